"""Validation of a world state given to ``World.set_state()``."""

from __future__ import annotations

from typing import TYPE_CHECKING, Any

import numpy as np

from vicarious.errors import StateError
from vicarious.world import constants as C
from vicarious.world.types import Arm, Fingers

if TYPE_CHECKING:
    from vicarious.world.world import World

__all__ = ["ROBOT_FIELDS", "check_state"]

#: Columns of a state's ``robots`` field: x, y, heading, arm, fingers, held object,
#: barrier object, arm travel, finger travel (version 2: the gripper moves at a speed).
ROBOT_FIELDS = 9

_FIELDS = (
    "version",
    "t",
    "robots",
    "ir",
    "objects",
    "touching",
    "camera_phase",
    "camera_pose",
    "camera_objects",
    "rng",
)


def _array(state: dict[str, Any], key: str, shape: tuple[int, ...]) -> np.ndarray[Any, Any]:
    value = np.asarray(state[key])
    if value.shape != shape:
        raise StateError(
            f"state field {key!r}: shape {value.shape} does not fit this world {shape}"
        )
    return value


def check_state(world: World, state: Any) -> None:
    """Raise ``StateError`` naming the first field of ``state`` that does not fit ``world``."""
    if not isinstance(state, dict):
        raise StateError(f"state must be a dict from World.get_state(), got {type(state).__name__}")
    missing = [k for k in _FIELDS if k not in state]
    if missing:
        raise StateError(f"state is missing field(s): {', '.join(missing)}")
    if state["version"] != 2:
        raise StateError(f"state field 'version': unsupported version {state['version']!r}")
    n, m = len(world.robots), len(world.objects)
    t = state["t"]
    if not isinstance(t, int | np.integer) or t < 0:
        raise StateError(f"state field 't': must be a non-negative integer, got {t!r}")
    robots = _array(state, "robots", (n, ROBOT_FIELDS))
    objects = _array(state, "objects", (m, 4))
    ir = _array(state, "ir", (n, len(C.IR_DIRECTIONS_DEG)))
    _array(state, "touching", (n, m))
    phase = _array(state, "camera_phase", (n,))
    _array(state, "camera_pose", (n, 4))
    _array(state, "camera_objects", (n, m, 2))
    for key, arr in (("robots", robots), ("objects", objects), ("ir", ir)):
        if not np.all(np.isfinite(arr)):
            raise StateError(f"state field {key!r}: contains NaN or infinity")
    if np.any((ir < 0) | (ir > C.IR_MAX)):
        raise StateError(f"state field 'ir': readings must lie in [0, {C.IR_MAX:g}]")
    if np.any((phase < 0) | (phase >= C.CAMERA_PERIOD)):
        raise StateError(f"state field 'camera_phase': values must lie in [0, {C.CAMERA_PERIOD})")
    slack = 1e-6
    for i, row in enumerate(robots):
        room = world.arena.rooms[world.robots[i].room]
        if not room.contains_disc(float(row[0]), float(row[1]), C.ROBOT_RADIUS - slack):
            raise StateError(f"state field 'robots' row {i}: position is outside its room")
        if int(row[3]) not in {a.value for a in Arm}:
            raise StateError(f"state field 'robots' row {i}: arm value {row[3]} is unknown")
        if int(row[4]) not in {f.value for f in Fingers}:
            raise StateError(f"state field 'robots' row {i}: fingers value {row[4]} is unknown")
        if not (0.0 <= row[7] < 1.0 and 0.0 <= row[8] < 1.0):
            raise StateError(f"state field 'robots' row {i}: gripper travel must lie in [0, 1)")
        held = int(row[5])
        if not -1 <= held < m or not -1 <= int(row[6]) < m:
            raise StateError(f"state field 'robots' row {i}: object index out of range")
        if (held >= 0) != (int(row[4]) == Fingers.HOLDING):
            raise StateError(f"state field 'robots' row {i}: held object and fingers disagree")
        if held >= 0 and int(objects[held, 2]) != i:
            raise StateError(f"state field 'objects' row {held}: not marked as held by robot {i}")
    for j, row in enumerate(objects):
        if not -1 <= int(row[2]) < n:
            raise StateError(f"state field 'objects' row {j}: holder index {row[2]} out of range")
        room = world.arena.rooms[world.objects[j].room]
        if int(row[2]) < 0 and not room.contains_disc(
            float(row[0]), float(row[1]), world.objects[j].radius - slack
        ):
            raise StateError(f"state field 'objects' row {j}: position is outside its room")
    rng = state["rng"]
    if (
        not isinstance(rng, dict)
        or rng.get("bit_generator") != type(world.np_random.bit_generator).__name__
    ):
        raise StateError("state field 'rng': not a state of this world's bit generator")
    # Try the state on a scratch generator, so a malformed one fails here, before
    # set_state() has changed anything, and as a StateError.
    try:
        type(world.np_random.bit_generator)().state = rng
    except (TypeError, ValueError, KeyError, OverflowError) as exc:
        raise StateError(f"state field 'rng': malformed generator state ({exc})") from exc
