"""CH planning conditions (Figure 6, spec §2.1) perceived for any robot within 15 cm."""

from __future__ import annotations

import math
from collections.abc import Collection
from itertools import combinations

from vicarious.world import Robot, World
from vicarious.world import constants as WC
from vicarious.world.physics import fingers_fit
from vicarious.world.types import Colour

__all__ = [
    "CLEAR_APPROACHES",
    "COLLECTION_GAP",
    "FACING_HALF_ANGLE",
    "HAND_EMPTY",
    "NEAR_RADIUS",
    "NEXTTO_TOLERANCE",
    "PERCEPTION_RADIUS",
    "REACH_PREFIX",
    "body_fits",
    "collection_name",
    "condition_vocabulary",
    "conditions",
    "conditions_with_hand",
    "is_clear",
    "named_colours",
    "object_conditions",
    "reach_conditions",
    "within_reach",
]

#: CH Figure 6: "Robot within fifteen cm of an object colored X" (centre to object edge).
NEAR_RADIUS = 0.15
#: CH §3.3 "a relatively small radius in which the imitator recognizes conditions": 15 cm.
PERCEPTION_RADIUS = 0.15
#: Nextto-X: X's centre within this distance of the grasp point (our choice, 1.5 cm).
NEXTTO_TOLERANCE = 0.015
#: Facing-X: bearing to X within ± this angle (our choice, 15°).
FACING_HALF_ANGLE = math.radians(15.0)
#: Near-XY-Collection: an X and a Y object with edge gap at most this (our choice, 2 cm).
COLLECTION_GAP = 0.02
#: Clear-X: approach directions tried for a collision-free grasp pose (our choice, 8).
CLEAR_APPROACHES = 8


def collection_name(a: Colour, b: Colour) -> str:
    """Collection condition name, colours in ``Colour`` order: ``Near-GreenBlue-Collection``."""
    first, second = sorted((a, b))
    return f"Near-{first.title}{second.title}-Collection"


def named_colours(name: str) -> frozenset[Colour]:
    """The colours of the objects that condition ``name`` is about.

    ``Near-Green`` → green, ``Near-GreenBlue-Collection`` → green and blue; a condition
    about no coloured object (``Hand-Empty``, the wall's) → none.
    """
    _, _, rest = name.partition("-")
    titles = {c.title: c for c in Colour}
    if rest in titles:
        return frozenset({titles[rest]})
    for a, b in combinations(Colour, 2):
        if name == collection_name(a, b):
            return frozenset({a, b})
    return frozenset()


def condition_vocabulary(colours: tuple[Colour, ...] = tuple(Colour)) -> tuple[str, ...]:
    """Every condition name that ``conditions()`` can return for objects of ``colours``."""
    names = [
        f"{kind}-{c.title}"
        for c in colours
        for kind in ("Near", "Nextto", "Facing", "Clear", "Holding")
    ]
    names += [collection_name(a, b) for a, b in combinations(sorted(colours), 2)]
    return tuple(names)


def body_fits(
    world: World,
    room: int,
    x: float,
    y: float,
    *,
    skip_objects: tuple[int, ...] = (),
    skip_robot: int = -1,
    margin: float = 0.0,
) -> bool:
    """Whether a robot body (radius + ``margin``) at (x, y) fits in ``room``.

    It must stay inside the walls and off every object on the floor and every robot,
    apart from the objects in ``skip_objects`` and the robot ``skip_robot``.
    """
    r = WC.ROBOT_RADIUS + margin
    if not world.arena.rooms[room].contains_disc(x, y, r):
        return False
    for j in world.objects_in_room(room):
        o = world.objects[j]
        if j not in skip_objects and o.active and math.hypot(o.x - x, o.y - y) < r + o.radius:
            return False
    for k in world.robots_in_room(room):
        other = world.robots[k]
        if k != skip_robot and math.hypot(other.x - x, other.y - y) < r + WC.ROBOT_RADIUS:
            return False
    return True


def is_clear(world: World, obj: int, observer: int) -> bool:
    """CH Figure 6 Clear-X: some approach direction gives a collision-free grasp pose.

    A grasp pose puts a robot's centre ``GRASP_DISTANCE`` from the object, facing it;
    it is free when that body stays inside the walls and off every other object on
    the floor, and the fingers find room on both sides of the object (the world's
    grasp rule, ``physics.fingers_fit``). The observing robot itself does not count
    as an obstacle.
    """
    o = world.objects[obj]
    if not o.can_lift or not o.active:
        return False
    for k in range(CLEAR_APPROACHES):
        a = 2.0 * math.pi * k / CLEAR_APPROACHES
        x = o.x + WC.GRASP_DISTANCE * math.cos(a)
        y = o.y + WC.GRASP_DISTANCE * math.sin(a)
        if body_fits(world, o.room, x, y, skip_objects=(obj,), skip_robot=observer) and fingers_fit(
            o, a + math.pi, world.objects, world.objects_in_room(o.room), world.arena.rooms[o.room]
        ):
            return True
    return False


