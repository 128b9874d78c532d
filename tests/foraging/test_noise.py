"""GMMH §7's noisy experience vectors and orienting failures, counted."""

from __future__ import annotations

import dataclasses

import numpy as np
import pytest

from vicarious.behaviours import Behaviour
from vicarious.errors import ConfigError
from vicarious.foraging import (
    ExperienceFile,
    RecallLearner,
    TrainingEpisode,
    noise,
    recall_episode,
    train_episode,
)
from vicarious.perception import StateVariant
from vicarious.world import gmmh_recall_scene


@pytest.fixture(scope="module")
def episode() -> TrainingEpisode:
    return train_episode("A", 1)


def test_each_step_has_the_trees_behaviour_for_the_true_state(
    episode: TrainingEpisode,
) -> None:
    assert len(episode.truth) == len(episode.heard) == len(episode.states)
    heard, truth = noise.noisy_rows(episode)
    assert 0.0 <= noise.noisy_share([episode]) == float(np.mean(heard != truth)) < 0.5


def test_the_share_counts_the_steps_whose_shout_is_not_the_truth(
    episode: TrainingEpisode,
) -> None:
    truth = list(episode.heard)
    truth[:10] = [Behaviour.ORIENT_WITH_FOOD] * 10
    truth[0] = episode.heard[0]  # one of the ten agrees with the shout
    made = dataclasses.replace(episode, truth=tuple(truth))
    changed = sum(h != t for h, t in zip(episode.heard[:10], truth[:10], strict=True))
    assert noise.noisy_share([made]) == pytest.approx(changed / len(truth))
    pairs = noise.noisy_pairs([made])
    assert next(iter(pairs)) == "MOVE_SLOWLY heard, ORIENT_WITH_FOOD true"  # GMMH's pair first
    assert sum(pairs.values()) == pytest.approx(changed / len(truth))


def test_filtered_files_are_counted_on_their_unique_rows(episode: TrainingEpisode) -> None:
    heard, _ = noise.noisy_rows(episode, filtered=True)
    assert len(heard) == len(episode.experience().unique()) < len(episode.heard)


def test_an_episode_without_its_truth_is_refused(episode: TrainingEpisode) -> None:
    with pytest.raises(ConfigError, match="truth"):
        noise.noisy_share([dataclasses.replace(episode, truth=())])


def test_a_learner_that_only_approaches_fails_to_orient_next_to_food() -> None:
    # Every vector says "move slowly": next to food the IR reflex turns it away.
    vectors = np.tile([0.0, 0.05, 0.5, 0.0, 1.0, 0.0, 0.0, 0.0], (4, 1))
    vectors[:, 1] = [0.01, 0.05, 0.2, 0.5]
    behaviours = np.full(4, int(Behaviour.MOVE_SLOWLY), dtype=np.int8)
    learner = RecallLearner().fit(
        [ExperienceFile(vectors, behaviours, StateVariant.EUCLIDEAN, "A", True, 0)]
    )
    rng = np.random.default_rng(3)
    out = recall_episode(learner, gmmh_recall_scene(rng), 5, rng, 600)
    assert out.collected == 0 and out.orienting_failures >= 1


def test_the_behaviour_share_counts_heard_and_true_steps(episode: TrainingEpisode) -> None:
    slow = noise.behaviour_share([episode], Behaviour.MOVE_SLOWLY)
    heard = sum(b is Behaviour.MOVE_SLOWLY for b in episode.heard) / len(episode.heard)
    true = sum(b is Behaviour.MOVE_SLOWLY for b in episode.truth) / len(episode.truth)
    assert slow == {"heard": heard, "true": true} and 0.0 < heard < 1.0
    assert noise.behaviour_share([], Behaviour.MOVE_SLOWLY) == {"heard": 0.0, "true": 0.0}
