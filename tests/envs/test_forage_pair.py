"""forage_pair_v0: the PettingZoo parallel contract, seeding, and the shout."""

from __future__ import annotations

import numpy as np
import pytest
from pettingzoo.test import parallel_api_test, parallel_seed_test

from vicarious.behaviours import correct_behaviour
from vicarious.envs import forage_pair_v0
from vicarious.errors import ActionError, ConfigError
from vicarious.foraging import train_episode
from vicarious.world import World


def test_parallel_api() -> None:
    parallel_api_test(forage_pair_v0.parallel_env(max_steps=150), num_cycles=200)


def test_parallel_seed() -> None:
    parallel_seed_test(lambda: forage_pair_v0.parallel_env(max_steps=150))


def test_agents_and_twin_corridors() -> None:
    env = forage_pair_v0.parallel_env()
    obs, _ = env.reset(seed=0)
    assert env.agents == ["teacher", "learner"]
    teacher, learner = env.world.robots
    assert teacher.room != learner.room
    # Identical corridors and starts: identical first observations.
    np.testing.assert_array_equal(obs["teacher"], obs["learner"])


def test_learner_hears_the_teachers_shout_and_both_forage() -> None:
    env = forage_pair_v0.parallel_env(max_steps=1200)
    env.reset(seed=3)
    collected = {"teacher": 0.0, "learner": 0.0}
    while env.agents:
        shout = int(correct_behaviour(env._agents["teacher"].state(env.world)))
        actions = {a: shout for a in env.agents}
        _, rewards, _, _, infos = env.step(actions)
        for a, r in rewards.items():
            collected[a] += r
        if "learner" in infos and "teacher" in actions:
            assert infos["learner"]["heard"] == shout
    assert collected["teacher"] == 1.0


def test_setup_r_draws_the_places_of_train_episode_from_each_reset_seed() -> None:
    parallel_api_test(forage_pair_v0.parallel_env(setup="R", max_steps=150), num_cycles=200)
    env = forage_pair_v0.parallel_env(setup="R")
    obs, _ = env.reset(seed=4)
    np.testing.assert_array_equal(obs["teacher"], obs["learner"])  # twin places
    episode = train_episode("R", 4)
    assert env.world.robots[1].pose == pytest.approx(World(env.config, seed=4).robots[1].pose)
    np.testing.assert_allclose(obs["learner"], episode.states[0].vector(), rtol=0, atol=1e-6)
    again, _ = env.reset()  # no seed: the same places again
    np.testing.assert_array_equal(again["learner"], obs["learner"])
    other, _ = env.reset(seed=5)
    assert not np.array_equal(other["learner"], obs["learner"])


def test_replay() -> None:
    def rollout() -> list[np.ndarray]:
        env = forage_pair_v0.parallel_env()
        obs, _ = env.reset(seed=9)
        seen = [obs["learner"]]
        rng = np.random.default_rng(1)
        for _ in range(100):
            obs, *_ = env.step({a: int(rng.integers(10)) for a in env.agents})
            seen.append(obs["learner"])
        return seen

    for a, b in zip(rollout(), rollout(), strict=True):
        np.testing.assert_array_equal(a, b)


def test_bad_input() -> None:
    with pytest.raises(ConfigError, match="setup"):
        forage_pair_v0.parallel_env(setup="C")
    env = forage_pair_v0.parallel_env()
    env.reset(seed=0)
    with pytest.raises(ActionError, match="no action"):
        env.step({"teacher": 0})
