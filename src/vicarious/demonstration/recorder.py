"""Recording a demonstrator's episode in a fresh world as a Trace (spec §4)."""

from __future__ import annotations

import sys
from collections.abc import Callable, Sequence
from dataclasses import dataclass
from typing import Any

import numpy as np
import numpy.typing as npt
from tqdm import tqdm

from vicarious.behaviours.demonstrator import Decision, Demonstrator
from vicarious.demonstration.trace import FPS, Trace
from vicarious.errors import ConfigError, DataError
from vicarious.perception import condition_vocabulary, conditions
from vicarious.world import Action, World, WorldConfig, config_to_dict
from vicarious.world.state import ROBOT_FIELDS

__all__ = ["RecordingWorld", "record"]

_SIGNALS = (-1, 0, 1)


def _count(name: str, value: object, low: int) -> int:
    """``value`` as a Python int ≥ ``low`` (numpy integers welcome), else ConfigError."""
    if isinstance(value, bool) or not isinstance(value, int | np.integer) or value < low:
        raise ConfigError(f"record: {name} must be an integer ≥ {low}, got {value!r}")
    return int(value)


def _index(names: tuple[str, ...], what: str) -> dict[str, int]:
    index: dict[str, int] = {}
    for k, name in enumerate(names):
        if not isinstance(name, str) or name in index:
            raise DataError(f"record: {what} {name!r} is not a string or appears twice")
        index[name] = k
    return index


def _check_decision(decision: Decision, t: int, n: int) -> npt.NDArray[np.float64]:
    """The decision's actions as an (n, 4) array; DataError on a malformed decision."""
    if len(decision.actions) != n:
        raise DataError(
            f"record: frame {t}: the demonstrator gave {len(decision.actions)} actions "
            f"for {n} robots"
        )
    rows = []
    for i, a in enumerate(decision.actions):
        try:
            row = [float(v) for v in a]
        except (TypeError, ValueError):
            row = []
        if len(row) != 4:
            raise DataError(
                f"record: frame {t}: the action for robot {i} must be "
                f"(left, right, arm, fingers), got {a!r}"
            )
        rows.append(row)
    actions = np.array(rows, dtype=np.float64).reshape(n, 4)
    signal = decision.signal
    if isinstance(signal, bool) or signal not in _SIGNALS:
        raise DataError(f"record: frame {t}: signal {signal!r} is not one of -1, 0, +1")
    return actions


def record(
    config: WorldConfig,
    demonstrator: Demonstrator,
    *,
    seed: int,
    max_steps: int,
    scenario: str | None = None,
    episode_index: int = 0,
    progress: bool = False,
) -> Trace:
    """Run ``demonstrator`` in ``World(config, seed=seed)`` and record every frame.

    Each frame stores the world as it is before acting, the demonstrating
    robot's conditions, and the decision (actions, signal, label). Recording
    stops after the frame the demonstrator says is done, or at ``max_steps``.

    Args:
        config: The scene.
        demonstrator: Anything satisfying the ``Demonstrator`` protocol.
        seed: Seed of the world (motor and sensor noise).
        max_steps: Most frames to record.
        scenario: Name stored in the trace; by default ``demonstrator.name``.
        episode_index: Index of the episode in its dataset.
        progress: Show a progress bar on stderr.

    Returns:
        The trace; ``completed`` says whether the demonstrator finished.

    Raises:
        ConfigError: for a bad seed, step cap, scene or demonstrator robot.
        DataError: for a decision with an unknown label, a bad signal or the
            wrong number of actions, naming the frame.
    """
    seed = _count("seed", seed, 0)
    max_steps = _count("max_steps", max_steps, 1)
    episode_index = _count("episode_index", episode_index, 0)
    world = World(config, seed=seed)
    demonstrator.reset(world)
    labels = tuple(demonstrator.labels)
    label_index = _index(labels, "demonstrator label")
    names = condition_vocabulary()
    cond_index = _index(names, "condition")
    robot = demonstrator.robot
    n, m = len(world.robots), len(world.objects)
    if isinstance(robot, bool) or not isinstance(robot, int) or not 0 <= robot < n:
        raise ConfigError(f"record: demonstrator robot {robot!r} is not one of the {n} robots")
    robots = np.empty((max_steps, n, ROBOT_FIELDS))
    objects = np.empty((max_steps, m, 4))
    action = np.empty((max_steps, n, 4))
    signal = np.empty(max_steps, dtype=np.int8)
    label = np.empty(max_steps, dtype=np.int16)
    multi_hot = np.zeros((max_steps, len(names)), dtype=bool)
    completed = False
    length = max_steps
    with tqdm(
        total=max_steps,
        disable=not progress,
        file=sys.stderr,
        desc=scenario or demonstrator.name,
        unit="frame",
    ) as bar:
        for t in range(max_steps):
            state = world.get_state()
            robots[t] = state["robots"]
            objects[t] = state["objects"]
            for name in conditions(world, robot):
                if name not in cond_index:
                    raise DataError(
                        f"record: frame {t}: condition {name!r} is not in the vocabulary"
                    )
                multi_hot[t, cond_index[name]] = True
            decision = demonstrator.decide(world)
            action[t] = _check_decision(decision, t, n)
            if decision.label not in label_index:
                raise DataError(
                    f"record: frame {t}: label {decision.label!r} is not one of the "
                    f"demonstrator's labels {labels}"
                )
            label[t] = label_index[decision.label]
            signal[t] = decision.signal
            bar.update(1)
            if decision.done:
                completed = True
                length = t + 1
                break
            if t + 1 < max_steps:
                world.step(decision.actions)
    return _assemble(
        _Frames(
            robots[:length],
            objects[:length],
            action[:length],
            signal[:length],
            label[:length],
            multi_hot[:length],
            labels,
            names,
        ),
        scenario=demonstrator.name if scenario is None else scenario,
        seed=seed,
        robot=robot,
        completed=completed,
        config=config,
        episode_index=episode_index,
    )


