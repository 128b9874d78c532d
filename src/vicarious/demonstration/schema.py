"""The on-disk layout of a trace: file paths, Parquet columns, features and metadata keys."""

from __future__ import annotations

from dataclasses import dataclass
from typing import Any

from vicarious.demonstration.trace import FPS, Trace
from vicarious.demonstration.validation import ACTION_PARTS, POSE_PARTS, parse_world_config
from vicarious.errors import DataError
from vicarious.world import Arm, Fingers

__all__ = [
    "ARM_NAMES",
    "CACHE_PATH",
    "CONDITION_PREFIX",
    "DATA_PATH",
    "FINGER_NAMES",
    "FORMAT_VERSION",
    "INFO_PATH",
    "META_KEYS",
    "Column",
    "Meta",
    "columns",
    "features",
    "parse_meta",
    "trace_meta",
]

#: Version of the on-disk format; a reader refuses any other.
FORMAT_VERSION = 1
#: Where a dataset directory keeps an episode's frames, its metadata and the fast cache.
DATA_PATH = "data/episode_{episode_index:06d}.parquet"
INFO_PATH = "meta/info.json"
CACHE_PATH = "cache/episode_{episode_index:06d}.npz"
#: Condition columns are named ``cond.<condition name>``, e.g. ``cond.Near-Green``.
CONDITION_PREFIX = "cond."
#: Names of the gripper states, listed in the order of their stored integer values.
ARM_NAMES = [a.name.lower() for a in sorted(Arm, key=int)]
FINGER_NAMES = [f.name.lower() for f in sorted(Fingers, key=int)]
#: Keys of the metadata shared by info.json and the npz files, in writing order.
META_KEYS = (
    "format_version",
    "fps",
    "scenario",
    "seed",
    "episode_index",
    "completed",
    "demonstrator_robot",
    "n_robots",
    "n_objects",
    "n_frames",
    "vocabularies",
    "world_config",
)
_VOCABULARY_KEYS = ("labels", "conditions", "arm", "fingers")


@dataclass(frozen=True, slots=True)
class Column:
    """One Parquet column: its name and dtype, and where it lives in a Trace.

    Attributes:
        name: Column name, e.g. ``robot0.x``.
        dtype: ``float64``, ``int64``, ``int16``, ``int8``, ``bool`` or ``string``.
        field: The Trace array it comes from ("" for ``episode_index``, a scalar).
        index: Position within a frame of that array, e.g. (robot, component).
    """

    name: str
    dtype: str
    field: str
    index: tuple[int, ...] = ()


def columns(n_robots: int, n_objects: int, condition_names: tuple[str, ...]) -> tuple[Column, ...]:
    """Every column of an episode's Parquet file, in file order."""
    cols = [
        Column("episode_index", "int64", ""),
        Column("frame_index", "int64", "frame_index"),
        Column("timestamp", "float64", "timestamp"),
    ]
    for i in range(n_robots):
        cols += [
            Column(f"robot{i}.{p}", "float64", "robot_pose", (i, k))
            for k, p in enumerate(POSE_PARTS)
        ]
        cols += [
            Column(f"robot{i}.arm", "int8", "robot_arm", (i,)),
            Column(f"robot{i}.fingers", "int8", "robot_fingers", (i,)),
            Column(f"robot{i}.held", "int16", "robot_held", (i,)),
        ]
    for j in range(n_objects):
        cols += [
            Column(f"object{j}.x", "float64", "object_xy", (j, 0)),
            Column(f"object{j}.y", "float64", "object_xy", (j, 1)),
            Column(f"object{j}.held_by", "int16", "object_held_by", (j,)),
            Column(f"object{j}.collected", "bool", "object_collected", (j,)),
        ]
    for i in range(n_robots):
        cols += [
            Column(f"action{i}.{p}", "float64", "action", (i, k))
            for k, p in enumerate(ACTION_PARTS)
        ]
    cols += [Column("signal", "int8", "signal"), Column("label", "string", "label")]
    cols += [
        Column(f"{CONDITION_PREFIX}{name}", "bool", "conditions", (k,))
        for k, name in enumerate(condition_names)
    ]
    return tuple(cols)


def features(cols: tuple[Column, ...]) -> dict[str, dict[str, Any]]:
    """The ``features`` entry of info.json: column name -> dtype and per-row shape."""
    return {c.name: {"dtype": c.dtype, "shape": [1]} for c in cols}


