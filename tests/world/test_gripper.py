"""The gripper state machine: optical barrier, grasp, carry, release, collection."""

from __future__ import annotations

import math

import pytest

from vicarious.world import (
    IDLE,
    Action,
    Arena,
    Arm,
    Colour,
    Fingers,
    FoodType,
    Home,
    Kind,
    ObjectSpec,
    RobotSpec,
    Room,
    World,
    WorldConfig,
    constants,
)
from worlds import room_world

G = constants.GRASP_DISTANCE
CLOSE = Action(fingers=1.0)
OPEN = Action(fingers=-1.0)
RAISE = Action(arm=1.0)
LOWER = Action(arm=-1.0)


def hold(world: World, action: Action, robot: int = 0) -> int:
    """Hold a gripper command until its move completes (spec §1); the steps it took."""
    others = [IDLE] * len(world.robots)
    others[robot] = action
    for steps in range(1, 100):
        world.step(others)
        if not world.robots[robot].gripper_moving:
            return steps
    raise AssertionError("the gripper move never completed")


def world_with(obj: ObjectSpec | None = None, *, x=0.2, y=0.25, theta=0.0, home=None) -> World:
    return room_world(((x, y, theta),), (obj,) if obj is not None else (), home=home)


def ahead(forward: float, lateral: float = 0.0, *, x=0.2, y=0.25, theta=0.0):
    """The point ``forward`` ahead of and ``lateral`` left of the pose (x, y, theta)."""
    c, s = math.cos(theta), math.sin(theta)
    return x + forward * c - lateral * s, y + forward * s + lateral * c


def block_at(forward: float, lateral: float = 0.0, **kw) -> ObjectSpec:
    bx, by = ahead(forward, lateral)
    return ObjectSpec(Colour.GREEN, bx, by, **kw)


def test_new_robot_has_arm_down_and_fingers_open():
    world = world_with()
    r = world.robots[0]
    assert (r.arm, r.fingers, r.held, r.barrier) == (Arm.DOWN, Fingers.OPEN, -1, -1)
    assert not r.holding
    assert not r.object_in_gripper


@pytest.mark.parametrize("theta", [0.0, 2.0, -1.2])
def test_barrier_breaks_for_an_object_centred_in_the_claw_box(theta: float):
    bx, by = ahead(G, theta=theta)
    world = world_with(ObjectSpec(Colour.GREEN, bx, by), theta=theta)
    assert world.robots[0].barrier == 0
    assert world.robots[0].object_in_gripper


@pytest.mark.parametrize(
    ("forward", "lateral"),
    [(G, 0.02), (G, -0.02), (0.07, 0.0), (0.1, 0.0)],
)
def test_barrier_stays_whole_for_an_object_outside_the_claw_box(forward, lateral):
    world = world_with(block_at(forward, lateral))
    assert world.robots[0].barrier == -1
    assert not world.robots[0].object_in_gripper


def test_barrier_needs_the_arm_down():
    world = world_with(block_at(G))
    hold(world, RAISE)
    assert world.robots[0].arm is Arm.UP
    assert world.robots[0].barrier == -1
    hold(world, LOWER)
    assert world.robots[0].arm is Arm.DOWN
    assert world.robots[0].barrier == 0


def test_barrier_needs_the_fingers_open():
    world = world_with(block_at(G, kind=Kind.FOOD, food_type=FoodType.POISONOUS))
    hold(world, CLOSE)
    assert world.robots[0].fingers is Fingers.CLOSED
    assert world.robots[0].barrier == -1
    hold(world, OPEN)
    assert world.robots[0].fingers is Fingers.OPEN
    assert world.robots[0].barrier == 0


@pytest.mark.parametrize(
    ("kind", "food_type"), [(Kind.BLOCK, None), (Kind.FOOD, FoodType.LIFTABLE)]
)
def test_closing_on_a_liftable_object_holds_it_and_it_moves_with_the_robot(kind, food_type):
    world = world_with(block_at(G, kind=kind, food_type=food_type))
    hold(world, CLOSE)
    r, o = world.robots[0], world.objects[0]
    assert r.fingers is Fingers.HOLDING
    assert r.held == 0
    assert r.holding and r.object_in_gripper
    assert o.held_by == 0
    assert not o.active
    for action in [Action(0.04, 0.04)] * 5 + [Action(-0.03, 0.03)] * 5:
        world.step([action])
        gx, gy = r.grasp_point
        assert (o.x, o.y) == pytest.approx((gx, gy), abs=1e-12)
    assert r.x > 0.2  # it really drove