@dataclass(frozen=True)
class _Frames:
    """Per-frame rows of a recording, and the vocabularies of its label and condition columns."""

    robots: npt.NDArray[np.float64]
    objects: npt.NDArray[np.float64]
    action: npt.NDArray[np.float64]
    signal: npt.NDArray[np.int8]
    label: npt.NDArray[np.int16]
    multi_hot: npt.NDArray[np.bool_]
    labels: tuple[str, ...]
    condition_names: tuple[str, ...]


def _assemble(
    frames: _Frames,
    *,
    scenario: str,
    seed: int,
    robot: int,
    completed: bool,
    config: WorldConfig,
    episode_index: int,
) -> Trace:
    """A Trace from per-frame ``get_state`` rows: robots (T, n, ROBOT_FIELDS), objects (T, m, 4)."""
    robots, objects = frames.robots, frames.objects
    index = np.arange(len(robots), dtype=np.int64)
    return Trace(
        frame_index=index,
        timestamp=index / FPS,
        robot_pose=robots[:, :, 0:3].copy(),
        robot_arm=robots[:, :, 3].astype(np.int8),
        robot_fingers=robots[:, :, 4].astype(np.int8),
        robot_held=robots[:, :, 5].astype(np.int16),
        object_xy=objects[:, :, 0:2].copy(),
        object_held_by=objects[:, :, 2].astype(np.int16),
        object_collected=objects[:, :, 3].astype(bool),
        action=frames.action.copy(),
        signal=frames.signal.copy(),
        label=frames.label.copy(),
        conditions=frames.multi_hot.copy(),
        labels=frames.labels,
        condition_names=frames.condition_names,
        scenario=scenario,
        seed=seed,
        demonstrator_robot=robot,
        completed=completed,
        world_config=config_to_dict(config),
        episode_index=episode_index,
    )


