"""Stepping the bodies: differential-drive kinematics, the gripper, and contact resolution.

Everything here works on plain Python floats: with a handful of bodies per room,
scalar arithmetic beats numpy's per-call overhead by a wide margin.
"""

from __future__ import annotations

import math
from collections.abc import Sequence

from vicarious.world import constants as C
from vicarious.world.arena import Room
from vicarious.world.bodies import Robot, WorldObject
from vicarious.world.types import Arm, Fingers, Kind

__all__ = [
    "apply_gripper",
    "claw_object",
    "drive",
    "fingers_fit",
    "resolve_contacts",
    "separate_robots",
]

_R = C.ROBOT_RADIUS
_TWO_PI = 2.0 * math.pi


def wrap_angle(a: float) -> float:
    """Wrap an angle to [-π, π)."""
    return (a + math.pi) % _TWO_PI - math.pi


def drive(robot: Robot, left: float, right: float, dt: float) -> None:
    """Move ``robot`` along the exact arc of its wheel speeds for ``dt`` seconds."""
    v = 0.5 * (left + right)
    w = (right - left) / C.AXLE_LENGTH
    th = robot.theta
    if abs(w) < 1e-9:
        robot.x += v * dt * math.cos(th)
        robot.y += v * dt * math.sin(th)
    else:
        th1 = th + w * dt
        k = v / w
        robot.x += k * (math.sin(th1) - math.sin(th))
        robot.y -= k * (math.cos(th1) - math.cos(th))
        robot.theta = wrap_angle(th1)


def claw_object(robot: Robot, objects: Sequence[WorldObject], candidates: Sequence[int]) -> int:
    """Index of the object whose centre lies in the claw box, or -1 (the optical barrier).

    The barrier only works with the arm down and the fingers open (spec §1).
    """
    if robot.arm is not Arm.DOWN or robot.fingers is not Fingers.OPEN:
        return -1
    c = math.cos(robot.theta)
    s = math.sin(robot.theta)
    best = -1
    best_f = math.inf
    for j in candidates:
        o = objects[j]
        if not o.active:
            continue
        dx = o.x - robot.x
        dy = o.y - robot.y
        f = dx * c + dy * s
        lateral = abs(dy * c - dx * s)
        in_box = C.CLAW_BOX_NEAR <= f <= C.CLAW_BOX_FAR and lateral <= C.CLAW_BOX_HALF_WIDTH
        if in_box and f < best_f:
            best, best_f = j, f
    return best


def fingers_fit(
    o: WorldObject,
    heading: float,
    objects: Sequence[WorldObject],
    candidates: Sequence[int],
    room: Room,
) -> bool:
    """Whether the fingers of a claw facing ``heading`` find room on both sides of ``o``.

    Each finger (a disc of ``FINGER_RADIUS``) closes on ``o`` from one side, across the
    heading; it must stay inside the walls and off every other object on the floor.
    """
    reach = o.radius + C.FINGER_RADIUS
    lx, ly = -math.sin(heading) * reach, math.cos(heading) * reach
    for fx, fy in ((o.x + lx, o.y + ly), (o.x - lx, o.y - ly)):
        if not room.contains_disc(fx, fy, C.FINGER_RADIUS):
            return False
        for j in candidates:
            other = objects[j]
            if other is o or not other.active:
                continue
            if math.hypot(other.x - fx, other.y - fy) < other.radius + C.FINGER_RADIUS:
                return False
    return True


#: A move whose travel is this close to 1 has completed (ten 0.1 s steps of speed 1 sum
#: to 0.9999999999999999 in floating point).
_DONE = 1.0 - 1e-9


def _travel(done: float, command: float, toward: float, seconds: float) -> float:
    """The share of a move done after one step of ``command`` (``toward`` its sign of progress).

    A command toward the other state advances the move by |command| × DT / ``seconds``;
    one back toward the state last reached undoes it, down to 0.
    """
    done += command * toward * C.DT / seconds
    return done if done > 1.0 - _DONE else 0.0


