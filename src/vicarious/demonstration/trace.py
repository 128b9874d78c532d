"""One recorded demonstration episode as read-only numpy arrays (spec §4)."""

from __future__ import annotations

import copy
import operator
from dataclasses import dataclass, fields
from typing import Any, SupportsIndex

import numpy as np
import numpy.typing as npt

from vicarious.demonstration.validation import ARRAY_FIELDS, check_trace
from vicarious.errors import ConfigError
from vicarious.world import Arm, Fingers, World, WorldConfig, config_from_dict
from vicarious.world import constants as WC

__all__ = ["FPS", "Trace"]

#: Frames per second: one frame per world step of 0.1 s (CH §4.1 samples at 10 Hz).
FPS = round(1.0 / WC.DT)


@dataclass(frozen=True, kw_only=True, eq=False, repr=False)
class Trace:
    """One demonstration episode of T frames in a world of n robots and m objects.

    Frame t holds the world as it was *before* the decision of frame t was
    executed, and that decision. Arrays are validated on construction and then
    read-only; two traces are equal when every array and every metadata field is.

    Attributes:
        frame_index: (T,) int64, 0 … T-1.
        timestamp: (T,) float64 seconds, frame_index / FPS.
        robot_pose: (T, n, 3) float64 (x, y, theta) in metres and radians.
        robot_arm: (T, n) int8 ``Arm`` values.
        robot_fingers: (T, n) int8 ``Fingers`` values.
        robot_held: (T, n) int16 index of the held object, or -1.
        object_xy: (T, m, 2) float64 object centres.
        object_held_by: (T, m) int16 index of the holding robot, or -1.
        object_collected: (T, m) bool, collected at a home.
        action: (T, n, 4) float64 commanded (left, right, arm, fingers) per robot.
        signal: (T,) int8 demonstrator signal in {-1, 0, +1} (CH §3.1.1).
        label: (T,) int16 indices into ``labels``.
        conditions: (T, K) bool, the demonstrating robot's conditions (CH Fig. 6)
            multi-hot over ``condition_names``.
        labels: The demonstrator's label vocabulary.
        condition_names: The condition vocabulary, K names.
        scenario: Name of the demonstration, e.g. ``ch-demo1``.
        seed: Seed of the world the episode was recorded in.
        demonstrator_robot: Index of the demonstrating robot.
        completed: The demonstrator said done before the step cap.
        world_config: ``config_to_dict`` of the scene, to rebuild and draw it.
        episode_index: Index of the episode in its dataset.
    """

    frame_index: npt.NDArray[np.int64]
    timestamp: npt.NDArray[np.float64]
    robot_pose: npt.NDArray[np.float64]
    robot_arm: npt.NDArray[np.int8]
    robot_fingers: npt.NDArray[np.int8]
    robot_held: npt.NDArray[np.int16]
    object_xy: npt.NDArray[np.float64]
    object_held_by: npt.NDArray[np.int16]
    object_collected: npt.NDArray[np.bool_]
    action: npt.NDArray[np.float64]
    signal: npt.NDArray[np.int8]
    label: npt.NDArray[np.int16]
    conditions: npt.NDArray[np.bool_]
    labels: tuple[str, ...]
    condition_names: tuple[str, ...]
    scenario: str
    seed: int
    demonstrator_robot: int
    completed: bool
    world_config: dict[str, Any]
    episode_index: int = 0

    def __post_init__(self) -> None:
        """Validate every field and make the arrays read-only.

        Raises:
            TraceError: (a DataError) naming the first bad field and row.
        """
        for name in ("labels", "condition_names"):
            value = getattr(self, name)
            if isinstance(value, list):
                object.__setattr__(self, name, tuple(value))
        object.__setattr__(self, "world_config", copy.deepcopy(self.world_config))
        check_trace(self)
        for name, _, _ in ARRAY_FIELDS:
            view = getattr(self, name).view()
            view.flags.writeable = False
            object.__setattr__(self, name, view)

    # -- sizes ----------------------------------------------------------------
    def __len__(self) -> int:
        return int(self.frame_index.shape[0])

    @property
    def n_robots(self) -> int:
        """Number of robots in the world."""
        return int(self.robot_pose.shape[1])

    @property
    def n_objects(self) -> int:
        """Number of objects in the world."""
        return int(self.object_xy.shape[1])

    @property
    def config(self) -> WorldConfig:
        """The scene, rebuilt from ``world_config``."""
        return config_from_dict(self.world_config)

    # -- reading frames -------------------------------------------------------
    def _row(self, t: SupportsIndex) -> int:
        row = operator.index(t)
        length = len(self)
        if not -length <= row < length:
            raise IndexError(f"frame {row} is out of range for a trace of {length} frames")
        return row % length

    def boundaries(self) -> npt.NDArray[np.int64]:
        """Frames where a new segment's states start: t + 1 for each +1 signal at t, below T.

        CH §3.1.1: the signal at t says the step is complete in frame t's state, so
        that state ends the step's segment (its operator's effects are read there).
        """
        starts = np.flatnonzero(self.signal == 1) + 1
        return starts[starts < len(self)].astype(np.int64)

    def action_boundaries(self) -> npt.NDArray[np.int64]:
        """Frames where a new segment's actions start in ``khepera_stream``: each +1 signal's.

        The demonstrator does not stop to signal (spec §3): the action of the signal's
        frame is the next step's first, one frame before ``boundaries()``. This is the
        truth an induced segmenter of the action stream is scored against; add 1 to
        its boundaries to cut the states.
        """
        starts = np.flatnonzero(self.signal == 1)
        return starts[(starts > 0) & (starts < len(self) - 1)].astype(np.int64)

    def label_at(self, t: SupportsIndex) -> str:
        """The label of frame ``t``."""
        return self.labels[int(self.label[self._row(t)])]

    #: Alias of ``label_at``.
    labels_at = label_at

    def conditions_at(self, t: SupportsIndex) -> frozenset[str]:
        """The demonstrating robot's conditions at frame ``t``."""
        row = self.conditions[self._row(t)]
        return frozenset(self.condition_names[int(k)] for k in np.flatnonzero(row))

    def khepera_stream(self) -> npt.NDArray[np.float64]:
        """(T, 4) commanded (left, right, arm, fingers) speeds of the demonstrator (CH §4.1)."""
        return np.array(self.action[:, self.demonstrator_robot, :], dtype=np.float64)

    def world_at(self, t: SupportsIndex, world: World | None = None) -> World:
        """A world put into frame ``t``'s poses, gripper states and object places, for drawing.

        Args:
            t: The frame.
            world: A world of this trace's scene to reuse (faster in a loop); by
                default a new one is built. IR readings and the optical barrier are
                not recorded and are left as they were; a gripper part-way through
                a move is put at the state it last reached.

        Raises:
            ConfigError: if ``world`` has other numbers of robots or objects.
        """
        row = self._row(t)
        if world is None:
            world = World(self.config, seed=self.seed)
        elif (len(world.robots), len(world.objects)) != (self.n_robots, self.n_objects):
            raise ConfigError(
                f"world_at: the world has {len(world.robots)} robots and {len(world.objects)} "
                f"objects, the trace {self.n_robots} and {self.n_objects}"
            )
        for i, robot in enumerate(world.robots):
            robot.x, robot.y, robot.theta = (float(v) for v in self.robot_pose[row, i])
            robot.arm = Arm(int(self.robot_arm[row, i]))
            robot.fingers = Fingers(int(self.robot_fingers[row, i]))
            robot.held = int(self.robot_held[row, i])
            robot.arm_travel = robot.finger_travel = 0.0
        for j, obj in enumerate(world.objects):
            obj.x, obj.y = (float(v) for v in self.object_xy[row, j])
            obj.held_by = int(self.object_held_by[row, j])
            obj.collected = bool(self.object_collected[row, j])
        world.t = int(self.frame_index[row])
        return world

    # -- comparison -----------------------------------------------------------
    def __eq__(self, other: object) -> bool:
        if not isinstance(other, Trace):
            return NotImplemented
        for f in fields(self):
            a, b = getattr(self, f.name), getattr(other, f.name)
            if isinstance(a, np.ndarray):
                if a.dtype != b.dtype or not np.array_equal(a, b):
                    return False
            elif a != b:
                return False
        return True

    #: Traces compare by value and hold mutable-looking arrays: not hashable.
    __hash__ = None  # type: ignore[assignment]

    def __repr__(self) -> str:
        return (
            f"Trace(scenario={self.scenario!r}, seed={self.seed}, "
            f"episode_index={self.episode_index}, frames={len(self)}, robots={self.n_robots}, "
            f"objects={self.n_objects}, completed={self.completed})"
        )
