"""The modules' inputs: the wall sensor's groups and focusing a sensor on a step's objects."""

from __future__ import annotations

import numpy as np
import pytest

from vicarious.errors import ConfigError
from vicarious.execution import WALL_GROUPS, ColourSensor, WallSensor
from vicarious.execution.inputs import INPUTS_PER_COLOUR
from vicarious.world import Colour, World, ch_wall_scene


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
