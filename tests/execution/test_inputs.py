"""The modules' inputs: the wall sensor's groups and focusing a sensor on a step's objects."""

from __future__ import annotations

import math

import numpy as np
import pytest

from vicarious.errors import ConfigError
from vicarious.execution import WALL_GROUPS, ColourSensor, WallSensor, input_names, module_input
from vicarious.execution.inputs import INPUTS_PER_COLOUR, SIDE_PARTS, inputs_per_group
from vicarious.world import (
    Arena,
    Colour,
    ObjectSpec,
    RobotSpec,
    Room,
    World,
    WorldConfig,
    ch_wall_scene,
)


def test_a_focused_wall_sensor_reads_its_groups_of_the_full_input() -> None:
    world = World(ch_wall_scene(np.random.default_rng(3)), seed=3)
    full = WallSensor()(world, 0)
    end = WallSensor().focused(frozenset({"At-Wall-End", "Clear-Yellow", "Near-Yellow"}))
    assert end.groups == (WALL_GROUPS.index("yellow"), WALL_GROUPS.index("wall-end"))
    x = end(world, 0)
    assert x.shape == (end.n_inputs,) == (2 * INPUTS_PER_COLOUR + 2,)
    seven = INPUTS_PER_COLOUR
    assert np.array_equal(x[:seven], full[seven : 2 * seven])
    assert np.array_equal(x[seven : 2 * seven], full[3 * seven : 4 * seven])
    assert np.array_equal(x[-2:], full[-2:])  # the gripper is always read
    assert end.names()[:2] == ("yellow-left", "yellow-front")
    backwards = WallSensor((3, 2, 1, 0))(world, 0)  # groups are read in the order given
    assert np.array_equal(backwards[:seven], full[3 * seven : 4 * seven])
    assert np.array_equal(backwards[-2:], full[-2:])


@pytest.mark.parametrize(
    ("names", "groups"),
    [
        ({"Holding-White"}, ("white",)),
        ({"At-Wall"}, ("yellow", "wall")),
        ({"Near-Wall", "Hand-Empty"}, ("wall",)),
        ({"Hand-Empty"}, WALL_GROUPS),  # names no object: the whole input
    ],
)
def test_focus_follows_the_objects_the_conditions_name(
    names: set[str], groups: tuple[str, ...]
) -> None:
    focused = WallSensor().focused(frozenset(names))
    assert tuple(WALL_GROUPS[g] for g in focused.groups) == groups


def test_a_colour_sensor_keeps_the_named_colours_in_its_order() -> None:
    sensor = ColourSensor((Colour.GREEN, Colour.RED, Colour.BLUE))
    both = sensor.focused(frozenset({"Near-GreenBlue-Collection", "Hand-Empty"}))
    assert both.colours == (Colour.GREEN, Colour.BLUE)
    assert sensor.focused(frozenset({"Holding-Red"})).colours == (Colour.RED,)
    assert sensor.focused(frozenset({"Near-Yellow"})) is sensor  # not one of its colours


@pytest.mark.parametrize("groups", [(), (0, 0), (4,), (-1,)])
def test_bad_groups_are_a_clear_error(groups: tuple[int, ...]) -> None:
    with pytest.raises(ConfigError, match="groups must be distinct"):
        WallSensor(groups)


#: Where each part of the first group lies in an input.
_PART_INDEX = {n.removeprefix("white-"): k for k, n in enumerate(input_names((Colour.WHITE,)))}


def _one_block_at(bearing_deg: float) -> World:
    """A robot at the room's centre facing +x, a white block 20 cm away at ``bearing_deg``."""
    arena = Arena("test", (Room(0.0, 0.0, 1.0, 1.0),))
    b = math.radians(bearing_deg)
    block = ObjectSpec(Colour.WHITE, 0.5 + 0.2 * math.cos(b), 0.5 + 0.2 * math.sin(b))
    return World(WorldConfig(arena, (RobotSpec(0.5, 0.5, 0.0),), (block,), motor_noise=0.0), 0)


@pytest.mark.parametrize(
    ("bearing", "left", "right"),
    [(20.0, 1.0, 0.0), (-20.0, 0.0, 1.0), (5.0, 0.0, 0.0), (-5.0, 0.0, 0.0), (45.0, 0.0, 0.0)],
)
def test_the_front_sides_tell_which_way_an_object_in_front_lies(
    bearing: float, left: float, right: float
) -> None:
    world = _one_block_at(bearing)
    plain = module_input(world, 0, (Colour.WHITE,))
    x = module_input(world, 0, (Colour.WHITE,), sides=True)
    assert x.shape == (inputs_per_group(True) + 2,) == (INPUTS_PER_COLOUR + len(SIDE_PARTS) + 2,)
    assert np.array_equal(x[:INPUTS_PER_COLOUR], plain[:INPUTS_PER_COLOUR])
    assert (x[INPUTS_PER_COLOUR], x[INPUTS_PER_COLOUR + 1]) == (left, right)
    # Without the sides, 20° left and 20° right are the same input.
    if abs(bearing) == 20.0:
        mirrored = module_input(_one_block_at(-bearing), 0, (Colour.WHITE,))
        assert np.array_equal(plain, mirrored)


