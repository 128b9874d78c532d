"""``vicarious/GoToGreen-v0``: the CH §4.2 vicarious-learning task as a Gymnasium environment."""

from __future__ import annotations

import math
from typing import Any

import gymnasium as gym
import numpy as np
import numpy.typing as npt

from vicarious.errors import ActionError, ConfigError
from vicarious.perception import sector_input
from vicarious.world import VL_LAYOUTS, Action, Colour, World, ch_vl_scene
from vicarious.world import constants as WC

__all__ = ["GO_TO_GREEN_ACTIONS", "GoToGreenEnv"]

#: Discrete actions of the VL task (spec §6, our choice): forward, turn left, turn right.
GO_TO_GREEN_ACTIONS = ("forward", "turn-left", "turn-right")
#: Turn speed of the turning actions, rad/s (spec §1: turning up to 60°/s).
_TURN = WC.MAX_TURN_RATE * WC.AXLE_LENGTH / 2.0
_WHEELS = (
    Action(WC.FAST_SPEED, WC.FAST_SPEED),
    Action(-_TURN, _TURN),
    Action(_TURN, -_TURN),
)
#: Default episode cap in steps (our choice: 300 simulated seconds).
DEFAULT_MAX_STEPS = 3000


class GoToGreenEnv(gym.Env[npt.NDArray[Any], np.int64]):
    """Move to the green object in the 4 ft arena with five coloured objects (CH §4.2).

    Observation: the 6-dim sector input (green left/front/right, red left/front/right).
    Reward: +1 for touching green (the episode ends), −1 at the onset of touching red.
    The scene is re-drawn from the environment's generator at every reset.

    Args:
        max_steps: Steps before the episode is truncated.
        continuous: Sector entries 1 − d/R instead of 0/1 (beyond the paper).
        motor_noise: Wheel noise of the world.
        render_mode: ``"rgb_array"`` or ``None``.
        layout: The scene's layout (``world.VL_LAYOUTS``): every object at random, or
            red on the robot's way to green (CH Figure 4's scene, spec §1 revised).
    """

    metadata = {"render_modes": ["rgb_array"], "render_fps": 10}  # noqa: RUF012

    def __init__(
        self,
        max_steps: int = DEFAULT_MAX_STEPS,
        continuous: bool = False,
        motor_noise: float = WC.MOTOR_NOISE_SIGMA,
        render_mode: str | None = None,
        layout: str = "random",
    ) -> None:
        if max_steps < 1:
            raise ConfigError(f"GoToGreen-v0: max_steps must be ≥ 1, got {max_steps}")
        if render_mode not in (None, "rgb_array"):
            raise ConfigError(f"GoToGreen-v0: unsupported render_mode {render_mode!r}")
        if layout not in VL_LAYOUTS:
            raise ConfigError(f"GoToGreen-v0: layout must be one of {VL_LAYOUTS}, got {layout!r}")
        self.layout = layout
        self.max_steps = max_steps
        self.continuous = continuous
        self.motor_noise = motor_noise
        self.render_mode = render_mode
        self.observation_space = gym.spaces.Box(0.0, 1.0, shape=(6,), dtype=np.float32)
        self.action_space = gym.spaces.Discrete(len(GO_TO_GREEN_ACTIONS))
        self.world: World | None = None
        self._touching_red = False

    def _obs(self) -> npt.NDArray[np.float32]:
        assert self.world is not None
        return sector_input(self.world, 0, continuous=self.continuous).astype(np.float32)

    def _touch(self, colour: Colour) -> bool:
        assert self.world is not None
        return any(self.world.objects[j].colour is colour for j in self.world.touching[0])

    def _info(self) -> dict[str, Any]:
        assert self.world is not None
        w = self.world
        me = w.robots[0]
        reds = [o for o in w.objects if o.colour is Colour.RED]
        d_red = min((math.hypot(o.x - me.x, o.y - me.y) - o.radius for o in reds), default=math.inf)
        return {"step": w.t, "touching_red": self._touching_red, "distance_to_red": d_red}

    def reset(
        self, *, seed: int | None = None, options: dict[str, Any] | None = None
    ) -> tuple[npt.NDArray[np.float32], dict[str, Any]]:
        """Draw a new scene and put the robot in it."""
        super().reset(seed=seed)
        config = ch_vl_scene(self.np_random, layout=self.layout, motor_noise=self.motor_noise)
        self.world = World(config, seed=int(self.np_random.integers(2**63 - 1)))
        self._touching_red = self._touch(Colour.RED)
        return self._obs(), self._info()

    def step(
        self, action: int | np.int64
    ) -> tuple[npt.NDArray[np.float32], float, bool, bool, dict[str, Any]]:
        """Run one of forward / turn-left / turn-right for one 0.1 s step."""
        if self.world is None:
            raise ActionError("GoToGreen-v0: call reset() before step()")
        if not self.action_space.contains(action):
            raise ActionError(f"GoToGreen-v0: action {action!r} is not in {{0, 1, 2}}")
        self.world.step([_WHEELS[int(action)]])
        reward = 0.0
        red = self._touch(Colour.RED)
        if red and not self._touching_red:
            reward -= 1.0
        self._touching_red = red
        terminated = self._touch(Colour.GREEN)
        if terminated:
            reward += 1.0
        truncated = not terminated and self.world.t >= self.max_steps
        return self._obs(), reward, terminated, truncated, self._info()

    def render(self) -> npt.NDArray[np.uint8] | None:
        """An RGB picture of the arena when ``render_mode == "rgb_array"``."""
        if self.render_mode != "rgb_array" or self.world is None:
            return None
        return self.world.render(scale=300.0)