def trace_meta(trace: Trace) -> dict[str, Any]:
    """The metadata of ``trace`` under ``META_KEYS``, JSON-ready."""
    return {
        "format_version": FORMAT_VERSION,
        "fps": FPS,
        "scenario": trace.scenario,
        "seed": trace.seed,
        "episode_index": trace.episode_index,
        "completed": trace.completed,
        "demonstrator_robot": trace.demonstrator_robot,
        "n_robots": trace.n_robots,
        "n_objects": trace.n_objects,
        "n_frames": len(trace),
        "vocabularies": {
            "labels": list(trace.labels),
            "conditions": list(trace.condition_names),
            "arm": ARM_NAMES,
            "fingers": FINGER_NAMES,
        },
        "world_config": trace.world_config,
    }


@dataclass(frozen=True, slots=True)
class Meta:
    """Checked metadata of one stored episode (see ``trace_meta`` for the keys)."""

    scenario: str
    seed: int
    episode_index: int
    completed: bool
    demonstrator_robot: int
    n_robots: int
    n_objects: int
    n_frames: int
    labels: tuple[str, ...]
    condition_names: tuple[str, ...]
    world_config: dict[str, Any]


def _count(data: dict[str, Any], key: str, where: str) -> int:
    value = data[key]
    if not isinstance(value, int) or isinstance(value, bool) or value < 0:
        raise DataError(f"{where}: key {key!r}: expected a non-negative integer, got {value!r}")
    return value


def _names(value: Any, key: str, where: str) -> tuple[str, ...]:
    if not isinstance(value, list) or not all(isinstance(s, str) for s in value):
        raise DataError(f"{where}: key 'vocabularies.{key}': expected a list of strings")
    if len(set(value)) != len(value):
        dup = next(s for s in value if value.count(s) > 1)
        raise DataError(f"{where}: key 'vocabularies.{key}': name {dup!r} appears twice")
    return tuple(value)


def _check_keys(data: Any, where: str, extra: tuple[str, ...]) -> dict[str, Any]:
    if not isinstance(data, dict):
        raise DataError(f"{where}: expected a JSON object, got {type(data).__name__}")
    version = data.get("format_version")
    if version != FORMAT_VERSION:
        raise DataError(
            f"{where}: format_version {version!r} is not supported (this reader knows "
            f"{FORMAT_VERSION})"
        )
    missing = [k for k in (*META_KEYS, *extra) if k not in data]
    if missing:
        raise DataError(f"{where}: missing key(s) {', '.join(missing)}")
    unknown = sorted(set(data) - {*META_KEYS, *extra})
    if unknown:
        raise DataError(f"{where}: unknown key(s) {', '.join(unknown)}")
    return data


def parse_meta(data: Any, where: str, extra: tuple[str, ...] = ()) -> Meta:
    """Check metadata read from ``where`` and return it typed.

    Args:
        data: The decoded JSON.
        where: The file, for messages.
        extra: Keys allowed (and required) beyond ``META_KEYS``; not checked here.

    Raises:
        DataError: naming ``where`` and the first missing, unknown or bad key.
    """
    data = _check_keys(data, where, extra)
    if data["fps"] != FPS:
        raise DataError(f"{where}: key 'fps': expected {FPS}, got {data['fps']!r}")
    if not isinstance(data["scenario"], str):
        raise DataError(f"{where}: key 'scenario': expected a string, got {data['scenario']!r}")
    if not isinstance(data["completed"], bool):
        raise DataError(f"{where}: key 'completed': expected true or false")
    counts = {
        k: _count(data, k, where)
        for k in (
            "seed",
            "episode_index",
            "demonstrator_robot",
            "n_robots",
            "n_objects",
            "n_frames",
        )
    }
    vocab = data["vocabularies"]
    if not isinstance(vocab, dict) or sorted(vocab) != sorted(_VOCABULARY_KEYS):
        raise DataError(
            f"{where}: key 'vocabularies': expected the keys {', '.join(_VOCABULARY_KEYS)}"
        )
    for key, names in (("arm", ARM_NAMES), ("fingers", FINGER_NAMES)):
        if vocab[key] != names:
            raise DataError(
                f"{where}: key 'vocabularies.{key}': expected {names}, got {vocab[key]!r}"
            )
    config = parse_world_config(data["world_config"], where)
    for key, what, found in (
        ("n_robots", "robots", len(config.robots)),
        ("n_objects", "objects", len(config.objects)),
    ):
        if counts[key] != found:
            raise DataError(
                f"{where}: key {key!r} is {counts[key]} but world_config has {found} {what}"
            )
    if counts["demonstrator_robot"] >= counts["n_robots"]:
        raise DataError(
            f"{where}: key 'demonstrator_robot': robot {counts['demonstrator_robot']} does not "
            f"exist ({counts['n_robots']} robots)"
        )
    return Meta(
        scenario=data["scenario"],
        completed=data["completed"],
        labels=_names(vocab["labels"], "labels", where),
        condition_names=_names(vocab["conditions"], "conditions", where),
        world_config=data["world_config"],
        **counts,
    )