def apply_gripper(
    index: int,
    robot: Robot,
    arm: float,
    fingers: float,
    objects: Sequence[WorldObject],
    candidates: Sequence[int],
    room: Room,
) -> None:
    """Run the gripper for one step: the arm's and the fingers' motors move at once.

    Spec §1 (revised): a full arm move takes ``ARM_TRAVEL_TIME`` and a full finger move
    ``FINGER_TRAVEL_TIME`` at speed 1, so a command must be held until its move
    completes; a state (and what comes with it: a grasp, a release) is reached only
    then. A command toward the state already reached does nothing. Held together,
    "lower and open" releases when the fingers have opened, before the arm is down.
    """
    if arm != 0.0:
        toward = 1.0 if robot.arm is Arm.DOWN else -1.0
        if robot.arm_travel > 0.0 or arm * toward > 0.0:
            robot.arm_travel = _travel(robot.arm_travel, arm, toward, C.ARM_TRAVEL_TIME)
            if robot.arm_travel >= _DONE:
                robot.arm = Arm.UP if robot.arm is Arm.DOWN else Arm.DOWN
                robot.arm_travel = 0.0
    if fingers == 0.0:
        return
    toward = 1.0 if robot.fingers is Fingers.OPEN else -1.0
    if robot.finger_travel == 0.0 and fingers * toward < 0.0:
        return
    robot.finger_travel = _travel(robot.finger_travel, fingers, toward, C.FINGER_TRAVEL_TIME)
    if robot.finger_travel < _DONE:
        return
    robot.finger_travel = 0.0
    if robot.fingers is Fingers.OPEN:
        target = claw_object(robot, objects, candidates)
        if (
            target >= 0
            and objects[target].can_lift
            and fingers_fit(objects[target], robot.theta, objects, candidates, room)
        ):
            robot.fingers = Fingers.HOLDING
            robot.held = target
            objects[target].held_by = index
        else:
            robot.fingers = Fingers.CLOSED
    else:
        if robot.held >= 0:
            release(robot, objects, candidates, room)
        robot.fingers = Fingers.OPEN


def release(
    robot: Robot, objects: Sequence[WorldObject], candidates: Sequence[int], room: Room
) -> None:
    """Put the held object down at the grasp point; food released in a home is collected."""
    o = objects[robot.held]
    gx, gy = robot.grasp_point
    o.x, o.y = _clamp_disc(gx, gy, o.radius, room)
    o.held_by = -1
    robot.held = -1
    for j in candidates:
        other = objects[j]
        if other is o or not other.active:
            continue
        _push_apart(o, other.x, other.y, other.radius)
    o.x, o.y = _clamp_disc(o.x, o.y, o.radius, room)
    # Food put down in the home, or by a robot standing in it, is collected (spec §8, our
    # reading of "carried home"): the grasp point of a robot in a small home may lie outside it.
    home = room.home
    if o.kind is Kind.FOOD and home is not None:
        o.collected = home.contains(o.x, o.y) or home.contains(robot.x, robot.y)


def _clamp_disc(x: float, y: float, r: float, room: Room) -> tuple[float, float]:
    # min(max(v, lo), hi) written out: the hottest call of a world step, and the same
    # arithmetic (x1 = x0 + width, as Room.x1) without four builtin and two property calls.
    x0, y0 = room.x0, room.y0
    lo, hi = x0 + r, (x0 + room.width) - r
    x = lo if x < lo else hi if x > hi else x
    lo, hi = y0 + r, (y0 + room.height) - r
    y = lo if y < lo else hi if y > hi else y
    return x, y


def _push_apart(o: WorldObject, cx: float, cy: float, cr: float) -> bool:
    """Move ``o`` out of the disc (cx, cy, cr); True if it had to move."""
    dx = o.x - cx
    dy = o.y - cy
    d = math.hypot(dx, dy)
    gap = o.radius + cr - d
    if gap <= 0.0:
        return False
    if d < 1e-12:
        dx, dy, d = 1.0, 0.0, 1.0
    o.x += dx / d * gap
    o.y += dy / d * gap
    return True


