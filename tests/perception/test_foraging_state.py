"""GMMH §4 state vector: gripper, food and home distances, food type, gripper height."""

from __future__ import annotations

import math

import numpy as np
import pytest

from vicarious.perception import (
    D_CLOSE,
    D_NEXT,
    FoodDistance,
    PerceivedFood,
    StateVariant,
    foraging_state,
    perceived_food,
)
from vicarious.world import (
    Action,
    Arena,
    Colour,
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

W, H = 0.6, 0.65
HOME = Home(0.3, 0.04)
DIAG = math.hypot(W, H)
G = constants.GRASP_DISTANCE


def food(x, y, food_type=FoodType.LIFTABLE, room=0) -> ObjectSpec:
    return ObjectSpec(Colour.GREEN, x, y, Kind.FOOD, food_type, room)


def scene(robot=(0.3, 0.3, 0.0), objects=(), *, camera=False, home=HOME, seed=0) -> World:
    return room_world((robot,), objects, width=W, height=H, home=home, camera=camera, seed=seed)


def test_thresholds():
    assert math.isclose(D_NEXT, 0.050)
    assert math.isclose(D_CLOSE, 0.120)


def test_distances_to_food_and_home():
    world = scene((0.3, 0.3, 0.0), [food(0.4, 0.5), food(0.2, 0.35)])
    s = foraging_state(world, 0)
    assert s.food_distance == pytest.approx(math.hypot(0.1, 0.05))  # the nearer one
    assert s.home_distance == pytest.approx(0.26)
    assert s.diagonal == pytest.approx(DIAG)
    assert not s.at_home
    assert not s.object_in_gripper
    assert not s.gripper_up
    assert s.food_type is PerceivedFood.UNKNOWN


def test_blocks_are_not_food_and_no_food_means_the_diagonal():
    world = scene((0.3, 0.3, 0.0), [ObjectSpec(Colour.GREEN, 0.35, 0.3)])
    assert foraging_state(world, 0).food_distance == pytest.approx(DIAG)


def test_no_home_means_the_diagonal():
    world = scene((0.3, 0.3, 0.0), home=None)
    s = foraging_state(world, 0)
    assert s.home_distance == pytest.approx(DIAG)
    assert not s.at_home


@pytest.mark.parametrize(
    ("x", "y", "inside"),
    [
        (0.3, 0.04, True),
        (0.3 + 0.055, 0.04, True),
        (0.3 + 0.065, 0.04, False),
        (0.3, 0.04 + 0.035, True),
        (0.3, 0.04 + 0.045, False),
        (0.3 + 0.045, 0.04 + 0.03, False),  # inside the bounding box, outside the ellipse
    ],
)
def test_at_home_inside_the_ellipse(x, y, inside):
    s = foraging_state(scene((x, y, 0.0)), 0)
    assert s.at_home is inside
    assert s.home_distance == pytest.approx(math.hypot(x - 0.3, y - 0.04))


@pytest.mark.parametrize(
    ("identified", "expected"),
    [
        (None, PerceivedFood.UNKNOWN),
        (FoodType.LIFTABLE, PerceivedFood.LIFTABLE),
        (FoodType.PUSHABLE, PerceivedFood.PUSHABLE),
        (FoodType.POISONOUS, PerceivedFood.POISONOUS),
    ],
)
def test_food_type_unknown_until_identified(identified, expected):
    world = scene((0.3, 0.3, 0.0), [food(0.4, 0.4, FoodType.POISONOUS)])
    assert foraging_state(world, 0, identified).food_type is expected
    assert perceived_food(identified) is expected


def test_object_in_gripper_from_the_barrier_and_from_holding():
    world = scene((0.3, 0.3, 0.0), [food(0.3 + G, 0.3)])
    s = foraging_state(world, 0)
    assert s.object_in_gripper  # barrier broken, fingers open
    assert s.food_distance == pytest.approx(G)
    for _ in range(round(constants.FINGER_TRAVEL_TIME / constants.DT)):  # a whole move
        world.step([Action(fingers=1.0)])
    for _ in range(round(constants.ARM_TRAVEL_TIME / constants.DT)):  # a whole move
        world.step([Action(arm=1.0)])
    s = foraging_state(world, 0)
    assert s.object_in_gripper
    assert s.gripper_up
    # The food in its own gripper is not "food on the floor".
    assert s.food_distance == pytest.approx(DIAG)


def test_barrier_without_holding_and_arm_up_without_food():
    world = scene((0.3, 0.3, 0.0), [food(0.3 + G, 0.3, FoodType.POISONOUS)])
    for _ in range(round(constants.ARM_TRAVEL_TIME / constants.DT)):  # a whole move
        world.step([Action(arm=1.0)])
    s = foraging_state(world, 0)
    assert s.gripper_up
    assert not s.object_in_gripper  # the barrier needs the arm down


def test_euclidean_vector_has_8_normalised_dims():
    world = scene((0.3, 0.3, 0.0), [food(0.4, 0.5)])
    s = foraging_state(world, 0, FoodType.PUSHABLE)
    vec = s.vector(StateVariant.EUCLIDEAN)
    assert vec.shape == (8,)
    assert vec.dtype == np.float64
    expected = [0.0, math.hypot(0.1, 0.2) / DIAG, 0.26 / DIAG, 0.0, 0.0, 1.0, 0.0, 0.0]
    assert vec == pytest.approx(expected)
    assert np.array_equal(s.vector(), vec)  # Euclidean is the default


def test_euclidean_vector_with_food_held_and_arm_up():
    world = scene((0.3, 0.3, 0.0), [food(0.3 + G, 0.3)])
    for _ in range(round(constants.FINGER_TRAVEL_TIME / constants.DT)):  # a whole move
        world.step([Action(fingers=1.0)])
    for _ in range(round(constants.ARM_TRAVEL_TIME / constants.DT)):  # a whole move
        world.step([Action(arm=1.0)])
    vec = foraging_state(world, 0, FoodType.LIFTABLE).vector()
    assert vec.tolist() == pytest.approx([1.0, 1.0, 0.26 / DIAG, 0.0, 1.0, 0.0, 0.0, 1.0])


@pytest.mark.parametrize(
    ("distance", "level"),
    [
        (0.045, FoodDistance.NEXT),
        (0.0499, FoodDistance.NEXT),
        (0.0501, FoodDistance.CLOSE),
        (0.119, FoodDistance.CLOSE),
        (0.121, FoodDistance.FAR),
        (0.25, FoodDistance.FAR),
    ],
)
def test_discretised_food_level(distance, level):
    world = scene((0.3, 0.3, math.pi / 2), [food(0.3 + distance, 0.3)])
    s = foraging_state(world, 0)
    assert s.food_distance == pytest.approx(distance)
    assert s.food_level is level
    vec = s.vector(StateVariant.DISCRETISED)
    assert vec.shape == (8,)
    assert vec[1] == {FoodDistance.FAR: 0.0, FoodDistance.CLOSE: 0.5, FoodDistance.NEXT: 1.0}[level]
    assert vec[2] == 0.0


def test_discretised_at_home():
    world = scene((0.3, 0.05, math.pi / 2), [food(0.3, 0.5)])
    s = foraging_state(world, 0)
    assert s.at_home
    vec = s.vector(StateVariant.DISCRETISED)
    assert vec.tolist() == [0.0, 0.0, 1.0, 1.0, 0.0, 0.0, 0.0, 0.0]
    # The Euclidean form keeps the true distance instead.
    assert s.vector()[2] == pytest.approx(0.01 / DIAG)


def test_reads_the_stale_camera_view_when_the_world_runs_the_camera():
    world = scene((0.1234, 0.3, 0.0), [food(0.5, 0.3)], camera=True, seed=1)
    stale_seen = 0
    for _ in range(9):
        world.step([Action(0.04, 0.04)])
        view = world.camera[0]
        s = foraging_state(world, 0)
        cx, cy, _ = view.pose
        _, fx, fy = view.objects[0]
        assert s.food_distance == pytest.approx(math.hypot(fx - cx, fy - cy), abs=1e-12)
        assert s.home_distance == pytest.approx(math.hypot(cx - 0.3, cy - 0.04), abs=1e-12)
        true = foraging_state(world, 0, use_camera=False)
        robot = world.robots[0]
        assert true.food_distance == pytest.approx(0.5 - robot.x, abs=1e-12)
        if view.step < world.t:
            stale_seen += 1
            # 4 mm per step: the stale view is behind the robot.
            assert s.food_distance > true.food_distance + 0.003
    assert stale_seen >= 5


def test_without_a_camera_true_positions_are_used():
    world = scene((0.1234, 0.3, 0.0), [food(0.5, 0.3)], camera=False)
    world.step([Action(0.04, 0.04)])
    s = foraging_state(world, 0)
    assert s.food_distance == pytest.approx(0.5 - 0.1274, abs=1e-12)


def test_collected_food_is_gone():
    arena = Arena("test", (Room(0.0, 0.0, W, H, HOME),))
    robot = RobotSpec(0.3, 0.04 + 0.09, -math.pi / 2)
    config = WorldConfig(
        arena, (robot,), (food(0.3, 0.13 - G), food(0.5, 0.5)), motor_noise=0.0, ir=False
    )
    world = World(config, seed=0)
    for _ in range(round(constants.FINGER_TRAVEL_TIME / constants.DT)):  # a whole move
        world.step([Action(fingers=1.0)])
    for _ in range(6):
        world.step([Action(0.05, 0.05)])
    for _ in range(round(constants.FINGER_TRAVEL_TIME / constants.DT)):  # a whole move
        world.step([Action(fingers=-1.0)])
    assert world.objects[0].collected
    s = foraging_state(world, 0)
    assert s.food_distance == pytest.approx(
        math.hypot(0.5 - world.robots[0].x, 0.5 - world.robots[0].y)
    )
