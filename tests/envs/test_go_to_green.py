"""GoToGreen-v0: the Gymnasium contract, rewards, and replay."""

from __future__ import annotations

import gymnasium as gym
import numpy as np
import pytest
from gymnasium.utils.env_checker import check_env

import vicarious.envs  # noqa: F401  (registers the environments)
from vicarious.envs import GoToGreenEnv
from vicarious.errors import ActionError, ConfigError, VicariousError
from vicarious.world import Colour


def test_passes_gymnasium_env_checker() -> None:
    env = gym.make("vicarious/GoToGreen-v0", render_mode="rgb_array")
    check_env(env.unwrapped)


def test_replay_same_seed_same_actions_same_observations() -> None:
    actions = np.random.default_rng(3).integers(0, 3, size=300)

    def rollout() -> list[np.ndarray]:
        env = GoToGreenEnv()
        obs, _ = env.reset(seed=11)
        seen = [obs]
        for a in actions:
            obs, _, term, trunc, _ = env.step(int(a))
            seen.append(obs)
            if term or trunc:
                break
        assert env.world is not None
        seen.append(np.array(env.world.robots[0].pose))
        return seen

    first, second = rollout(), rollout()
    assert len(first) == len(second)
    for a, b in zip(first, second, strict=True):
        np.testing.assert_array_equal(a, b)


def test_different_seeds_draw_different_scenes() -> None:
    env = GoToGreenEnv()
    env.reset(seed=1)
    assert env.world is not None
    a = [(o.x, o.y) for o in env.world.objects]
    env.reset(seed=2)
    b = [(o.x, o.y) for o in env.world.objects]
    assert a != b


def test_touching_green_ends_with_reward_one() -> None:
    env = GoToGreenEnv(motor_noise=0.0)
    env.reset(seed=0)
    world = env.world
    assert world is not None
    green = next(o for o in world.objects if o.colour is Colour.GREEN)
    robot = world.robots[0]
    # Put the robot just behind green, facing it: one step forward touches it.
    robot.theta = 0.0
    robot.x, robot.y = green.x - (0.0275 + green.radius + 0.002), green.y
    assert world.arena.rooms[0].contains_disc(robot.x, robot.y, 0.0275)
    _, reward, terminated, truncated, _ = env.step(0)
    assert terminated and not truncated
    assert reward >= 1.0


def test_onset_of_touching_red_costs_one_once() -> None:
    env = GoToGreenEnv(motor_noise=0.0)
    env.reset(seed=5)
    world = env.world
    assert world is not None
    red = next(o for o in world.objects if o.colour is Colour.RED)
    robot = world.robots[0]
    robot.theta = 0.0
    robot.x, robot.y = red.x - (0.0275 + red.radius + 0.002), red.y
    rewards = []
    for _ in range(3):
        _, r, term, _, info = env.step(0)
        rewards.append(r)
        assert not term
    assert rewards[0] == -1.0
    assert rewards[1:] == [0.0, 0.0]  # still touching: no new onset
    assert info["touching_red"]


def test_truncates_at_max_steps() -> None:
    env = GoToGreenEnv(max_steps=5)
    env.reset(seed=0)
    out = [env.step(1) for _ in range(5)]
    assert out[-1][3] is True
    assert not any(step[3] for step in out[:-1])


def test_bad_input_raises_project_errors() -> None:
    env = GoToGreenEnv()
    with pytest.raises(ActionError, match="reset"):
        env.step(0)
    env.reset(seed=0)
    with pytest.raises(ActionError, match="not in"):
        env.step(7)
    with pytest.raises(ConfigError, match="max_steps"):
        GoToGreenEnv(max_steps=0)
    assert issubclass(ActionError, VicariousError)


def test_render_returns_rgb() -> None:
    env = GoToGreenEnv(render_mode="rgb_array")
    env.reset(seed=0)
    frame = env.render()
    assert frame is not None and frame.ndim == 3 and frame.dtype == np.uint8
