"""A back-off reflex below the reactive modules, beyond the paper.

CH's modules choose among forward and two turns (spec §6) and read where objects are,
not what stands in the way. Pressed against something it cannot push (a row of wall
blocks, an arena wall, a held block against either), a forward primitive leaves the
robot where it was and its input unchanged, so the module chooses forward again, or
turns to and fro, until its timeout runs out. Behaviour-based robots put an obstacle
reflex beneath their learned or planned behaviours (GMMH's travelling behaviours keep
the Khepera's, ``behaviours.foraging``); this is one for the operator modules: a
forward primitive that stalls (moved the robot less than ``STALL_DISTANCE``, what a
Khepera's wheel encoders report as a stall) is followed by a short reverse and a
quarter turn away from what the robot touches. The module then chooses again from
where the reflex left it.
"""

from __future__ import annotations

import math
from collections.abc import Callable

from vicarious.execution.modules import DRIVE_ACTIONS, PRIMITIVES
from vicarious.world import Action, World
from vicarious.world import constants as WC

__all__ = [
    "BACK_STEPS",
    "STALL_DISTANCE",
    "TURN_AWAY_STEPS",
    "back_off",
    "contact_side",
]

#: A forward primitive that moved the robot less than this has stalled (our choice: a
#: quarter of the 4 cm it moves when free).
STALL_DISTANCE = 0.01
#: Reverse this many 0.1 s world steps (2 cm at the forward speed; our choice).
BACK_STEPS = 5
#: Then turn this many world steps away from the contact (90°; our choice).
TURN_AWAY_STEPS = 15
_TURN_LEFT = DRIVE_ACTIONS[PRIMITIVES.index("turn-left")]
_TURN_RIGHT = DRIVE_ACTIONS[PRIMITIVES.index("turn-right")]


def contact_side(world: World, robot: int) -> float:
    """Where robot ``robot`` touches things: > 0 on its left, < 0 on its right, 0 unknown.

    The sum of sin(bearing) over the objects it touches and the arena walls within
    reach of its body or of the block it holds.
    """
    me = world.robots[robot]
    points = [(world.objects[j].x, world.objects[j].y) for j in world.touching[robot]]
    room = world.arena.rooms[me.room]
    reach = WC.ROBOT_RADIUS + WC.TOUCH_TOLERANCE
    bodies = [(me.x, me.y, reach)]
    if me.held >= 0:
        gx, gy = me.grasp_point
        bodies.append((gx, gy, world.objects[me.held].radius + WC.TOUCH_TOLERANCE))
    for x, y, r in bodies:
        if x - room.x0 <= r:
            points.append((room.x0, y))
        if room.x1 - x <= r:
            points.append((room.x1, y))
        if y - room.y0 <= r:
            points.append((x, room.y0))
        if room.y1 - y <= r:
            points.append((x, room.y1))
    return sum(math.sin(math.atan2(py - me.y, px - me.x) - me.theta) for px, py in points)


def back_off(world: World, robot: int, until: Callable[[World], bool] | None = None) -> int:
    """Reverse ``BACK_STEPS`` steps, then turn ``TURN_AWAY_STEPS`` away from the contact.

    The turn goes right when the contact is on the left, else left. Every other robot
    stands still. ``until`` stops it on the world step at which it becomes true, as it
    stops a primitive.

    Returns:
        The world steps it took.
    """
    side = contact_side(world, robot)
    turn = _TURN_RIGHT if side > 0.0 else _TURN_LEFT
    actions = [Action()] * len(world.robots)
    steps = 0
    for action, count in (
        (Action(-WC.FAST_SPEED, -WC.FAST_SPEED), BACK_STEPS),
        (turn, TURN_AWAY_STEPS),
    ):
        actions[robot] = action
        for _ in range(count):
            world.step(actions)
            steps += 1
            if until is not None and until(world):
                return steps
    return steps
