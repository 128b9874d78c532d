"""Checks of a Trace's arrays and metadata, naming the first bad field, row and item."""

from __future__ import annotations

from typing import TYPE_CHECKING, Any

import numpy as np
import numpy.typing as npt

from vicarious.errors import ConfigError, DataError
from vicarious.world import Arm, Fingers, WorldConfig, config_from_dict
from vicarious.world import constants as WC

if TYPE_CHECKING:
    from vicarious.demonstration.trace import Trace

__all__ = [
    "ACTION_PARTS",
    "ARRAY_FIELDS",
    "POSE_PARTS",
    "TraceError",
    "check_metadata",
    "check_trace",
    "parse_world_config",
]

#: Every array of a Trace: name, dtype and shape in the symbols T (frames), n (robots),
#: m (objects) and K (condition names), or a fixed length.
ARRAY_FIELDS: tuple[tuple[str, str, tuple[str | int, ...]], ...] = (
    ("frame_index", "int64", ("T",)),
    ("timestamp", "float64", ("T",)),
    ("robot_pose", "float64", ("T", "n", 3)),
    ("robot_arm", "int8", ("T", "n")),
    ("robot_fingers", "int8", ("T", "n")),
    ("robot_held", "int16", ("T", "n")),
    ("object_xy", "float64", ("T", "m", 2)),
    ("object_held_by", "int16", ("T", "m")),
    ("object_collected", "bool", ("T", "m")),
    ("action", "float64", ("T", "n", 4)),
    ("signal", "int8", ("T",)),
    ("label", "int16", ("T",)),
    ("conditions", "bool", ("T", "K")),
)
#: Components of ``robot_pose`` and ``action`` along their last axis.
POSE_PARTS = ("x", "y", "theta")
ACTION_PARTS = ("left", "right", "arm", "fingers")
_XY_PARTS = ("x", "y")
#: A timestamp may differ from frame_index / fps by this much (seconds).
_TIME_TOLERANCE = 1e-6
#: Slack on the wheel-speed limit, as in the world's own action check.
_SPEED_SLACK = 1e-9


class TraceError(DataError):
    """A field of a Trace is malformed.

    Attributes:
        field: The Trace field.
        row: The first bad frame, or None for a whole-field problem.
        index: Position within the frame (robot, object, component …), possibly empty.
        reason: What is wrong, without the location.
    """

    def __init__(
        self, field: str, reason: str, row: int | None = None, index: tuple[int, ...] = ()
    ) -> None:
        self.field = field
        self.row = row
        self.index = index
        self.reason = reason
        where = f"trace field {field!r}"
        if row is not None:
            where += f" row {row}"
        if index:
            where += f" ({_describe(field, index)})"
        super().__init__(f"{where}: {reason}")


def _describe(field: str, index: tuple[int, ...]) -> str:
    parts = {"robot_pose": POSE_PARTS, "action": ACTION_PARTS, "object_xy": _XY_PARTS}
    if field == "conditions":
        return f"condition {index[0]}"
    who = "object" if field.startswith("object") else "robot"
    text = f"{who} {index[0]}"
    if len(index) > 1 and field in parts:
        text += f" {parts[field][index[1]]}"
    return text


def _first(field: str, bad: npt.NDArray[np.bool_], reason: str, values: Any = None) -> None:
    """Raise a TraceError at the first True of ``bad`` (frame axis first), if any."""
    if not bad.any():
        return
    where = tuple(int(i) for i in np.argwhere(bad)[0])
    if values is not None:
        reason = f"value {np.asarray(values)[where].item()!r} {reason}"
    raise TraceError(field, reason, where[0], where[1:])


def parse_world_config(data: Any, where: str) -> WorldConfig:
    """Rebuild the scene of ``data`` (config_to_dict output), as a DataError if it is bad."""
    if not isinstance(data, dict):
        raise DataError(f"{where}: world_config must be an object, got {type(data).__name__}")
    try:
        return config_from_dict(data, where="world_config")
    except ConfigError as exc:
        raise DataError(f"{where}: {exc}") from exc


def _is_int(value: object) -> bool:
    return isinstance(value, int) and not isinstance(value, bool)


def _check_names(field: str, names: object) -> None:
    if not isinstance(names, tuple) or not all(isinstance(s, str) for s in names):
        raise TraceError(field, "must be a tuple of strings")
    seen: set[str] = set()
    for s in names:
        if s in seen:
            raise TraceError(field, f"name {s!r} appears twice")
        seen.add(s)


