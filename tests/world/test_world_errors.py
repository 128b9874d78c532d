"""Bad input raises a VicariousError whose message says what is wrong."""

from __future__ import annotations

import math

import numpy as np
import pytest

from vicarious.errors import ActionError, ConfigError, StateError, VicariousError
from vicarious.world import (
    IDLE,
    Action,
    Arena,
    Colour,
    Home,
    ObjectSpec,
    RobotSpec,
    Room,
    World,
    WorldConfig,
    constants,
)

ARENA = Arena("test", (Room(0.0, 0.0, 0.5, 0.5),))


def world(n_robots: int = 1) -> World:
    robots = tuple(RobotSpec(0.1 + 0.1 * i, 0.25) for i in range(n_robots))
    objects = (ObjectSpec(Colour.GREEN, 0.4, 0.4),)
    return World(WorldConfig(ARENA, robots, objects, motor_noise=0.0), seed=0)


def test_every_project_error_is_a_vicarious_error():
    for cls in (ActionError, ConfigError, StateError):
        assert issubclass(cls, VicariousError)


# -- configuration ----------------------------------------------------------
@pytest.mark.parametrize(
    ("spec", "words"),
    [
        (ObjectSpec(Colour.GREEN, 0.6, 0.2), ["object 0", "outside"]),
        (ObjectSpec(Colour.GREEN, 0.005, 0.2), ["object 0", "outside"]),
        (ObjectSpec(Colour.GREEN, 0.2, 0.2, room=3), ["room 3"]),
    ],
)
def test_object_outside_the_walls(spec, words):
    with pytest.raises(ConfigError) as info:
        World(WorldConfig(ARENA, (), (spec,)))
    for word in words:
        assert word in str(info.value)


def test_robot_outside_the_walls():
    with pytest.raises(ConfigError, match=r"robot 0 \(bob\).*outside"):
        World(WorldConfig(ARENA, (RobotSpec(0.49, 0.25, name="bob"),)))


def test_overlapping_objects():
    objects = (ObjectSpec(Colour.GREEN, 0.2, 0.2), ObjectSpec(Colour.RED, 0.21, 0.2))
    with pytest.raises(ConfigError, match=r"object 0 \(green block\) and object 1 .*overlap"):
        World(WorldConfig(ARENA, (), objects))


def test_robot_overlapping_an_object():
    with pytest.raises(ConfigError, match="overlap"):
        World(WorldConfig(ARENA, (RobotSpec(0.2, 0.2),), (ObjectSpec(Colour.RED, 0.23, 0.2),)))


def test_touching_bodies_do_not_overlap():
    gap = constants.ROBOT_RADIUS + constants.OBJECT_RADIUS
    World(WorldConfig(ARENA, (RobotSpec(0.2, 0.2),), (ObjectSpec(Colour.RED, 0.2 + gap, 0.2),)))


@pytest.mark.parametrize(
    ("room", "word"),
    [
        (Room(0.0, 0.0, -0.5, 0.5), "width"),
        (Room(0.0, 0.0, 0.5, 0.0), "height"),
        (Room(0.0, 0.0, math.nan, 0.5), "width"),
        (Room(math.inf, 0.0, 0.5, 0.5), "corner"),
    ],
)
def test_bad_room_size(room, word):
    with pytest.raises(ConfigError, match=word):
        Arena("bad", (room,))


def test_bad_arenas():
    with pytest.raises(ConfigError, match="at least one room"):
        Arena("empty", ())
    with pytest.raises(ConfigError, match="rooms 0 and 1 overlap"):
        Arena("x", (Room(0.0, 0.0, 0.5, 0.5), Room(0.4, 0.0, 0.5, 0.5)))
    with pytest.raises(ConfigError, match="home"):
        Arena("x", (Room(0.0, 0.0, 0.5, 0.5, Home(0.8, 0.1)),))
    with pytest.raises(ConfigError, match="semi-axes"):
        Arena("x", (Room(0.0, 0.0, 0.5, 0.5, Home(0.2, 0.1, -0.1, 0.1)),))


@pytest.mark.parametrize(
    ("kwargs", "word"),
    [
        ({"colour": "purple"}, "purple"),
        ({"colour": 42}, "42"),
        ({"colour": "green", "kind": "brick"}, "brick"),
        ({"colour": "green", "kind": "food", "food_type": "spicy"}, "spicy"),
        ({"colour": "green", "kind": "block", "food_type": "liftable"}, "block has no food type"),
    ],
)
def test_unknown_names(kwargs, word):
    with pytest.raises(ConfigError) as info:
        ObjectSpec(x=0.1, y=0.1, **kwargs)
    assert word in str(info.value)


def test_unknown_colour_message_lists_the_allowed_names():
    with pytest.raises(ConfigError, match="green, red, blue"):
        ObjectSpec("purple", 0.1, 0.1)


@pytest.mark.parametrize("field", ["motor_noise", "ir_noise"])
@pytest.mark.parametrize("value", [-0.1, math.nan])
def test_bad_noise(field, value):
    with pytest.raises(ConfigError, match=field):
        World(WorldConfig(ARENA, **{field: value}))


def test_non_finite_robot_pose():
    with pytest.raises(ConfigError, match="finite"):
        World(WorldConfig(ARENA, (RobotSpec(0.2, 0.2, math.nan),)))


def test_bad_object_radius():
    with pytest.raises(ConfigError, match="radius"):
        World(WorldConfig(ARENA, (), (ObjectSpec(Colour.RED, 0.2, 0.2, radius=0.0),)))


