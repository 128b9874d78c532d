"""GMMH Table 1: the ten foraging behaviours, the teacher's decision tree, and the shout.

The learner "knows a priori how to execute some behaviours but does not know when"
(GMMH abstract): ``ForagingAgent.act`` executes a behaviour for one step, and the
decision tree ``situation_of`` (spec §3, the paper gives none) says which one a
teacher would choose.
"""

from __future__ import annotations

import math
from enum import IntEnum

from vicarious.behaviours.steering import bearing_to, steer_to, turn_in_place
from vicarious.perception import D_CLOSE, D_NEXT, ForagingState, PerceivedFood, foraging_state
from vicarious.world import Action, Arm, Fingers, FoodType, Kind, World

__all__ = [
    "CORRECT_BEHAVIOUR",
    "FORAGE_FAST",
    "FORAGE_SLOW",
    "Behaviour",
    "ForagingAgent",
    "Situation",
    "correct_behaviour",
    "situation_of",
]


class Situation(IntEnum):
    """GMMH Table 1 "STATE": the ten mutually exclusive situations of foraging."""

    SEARCH = 0
    CLOSE_TO_FOOD = 1
    NEXT_TO_FOOD = 2
    ORIENTED_WITH_FOOD = 3
    READY_TO_PICK_UP_FOOD = 4
    READY_TO_PUSH_FOOD = 5
    MUST_AVOID_FOOD = 6
    FOOD_IN_HAND = 7
    AT_HOME_NO_FOOD = 8
    AT_HOME_WITH_FOOD = 9


class Behaviour(IntEnum):
    """GMMH Table 1 "BEHAVIOUR": the ten hand-coded behaviours, in the table's order."""

    SEARCH_FOR_FOOD = 0
    MOVE_SLOWLY = 1
    ORIENT_WITH_FOOD = 2
    EXPLORE_FOOD = 3
    PICK_UP_FOOD = 4
    PUSH_FOOD = 5
    AVOID_FOOD = 6
    GO_HOME = 7
    AVOID_HOME = 8
    RELEASE_FOOD = 9


#: GMMH Table 1: the correct behaviour for each situation.
CORRECT_BEHAVIOUR: dict[Situation, Behaviour] = {s: Behaviour(int(s)) for s in Situation}


def situation_of(state: ForagingState) -> Situation:
    """The teacher's decision tree over a state vector (spec §3)."""
    if state.at_home:
        return Situation.AT_HOME_WITH_FOOD if state.object_in_gripper else Situation.AT_HOME_NO_FOOD
    if state.object_in_gripper:
        if state.gripper_up:
            return Situation.FOOD_IN_HAND
        return {
            PerceivedFood.UNKNOWN: Situation.ORIENTED_WITH_FOOD,
            PerceivedFood.LIFTABLE: Situation.READY_TO_PICK_UP_FOOD,
            PerceivedFood.PUSHABLE: Situation.READY_TO_PUSH_FOOD,
            PerceivedFood.POISONOUS: Situation.MUST_AVOID_FOOD,
        }[state.food_type]
    if state.food_distance <= D_NEXT:
        return Situation.NEXT_TO_FOOD
    if state.food_distance <= D_CLOSE:
        return Situation.CLOSE_TO_FOOD
    return Situation.SEARCH


def correct_behaviour(state: ForagingState) -> Behaviour:
    """What the teacher would do in ``state``: the oracle of the GMMH score (§6)."""
    return CORRECT_BEHAVIOUR[situation_of(state)]


#: GMMH behaviour speeds, m/s, calibrated to the paper's anchor (GMMH §7: the teacher
#: needs 540 steps on average to clear the 600 x 650 mm arena of 2 foods). How: the
#: teacher's own tree ran 100 recall scenes (``gmmh_recall_scene`` with generator seeds
#: 0-99, world seeds 0-99) with the fast/slow pair scaled from the CH behaviours'
#: 40/15 mm/s; 40/15 cleared the arena in 376 steps on average, 26/10 in 537 (sd 122).
#: The experiment ``teacher-steps`` measures it again.
FORAGE_FAST = 0.026
FORAGE_SLOW = 0.010
#: Heading error below which ORIENT_WITH_FOOD creeps forward (our choice).
_ORIENT_TOLERANCE = math.radians(8.0)
#: ORIENT_WITH_FOOD creeps forward only with the food this close, metres (our choice:
#: D_NEXT plus the camera's lag of a few millimetres).
_ORIENT_REACH = D_NEXT + 0.010
#: Turn rate of searching and avoiding, rad/s (our choice).
_SEARCH_TURN = math.radians(45.0)


#: Front IR reading above which the travelling behaviours turn away (our choice: about
#: 8 mm from the sensor, closer than the teacher's NEXT_TO_FOOD distance of 10 mm).
IR_AVOID = 750.0


def _avoid_obstacle(ir: tuple[float, ...]) -> Action | None:
    # Sensors 1-4 look 45°, 10°, -10°, -45° (constants.IR_DIRECTIONS_DEG).
    left, right = max(ir[1], ir[2]), max(ir[3], ir[4])
    if max(left, right) <= IR_AVOID:
        return None
    turn = -_SEARCH_TURN if left >= right else _SEARCH_TURN
    return turn_in_place(turn)


#: The behaviours that drive about rather than work on food or the gripper.
_TRAVELLING = frozenset(
    {Behaviour.SEARCH_FOR_FOOD, Behaviour.MOVE_SLOWLY, Behaviour.AVOID_HOME, Behaviour.AVOID_FOOD}
)


