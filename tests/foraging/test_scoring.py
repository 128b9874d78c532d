"""The GMMH score and penalties, and a recall episode end to end."""

from __future__ import annotations

import numpy as np
import pytest

from vicarious.foraging import PENALTIES, RecallLearner, recall_episode, score, train_episode
from vicarious.foraging.scoring import teacher_episode
from vicarious.world import gmmh_recall_scene


def test_score_and_penalties() -> None:
    assert score(80, 100, 0.0) == 80.0
    assert PENALTIES[1](1, 1) == -20.0 and PENALTIES[1](0, 1) == 0.0
    assert PENALTIES[2](2, 2) == -20.0 and PENALTIES[2](1, 2) == -5.0
    assert PENALTIES[3](2, 2) == -20.0 and PENALTIES[4](1, 2) == -10.0
    with pytest.raises(ValueError):
        score(1, 0, 0.0)


def test_a_trained_learner_forages() -> None:
    files = [train_episode("A", s).experience().unique() for s in (1, 2, 3)]
    learner = RecallLearner().fit(files)
    rng = np.random.default_rng(0)
    scene = gmmh_recall_scene(rng)
    out = recall_episode(learner, scene, 7, rng, 800)
    assert out.collected >= 1 and out.correct / out.steps > 0.6
    teacher = teacher_episode(scene, 7, 800)
    assert teacher.collected == 2