def test_sensors_with_the_front_sides_keep_them_when_focused() -> None:
    world = World(ch_wall_scene(np.random.default_rng(3)), seed=3)
    wall = WallSensor(sides=True)
    assert wall.n_inputs == len(WALL_GROUPS) * inputs_per_group(True) + 2 == wall(world, 0).size
    end = wall.focused(frozenset({"At-Wall-End"}))
    assert end.sides and end(world, 0).size == end.n_inputs == inputs_per_group(True) + 2
    assert "wall-end-front-left" in end.names()
    assert np.array_equal(end(world, 0)[:-2], wall(world, 0)[27:36])
    colours = ColourSensor((Colour.GREEN, Colour.RED), sides=True).focused(frozenset({"Near-Red"}))
    assert colours == ColourSensor((Colour.RED,), sides=True)
    assert input_names((Colour.RED,), sides=True)[-4:-2] == ("red-front-left", "red-front-right")


def test_the_wall_sensor_can_read_the_nearest_loose_block_alone() -> None:
    arena = Arena("test", (Room(0.0, 0.0, 1.0, 1.0),))
    near_left = ObjectSpec(Colour.WHITE, 0.5 + 0.1, 0.5 + 0.1)  # 45° left, 14 cm
    far_right = ObjectSpec(Colour.WHITE, 0.5 + 0.3, 0.5 - 0.3)  # 45° right, 42 cm
    robots = (RobotSpec(0.5, 0.5, 0.0),)
    world = World(WorldConfig(arena, robots, (near_left, far_right), motor_noise=0.0), 0)
    left, right = _PART_INDEX["left"], _PART_INDEX["right"]
    every = WallSensor()(world, 0)
    assert (every[left], every[right]) == (1.0, 1.0)
    nearest = WallSensor(nearest=True)
    x = nearest(world, 0)
    assert (x[left], x[right]) == (1.0, 0.0)
    focused = nearest.focused(frozenset({"Nextto-White"}))
    assert focused.nearest and focused(world, 0)[right] == 0.0


def _blue_ahead(distance: float) -> World:
    """A robot at the room's centre facing +x, a blue block ``distance`` ahead of its centre."""
    arena = Arena("test", (Room(0.0, 0.0, 1.0, 1.0),))
    block = ObjectSpec(Colour.BLUE, 0.5 + distance, 0.5)
    return World(WorldConfig(arena, (RobotSpec(0.5, 0.5, 0.0),), (block,), motor_noise=0.0), 0)


@pytest.mark.parametrize(("distance", "within"), [(0.08, 1.0), (0.14, 0.0)])
def test_the_reach_tells_an_object_beside_the_claw_from_one_farther_ahead(
    distance: float, within: float
) -> None:
    world = _blue_ahead(distance)
    plain = module_input(world, 0, (Colour.BLUE,), sides=True)
    x = module_input(world, 0, (Colour.BLUE,), sides=True, reach=True)
    stride = inputs_per_group(True, True)
    assert x.shape == (stride + 2,) == (INPUTS_PER_COLOUR + len(SIDE_PARTS) + 1 + 2,)
    assert np.array_equal(x[: stride - 1], plain[: stride - 1])
    assert x[stride - 1] == within
    # Near and dead ahead hold at both distances: without the reach they are one input.
    assert np.array_equal(plain, module_input(_blue_ahead(0.08), 0, (Colour.BLUE,), sides=True))
    sensor = ColourSensor((Colour.GREEN, Colour.BLUE), reach=True)
    assert sensor.focused(frozenset({"Near-Blue"})) == ColourSensor((Colour.BLUE,), reach=True)
    assert sensor.n_inputs == sensor(world, 0).size == 2 * inputs_per_group(False, True) + 2
    assert input_names((Colour.BLUE,), reach=True)[-3] == "blue-reach"


def test_graded_directions_read_how_near_the_nearest_object_is() -> None:
    # A green block ahead at 30 cm and one at 45 cm to the left, in a 1 m room: the
    # front reads 1 - 0.3/R, the left 1 - 0.45/R; near, claw and held stay 0 or 1.
    room = Room(0.0, 0.0, 1.0, 1.0)
    objects = (ObjectSpec(Colour.GREEN, 0.8, 0.5), ObjectSpec(Colour.GREEN, 0.5, 0.95))
    world = World(
        WorldConfig(Arena("test", (room,)), (RobotSpec(0.5, 0.5, 0.0),), objects, motor_noise=0.0),
        seed=0,
    )
    binary = module_input(world, 0, (Colour.GREEN,))
    graded = module_input(world, 0, (Colour.GREEN,), graded=True)
    diagonal = math.hypot(1.0, 1.0)
    assert binary[:4].tolist() == [1.0, 1.0, 0.0, 1.0]  # left, front, right, ahead
    assert graded[1] == pytest.approx(1.0 - 0.3 / diagonal)
    assert graded[3] == graded[1]  # dead ahead: the same block
    assert 0.0 < graded[0] < graded[1]  # the farther block, to the left
    assert np.array_equal(graded[4:], binary[4:])
    sensor = ColourSensor((Colour.GREEN, Colour.RED), graded=True)
    assert sensor.focused(frozenset({"Near-Green"})).graded
    assert WallSensor(graded=True).focused(frozenset({"At-Wall-End"})).graded
