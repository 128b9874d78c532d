"""The CH reactive behaviours, each on a tiny hand-made scene."""

from __future__ import annotations

import math

from vicarious.behaviours import (
    Approach,
    Avoid,
    Drop,
    FollowRobot,
    Orient,
    PickUp,
    PullAway,
    Push,
    ReactiveBehaviour,
    Search,
    detour,
)
from vicarious.world import (
    Arm,
    Colour,
    Fingers,
    FoodType,
    Kind,
    ObjectSpec,
    RobotSpec,
    World,
    WorldConfig,
    ch_arena,
    gmmh_arena,
)


def _world(*objects: ObjectSpec, robots: tuple[RobotSpec, ...] | None = None) -> World:
    robots = robots or (RobotSpec(0.3, 0.3, 0.0),)
    return World(WorldConfig(ch_arena(), robots, objects, motor_noise=0.05, ir=False), seed=1)


def _run(world: World, b: ReactiveBehaviour, limit: int = 3000) -> int:
    for t in range(limit):
        if b.finished(world):
            return t
        world.step([b.act(world)] + [(0.0, 0.0, 0.0, 0.0)] * (len(world.robots) - 1))
    raise AssertionError(f"{type(b).__name__} did not finish in {limit} steps")


def test_approach_ends_with_the_object_in_the_claw() -> None:
    world = _world(ObjectSpec(Colour.GREEN, 0.8, 0.7))
    _run(world, Approach(0, 0))
    assert world.robots[0].barrier == 0
    gx, gy = world.robots[0].grasp_point
    assert math.hypot(gx - 0.8, gy - 0.7) < 0.012


def test_approach_goes_round_an_obstacle_in_the_way() -> None:
    world = _world(ObjectSpec(Colour.GREEN, 0.9, 0.3), ObjectSpec(Colour.RED, 0.42, 0.3))
    assert detour(world, 0, 0.9, 0.3, ignore=(0,)) != (0.9, 0.3)
    _run(world, Approach(0, 0))
    assert world.robots[0].barrier == 0


def test_pick_up_carry_and_drop() -> None:
    world = _world(ObjectSpec(Colour.GREEN, 0.5, 0.3), ObjectSpec(Colour.BLUE, 0.5, 0.8))
    _run(world, Approach(0, 0))
    _run(world, PickUp(0))
    me = world.robots[0]
    assert me.fingers is Fingers.HOLDING and me.arm is Arm.UP
    _run(world, Approach(0, 1, standoff=0.031))
    _run(world, Drop(0))
    assert me.held == -1
    green, blue = world.objects
    gap = math.hypot(green.x - blue.x, green.y - blue.y) - green.radius - blue.radius
    assert 0.0 <= gap <= 0.02


def test_pull_away_and_orient_and_search() -> None:
    world = _world(ObjectSpec(Colour.GREEN, 0.36, 0.3))
    _run(world, PullAway(0, 0, clearance=0.15))
    me = world.robots[0]
    assert math.hypot(me.x - 0.36, me.y - 0.3) - 0.0125 >= 0.15
    _run(world, Orient(0, 0))
    _run(world, Search(0, Colour.GREEN))


def test_avoid_backs_off() -> None:
    world = _world(ObjectSpec(Colour.RED, 0.345, 0.3))
    _run(world, Avoid(0, 0, distance=0.08))
    assert math.hypot(world.robots[0].x - 0.345, world.robots[0].y - 0.3) > 0.1


def test_push_moves_pushable_food() -> None:
    cfg = WorldConfig(
        gmmh_arena(),
        (RobotSpec(0.2, 0.3, 0.0),),
        (ObjectSpec("green", 0.3, 0.3, kind=Kind.FOOD, food_type=FoodType.PUSHABLE),),
        motor_noise=0.0,
        ir=False,
    )
    world = World(cfg, seed=0)
    _run(world, Push(0, 0, (0.45, 0.3)), limit=2000)
    assert math.hypot(world.objects[0].x - 0.45, world.objects[0].y - 0.3) <= 0.02


def test_follow_robot_keeps_its_distance() -> None:
    world = _world(robots=(RobotSpec(0.3, 0.3, 0.0), RobotSpec(0.8, 0.8, 0.0)))
    _run(world, FollowRobot(0, 1, distance=0.15))
    a, b = world.robots
    assert abs(math.hypot(a.x - b.x, a.y - b.y) - 0.15) <= 0.02
