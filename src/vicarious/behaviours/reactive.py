"""CH reactive behaviours: small policies from perception to wheel, arm and finger commands.

Each behaviour is an object with ``act(world) -> Action`` and ``finished(world)``;
a plan runs one until it is finished, then the next (CH §2, Figure 1). Perception
is the map sensor (true positions, CH §4).
"""

from __future__ import annotations

import math
from typing import Protocol

from vicarious.behaviours.navigation import STAGING_DISTANCE, approach_direction, detour
from vicarious.behaviours.steering import bearing_to, steer_to, turn_in_place
from vicarious.world import Action, Arm, Colour, Fingers, World
from vicarious.world import constants as WC

__all__ = [
    "Approach",
    "Avoid",
    "Carry",
    "Drop",
    "FollowRobot",
    "Orient",
    "PickUp",
    "PullAway",
    "Push",
    "ReactiveBehaviour",
    "Search",
    "nearest_of_colour",
]

#: The final approach is done when the grasp point is this close to its goal (our choice).
ARRIVED = 0.010
#: ... and the heading error below this (our choice).
FACING = math.radians(10.0)
#: Slow down for the final approach inside this distance of the final pose (our choice).
SLOW_RADIUS = 0.06
#: Reached a staging point within this distance (our choice).
WAYPOINT = 0.02


class ReactiveBehaviour(Protocol):
    """A reactive behaviour: what to do now, and whether it has done its job."""

    def act(self, world: World) -> Action:
        """The command for this step."""
        ...

    def finished(self, world: World) -> bool:
        """Whether the behaviour's end condition holds."""
        ...


def nearest_of_colour(
    world: World, robot: int, colour: Colour, exclude: tuple[int, ...] = ()
) -> int | None:
    """Index of the nearest object of ``colour`` on the floor of the robot's room."""
    me = world.robots[robot]
    best, best_d = None, math.inf
    for j in world.objects_in_room(me.room):
        o = world.objects[j]
        if o.colour is colour and o.active and j not in exclude:
            d = math.hypot(o.x - me.x, o.y - me.y)
            if d < best_d:
                best, best_d = j, d
    return best


def _gripper_ready(world: World, robot: int, carrying: bool) -> tuple[float, float]:
    """Arm and finger commands that put the gripper in travelling shape."""
    me = world.robots[robot]
    if carrying:
        return (1.0 if me.arm is Arm.DOWN else 0.0), 0.0
    arm = -1.0 if me.arm is Arm.UP else 0.0
    fingers = -1.0 if me.fingers is not Fingers.OPEN else 0.0
    return arm, fingers


#: Steps to reverse when a carried object jams against an obstacle (our choice: 3 cm).
BACK_OFF_STEPS = 20
#: A carried object closer than this to an obstacle counts as jammed, metres (our choice).
JAM_GAP = 0.004


def _jammed(world: World, robot: int, ignore: tuple[int, ...]) -> bool:
    me = world.robots[robot]
    if me.held < 0:
        return False
    held = world.objects[me.held]
    for j in world.objects_in_room(me.room):
        o = world.objects[j]
        if j in ignore or not o.active:
            continue
        if math.hypot(o.x - held.x, o.y - held.y) - o.radius - held.radius < JAM_GAP:
            return True
    return False


