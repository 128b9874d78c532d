"""CH §4.2 sector input: green and red objects to the left, front and right (spec §2.2)."""

from __future__ import annotations

import math

import numpy as np
import numpy.typing as npt

from vicarious.world import World
from vicarious.world.types import Colour

__all__ = ["SECTORS", "SECTOR_COLOURS", "SECTOR_NAMES", "sector_input"]

#: Sectors relative to the heading, (low, high) in radians (our choice, spec §2.2).
SECTORS: tuple[tuple[float, float], ...] = (
    (math.radians(30.0), math.radians(90.0)),  # left
    (math.radians(-30.0), math.radians(30.0)),  # front
    (math.radians(-90.0), math.radians(-30.0)),  # right
)
#: CH §4.2: "green object to the left; green object front; green object right; red …".
SECTOR_COLOURS = (Colour.GREEN, Colour.RED)
SECTOR_NAMES = tuple(
    f"{c.name.lower()}-{side}" for c in SECTOR_COLOURS for side in ("left", "front", "right")
)


def sector_input(
    world: World,
    robot: int,
    *,
    pose: tuple[float, float, float] | None = None,
    continuous: bool = False,
    max_range: float | None = None,
) -> npt.NDArray[np.float64]:
    """The 6-dim sector vector of robot ``robot`` from the map sensor (no occlusion).

    Args:
        world: The world.
        robot: Whose room and objects to look at.
        pose: Place the sensor model here instead of at the robot: how the imitator
            reads the demonstrator's input with its own sensors (CH §3.2).
        continuous: Beyond the paper: each entry is 1 − d/R for the nearest object of
            that colour in the sector (R = ``max_range`` or the room's diagonal).
        max_range: Ignore objects farther than this, metres (default: no limit).
    """
    me = world.robots[robot]
    x, y, theta = pose if pose is not None else me.pose
    room = world.arena.rooms[me.room]
    scale = max_range if max_range is not None else room.diagonal
    out = np.zeros(6, dtype=np.float64)
    for j in world.objects_in_room(me.room):
        o = world.objects[j]
        if not o.active or o.colour not in SECTOR_COLOURS:
            continue
        d = math.hypot(o.x - x, o.y - y)
        if max_range is not None and d > max_range:
            continue
        bearing = (math.atan2(o.y - y, o.x - x) - theta + math.pi) % (2.0 * math.pi) - math.pi
        base = 3 * SECTOR_COLOURS.index(o.colour)
        for k, (lo, hi) in enumerate(SECTORS):
            if lo <= bearing <= hi:
                value = max(0.0, 1.0 - d / scale) if continuous else 1.0
                out[base + k] = max(out[base + k], value)
    return out
