"""Learning to forage through imitation (GMMH): experience files, recall, scoring."""

from __future__ import annotations

from vicarious.foraging import noise
from vicarious.foraging.experience import DISTANCE_SCALE, VECTOR_NAMES, ExperienceFile, encode
from vicarious.foraging.recall import VOTES, RecallLearner
from vicarious.foraging.scoring import (
    PENALTIES,
    RecallOutcome,
    recall_episode,
    score,
    teacher_episode,
)
from vicarious.foraging.storage import (
    EXPERIENCE_FORMAT_VERSION,
    load_experience,
    load_experience_dir,
    save_experience,
)
from vicarious.foraging.training import (
    COMPLETE_SETUPS,
    CORRECTION_ANGLE,
    CORRECTION_STEP,
    TrainingEpisode,
    train_episode,
    training_pool,
)

__all__ = [
    "COMPLETE_SETUPS",
    "CORRECTION_ANGLE",
    "CORRECTION_STEP",
    "DISTANCE_SCALE",
    "EXPERIENCE_FORMAT_VERSION",
    "PENALTIES",
    "VECTOR_NAMES",
    "VOTES",
    "ExperienceFile",
    "RecallLearner",
    "RecallOutcome",
    "TrainingEpisode",
    "encode",
    "load_experience",
    "load_experience_dir",
    "noise",
    "recall_episode",
    "save_experience",
    "score",
    "teacher_episode",
    "train_episode",
    "training_pool",
]
