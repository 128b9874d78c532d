"""The GMMH overhead camera: refresh period, per-robot phase, 1 mm grid, stale views."""

from __future__ import annotations

import math

import pytest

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

PERIOD = constants.CAMERA_PERIOD
Q = constants.CAMERA_QUANTUM


def camera_world(seed: int = 0, n_robots: int = 3, camera: bool = True) -> World:
    arena = Arena("test", (Room(0.0, 0.0, 1.0, 1.0),))
    robots = tuple(RobotSpec(0.1, 0.1234567 + 0.2 * i, 0.0) for i in range(n_robots))
    objects = (
        ObjectSpec(Colour.GREEN, 0.8123456, 0.9, Kind.FOOD, FoodType.LIFTABLE),
        ObjectSpec(Colour.GREEN, 0.3, 0.2 + 0.0004, Kind.FOOD, FoodType.PUSHABLE),
    )
    config = WorldConfig(arena, robots, objects, motor_noise=0.0, ir=False, camera=camera)
    return World(config, seed=seed)


def on_grid(v: float) -> bool:
    return abs(v / Q - round(v / Q)) < 1e-6


def run(world: World, steps: int):
    """Step every robot forward at 3.3 cm/s; return the true poses after each step."""
    poses = [[r.pose for r in world.robots]]
    for _ in range(steps):
        world.step([Action(0.033, 0.033)] * len(world.robots))
        poses.append([r.pose for r in world.robots])
    return poses


def test_views_refresh_every_period_with_each_robots_phase():
    world = camera_world(seed=0)
    assert all(0 <= p < PERIOD for p in world.camera_phase)
    poses = [[r.pose for r in world.robots]]
    for t in range(1, 13):
        world.step([Action(0.033, 0.033)] * 3)
        poses.append([r.pose for r in world.robots])
        for i, view in enumerate(world.camera):
            phase = world.camera_phase[i]
            due = [s for s in range(1, t + 1) if (s + phase) % PERIOD == 0]
            last = due[-1] if due else 0
            assert view.step == last, (i, t)
            x, y, th = poses[last][i]
            assert view.pose[0] == pytest.approx(round(x / Q) * Q, abs=1e-12)
            assert view.pose[1] == pytest.approx(round(y / Q) * Q, abs=1e-12)
            assert view.pose[2] == th
            assert t - view.step < PERIOD


def test_phases_differ_between_robots_for_some_seed_and_so_do_refresh_steps():
    for seed in range(50):
        world = camera_world(seed=seed)
        if len(set(world.camera_phase)) > 1:
            break
    else:
        pytest.fail("camera phases were equal for all robots with 50 seeds")
    refreshed = [set() for _ in world.robots]
    for _ in range(6):
        world.step([Action()] * 3)
        for i, view in enumerate(world.camera):
            refreshed[i].add(view.step)
    assert len({frozenset(s) for s in refreshed}) > 1


def test_positions_are_quantised_to_a_millimetre():
    world = camera_world(seed=2)
    run(world, 7)
    for view in world.camera:
        assert on_grid(view.pose[0])
        assert on_grid(view.pose[1])
        for _, ox, oy in view.objects:
            assert on_grid(ox)
            assert on_grid(oy)
    # The true positions are not on the grid, so quantising really happened.
    assert not on_grid(world.robots[0].y)
    assert not on_grid(world.objects[0].x)
    view = world.camera[0]
    assert view.objects[0] == (0, pytest.approx(0.812), pytest.approx(0.9))
    assert abs(view.objects[1][2] - world.objects[1].y) <= Q / 2 + 1e-12


def test_views_are_stale_between_refreshes():
    world = camera_world(seed=0)
    run(world, 1)
    stale_seen = False
    for _ in range(PERIOD * 2):
        old = list(world.camera)
        world.step([Action(0.05, 0.05)] * 3)
        for i, view in enumerate(world.camera):
            if view.step == old[i].step:
                stale_seen = True
                assert view == old[i]
                # The robot moved 5 mm while its view stayed put.
                assert abs(world.robots[i].x - view.pose[0]) > 0.004
    assert stale_seen


def test_object_views_track_a_pushed_food_only_on_refresh():
    arena = Arena("test", (Room(0.0, 0.0, 0.6, 0.3),))
    food = ObjectSpec(Colour.GREEN, 0.15, 0.15, Kind.FOOD, FoodType.PUSHABLE)
    config = WorldConfig(
        arena, (RobotSpec(0.1, 0.15, 0.0),), (food,), motor_noise=0.0, ir=False, camera=True
    )
    world = World(config, seed=0)
    for _ in range(12):
        world.step([Action(0.05, 0.05)])
        view = world.camera[0]
        if view.step == world.t:
            assert view.objects[0][1] == pytest.approx(round(world.objects[0].x / Q) * Q)
    assert world.objects[0].x > 0.15 + 0.01


def test_collected_food_leaves_the_view():
    arena = Arena("test", (Room(0.0, 0.0, 0.4, 0.4, Home(0.2, 0.04)),))
    g = constants.GRASP_DISTANCE
    robot = RobotSpec(0.2, 0.12, -math.pi / 2)
    objects = (
        ObjectSpec(Colour.GREEN, 0.2, 0.12 - g, Kind.FOOD, FoodType.LIFTABLE),
        ObjectSpec(Colour.GREEN, 0.3, 0.3, Kind.FOOD, FoodType.LIFTABLE),
    )
    config = WorldConfig(arena, (robot,), objects, motor_noise=0.0, ir=False, camera=True)
    world = World(config, seed=0)
    for _ in range(round(constants.FINGER_TRAVEL_TIME / constants.DT)):
        world.step([Action(fingers=1.0)])
    for _ in range(4):
        world.step([Action(0.05, 0.05)])
    for _ in range(round(constants.FINGER_TRAVEL_TIME / constants.DT)):
        world.step([Action(fingers=-1.0)])
    assert world.objects[0].collected
    for _ in range(PERIOD):
        world.step([Action()])
    assert [j for j, _, _ in world.camera[0].objects] == [1]


def test_no_camera_no_views():
    world = camera_world(camera=False)
    run(world, 4)
    assert world.camera == []


def test_heading_is_not_quantised():
    world = camera_world(seed=0, n_robots=1)
    for _ in range(PERIOD):
        world.step([Action(-0.0123, 0.0123)])
    view = world.camera[0]
    assert view.step > 0
    assert not on_grid(view.pose[2])
    assert math.isfinite(view.pose[2])
