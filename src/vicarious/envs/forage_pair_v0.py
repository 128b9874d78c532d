"""``forage_pair_v0``: GMMH training as a PettingZoo parallel environment.

The teacher and the learner forage in their twin corridors (GMMH §5, Figure 1);
each picks one of the ten behaviours per step. The learner's info carries the
behaviour the teacher "shouted" in the same step.
"""

from __future__ import annotations

import functools
from typing import Any, ClassVar

import gymnasium as gym
import numpy as np
import numpy.typing as npt
from pettingzoo import ParallelEnv

from vicarious.behaviours import Behaviour, ForagingAgent, correct_behaviour
from vicarious.envs.forage import state_space
from vicarious.errors import ActionError, ConfigError
from vicarious.perception import StateVariant
from vicarious.world import Action, World, gmmh_training_scene, training_places_rng
from vicarious.world import constants as WC

__all__ = ["AGENTS", "ForagePairEnv", "env", "parallel_env"]

AGENTS = ("teacher", "learner")
#: Default step limit of a training episode (our choice).
DEFAULT_MAX_STEPS = 800

Obs = npt.NDArray[np.float32]


class ForagePairEnv(ParallelEnv[str, Obs, int]):  # type: ignore[misc]
    """Teacher (robot 0) and learner (robot 1) in twin corridors, stepped together.

    Args:
        setup: ``"A"`` (robot mid-corridor, food at the far end), ``"B"`` (swapped), or
            ``"R"`` (beyond the paper: robot and food at random places, drawn anew by
            each ``reset(seed=…)`` as ``train_episode("R", seed)`` draws them).
        max_steps: Step limit.
        variant: ``"euclidean"`` or ``"discretised"`` state vector.
        motor_noise: Wheel noise of the world.
        render_mode: ``"rgb_array"`` or ``None``.
    """

    metadata: ClassVar[dict[str, Any]] = {
        "render_modes": ["rgb_array"],
        "name": "forage_pair_v0",
        "render_fps": 10,
        "is_parallelizable": True,
    }

    def __init__(
        self,
        setup: str = "A",
        max_steps: int = DEFAULT_MAX_STEPS,
        variant: str = "euclidean",
        motor_noise: float = WC.MOTOR_NOISE_SIGMA,
        render_mode: str | None = None,
    ) -> None:
        self.setup, self.motor_noise = setup, motor_noise
        places = training_places_rng(0) if setup == "R" else None
        self.config = gmmh_training_scene(setup, motor_noise=motor_noise, rng=places)
        if max_steps < 1:
            raise ConfigError(f"forage_pair_v0: max_steps must be ≥ 1, got {max_steps}")
        try:
            self.variant = StateVariant(variant)
        except ValueError as exc:
            raise ConfigError(f"forage_pair_v0: unknown variant {variant!r}") from exc
        if render_mode not in (None, "rgb_array"):
            raise ConfigError(f"forage_pair_v0: unsupported render_mode {render_mode!r}")
        self.max_steps = max_steps
        self.render_mode = render_mode
        self.possible_agents = list(AGENTS)
        self.agents: list[str] = []
        self._agents = {name: ForagingAgent(i) for i, name in enumerate(AGENTS)}
        self.world = World(self.config)

    @functools.cache  # noqa: B019 - one space object per agent, as PettingZoo asks
    def observation_space(self, agent: str) -> gym.spaces.Space[Any]:
        """The state-vector space, the same for both agents."""
        return state_space()

    @functools.cache  # noqa: B019
    def action_space(self, agent: str) -> gym.spaces.Space[Any]:
        """The ten GMMH behaviours."""
        return gym.spaces.Discrete(len(Behaviour))

    def _obs(self, name: str) -> Obs:
        return self._agents[name].state(self.world).vector(self.variant).astype(np.float32)

    def _done(self, name: str) -> bool:
        room = self.world.robots[self._agents[name].robot].room
        return all(self.world.objects[j].collected for j in self.world.objects_in_room(room))

    def reset(
        self, seed: int | None = None, options: dict[str, Any] | None = None
    ) -> tuple[dict[str, Obs], dict[str, dict[str, Any]]]:
        """Start a training episode; ``seed`` seeds the world (and setup R's places).

        Without a seed the episode starts again from the same places.
        """
        if seed is not None:
            if self.setup == "R":
                places = training_places_rng(seed)
                self.config = gmmh_training_scene("R", motor_noise=self.motor_noise, rng=places)
            self.world = World(self.config, seed=seed)
        else:
            self.world.reset()
        self.agents = list(self.possible_agents)
        for agent in self._agents.values():
            agent.reset()
        return {a: self._obs(a) for a in self.agents}, {a: {} for a in self.agents}

    def step(
        self, actions: dict[str, int]
    ) -> tuple[
        dict[str, Obs],
        dict[str, float],
        dict[str, bool],
        dict[str, bool],
        dict[str, dict[str, Any]],
    ]:
        """Both robots execute their behaviour for one step; a done agent stands still."""
        if not self.agents:
            raise ActionError("forage_pair_v0: call reset() before step()")
        for name in self.agents:
            if name not in actions:
                raise ActionError(f"forage_pair_v0: no action for agent {name!r}")
            if not self.action_space(name).contains(actions[name]):
                raise ActionError(
                    f"forage_pair_v0: action {actions[name]!r} of {name!r} is not 0..9"
                )
        infos: dict[str, dict[str, Any]] = {}
        commands: list[Action] = []
        before = {}
        for name, agent in self._agents.items():
            room = self.world.robots[agent.robot].room
            before[name] = sum(
                self.world.objects[j].collected for j in self.world.objects_in_room(room)
            )
            if name in self.agents:
                state = agent.state(self.world)
                behaviour = Behaviour(int(actions[name]))
                infos[name] = {"correct_behaviour": int(correct_behaviour(state))}
                commands.append(agent.act(self.world, behaviour))
            else:
                commands.append(Action())
        if "learner" in infos and "teacher" in actions:
            infos["learner"]["heard"] = int(actions["teacher"])
        self.world.step(commands)
        obs, rewards, terms, truncs = {}, {}, {}, {}
        for name in self.agents:
            room = self.world.robots[self._agents[name].robot].room
            after = sum(self.world.objects[j].collected for j in self.world.objects_in_room(room))
            obs[name] = self._obs(name)
            rewards[name] = float(after - before[name])
            terms[name] = self._done(name)
            truncs[name] = not terms[name] and self.world.t >= self.max_steps
        self.agents = [a for a in self.agents if not (terms[a] or truncs[a])]
        return obs, rewards, terms, truncs, infos

    def render(self) -> npt.NDArray[np.uint8] | None:
        """Both corridors side by side, when ``render_mode == "rgb_array"``."""
        if self.render_mode != "rgb_array":
            return None
        return self.world.render()

    def close(self) -> None:
        """Nothing to release."""

    def state(self) -> npt.NDArray[np.float32]:
        """Both agents' state vectors side by side."""
        return np.concatenate([self._obs(a) for a in self.possible_agents])


def parallel_env(**kwargs: Any) -> ForagePairEnv:
    """The parallel environment (PettingZoo convention)."""
    return ForagePairEnv(**kwargs)


env = parallel_env