def resolve_contacts(
    robot: Robot, objects: Sequence[WorldObject], candidates: Sequence[int], room: Room
) -> list[int]:
    """Push the robot out of walls and obstacles, push pushable objects; return touched objects.

    A pushable object in contact moves along the contact normal; it is then kept
    inside the walls and out of other objects, and whatever overlap remains pushes
    the robot back. A held object sticks out in front of the body and meets walls
    and objects as part of the robot.
    """
    x, y = _clamp_disc(robot.x, robot.y, _R, room)
    robot.x, robot.y = x, y
    touching: list[int] = []
    reach = _R + C.OBJECT_RADIUS * 2.0 + C.TOUCH_TOLERANCE
    for j in candidates:
        o = objects[j]
        if not o.active:
            continue
        dx = robot.x - o.x
        dy = robot.y - o.y
        if abs(dx) > reach or abs(dy) > reach:
            continue
        d = math.hypot(dx, dy)
        contact = _R + o.radius
        if d > contact + C.TOUCH_TOLERANCE:
            continue
        touching.append(j)
        gap = contact - d
        if gap <= 0.0:
            continue
        if d < 1e-12:
            dx, dy, d = math.cos(robot.theta), math.sin(robot.theta), 1.0
        nx, ny = dx / d, dy / d
        if o.can_push:
            o.x -= nx * gap
            o.y -= ny * gap
            for k in candidates:
                other = objects[k]
                if other is not o and other.active:
                    _push_apart(o, other.x, other.y, other.radius)
            o.x, o.y = _clamp_disc(o.x, o.y, o.radius, room)
            gap = contact - math.hypot(robot.x - o.x, robot.y - o.y)
        if gap > 0.0:
            robot.x += nx * gap
            robot.y += ny * gap
    if robot.held >= 0:
        _hold_in_front(robot, objects, candidates, room)
    robot.x, robot.y = _clamp_disc(robot.x, robot.y, _R, room)
    return touching


def _hold_in_front(
    robot: Robot, objects: Sequence[WorldObject], candidates: Sequence[int], room: Room
) -> None:
    held = objects[robot.held]
    gx, gy = robot.grasp_point
    cx, cy = _clamp_disc(gx, gy, held.radius, room)
    robot.x += cx - gx
    robot.y += cy - gy
    gx, gy = cx, cy
    for j in candidates:
        o = objects[j]
        if not o.active:
            continue
        dx = gx - o.x
        dy = gy - o.y
        d = math.hypot(dx, dy)
        gap = held.radius + o.radius - d
        if gap <= 0.0 or d < 1e-12:
            continue
        if o.can_push:
            o.x -= dx / d * gap
            o.y -= dy / d * gap
            o.x, o.y = _clamp_disc(o.x, o.y, o.radius, room)
        else:
            robot.x += dx / d * gap
            robot.y += dy / d * gap
            gx += dx / d * gap
            gy += dy / d * gap
    held.x, held.y = robot.grasp_point


def separate_robots(a: Robot, b: Robot, room: Room) -> bool:
    """Push two robots in one room apart equally, never into a wall; True if in contact.

    Robot ``a`` moves half the overlap (as far as its walls allow) and ``b`` takes
    the rest, so a robot pinned against a wall is not pushed through it.
    """
    dx = a.x - b.x
    dy = a.y - b.y
    d = math.hypot(dx, dy)
    contact = 2.0 * _R
    if d > contact + C.TOUCH_TOLERANCE:
        return False
    gap = contact - d
    if gap > 0.0:
        if d < 1e-12:
            dx, dy, d = 1.0, 0.0, 1.0
        nx, ny = dx / d, dy / d
        a.x, a.y = _clamp_disc(a.x + 0.5 * gap * nx, a.y + 0.5 * gap * ny, _R, room)
        rest = contact - math.hypot(a.x - b.x, a.y - b.y)
        if rest > 0.0:
            b.x, b.y = _clamp_disc(b.x - rest * nx, b.y - rest * ny, _R, room)
            # ``b`` pinned against a wall: ``a`` takes what is left of the overlap.
            rest = contact - math.hypot(a.x - b.x, a.y - b.y)
            if rest > 0.0:
                a.x, a.y = _clamp_disc(a.x + rest * nx, a.y + rest * ny, _R, room)
    return True
