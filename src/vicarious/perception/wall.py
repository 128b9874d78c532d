"""The wall domain's descriptives (CH §4.3): the wall's blocks, its end, a finished wall.

CH §3.3: "the imitator must start with a reasonable set of logical descriptives for the
domain". Figure 6 gives them for green-next-to-blue; for wall building the paper gives
none, so these are ours [P]:

- a white block standing in a wall slot is part of the wall, perceived as ``Wall``
  (Near-Wall, Nextto-Wall, Facing-Wall) and no longer as building material (White);
- ``At-Wall``: the robot is at the wall, its centre within ``AT_WALL_DISTANCE`` of the
  line between the markers — "bring it to the wall";
- ``At-Wall-End``: the robot's grasp point is at the wall's end, the first slot (from
  the left marker) that holds no block — "the correct place at the end of the wall";
- ``Hand-Empty``: the robot holds nothing (blocks-world STRIPS's *handempty*), so that
  putting a block down is an effect a step can be checked for.
"""

from __future__ import annotations

import math

from vicarious.perception.conditions import (
    HAND_EMPTY,
    condition_vocabulary,
    conditions,
    object_conditions,
)
from vicarious.world import Colour, World, wall_markers, wall_slots

__all__ = [
    "AT_WALL",
    "AT_WALL_DISTANCE",
    "AT_WALL_END",
    "HAND_EMPTY",
    "SLOT_TOLERANCE",
    "WALL",
    "is_gripper_condition",
    "next_free_slot",
    "wall_blocks",
    "wall_complete",
    "wall_condition_vocabulary",
    "wall_conditions",
    "wall_state",
]

#: A wall block counts as placed within this distance of its slot (our choice: 1.5 cm,
#: the Nextto-X tolerance).
SLOT_TOLERANCE = 0.015
#: How the wall's blocks are named in conditions.
WALL = "Wall"
#: The robot is at the wall.
AT_WALL = "At-Wall"
#: How close to the line between the markers counts as at the wall, metres (our choice:
#: 30 cm, so that the builder's staging point 20 cm in front of the wall is in with room
#: to spare: the robot's centre stops 23.7-25.5 cm from the line there, and at 25 cm one
#: watched cycle in five ended "bring it to the wall" without being at it).
AT_WALL_DISTANCE = 0.30
#: The robot's grasp point is at the wall's next free slot.
AT_WALL_END = "At-Wall-End"


def _slot_holder(world: World, x: float, y: float) -> int | None:
    for j, o in enumerate(world.objects):
        if o.colour is Colour.WHITE and o.active and math.hypot(o.x - x, o.y - y) <= SLOT_TOLERANCE:
            return j
    return None


def wall_state(world: World) -> tuple[frozenset[int], tuple[float, float] | None]:
    """The wall's blocks and its end, from one look at the slots.

    Returns:
        The indices of the white blocks standing in a wall slot, and the first slot
        from the left marker with no block (None when the wall is complete).
    """
    blocks: set[int] = set()
    end: tuple[float, float] | None = None
    for x, y in wall_slots(world.arena.rooms[0]):
        j = _slot_holder(world, x, y)
        if j is not None:
            blocks.add(j)
        elif end is None:
            end = (x, y)
    return frozenset(blocks), end


def wall_blocks(world: World) -> frozenset[int]:
    """Indices of the white blocks standing in a wall slot."""
    return wall_state(world)[0]


def next_free_slot(world: World) -> tuple[float, float] | None:
    """The wall's end: the first slot from the left marker with no block; None when full."""
    return wall_state(world)[1]


def wall_complete(world: World) -> bool:
    """Every wall slot holds a white block (CH §4.3, spec §3: a wall of 5)."""
    return next_free_slot(world) is None


def wall_conditions(world: World, robot: int) -> frozenset[str]:
    """Robot ``robot``'s conditions in the wall domain: Figure 6's, the wall, its end."""
    in_wall, end = wall_state(world)
    out = set(conditions(world, robot, exclude=in_wall))
    for j in in_wall:
        out |= object_conditions(world, robot, j, WALL)
    me = world.robots[robot]
    if me.held < 0:
        out.add(HAND_EMPTY)
    (ax, ay), (bx, by) = wall_markers(world.arena.rooms[0])
    u = min(
        1.0,
        max(
            0.0,
            ((me.x - ax) * (bx - ax) + (me.y - ay) * (by - ay)) / ((bx - ax) ** 2 + (by - ay) ** 2),
        ),
    )
    if math.hypot(me.x - ax - u * (bx - ax), me.y - ay - u * (by - ay)) <= AT_WALL_DISTANCE:
        out.add(AT_WALL)
    if end is not None:
        gx, gy = world.robots[robot].grasp_point
        if math.hypot(end[0] - gx, end[1] - gy) <= SLOT_TOLERANCE:
            out.add(AT_WALL_END)
    return frozenset(out)


def is_gripper_condition(name: str) -> bool:
    """Whether ``name`` says what the gripper holds (Holding-X, Hand-Empty)."""
    return name == HAND_EMPTY or name.startswith("Holding-")


def wall_condition_vocabulary() -> tuple[str, ...]:
    """Every name ``wall_conditions`` can return."""
    wall = tuple(f"{kind}-{WALL}" for kind in ("Near", "Nextto", "Facing"))
    return (*condition_vocabulary(), *wall, AT_WALL, AT_WALL_END, HAND_EMPTY)