def test_raising_carries_the_object_and_opening_releases_it_in_front():
    world = world_with(block_at(G))
    hold(world, CLOSE)
    hold(world, RAISE)
    r, o = world.robots[0], world.objects[0]
    assert (r.arm, r.fingers, r.held) == (Arm.UP, Fingers.HOLDING, 0)
    for _ in range(10):
        world.step([Action(0.05, 0.05)])
    assert r.x == pytest.approx(0.25, abs=1e-12)
    assert (o.x, o.y) == pytest.approx(r.grasp_point, abs=1e-12)
    hold(world, LOWER)
    assert r.held == 0  # lowering alone does not let go
    hold(world, OPEN)
    assert (r.fingers, r.held, o.held_by) == (Fingers.OPEN, -1, -1)
    assert o.active
    assert (o.x, o.y) == pytest.approx((0.25 + G, 0.25), abs=1e-12)
    # Released in the claw box with the arm down: the barrier sees it again.
    assert r.barrier == 0
    # Driving away leaves it where it was put.
    for _ in range(5):
        world.step([Action(-0.05, -0.05)])
    assert (o.x, o.y) == pytest.approx((0.25 + G, 0.25), abs=1e-12)
    assert world.robots[0].barrier == -1


@pytest.mark.parametrize("food_type", [FoodType.POISONOUS, FoodType.PUSHABLE])
def test_closing_on_a_non_liftable_food_just_closes(food_type):
    world = world_with(block_at(G, kind=Kind.FOOD, food_type=food_type))
    before = (world.objects[0].x, world.objects[0].y)
    hold(world, CLOSE)
    r, o = world.robots[0], world.objects[0]
    assert (r.fingers, r.held) == (Fingers.CLOSED, -1)
    assert o.held_by == -1
    assert (o.x, o.y) == before
    assert not r.object_in_gripper


def test_closing_on_nothing_or_with_the_arm_up_just_closes():
    world = world_with()
    hold(world, CLOSE)
    assert (world.robots[0].fingers, world.robots[0].held) == (Fingers.CLOSED, -1)
    world = world_with(block_at(G))
    hold(world, RAISE)
    hold(world, CLOSE)
    assert (world.robots[0].fingers, world.robots[0].held) == (Fingers.CLOSED, -1)
    assert world.objects[0].held_by == -1


def test_idle_commands_leave_the_gripper_as_it_is():
    world = world_with(block_at(G))
    hold(world, CLOSE)
    for _ in range(3):
        world.step([IDLE])
    assert world.robots[0].fingers is Fingers.HOLDING
    hold(world, CLOSE)  # closing again changes nothing
    assert world.robots[0].held == 0


def test_held_object_does_not_pass_through_a_wall():
    world = world_with(block_at(G))
    hold(world, CLOSE)
    for _ in range(40):
        world.step([Action(0.1, 0.1)])
    o = world.objects[0]
    assert o.x == pytest.approx(0.5 - o.radius, abs=1e-9)
    assert world.robots[0].x == pytest.approx(0.5 - o.radius - G, abs=1e-9)


def home_world(kind: Kind, food_type: FoodType | None):
    # Home at the bottom wall; the robot faces it with the object in its claws.
    home = Home(0.25, 0.04)
    x, y, theta = 0.25, 0.2, -math.pi / 2
    bx, by = ahead(G, x=x, y=y, theta=theta)
    obj = ObjectSpec(Colour.GREEN, bx, by, kind, food_type)
    return world_with(obj, x=x, y=y, theta=theta, home=home)


def test_food_released_inside_the_home_is_collected():
    world = home_world(Kind.FOOD, FoodType.LIFTABLE)
    hold(world, CLOSE)
    hold(world, RAISE)
    for _ in range(10):
        world.step([Action(0.05, 0.05)])  # 5 cm towards the home: grasp point at y=0.105
    assert not world.arena.rooms[0].home.contains(*world.robots[0].grasp_point)
    for _ in range(9):
        world.step([Action(0.05, 0.05)])  # grasp point at y=0.06, inside the ellipse
    assert world.arena.rooms[0].home.contains(*world.robots[0].grasp_point)
    hold(world, OPEN)
    o = world.objects[0]
    assert o.collected
    assert not o.active
    assert world.robots[0].held == -1


def test_food_released_outside_the_home_is_not_collected():
    world = home_world(Kind.FOOD, FoodType.LIFTABLE)
    hold(world, CLOSE)
    hold(world, OPEN)
    assert world.objects[0].held_by == -1
    assert not world.objects[0].collected


def test_a_block_released_in_the_home_is_not_collected():
    world = home_world(Kind.BLOCK, None)
    hold(world, CLOSE)
    for _ in range(19):
        world.step([Action(0.05, 0.05)])
    hold(world, OPEN)
    assert world.objects[0].held_by == -1
    assert not world.objects[0].collected