class RecordingWorld(World):
    """A world that keeps every frame it steps through, to be turned into a Trace.

    For agents that run their own loop over a world (the CH imitator's motor
    primitives step it several times per decision): each ``step`` first stores the
    world as it is and the actions about to be taken, exactly as ``record`` stores a
    demonstrator's frames, together with robot ``robot``'s conditions.

    Args:
        config: The scene.
        seed: Seed of the world.
        robot: The robot whose conditions are kept (the "demonstrator" of the trace).
        perceive: The conditions to keep (default: Figure 6's, ``perception.conditions``),
            e.g. a domain's own (``perception.wall_conditions``).
        vocabulary: Every name ``perceive`` can return (required with ``perceive``).

    Raises:
        ConfigError: for a robot that is not in the scene, or ``perceive`` without
            ``vocabulary``.
    """

    def __init__(
        self,
        config: WorldConfig,
        seed: int,
        *,
        robot: int = 0,
        perceive: Callable[[World, int], frozenset[str]] | None = None,
        vocabulary: tuple[str, ...] | None = None,
    ) -> None:
        if perceive is not None and vocabulary is None:
            raise ConfigError("RecordingWorld: give the vocabulary of the perceive function")
        super().__init__(config, seed=seed)
        if not 0 <= robot < len(self.robots):
            raise ConfigError(
                f"RecordingWorld: robot {robot} is not one of the {len(self.robots)} robots"
            )
        self.recorded_robot = robot
        self.seed = seed
        self._perceive = conditions if perceive is None else perceive
        self._names = condition_vocabulary() if vocabulary is None else vocabulary
        self._cond_index = {name: k for k, name in enumerate(self._names)}
        self._robots: list[npt.NDArray[np.float64]] = []
        self._objects: list[npt.NDArray[np.float64]] = []
        self._actions: list[npt.NDArray[np.float64]] = []
        self._conditions: list[npt.NDArray[np.bool_]] = []

    def reset(self, seed: int | None = None) -> None:
        """Reset the world (``World.reset``) and forget the frames kept so far."""
        super().reset(seed=seed)
        if hasattr(self, "_robots"):  # World.__init__ resets before the lists exist
            for kept in self._kept:
                kept.clear()

    @property
    def _kept(self) -> tuple[list[Any], ...]:
        return (self._robots, self._objects, self._actions, self._conditions)

    def _keep(self, actions: npt.NDArray[np.float64]) -> None:
        row = np.zeros(len(self._names), dtype=bool)
        for name in self._perceive(self, self.recorded_robot):
            k = self._cond_index.get(name)
            if k is None:
                raise DataError(f"RecordingWorld: condition {name!r} is not in the vocabulary")
            row[k] = True
        state = self.get_state()
        self._robots.append(state["robots"])
        self._objects.append(state["objects"])
        self._actions.append(actions)
        self._conditions.append(row)

    def step(
        self, actions: Sequence[Action] | Sequence[Sequence[float]] | npt.NDArray[Any]
    ) -> None:
        """Store the frame, then advance the world by one control step.

        Raises:
            ActionError: as ``World.step`` for bad actions; nothing is kept then.
        """
        self._keep(np.zeros((len(self.robots), 4)))
        try:
            super().step(actions)
        except Exception:
            for kept in self._kept:
                kept.pop()
            raise
        # The world has checked the actions: they are (left, right, arm, fingers) each.
        self._actions[-1] = np.array([[float(v) for v in a] for a in actions], dtype=np.float64)

    def trace(
        self,
        labels: Sequence[str],
        signals: Sequence[int],
        *,
        vocabulary: tuple[str, ...],
        scenario: str,
        completed: bool,
    ) -> Trace:
        """The recorded frames, plus the world as it is now (idle), as a Trace.

        Args:
            labels: One label per frame (``n_frames`` of them).
            signals: One signal in {-1, 0, +1} per frame.
            vocabulary: Every label used.
            scenario: The trace's name.
            completed: Whether the agent finished what it set out to do.

        Raises:
            DataError: for label or signal sequences of the wrong length or content.
        """
        self._keep(np.zeros((len(self.robots), 4)))
        try:
            n = len(self._robots)
            if len(labels) != n or len(signals) != n:
                raise DataError(
                    f"RecordingWorld.trace: {n} frames but {len(labels)} labels and "
                    f"{len(signals)} signals"
                )
            index = _index(vocabulary, "label")
            unknown = sorted(set(labels) - set(index))
            if unknown:
                raise DataError(f"RecordingWorld.trace: labels {unknown} are not in the vocabulary")
            bad = sorted(set(signals) - set(_SIGNALS))
            if bad:
                raise DataError(f"RecordingWorld.trace: signals {bad} are not -1, 0 or +1")
            return _assemble(
                _Frames(
                    np.array(self._robots),
                    np.array(self._objects),
                    np.array(self._actions),
                    np.array(signals, dtype=np.int8),
                    np.array([index[name] for name in labels], dtype=np.int16),
                    np.array(self._conditions),
                    vocabulary,
                    self._names,
                ),
                scenario=scenario,
                seed=self.seed,
                robot=self.recorded_robot,
                completed=completed,
                config=self.config,
                episode_index=0,
            )
        finally:
            for kept in self._kept:
                kept.pop()

    @property
    def n_frames(self) -> int:
        """Frames a trace made now would hold: the steps taken, plus the current state."""
        return len(self._robots) + 1
