"""Contacts: walls, obstacles, pushable food, rooms, and robots meeting each other."""

from __future__ import annotations

import math

import pytest

from vicarious.perception import conditions
from vicarious.world import (
    IDLE,
    Action,
    Arena,
    Colour,
    FoodType,
    Kind,
    ObjectSpec,
    RobotSpec,
    Room,
    World,
    WorldConfig,
    constants,
)
from worlds import room_world

R = constants.ROBOT_RADIUS
OR = constants.OBJECT_RADIUS
FAST = 0.1  # m/s: 1 cm per step


def box_world(robots, objects=(), *, width=0.5, height=0.5, ir=False):
    return room_world(robots, objects, width=width, height=height, ir=ir)


def drive(world: World, action: Action, steps: int) -> None:
    for _ in range(steps):
        world.step([action] * len(world.robots))


@pytest.mark.parametrize(
    ("theta", "axis", "wall"),
    [(0.0, 0, 0.5 - R), (math.pi / 2, 1, 0.5 - R), (math.pi, 0, R), (-math.pi / 2, 1, R)],
)
def test_robot_driving_into_a_wall_stops_at_its_radius(theta: float, axis: int, wall: float):
    world = box_world([RobotSpec(0.25, 0.25, theta)])
    drive(world, Action(FAST, FAST), 40)
    pose = world.robots[0].pose
    assert pose[axis] == pytest.approx(wall, abs=1e-12)
    assert pose[1 - axis] == pytest.approx(0.25, abs=1e-12)


def test_robot_driving_diagonally_into_a_corner_stays_inside():
    world = box_world([RobotSpec(0.25, 0.25, math.radians(45))])
    drive(world, Action(FAST, FAST), 50)
    x, y, _ = world.robots[0].pose
    assert x == pytest.approx(0.5 - R, abs=1e-12)
    assert y == pytest.approx(0.5 - R, abs=1e-12)


@pytest.mark.parametrize(
    ("kind", "food_type"),
    [(Kind.BLOCK, None), (Kind.FOOD, FoodType.LIFTABLE), (Kind.FOOD, FoodType.POISONOUS)],
)
def test_robot_is_pushed_out_of_an_obstacle(kind, food_type):
    block = ObjectSpec(Colour.BLUE, 0.25, 0.25, kind, food_type)
    world = box_world([RobotSpec(0.1, 0.25, 0.0)], [block])
    drive(world, Action(FAST, FAST), 25)
    robot, obj = world.robots[0], world.objects[0]
    assert (obj.x, obj.y) == (0.25, 0.25)
    assert robot.x == pytest.approx(0.25 - R - OR, abs=1e-12)
    assert robot.y == pytest.approx(0.25, abs=1e-12)
    assert world.touching[0] == (0,)


def test_glancing_blow_slides_the_robot_round_a_block_without_overlap():
    block = ObjectSpec(Colour.RED, 0.25, 0.25)
    world = box_world([RobotSpec(0.1, 0.235, 0.0)], [block])
    for _ in range(40):
        world.step([Action(0.05, 0.05)])
        r = world.robots[0]
        assert math.hypot(r.x - 0.25, r.y - 0.25) >= R + OR - 1e-9
    assert (world.objects[0].x, world.objects[0].y) == (0.25, 0.25)
    # It slid past below the block.
    assert world.robots[0].y < 0.235


def test_pushable_food_is_pushed_ahead_of_the_robot():
    food = ObjectSpec(Colour.GREEN, 0.18, 0.25, Kind.FOOD, FoodType.PUSHABLE)
    world = box_world([RobotSpec(0.1, 0.25, 0.0)], [food])
    drive(world, Action(0.05, 0.05), 10)  # 5 cm of travel, the first 4 cm free
    robot, obj = world.robots[0], world.objects[0]
    assert robot.x == pytest.approx(0.15, abs=1e-12)
    assert obj.x == pytest.approx(0.15 + R + OR, abs=1e-12)
    assert obj.y == pytest.approx(0.25, abs=1e-12)
    assert world.touching[0] == (0,)