def _pinned_block_world(along_wall: bool, *, gap: float) -> World:
    """A block ``gap`` from the left wall and a robot with its claw over it.

    Along the wall the robot faces up, its body against the wall and the block to the
    left of its claw's axis; otherwise it faces the wall from the open side.
    """
    bx, by = constants.OBJECT_RADIUS + gap, 0.25
    if along_wall:
        pose = (constants.ROBOT_RADIUS + 0.001, by - G, math.pi / 2)
    else:
        pose = (bx + G, by, math.pi)
    arena = Arena("test", (Room(0.0, 0.0, 0.5, 0.5),))
    config = WorldConfig(
        arena,
        (RobotSpec(*pose),),
        (ObjectSpec(Colour.GREEN, bx, by),),
        motor_noise=0.0,
        ir=False,
    )
    return World(config, seed=0)


@pytest.mark.parametrize(
    ("along_wall", "gap", "held"),
    [
        (True, 0.003, False),  # a finger would go into the wall
        (True, 0.010, True),  # room for the finger between block and wall
        (False, 0.003, True),  # from the open side both fingers close beside the wall
    ],
)
def test_the_fingers_need_room_on_both_sides_of_a_block(along_wall, gap, held):
    world = _pinned_block_world(along_wall, gap=gap)
    assert world.robots[0].barrier == 0  # the claw is over the block either way
    hold(world, CLOSE)
    assert (world.robots[0].held == 0) is held
    assert world.robots[0].fingers is (Fingers.HOLDING if held else Fingers.CLOSED)


ARM_STEPS = round(constants.ARM_TRAVEL_TIME / constants.DT)
FINGER_STEPS = round(constants.FINGER_TRAVEL_TIME / constants.DT)


def test_an_arm_move_takes_its_travel_time_and_the_state_changes_when_it_completes():
    world = world_with()
    r = world.robots[0]
    for k in range(ARM_STEPS - 1):
        world.step([RAISE])
        assert r.arm is Arm.DOWN, k  # part-way up: the state reached is still DOWN
        assert r.arm_travel == pytest.approx((k + 1) / ARM_STEPS)
    world.step([RAISE])
    assert (r.arm, r.arm_travel) == (Arm.UP, 0.0)
    world.step([RAISE])  # toward the state already reached: nothing
    assert (r.arm, r.arm_travel) == (Arm.UP, 0.0)
    assert hold(world, LOWER) == ARM_STEPS


def test_a_finger_move_takes_its_travel_time_and_a_half_speed_twice_as_long():
    assert hold(world_with(block_at(G)), CLOSE) == FINGER_STEPS
    world = world_with(block_at(G))
    assert hold(world, Action(fingers=0.5)) == 2 * FINGER_STEPS
    assert world.robots[0].held == 0


def test_a_move_let_go_part_way_stays_and_a_reverse_command_undoes_it():
    world = world_with()
    r = world.robots[0]
    for _ in range(4):
        world.step([RAISE])
    for _ in range(3):
        world.step([IDLE])
    assert r.arm_travel == pytest.approx(0.4)
    for _ in range(2):
        world.step([LOWER])
    assert (r.arm, r.arm_travel) == (Arm.DOWN, pytest.approx(0.2))
    assert hold(world, LOWER) == 2
    assert (r.arm, r.arm_travel) == (Arm.DOWN, 0.0)


def test_arm_and_fingers_move_at_once():
    world = world_with(block_at(G))
    hold(world, CLOSE)
    hold(world, RAISE)
    r = world.robots[0]
    both = Action(arm=-1.0, fingers=-1.0)
    for _ in range(FINGER_STEPS):
        world.step([both])
    # The fingers have opened and let go while the arm is still on its way down.
    assert (r.fingers, r.held, r.arm) == (Fingers.OPEN, -1, Arm.UP)
    assert r.arm_travel == pytest.approx(FINGER_STEPS / ARM_STEPS)
    for _ in range(ARM_STEPS - FINGER_STEPS):
        world.step([both])
    assert (r.arm, r.arm_travel, r.finger_travel) == (Arm.DOWN, 0.0, 0.0)


def test_a_state_part_way_through_a_move_round_trips():
    world = world_with(block_at(G))
    for _ in range(3):
        world.step([CLOSE])
    state = world.get_state()
    twin = world_with(block_at(G))
    twin.set_state(state)
    assert twin.robots[0].finger_travel == world.robots[0].finger_travel > 0.0
    hold(world, CLOSE)
    hold(twin, CLOSE)
    assert twin.get_state()["robots"].tolist() == world.get_state()["robots"].tolist()
