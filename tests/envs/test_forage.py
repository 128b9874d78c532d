"""Forage-v0: the Gymnasium contract, the oracle in info, collection and replay."""

from __future__ import annotations

import gymnasium as gym
import numpy as np
import pytest
from gymnasium.utils.env_checker import check_env

import vicarious.envs  # noqa: F401  (registers the environments)
from vicarious.behaviours import Behaviour, correct_behaviour
from vicarious.envs import ForageEnv
from vicarious.errors import ActionError, ConfigError


def test_passes_gymnasium_env_checker() -> None:
    env = gym.make("vicarious/Forage-v0", render_mode="rgb_array")
    check_env(env.unwrapped)


@pytest.mark.parametrize("variant", ["euclidean", "discretised"])
def test_replay_same_seed_same_actions(variant: str) -> None:
    actions = np.random.default_rng(0).integers(0, 10, size=200)

    def rollout() -> list[np.ndarray]:
        env = ForageEnv(variant=variant)
        obs, _ = env.reset(seed=4)
        seen = [obs]
        for a in actions:
            obs, *_ = env.step(int(a))
            seen.append(obs)
        return seen

    for a, b in zip(rollout(), rollout(), strict=True):
        np.testing.assert_array_equal(a, b)


def test_following_the_oracle_collects_all_food() -> None:
    env = ForageEnv(max_steps=1500)
    _, info = env.reset(seed=1)
    correct = Behaviour.SEARCH_FOR_FOOD
    total = 0.0
    for _ in range(1500):
        _, reward, terminated, truncated, info = env.step(int(correct))
        total += reward
        assert info["correct"]
        if terminated or truncated:
            break
        correct = Behaviour(_next_correct(env))
    assert terminated, "the teacher's own policy should clear the arena"
    assert total == 2.0 and info["collected"] == 2


def _next_correct(env: ForageEnv) -> int:
    assert env.world is not None
    return int(correct_behaviour(env.agent.state(env.world)))


def test_observation_is_the_state_vector() -> None:
    env = ForageEnv()
    obs, _ = env.reset(seed=0)
    assert obs.shape == (8,) and obs.dtype == np.float32
    assert obs[3:7].sum() == 1.0  # one-hot food type: unknown at the start
    assert obs[3] == 1.0


def test_bad_input() -> None:
    with pytest.raises(ConfigError, match="variant"):
        ForageEnv(variant="fuzzy")
    with pytest.raises(ConfigError, match="food type"):
        ForageEnv(food_types=("chocolate",))
    env = ForageEnv()
    with pytest.raises(ActionError):
        env.step(0)
    env.reset(seed=0)
    with pytest.raises(ActionError, match="behaviour"):
        env.step(10)