class Approach:
    """Go to an object or a point: travel fast to a staging point, then approach slowly.

    Ends with the grasp point ``standoff`` from the target, facing it. With
    ``standoff = 0`` on an object, the object ends in the claw (Nextto-X): CH
    "go-to-colour". A carried object travels with the arm up.

    Args:
        robot: The robot driven.
        target: An object index, or a fixed (x, y) point.
        standoff: Final distance from the target to the grasp point, metres.
        direction: Approach from this direction (radians, from the target outwards);
            ``None`` picks the nearest free one.
    """

    def __init__(
        self,
        robot: int,
        target: int | tuple[float, float],
        standoff: float = 0.0,
        direction: float | None = None,
    ) -> None:
        self.robot = robot
        self.target = target
        self.standoff = standoff
        self.direction = direction
        self._staged = False
        self._backing = 0

    def _target_xy(self, world: World) -> tuple[float, float]:
        if isinstance(self.target, int):
            o = world.objects[self.target]
            return o.x, o.y
        return self.target

    def _ignore(self) -> tuple[int, ...]:
        return (self.target,) if isinstance(self.target, int) else ()

    def _grasp_distance(self, world: World) -> float:
        tx, ty = self._target_xy(world)
        gx, gy = world.robots[self.robot].grasp_point
        return math.hypot(tx - gx, ty - gy)

    def finished(self, world: World) -> bool:
        """Grasp point within ``ARRIVED`` of the standoff, facing the target."""
        tx, ty = self._target_xy(world)
        me = world.robots[self.robot]
        return (
            self._grasp_distance(world) <= self.standoff + ARRIVED
            and abs(bearing_to(me.pose, tx, ty)) <= FACING
        )

    def act(self, world: World) -> Action:
        """Travel to the staging point, then close in."""
        me = world.robots[self.robot]
        arm, fingers = _gripper_ready(world, self.robot, me.held >= 0)
        tx, ty = self._target_xy(world)
        ignore = self._ignore()
        reach = WC.GRASP_DISTANCE + self.standoff
        if self.direction is None:
            self.direction = approach_direction(world, self.robot, tx, ty, self.standoff, ignore)
            if self.direction is None:  # boxed in: head straight for it
                self.direction = math.atan2(me.y - ty, me.x - tx)
        c, s = math.cos(self.direction), math.sin(self.direction)
        if not self._staged:
            # On the approach line already, and close? Then skip the staging point.
            rel_x, rel_y = me.x - tx, me.y - ty
            along = rel_x * c + rel_y * s
            across = abs(-rel_x * s + rel_y * c)
            if reach - 0.005 <= along <= reach + STAGING_DISTANCE + 0.01 and across < 0.01:
                self._staged = True
        if not self._staged and self._backing == 0 and _jammed(world, self.robot, ignore):
            self._backing = BACK_OFF_STEPS
        if self._backing > 0:
            # A carried object jammed against an obstacle: back off before turning aside.
            self._backing -= 1
            return Action(-WC.SLOW_SPEED, -WC.SLOW_SPEED, arm, fingers)
        if not self._staged:
            sx = tx + (reach + STAGING_DISTANCE) * c
            sy = ty + (reach + STAGING_DISTANCE) * s
            if math.hypot(sx - me.x, sy - me.y) <= WAYPOINT:
                self._staged = True
            else:
                wx, wy = detour(world, self.robot, sx, sy, ignore)
                near = math.hypot(sx - me.x, sy - me.y) < SLOW_RADIUS
                speed = WC.SLOW_SPEED if near else WC.FAST_SPEED
                return steer_to(me.pose, wx, wy, speed, arm=arm, fingers=fingers)
        # Final approach: face the target, then creep until the grasp point arrives.
        err = bearing_to(me.pose, tx, ty)
        remaining = self._grasp_distance(world) - self.standoff
        if remaining <= ARRIVED:
            return turn_in_place(max(-WC.MAX_TURN_RATE, min(WC.MAX_TURN_RATE, 3.0 * err)))
        speed = WC.SLOW_SPEED if remaining < SLOW_RADIUS else WC.FAST_SPEED
        if abs(err) > FACING:
            speed = 0.0
        speed = min(speed, remaining / WC.DT)
        return steer_to(me.pose, tx, ty, speed, arm=arm, fingers=fingers)


class Orient:
    """Turn on the spot to face an object or a point."""

    def __init__(self, robot: int, target: int | tuple[float, float]) -> None:
        self.robot = robot
        self.target = target

    def _xy(self, world: World) -> tuple[float, float]:
        if isinstance(self.target, int):
            return world.objects[self.target].x, world.objects[self.target].y
        return self.target

    def finished(self, world: World) -> bool:
        """Facing within ``FACING``."""
        return abs(bearing_to(world.robots[self.robot].pose, *self._xy(world))) <= FACING / 2

    def act(self, world: World) -> Action:
        """Spin toward the target."""
        err = bearing_to(world.robots[self.robot].pose, *self._xy(world))
        return turn_in_place(max(-WC.MAX_TURN_RATE, min(WC.MAX_TURN_RATE, 3.0 * err)))


