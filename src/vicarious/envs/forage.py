"""``vicarious/Forage-v0``: the GMMH learner foraging alone, one behaviour per step."""

from __future__ import annotations

from typing import Any

import gymnasium as gym
import numpy as np
import numpy.typing as npt

from vicarious.behaviours import Behaviour, ForagingAgent, correct_behaviour, situation_of
from vicarious.errors import ActionError, ConfigError
from vicarious.perception import StateVariant
from vicarious.world import FoodType, World, gmmh_recall_scene
from vicarious.world import constants as WC

__all__ = ["ForageEnv", "state_space"]

#: Default step limit (spec §8: 800 steps, series 3 and 4).
DEFAULT_MAX_STEPS = 800


def state_space() -> gym.spaces.Box:
    """The space of GMMH state vectors as ``ForagingState.vector()`` makes them."""
    return gym.spaces.Box(0.0, 1.0, shape=(8,), dtype=np.float32)


class ForageEnv(gym.Env[npt.NDArray[Any], np.int64]):
    """Forage alone (GMMH §6): the state vector in, one of the ten behaviours out.

    Each step runs the chosen behaviour for one world step. Reward: +1 for each food
    collected (released at home). The episode ends when every food is home and is
    truncated at ``max_steps``. ``info["correct_behaviour"]`` is what the teacher's
    decision tree would have chosen in the state the action was taken in: the score
    of GMMH §6 counts these.

    Args:
        max_steps: Step limit.
        n_food: Food items in the arena.
        corridor: Forage in the 230 x 650 mm corridor (series 1) instead of the arena.
        variant: ``"euclidean"`` or ``"discretised"`` state vector.
        food_types: Names of the food types to draw from (default all liftable).
        motor_noise: Wheel noise of the world.
        render_mode: ``"rgb_array"`` or ``None``.
    """

    metadata = {"render_modes": ["rgb_array"], "render_fps": 10}  # noqa: RUF012

    def __init__(
        self,
        max_steps: int = DEFAULT_MAX_STEPS,
        n_food: int = 2,
        corridor: bool = False,
        variant: str = "euclidean",
        food_types: tuple[str, ...] = ("liftable",),
        motor_noise: float = WC.MOTOR_NOISE_SIGMA,
        render_mode: str | None = None,
    ) -> None:
        if max_steps < 1:
            raise ConfigError(f"Forage-v0: max_steps must be ≥ 1, got {max_steps}")
        if n_food < 1:
            raise ConfigError(f"Forage-v0: n_food must be ≥ 1, got {n_food}")
        try:
            self.variant = StateVariant(variant)
        except ValueError as exc:
            raise ConfigError(
                f"Forage-v0: variant must be 'euclidean' or 'discretised', got {variant!r}"
            ) from exc
        try:
            self.food_types = tuple(FoodType[name.upper()] for name in food_types)
        except KeyError as exc:
            raise ConfigError(f"Forage-v0: unknown food type in {food_types!r}") from exc
        if render_mode not in (None, "rgb_array"):
            raise ConfigError(f"Forage-v0: unsupported render_mode {render_mode!r}")
        self.max_steps = max_steps
        self.n_food = n_food
        self.corridor = corridor
        self.motor_noise = motor_noise
        self.render_mode = render_mode
        self.observation_space = state_space()
        self.action_space = gym.spaces.Discrete(len(Behaviour))
        self.world: World | None = None
        self.agent = ForagingAgent(0)

    def _obs(self) -> npt.NDArray[np.float32]:
        assert self.world is not None
        return self.agent.state(self.world).vector(self.variant).astype(np.float32)

    def _collected(self) -> int:
        assert self.world is not None
        return sum(o.collected for o in self.world.objects)

    def reset(
        self, *, seed: int | None = None, options: dict[str, Any] | None = None
    ) -> tuple[npt.NDArray[np.float32], dict[str, Any]]:
        """Draw random places for the robot and the food (spec §8) and start."""
        super().reset(seed=seed)
        config = gmmh_recall_scene(
            self.np_random,
            corridor=self.corridor,
            n_food=self.n_food,
            food_types=self.food_types,
            motor_noise=self.motor_noise,
        )
        self.world = World(config, seed=int(self.np_random.integers(2**63 - 1)))
        self.agent.reset()
        state = self.agent.state(self.world)
        info = {"situation": int(situation_of(state)), "collected": 0}
        return state.vector(self.variant).astype(np.float32), info

    def step(
        self, action: int | np.int64
    ) -> tuple[npt.NDArray[np.float32], float, bool, bool, dict[str, Any]]:
        """Execute behaviour ``action`` for one step."""
        if self.world is None:
            raise ActionError("Forage-v0: call reset() before step()")
        if not self.action_space.contains(action):
            raise ActionError(f"Forage-v0: action {action!r} is not a behaviour index 0..9")
        state = self.agent.state(self.world)
        correct = correct_behaviour(state)
        before = self._collected()
        self.world.step([self.agent.act(self.world, Behaviour(int(action)))])
        collected = self._collected()
        terminated = collected == len(self.world.objects)
        truncated = not terminated and self.world.t >= self.max_steps
        info = {
            "correct_behaviour": int(correct),
            "correct": int(correct) == int(action),
            "collected": collected,
        }
        return self._obs(), float(collected - before), terminated, truncated, info

    def render(self) -> npt.NDArray[np.uint8] | None:
        """An RGB picture of the arena when ``render_mode == "rgb_array"``."""
        if self.render_mode != "rgb_array" or self.world is None:
            return None
        return self.world.render()