# -- actions ------------------------------------------------------------------
@pytest.mark.parametrize(
    ("action", "words"),
    [
        (Action(math.nan, 0.0), ["robot 0", "left", "nan"]),
        (Action(0.0, math.inf), ["robot 0", "right", "inf"]),
        (Action(0.0, 0.0, math.nan), ["arm", "nan"]),
        (Action(0.2, 0.0), ["left=0.2", "outside"]),
        (Action(0.0, -0.11), ["right=-0.11"]),
        (Action(0.0, 0.0, 1.5), ["arm=1.5"]),
        (Action(0.0, 0.0, 0.0, -2.0), ["fingers=-2"]),
        ((0.0, 0.0, 0.0), ["robot 0", "expected (left, right, arm, fingers)"]),
        ("abcd", ["robot 0"]),
    ],
)
def test_bad_action(action, words):
    w = world()
    with pytest.raises(ActionError) as info:
        w.step([action])
    for word in words:
        assert word in str(info.value)
    assert w.t == 0


def test_bad_action_for_the_second_robot_is_named():
    with pytest.raises(ActionError, match="robot 1"):
        world(2).step([IDLE, Action(0.0, 0.5)])


def test_full_speed_is_allowed():
    w = world()
    w.step([Action(constants.MAX_WHEEL_SPEED, -constants.MAX_WHEEL_SPEED, 1.0, -1.0)])
    assert w.t == 1


@pytest.mark.parametrize("count", [0, 2, 3])
def test_wrong_number_of_actions(count):
    with pytest.raises(ActionError, match=rf"expected 1 actions.*got {count}"):
        world().step([IDLE] * count)


def test_actions_as_a_numpy_array():
    w = world(2)
    w.step(np.array([[0.01, 0.01, 0.0, 0.0], [0.0, 0.0, 0.0, 0.0]]))
    assert w.robots[0].x == pytest.approx(0.101)
    with pytest.raises(ActionError):
        w.step(np.zeros((2, 3)))


# -- set_state ----------------------------------------------------------------
def state_error(mutate) -> str:
    w = world(2)
    w.step([Action(0.02, 0.03), Action(0.01, 0.0)])
    before = w.get_state()
    s = w.get_state()
    mutate(s)
    with pytest.raises(StateError) as info:
        w.set_state(s)
    # A rejected state leaves the world as it was.
    after = w.get_state()
    for key in ("robots", "objects", "ir"):
        assert np.array_equal(after[key], before[key])
    assert after["rng"] == before["rng"]
    assert after["t"] == before["t"]
    return str(info.value)


def test_set_state_wrong_shape():
    def cut(s):
        s["robots"] = s["robots"][:, :5]

    assert "'robots'" in state_error(cut)


def test_set_state_wrong_shape_camera():
    def cut(s):
        s["camera_objects"] = s["camera_objects"][:, :0]

    assert "camera_objects" in state_error(cut)


@pytest.mark.parametrize("field", ["ir", "rng", "t", "touching"])
def test_set_state_missing_field(field):
    assert field in state_error(lambda s: s.pop(field))


def test_set_state_position_outside_the_room():
    def move(s):
        s["robots"][1, 0] = 0.7

    message = state_error(move)
    assert "'robots' row 1" in message
    assert "outside" in message


def test_set_state_object_outside_the_room():
    def move(s):
        s["objects"][0, 1] = -0.3

    assert "'objects' row 0" in state_error(move)


@pytest.mark.parametrize(
    "rng",
    [
        "garbage",
        None,
        {"bit_generator": "MT19937", "state": {"key": [], "pos": 0}},
        {"bit_generator": "PCG64", "state": "garbage"},
        {"bit_generator": "PCG64", "state": {"state": "x", "inc": 1}},
        {"bit_generator": "PCG64"},
        {
            "bit_generator": "PCG64",
            "state": {"state": -1, "inc": 1},
            "has_uint32": 0,
            "uinteger": 0,
        },
    ],
)
def test_set_state_garbage_rng(rng):
    def put(s):
        s["rng"] = rng

    assert "rng" in state_error(put)


@pytest.mark.parametrize(
    ("mutate", "word"),
    [
        (lambda s: s.update(version=7), "version"),
        (lambda s: s.update(t=-1), "'t'"),
        (lambda s: s.update(t=1.5), "'t'"),
        (lambda s: s["robots"].__setitem__((0, 2), np.nan), "NaN"),
        (lambda s: s["robots"].__setitem__((0, 4), 7.0), "fingers"),
        (lambda s: s["robots"].__setitem__((0, 5), 9.0), "object index"),
        (lambda s: s["robots"].__setitem__((0, 5), 0.0), "disagree"),
        (lambda s: s["ir"].__setitem__((0, 0), 2000.0), "'ir'"),
        (lambda s: s["camera_phase"].__setitem__(0, 3), "camera_phase"),
        (lambda s: s["objects"].__setitem__((0, 2), 5.0), "holder"),
    ],
)
def test_set_state_bad_values(mutate, word):
    assert word in state_error(mutate)


def test_set_state_not_a_dict():
    w = world()
    with pytest.raises(StateError, match="dict"):
        w.set_state([1, 2, 3])  # type: ignore[arg-type]


def test_set_state_from_another_world():
    other = World(WorldConfig(ARENA, (RobotSpec(0.1, 0.1),), ()), seed=0)
    with pytest.raises(StateError, match="objects"):
        world().set_state(other.get_state())