class PickUp:
    """Close the fingers on the object in the claw, then raise the arm (CH Pickup-X)."""

    def __init__(self, robot: int) -> None:
        self.robot = robot
        self._nudges = 0

    def finished(self, world: World) -> bool:
        """Holding something with the arm up."""
        me = world.robots[self.robot]
        return me.held >= 0 and me.arm is Arm.UP

    def act(self, world: World) -> Action:
        """One gripper move per step: lower and open, close, then raise."""
        me = world.robots[self.robot]
        if me.held >= 0:
            return Action(arm=1.0)
        if me.fingers is not Fingers.OPEN or me.arm is Arm.UP:
            return Action(arm=-1.0, fingers=-1.0)
        if me.barrier >= 0:
            return Action(fingers=1.0)
        # Nothing in the claw yet: creep forward a little.
        self._nudges += 1
        return Action(WC.SLOW_SPEED, WC.SLOW_SPEED) if self._nudges < 20 else Action(fingers=1.0)


class Drop:
    """Lower the arm, then open the fingers: the held object is put down in front."""

    def __init__(self, robot: int) -> None:
        self.robot = robot

    def finished(self, world: World) -> bool:
        """Nothing held, arm down, fingers open."""
        me = world.robots[self.robot]
        return me.held < 0 and me.arm is Arm.DOWN and me.fingers is Fingers.OPEN

    def act(self, world: World) -> Action:
        """Lower first, open on the next step."""
        me = world.robots[self.robot]
        if me.arm is Arm.UP:
            return Action(arm=-1.0)
        return Action(fingers=-1.0)


class PullAway:
    """Back away from an object, turn aside and drive on (CH Pull-Away).

    Ends ``clearance`` metres from the object's edge, having turned ``turn`` radians
    and driven ``aside`` metres, so that whatever is carried is set down off the line
    between the robot and the object.
    """

    def __init__(
        self,
        robot: int,
        away_from: int,
        clearance: float = 0.17,
        turn: float = math.pi / 2,
        aside: float = 0.08,
    ) -> None:
        self.robot = robot
        self.away_from = away_from
        self.clearance = clearance
        self.turn = turn
        self.aside = aside
        self._phase = 0
        self._heading = 0.0
        self._start = (0.0, 0.0)

    def _gap(self, world: World) -> float:
        me = world.robots[self.robot]
        o = world.objects[self.away_from]
        return math.hypot(o.x - me.x, o.y - me.y) - o.radius

    def finished(self, world: World) -> bool:
        """All three phases done."""
        return self._phase == 3

    def act(self, world: World) -> Action:
        """Reverse, then turn, then drive aside."""
        me = world.robots[self.robot]
        if self._phase == 0:
            if self._gap(world) < self.clearance:
                return Action(-WC.FAST_SPEED, -WC.FAST_SPEED)
            self._phase, self._heading = 1, me.theta + self.turn
        if self._phase == 1:
            err = math.remainder(self._heading - me.theta, 2.0 * math.pi)
            if abs(err) > math.radians(4.0):
                return turn_in_place(max(-WC.MAX_TURN_RATE, min(WC.MAX_TURN_RATE, 3.0 * err)))
            self._phase, self._start = 2, (me.x, me.y)
        if self._phase == 2:
            moved = math.hypot(me.x - self._start[0], me.y - self._start[1])
            room = world.arena.rooms[me.room]
            ahead = me.grasp_point
            blocked = not room.contains_disc(*ahead, WC.OBJECT_RADIUS + 0.03)
            if moved < self.aside and not blocked:
                return Action(WC.FAST_SPEED, WC.FAST_SPEED)
            self._phase = 3
        return Action()


