"""Determinism and replay: same seed, same run; get_state/set_state bit for bit."""

from __future__ import annotations

import copy
import math

import numpy as np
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

ARRAY_FIELDS = (
    "robots",
    "ir",
    "objects",
    "touching",
    "camera_phase",
    "camera_pose",
    "camera_objects",
)


def scene(motor_noise: float = 0.05) -> WorldConfig:
    arena = Arena(
        "test",
        (Room(0.0, 0.0, 0.4, 0.4, Home(0.2, 0.04)), Room(0.45, 0.0, 0.4, 0.4, Home(0.65, 0.04))),
    )
    g = constants.GRASP_DISTANCE
    robots = (
        RobotSpec(0.2, 0.2, math.pi / 2, 0, "a"),
        RobotSpec(0.1, 0.1, 0.0, 0, "b"),
        RobotSpec(0.65, 0.2, -math.pi / 2, 1, "c"),
    )
    objects = (
        ObjectSpec(Colour.GREEN, 0.2, 0.2 + g, Kind.FOOD, FoodType.LIFTABLE, 0),
        ObjectSpec(Colour.RED, 0.3, 0.1, Kind.FOOD, FoodType.PUSHABLE, 0),
        ObjectSpec(Colour.BLUE, 0.65, 0.2 - g, Kind.FOOD, FoodType.LIFTABLE, 1),
        ObjectSpec(Colour.WHITE, 0.75, 0.3, Kind.BLOCK, None, 1),
    )
    return WorldConfig(arena, robots, objects, motor_noise=motor_noise, ir=True, camera=True)


def actions(n_steps: int, seed: int = 7) -> list[list[Action]]:
    """A fixed, varied script: driving, turning, grasping, raising, releasing."""
    rng = np.random.default_rng(seed)
    script = []
    for t in range(n_steps):
        step = []
        for _ in range(3):
            left, right = rng.uniform(-0.06, 0.1, size=2)
            # Each gripper command is held until its move completes (spec §1).
            fingers = 1.0 if 2 <= t < 7 else (-1.0 if 34 <= t < 39 else 0.0)
            arm = 1.0 if 7 <= t < 17 else (-1.0 if 22 <= t < 32 else 0.0)
            if t < 7:  # stand still while the fingers close on what is in the claw
                left = right = 0.0
            step.append(Action(float(left), float(right), arm, fingers))
        script.append(step)
    return script


def assert_same_state(a: dict, b: dict) -> None:
    assert a.keys() == b.keys()
    assert a["t"] == b["t"]
    assert a["version"] == b["version"]
    for key in ARRAY_FIELDS:
        x, y = np.asarray(a[key]), np.asarray(b[key])
        assert x.dtype == y.dtype, key
        assert x.shape == y.shape, key
        assert x.tobytes() == y.tobytes(), key  # bit for bit, NaNs included
    assert a["rng"] == b["rng"]


def run(world: World, script) -> list[dict]:
    out = []
    for step in script:
        world.step(step)
        out.append(world.get_state())
    return out


def test_same_seed_same_actions_gives_identical_states():
    script = actions(40)
    a = run(World(scene(), seed=11), script)
    b = run(World(scene(), seed=11), script)
    for sa, sb in zip(a, b, strict=True):
        assert_same_state(sa, sb)
    # The script exercised the gripper: someone held something at some point.
    assert any(np.any(s["robots"][:, 5] >= 0) for s in a)


def test_different_seeds_differ_with_motor_noise():
    script = actions(10)
    a = run(World(scene(), seed=1), script)[-1]
    b = run(World(scene(), seed=2), script)[-1]
    assert not np.array_equal(a["robots"][:, :3], b["robots"][:, :3])
    assert a["rng"] != b["rng"]


def test_without_noise_the_seed_only_changes_the_generator_and_phases():
    config = WorldConfig(
        scene().arena, scene().robots, scene().objects, motor_noise=0.0, ir_noise=0.0
    )
    script = actions(10)
    a = run(World(config, seed=1), script)[-1]
    b = run(World(config, seed=2), script)[-1]
    assert np.array_equal(a["robots"], b["robots"])
    assert np.array_equal(a["objects"], b["objects"])


def test_reset_with_the_seed_replays_the_run():
    script = actions(15)
    world = World(scene(), seed=5)
    first = run(world, script)
    world.reset(seed=5)
    second = run(world, script)
    for sa, sb in zip(first, second, strict=True):
        assert_same_state(sa, sb)


def test_set_state_into_a_fresh_world_replays_bit_for_bit():
    script = actions(40)
    k = 12
    world = World(scene(), seed=3)
    run(world, script[:k])
    saved = world.get_state()
    tail = run(world, script[k:])

    fresh = World(scene(), seed=999)  # a different seed: the state carries the generator
    fresh.set_state(saved)
    assert_same_state(fresh.get_state(), saved)
    replay = run(fresh, script[k:])
    for sa, sb in zip(tail, replay, strict=True):
        assert_same_state(sa, sb)


def test_set_state_restores_gripper_and_held_objects():
    script = actions(10)
    world = World(scene(), seed=3)
    run(world, script)
    assert world.robots[0].held == 0
    saved = world.get_state()
    fresh = World(scene(), seed=0)
    fresh.set_state(saved)
    assert fresh.robots[0].held == 0
    assert fresh.objects[0].held_by == 0
    assert fresh.robots[0].fingers is world.robots[0].fingers
    assert fresh.robots[0].arm is world.robots[0].arm
    assert fresh.camera == world.camera
    assert fresh.touching == world.touching


def test_get_state_is_a_deep_copy():
    script = actions(30)
    world = World(scene(), seed=3)
    run(world, script[:5])
    saved = world.get_state()
    frozen = copy.deepcopy(saved)
    run(world, script[5:])
    assert world.t == 30
    assert_same_state(saved, frozen)


def test_set_state_copies_what_it_is_given():
    script = actions(20)
    world = World(scene(), seed=3)
    run(world, script[:5])
    saved = world.get_state()
    a, b = World(scene(), seed=0), World(scene(), seed=0)
    a.set_state(saved)
    b.set_state(copy.deepcopy(saved))
    saved["robots"][:] = 0.1
    saved["rng"]["state"]["state"] = 12345
    for step in script[5:]:
        a.step(step)
        b.step(step)
    assert_same_state(a.get_state(), b.get_state())


def test_state_arrays_have_documented_shapes():
    world = World(scene(), seed=0)
    s = world.get_state()
    n, m = 3, 4
    assert s["robots"].shape == (n, 9)
    assert s["ir"].shape == (n, 8)
    assert s["objects"].shape == (m, 4)
    assert s["touching"].shape == (n, m)
    assert s["camera_pose"].shape == (n, 4)
    assert s["camera_objects"].shape == (n, m, 2)
    # Robot c only sees the objects of its own room.
    assert np.all(np.isnan(s["camera_objects"][2, :2]))
    assert not np.any(np.isnan(s["camera_objects"][2, 2:]))


@pytest.mark.parametrize("n_steps", [1, 3])
def test_rng_state_advances_with_steps(n_steps: int):
    world = World(scene(), seed=0)
    before = world.get_state()["rng"]
    run(world, actions(n_steps))
    assert world.get_state()["rng"] != before
