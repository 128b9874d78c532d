"""Getting about the CH arena: approach directions, staging points and detours round obstacles.

Perception here is CH's map sensor (§4): true positions, no occlusion.
"""

from __future__ import annotations

import math

from vicarious.perception import body_fits
from vicarious.world import World
from vicarious.world import constants as WC
from vicarious.world.arena import Room

__all__ = [
    "APPROACH_DIRECTIONS",
    "STAGING_DISTANCE",
    "approach_direction",
    "detour",
    "pose_is_free",
]

#: Approach directions tried around an object (as CH Clear-X, spec §2.1: 8).
APPROACH_DIRECTIONS = 8
#: The staging point lies this far beyond the final pose along the approach line (our choice).
STAGING_DISTANCE = 0.10
#: Clearance kept from obstacles when passing them, metres (our choice).
CLEARANCE = 0.03
#: How far ahead the robot looks for obstacles, metres (our choice).
LOOKAHEAD = 0.15


def pose_is_free(
    world: World, robot: int, x: float, y: float, ignore: tuple[int, ...] = (), margin: float = 0.0
) -> bool:
    """Whether robot ``robot``'s body fits at (x, y): inside its walls, off other bodies."""
    room = world.robots[robot].room
    return body_fits(world, room, x, y, skip_objects=ignore, skip_robot=robot, margin=margin)


def approach_direction(
    world: World, robot: int, tx: float, ty: float, standoff: float, ignore: tuple[int, ...] = ()
) -> float | None:
    """The best free direction from which to approach the point (tx, ty).

    The final pose puts the robot's grasp point ``standoff`` from the target, facing
    it; the staging point lies ``STAGING_DISTANCE`` further out. Among the
    ``APPROACH_DIRECTIONS`` whose final pose and staging point are free, the one
    nearest the robot's present direction from the target wins.

    Returns:
        The direction (radians, from the target outwards), or ``None`` if none is free.
    """
    me = world.robots[robot]
    here = math.atan2(me.y - ty, me.x - tx)
    reach = WC.GRASP_DISTANCE + standoff
    best: float | None = None
    best_cost = math.inf
    for k in range(APPROACH_DIRECTIONS):
        a = 2.0 * math.pi * k / APPROACH_DIRECTIONS
        c, s = math.cos(a), math.sin(a)
        final = (tx + reach * c, ty + reach * s)
        staging = (tx + (reach + STAGING_DISTANCE) * c, ty + (reach + STAGING_DISTANCE) * s)
        if not pose_is_free(world, robot, *final, ignore):
            continue
        if not pose_is_free(world, robot, *staging, ignore, margin=0.005):
            continue
        cost = abs(math.remainder(a - here, 2.0 * math.pi))
        if cost < best_cost:
            best, best_cost = a, cost
    return best


def detour(
    world: World, robot: int, gx: float, gy: float, ignore: tuple[int, ...] = ()
) -> tuple[float, float]:
    """The point to head for on the way to (gx, gy): the goal, or a point beside an obstacle.

    Looks along the straight line to the goal for the nearest body whose centre passes
    within the robot's swept width; if there is one, aims beside it on the side the
    robot is already on.
    """
    me = world.robots[robot]
    dx, dy = gx - me.x, gy - me.y
    dist = math.hypot(dx, dy)
    if dist < 1e-9:
        return gx, gy
    ux, uy = dx / dist, dy / dist
    horizon = min(dist, LOOKAHEAD)
    lead = WC.GRASP_DISTANCE if me.held >= 0 else 0.0
    nearest: tuple[float, float, float, float] | None = None
    bodies: list[tuple[float, float, float]] = [
        (world.objects[j].x, world.objects[j].y, world.objects[j].radius)
        for j in world.objects_in_room(me.room)
        if j not in ignore and world.objects[j].active
    ]
    bodies += [
        (world.robots[k].x, world.robots[k].y, WC.ROBOT_RADIUS)
        for k in world.robots_in_room(me.room)
        if k != robot
    ]
    for bx, by, br in bodies:
        ox, oy = bx - me.x, by - me.y
        along = ox * ux + oy * uy
        across = -ox * uy + oy * ux
        width = WC.ROBOT_RADIUS + br + CLEARANCE * 0.5
        in_path = 0.0 < along < horizon + lead + br and abs(across) < width
        if in_path and (nearest is None or along < nearest[0]):
            nearest = (along, across, bx, by)
    if nearest is None:
        return gx, gy
    _, across, bx, by = nearest
    side = -1.0 if across > 0 else 1.0  # pass on the side the robot is already on
    offset = WC.ROBOT_RADIUS + 0.0125 + CLEARANCE + (WC.GRASP_DISTANCE if lead else 0.0) * 0.5
    px, py = bx + side * -uy * offset, by + side * ux * offset
    room: Room = world.arena.rooms[me.room]
    margin = WC.ROBOT_RADIUS + 0.005
    px = min(max(px, room.x0 + margin), room.x1 - margin)
    py = min(max(py, room.y0 + margin), room.y1 - margin)
    return px, py