class Push:
    """Push a pushable object toward a point by driving through it."""

    def __init__(self, robot: int, obj: int, goal: tuple[float, float], tolerance: float = 0.02):
        self.robot = robot
        self.obj = obj
        self.goal = goal
        self.tolerance = tolerance

    def finished(self, world: World) -> bool:
        """The object is within ``tolerance`` of the goal."""
        o = world.objects[self.obj]
        return math.hypot(o.x - self.goal[0], o.y - self.goal[1]) <= self.tolerance

    def act(self, world: World) -> Action:
        """Line up behind the object, facing the goal, and drive."""
        me = world.robots[self.robot]
        o = world.objects[self.obj]
        ux, uy = self.goal[0] - o.x, self.goal[1] - o.y
        norm = math.hypot(ux, uy) or 1.0
        behind = (o.x - ux / norm * 0.045, o.y - uy / norm * 0.045)
        if math.hypot(behind[0] - me.x, behind[1] - me.y) > 0.02:
            return steer_to(me.pose, *behind, WC.SLOW_SPEED)
        return steer_to(me.pose, *self.goal, WC.SLOW_SPEED)


class Search:
    """Turn on the spot until an object of ``colour`` is straight ahead (±30°)."""

    def __init__(self, robot: int, colour: Colour, rate: float = math.radians(45.0)) -> None:
        self.robot = robot
        self.colour = colour
        self.rate = rate

    def finished(self, world: World) -> bool:
        """Some object of the colour lies in the front sector."""
        me = world.robots[self.robot]
        return any(
            o.colour is self.colour
            and o.active
            and abs(bearing_to(me.pose, o.x, o.y)) <= math.radians(30.0)
            for o in (world.objects[j] for j in world.objects_in_room(me.room))
        )

    def act(self, world: World) -> Action:
        """Keep turning."""
        return turn_in_place(self.rate)


class FollowRobot:
    """Keep ``distance`` behind another robot (how the CH imitator watches, §4.3)."""

    def __init__(self, robot: int, leader: int, distance: float = 0.15) -> None:
        self.robot = robot
        self.leader = leader
        self.distance = distance

    def finished(self, world: World) -> bool:
        """Within 2 cm of the follow distance."""
        me, lead = world.robots[self.robot], world.robots[self.leader]
        return abs(math.hypot(lead.x - me.x, lead.y - me.y) - self.distance) <= 0.02

    def act(self, world: World) -> Action:
        """Head for the leader; stop at the follow distance."""
        me, lead = world.robots[self.robot], world.robots[self.leader]
        gap = math.hypot(lead.x - me.x, lead.y - me.y) - self.distance
        if gap <= 0.0:
            return turn_in_place(3.0 * bearing_to(me.pose, lead.x, lead.y) * 0.2)
        wx, wy = detour(world, self.robot, lead.x, lead.y)
        speed = WC.FAST_SPEED if gap > SLOW_RADIUS else WC.SLOW_SPEED
        return steer_to(me.pose, wx, wy, min(speed, gap / WC.DT))


class Carry(Approach):
    """Bring the held object to a target (CH Go-Blue while holding green): an approach, arm up."""

    def finished(self, world: World) -> bool:
        """Arrived and still holding."""
        return world.robots[self.robot].held >= 0 and super().finished(world)


class Avoid:
    """Back away from an object and turn aside until ``distance`` from its edge."""

    def __init__(self, robot: int, obj: int, distance: float = 0.10) -> None:
        self.robot = robot
        self.obj = obj
        self.distance = distance

    def _gap(self, world: World) -> float:
        me, o = world.robots[self.robot], world.objects[self.obj]
        return math.hypot(o.x - me.x, o.y - me.y) - o.radius - WC.ROBOT_RADIUS

    def finished(self, world: World) -> bool:
        """Far enough from the object."""
        return self._gap(world) >= self.distance

    def act(self, world: World) -> Action:
        """Reverse while the object is ahead, else drive away from it."""
        me, o = world.robots[self.robot], world.objects[self.obj]
        if abs(bearing_to(me.pose, o.x, o.y)) < math.pi / 2:
            return Action(-WC.SLOW_SPEED, -WC.FAST_SPEED)
        return steer_to(me.pose, o.x, o.y, WC.FAST_SPEED, away=True)