def object_conditions(world: World, robot: int, obj: int, name: str) -> set[str]:
    """Near-, Nextto- and Facing-``name`` that object ``obj`` gives robot ``robot``.

    Empty beyond ``PERCEPTION_RADIUS``; Clear-X and collections are left to ``conditions``.
    """
    me = world.robots[robot]
    o = world.objects[obj]
    d = math.hypot(o.x - me.x, o.y - me.y)
    out: set[str] = set()
    if d - o.radius > PERCEPTION_RADIUS:
        return out
    if d - o.radius <= NEAR_RADIUS:
        out.add(f"Near-{name}")
    gx, gy = me.grasp_point
    if math.hypot(o.x - gx, o.y - gy) <= NEXTTO_TOLERANCE:
        out.add(f"Nextto-{name}")
        out.add(f"Near-{name}")
    bearing = math.atan2(o.y - me.y, o.x - me.x) - me.theta
    bearing = (bearing + math.pi) % (2.0 * math.pi) - math.pi
    if abs(bearing) <= FACING_HALF_ANGLE:
        out.add(f"Facing-{name}")
    return out


def conditions(world: World, robot: int, *, exclude: Collection[int] = ()) -> frozenset[str]:
    """The CH conditions that hold for robot ``robot``, as a frozenset of names (spec §2.1).

    Only objects on the floor within ``PERCEPTION_RADIUS`` of the robot count; a held
    object gives only ``Holding-X``. Objects in ``exclude`` are not perceived (a domain
    may describe them otherwise, as the wall domain does its wall's blocks).
    """
    me = world.robots[robot]
    out: set[str] = set()
    if me.held >= 0:
        out.add(f"Holding-{world.objects[me.held].colour.title}")
    near: dict[Colour, list[int]] = {}
    for j in world.objects_in_room(me.room):
        o = world.objects[j]
        if not o.active or j in exclude:
            continue
        if math.hypot(o.x - me.x, o.y - me.y) - o.radius > PERCEPTION_RADIUS:
            continue
        t = o.colour.title
        seen = object_conditions(world, robot, j, t)
        out |= seen
        if f"Near-{t}" in seen:
            near.setdefault(o.colour, []).append(j)
        if f"Clear-{t}" not in out and is_clear(world, j, robot):
            out.add(f"Clear-{t}")
    for a, b in combinations(sorted(near), 2):
        if any(
            math.hypot(
                world.objects[i].x - world.objects[k].x, world.objects[i].y - world.objects[k].y
            )
            - world.objects[i].radius
            - world.objects[k].radius
            <= COLLECTION_GAP
            for i in near[a]
            for k in near[b]
        ):
            out.add(collection_name(a, b))
    return frozenset(out)


#: The robot holds nothing (blocks-world STRIPS's *handempty*; not one of Figure 6's).
HAND_EMPTY = "Hand-Empty"


def conditions_with_hand(world: World, robot: int) -> frozenset[str]:
    """Figure 6's conditions plus ``Hand-Empty`` when robot ``robot`` holds nothing.

    Beyond the paper: with Figure 6's descriptives alone a plan may ask a robot that
    holds one object to pick up another, or to go to the object it holds; an operator
    learned with ``Hand-Empty`` among its preconditions cannot be planned so.
    """
    out = conditions(world, robot)
    return out | {HAND_EMPTY} if world.robots[robot].held < 0 else out


#: Reach-X: the block the robot holds would stand with an X object if set down now.
REACH_PREFIX = "Reach-"


def within_reach(me: Robot, x: float, y: float, radius: float) -> bool:
    """Whether a disc at (x, y) of ``radius`` is within the claw's reach of robot ``me``.

    Within reach: a block set down from the claw (at the grasp point) would stand with
    it as a collection, edge gap at most ``COLLECTION_GAP``.
    """
    gx, gy = me.grasp_point
    return math.hypot(x - gx, y - gy) - radius - WC.OBJECT_RADIUS <= COLLECTION_GAP


def reach_conditions(world: World, robot: int) -> frozenset[str]:
    """``Reach-X`` for each object X within the claw's reach while robot ``robot`` holds one.

    Beyond the paper: Figure 6 has nothing that tells a robot carrying green 3 cm from
    blue from one 14 cm away (both are Near-Blue and Facing-Blue), so an operator
    learned from a demonstrator that carried green up to blue cannot ask for it.
    """
    me = world.robots[robot]
    if me.held < 0:
        return frozenset()
    out = set()
    for j in world.objects_in_room(me.room):
        o = world.objects[j]
        if j != me.held and o.active and within_reach(me, o.x, o.y, o.radius):
            out.add(REACH_PREFIX + o.colour.title)
    return frozenset(out)