def check_metadata(trace: Trace) -> WorldConfig:
    """Check the Trace's scalar fields and vocabularies; return its rebuilt world config."""
    _check_names("labels", trace.labels)
    _check_names("condition_names", trace.condition_names)
    if not isinstance(trace.scenario, str):
        raise TraceError("scenario", f"must be a string, got {type(trace.scenario).__name__}")
    for name in ("seed", "episode_index", "demonstrator_robot"):
        value = getattr(trace, name)
        if not _is_int(value) or value < 0:
            raise TraceError(name, f"must be a non-negative integer, got {value!r}")
    if not isinstance(trace.completed, bool):
        raise TraceError("completed", f"must be True or False, got {trace.completed!r}")
    if not isinstance(trace.world_config, dict):
        raise TraceError("world_config", "must be a dict from config_to_dict()")
    try:
        return config_from_dict(trace.world_config, where="config_to_dict() output")
    except ConfigError as exc:
        raise TraceError("world_config", str(exc)) from exc


def _check_arrays(trace: Trace, n: int, m: int) -> int:
    """Check every array's type, dtype and shape; return the number of frames T."""
    frames = trace.frame_index
    if not isinstance(frames, np.ndarray) or frames.ndim != 1:
        raise TraceError("frame_index", "must be a 1-D numpy array")
    dims = {"T": int(frames.shape[0]), "n": n, "m": m, "K": len(trace.condition_names)}
    for name, dtype, shape in ARRAY_FIELDS:
        value = getattr(trace, name)
        if not isinstance(value, np.ndarray):
            raise TraceError(name, f"must be a numpy array, got {type(value).__name__}")
        if value.dtype != np.dtype(dtype):
            raise TraceError(name, f"dtype {value.dtype}, expected {dtype}")
        expected = tuple(dims[s] if isinstance(s, str) else s for s in shape)
        if value.shape != expected:
            symbols = "x".join(str(s) for s in shape)
            raise TraceError(name, f"shape {value.shape}, expected {expected} ({symbols})")
    return dims["T"]


def check_trace(trace: Trace) -> None:
    """Validate ``trace`` whole.

    Raises:
        TraceError: (a DataError) naming the first bad field, and for values the
            first bad row and the robot, object or component within it.
    """
    config = check_metadata(trace)
    n, m = len(config.robots), len(config.objects)
    length = _check_arrays(trace, n, m)
    if trace.demonstrator_robot >= n:
        raise TraceError(
            "demonstrator_robot", f"robot {trace.demonstrator_robot} does not exist ({n} robots)"
        )
    from_fps = np.arange(length, dtype=np.int64)
    _first("frame_index", trace.frame_index != from_fps, "is not the row number", trace.frame_index)
    for name in ("timestamp", "robot_pose", "object_xy", "action"):
        values = getattr(trace, name)
        _first(name, ~np.isfinite(values), "is not a finite number", values)
    fps = round(1.0 / WC.DT)
    late = np.abs(trace.timestamp - trace.frame_index / fps) > _TIME_TOLERANCE
    _first("timestamp", late, f"is not frame_index / {fps} s", trace.timestamp)
    arms = np.array([a.value for a in Arm])
    fingers = np.array([f.value for f in Fingers])
    _first("robot_arm", ~np.isin(trace.robot_arm, arms), "is not an Arm value", trace.robot_arm)
    _first(
        "robot_fingers",
        ~np.isin(trace.robot_fingers, fingers),
        "is not a Fingers value",
        trace.robot_fingers,
    )
    held, held_by = trace.robot_held, trace.object_held_by
    _first("robot_held", (held < -1) | (held >= m), f"is not -1 or an object < {m}", held)
    _first(
        "object_held_by", (held_by < -1) | (held_by >= n), f"is not -1 or a robot < {n}", held_by
    )
    _check_holding(trace)
    vmax = WC.MAX_WHEEL_SPEED + _SPEED_SLACK
    limits = np.array([vmax, vmax, 1.0, 1.0])
    _first("action", np.abs(trace.action) > limits, "is outside the world's range", trace.action)
    signal = trace.signal
    _first("signal", ~np.isin(signal, (-1, 0, 1)), "is not one of -1, 0, +1", signal)
    k = len(trace.labels)
    label = trace.label
    _first("label", (label < 0) | (label >= k), f"is not an index into {k} labels", label)


def _check_holding(trace: Trace) -> None:
    """A held object and its holder name each other; HOLDING fingers go with a held object."""
    held, held_by = trace.robot_held, trace.object_held_by
    holding = trace.robot_fingers == Fingers.HOLDING
    _first("robot_held", (held >= 0) != holding, "disagrees with robot_fingers (HOLDING)", held)
    for field, forward, backward in (
        ("robot_held", held, held_by),
        ("object_held_by", held_by, held),
    ):
        rows, items = np.nonzero(forward >= 0)
        if not rows.size:
            continue
        back = backward[rows, forward[rows, items]]
        wrong = back != items
        if wrong.any():
            i = int(np.argmax(wrong))
            t, k = int(rows[i]), int(items[i])
            other = "object_held_by" if field == "robot_held" else "robot_held"
            raise TraceError(
                field, f"{int(forward[t, k])} does not match {other} ({int(back[i])})", t, (k,)
            )