def test_pushable_food_stops_at_the_wall_and_so_does_the_robot():
    food = ObjectSpec(Colour.GREEN, 0.4, 0.25, Kind.FOOD, FoodType.PUSHABLE)
    world = box_world([RobotSpec(0.3, 0.25, 0.0)], [food])
    drive(world, Action(FAST, FAST), 30)
    robot, obj = world.robots[0], world.objects[0]
    assert obj.x == pytest.approx(0.5 - OR, abs=1e-9)
    assert robot.x == pytest.approx(0.5 - OR - OR - R, abs=1e-9)


def test_bodies_in_different_rooms_never_interact():
    """Adjacent rooms: a robot and a food just across the wall are neither felt nor seen."""
    arena = Arena("twin", (Room(0.0, 0.0, 0.3, 0.3), Room(0.3, 0.0, 0.3, 0.3)))
    a = RobotSpec(0.3 - R - 0.01, 0.15, 0.0, room=0)
    b = RobotSpec(0.3 + R, 0.2, math.pi, room=1)
    food = ObjectSpec(Colour.GREEN, 0.3 + OR + 0.005, 0.15, Kind.FOOD, FoodType.PUSHABLE, room=1)
    shared = World(WorldConfig(arena, (a, b), (food,), motor_noise=0.0, ir_noise=0.0), 0)
    alone = World(WorldConfig(arena, (a,), (), motor_noise=0.0, ir_noise=0.0), 0)
    for _ in range(10):
        shared.step([Action(FAST, FAST), Action(FAST, FAST)])
        alone.step([Action(FAST, FAST)])
        assert shared.robots[0].pose == alone.robots[0].pose
        assert shared.robots[0].ir == alone.robots[0].ir
        assert shared.touching[0] == ()
    assert shared.robots[0].x == pytest.approx(0.3 - R, abs=1e-12)
    assert shared.robots[1].x == pytest.approx(0.3 + R, abs=1e-12)
    assert (shared.objects[0].x, shared.objects[0].y) == (0.3 + OR + 0.005, 0.15)
    assert conditions(shared, 0) == frozenset()
    assert shared.objects_in_room(0) == []
    assert shared.robots_in_room(1) == [1]


def test_two_robots_driving_head_on_are_separated():
    world = box_world([RobotSpec(0.15, 0.25, 0.0), RobotSpec(0.35, 0.25, math.pi)])
    for _ in range(20):
        world.step([Action(FAST, FAST), Action(FAST, FAST)])
        a, b = world.robots
        assert math.hypot(a.x - b.x, a.y - b.y) >= 2 * R - 1e-9
    a, b = world.robots
    # Symmetric push: they meet in the middle.
    assert a.x == pytest.approx(0.25 - R, abs=1e-9)
    assert b.x == pytest.approx(0.25 + R, abs=1e-9)


@pytest.mark.parametrize("pinned", [0, 1])
def test_robot_pushed_against_a_wall_by_another_stays_inside_and_apart(pinned: int):
    """Whichever robot index is pinned, neither enters the wall nor the other robot."""
    specs = [RobotSpec(R, 0.25, 0.0), RobotSpec(0.2, 0.25, math.pi)]
    acts = [IDLE, Action(FAST, FAST)]
    if pinned == 1:
        specs.reverse()
        acts.reverse()
    world = box_world(specs)
    for _ in range(25):
        world.step(acts)
        wall_robot, pusher = world.robots[pinned], world.robots[1 - pinned]
        assert wall_robot.x >= R - 1e-9
        assert math.hypot(wall_robot.x - pusher.x, wall_robot.y - pusher.y) >= 2 * R - 1e-9
    assert wall_robot.x == pytest.approx(R, abs=1e-9)
    assert pusher.x == pytest.approx(3 * R, abs=1e-9)
    # The state is one that set_state accepts (a robot inside a wall is rejected).
    fresh = box_world(specs)
    fresh.set_state(world.get_state())
    assert fresh.robots[pinned].pose == wall_robot.pose