class ForagingAgent:
    """One robot's executor of the GMMH behaviours, with its memory of the food type.

    The memory is what EXPLORE_FOOD learns ("upon successful orientation the food
    type is identified", GMMH §4); it is forgotten when nothing is in the gripper.
    Positions come from the overhead camera when the world runs one.

    Args:
        robot: Index of the robot this agent drives.
    """

    def __init__(self, robot: int) -> None:
        self.robot = robot
        self.identified: FoodType | None = None
        #: Whether the last ``act`` was the travelling behaviours' IR reflex turning the
        #: robot away from something right in front (GMMH §7's "avoiding it as an
        #: obstacle").
        self.reflexed = False

    def reset(self) -> None:
        """Forget the identified food type."""
        self.identified = None

    def state(self, world: World) -> ForagingState:
        """The robot's state vector, with what it has identified."""
        if not world.robots[self.robot].object_in_gripper:
            self.identified = None
        return foraging_state(world, self.robot, self.identified)

    def _view(self, world: World) -> tuple[tuple[float, float, float], list[tuple[float, float]]]:
        me = world.robots[self.robot]
        if world.config.camera:
            view = world.camera[self.robot]
            pose = view.pose
            seen = [(x, y) for j, x, y in view.objects if self._floor_food(world, j)]
        else:
            pose = me.pose
            seen = [
                (world.objects[j].x, world.objects[j].y)
                for j in world.objects_in_room(me.room)
                if self._floor_food(world, j)
            ]
        return pose, seen

    def _floor_food(self, world: World, j: int) -> bool:
        o = world.objects[j]
        return o.kind is Kind.FOOD and o.active

    def act(self, world: World, behaviour: Behaviour) -> Action:
        """The action that executes ``behaviour`` for one step."""
        self.reflexed = False
        action = self._act(world, behaviour)
        me = world.robots[self.robot]
        if behaviour in _TRAVELLING and me.held < 0:
            # Travelling with nothing held readies the gripper (arm down, fingers open),
            # as CH's behaviours do: a release lets go before the arm is down (the
            # gripper moves at a finite speed, spec §1), and a robot that searched with
            # its arm up would never break the optical barrier.
            arm = -1.0 if me.arm is Arm.UP or me.arm_travel > 0.0 else 0.0
            fingers = -1.0 if me.fingers is not Fingers.OPEN or me.finger_travel > 0.0 else 0.0
            action = action._replace(arm=arm, fingers=fingers)
        return action

    def _act(self, world: World, behaviour: Behaviour) -> Action:
        me = world.robots[self.robot]
        room = world.arena.rooms[me.room]
        pose, foods = self._view(world)
        nearest = min(foods, key=lambda f: math.hypot(f[0] - pose[0], f[1] - pose[1]), default=None)
        home = room.home
        if behaviour in (Behaviour.SEARCH_FOR_FOOD, Behaviour.MOVE_SLOWLY):
            # Travelling behaviours keep the Khepera's obstacle reflex: an object right in
            # front (food included) is turned away from. Executed next to the food, they
            # make the robot avoid it "as an obstacle" (GMMH §7's observed failure).
            reflex = _avoid_obstacle(me.ir)
            if reflex is not None:
                self.reflexed = True
                return reflex
            if nearest is None:
                return turn_in_place(_SEARCH_TURN)
            speed = FORAGE_FAST if behaviour is Behaviour.SEARCH_FOR_FOOD else FORAGE_SLOW
            return steer_to(pose, *nearest, speed)
        if behaviour is Behaviour.ORIENT_WITH_FOOD:
            # Lower the arm and open the fingers, face the food, creep until the barrier breaks.
            arm = -1.0 if me.arm is Arm.UP else 0.0
            fingers = -1.0 if me.fingers is not Fingers.OPEN else 0.0
            if nearest is None:
                return turn_in_place(_SEARCH_TURN, arm=arm, fingers=fingers)
            # Orienting turns on the spot; it creeps forward only with the food within
            # reach of the claw, so executed away from food it leaves the robot turning
            # there (GMMH §7: "orienting with food ... even if there was not any food").
            err = bearing_to(pose, *nearest)
            reach = math.hypot(nearest[0] - pose[0], nearest[1] - pose[1]) <= _ORIENT_REACH
            speed = FORAGE_SLOW if reach and abs(err) < _ORIENT_TOLERANCE else 0.0
            return steer_to(pose, *nearest, speed, arm=arm, fingers=fingers)
        if behaviour is Behaviour.EXPLORE_FOOD:
            target = me.held if me.held >= 0 else me.barrier
            if target >= 0:
                self.identified = world.objects[target].food_type
            return Action()
        if behaviour is Behaviour.PICK_UP_FOOD:
            if me.fingers is Fingers.OPEN:
                return Action(fingers=1.0)
            return Action(arm=1.0)
        if behaviour is Behaviour.PUSH_FOOD:
            if home is None:
                return Action(FORAGE_SLOW, FORAGE_SLOW)
            return steer_to(pose, home.cx, home.cy, FORAGE_SLOW)
        if behaviour is Behaviour.AVOID_FOOD:
            return Action(-FORAGE_SLOW, -FORAGE_FAST)
        if behaviour is Behaviour.GO_HOME:
            if home is None:
                return turn_in_place(_SEARCH_TURN)
            return steer_to(pose, home.cx, home.cy, FORAGE_FAST)
        if behaviour is Behaviour.AVOID_HOME:
            self.identified = None
            # Leave toward the middle of the room: straight "away from the home centre"
            # points into the end wall for a robot at the home's rim.
            cx, cy = room.x0 + room.width / 2.0, room.y0 + room.height / 2.0
            return steer_to(pose, cx, cy, FORAGE_FAST)
        # RELEASE_FOOD: lower and open at once; the fingers, faster, let go first.
        return Action(arm=-1.0, fingers=-1.0)
