"""CH §4.2 sector input: green and red left/front/right."""

from __future__ import annotations

import math

import numpy as np
import pytest

from vicarious.perception import SECTOR_NAMES, sector_input
from vicarious.world import (
    Action,
    Colour,
    ObjectSpec,
    World,
    constants,
)
from worlds import room_world

X0, Y0 = 0.5, 0.5
SIDE = 1.0


def scene(objects, theta: float = 0.0) -> World:
    return room_world(((X0, Y0, theta),), objects, width=SIDE)


def at(colour: Colour, distance: float, bearing_deg: float, x=X0, y=Y0, theta=0.0):
    a = theta + math.radians(bearing_deg)
    return ObjectSpec(colour, x + distance * math.cos(a), y + distance * math.sin(a))


def one_hot(name: str) -> list[float]:
    return [1.0 if n == name else 0.0 for n in SECTOR_NAMES]


def test_sector_names():
    assert SECTOR_NAMES == (
        "green-left",
        "green-front",
        "green-right",
        "red-left",
        "red-front",
        "red-right",
    )


@pytest.mark.parametrize("theta", [0.0, 2.5])
@pytest.mark.parametrize(
    ("colour", "bearing", "name"),
    [
        (Colour.GREEN, 60.0, "green-left"),
        (Colour.GREEN, 0.0, "green-front"),
        (Colour.GREEN, -60.0, "green-right"),
        (Colour.RED, 45.0, "red-left"),
        (Colour.RED, 20.0, "red-front"),
        (Colour.RED, -29.0, "red-front"),
        (Colour.RED, -85.0, "red-right"),
    ],
)
def test_an_object_at_a_known_bearing_lights_its_sector(colour, bearing, name, theta):
    world = scene([at(colour, 0.2, bearing, theta=theta)], theta=theta)
    vec = sector_input(world, 0)
    assert vec.shape == (6,)
    assert vec.dtype == np.float64
    assert vec.tolist() == one_hot(name)


@pytest.mark.parametrize("bearing", [100.0, 180.0, -135.0])
def test_objects_behind_are_not_seen(bearing):
    assert not sector_input(scene([at(Colour.GREEN, 0.2, bearing)]), 0).any()


def test_other_colours_are_ignored():
    objects = [at(Colour.BLUE, 0.2, 0.0), at(Colour.YELLOW, 0.2, 60.0)]
    assert not sector_input(scene(objects), 0).any()


def test_several_objects_and_no_range_limit():
    objects = [
        at(Colour.GREEN, 0.4, 50.0),
        at(Colour.GREEN, 0.45, -5.0),
        at(Colour.RED, 0.3, -50.0),
    ]
    vec = sector_input(scene(objects), 0)
    assert vec.tolist() == [1.0, 1.0, 0.0, 0.0, 0.0, 1.0]
    # max_range cuts off the farther ones.
    assert sector_input(scene(objects), 0, max_range=0.35).tolist() == one_hot("red-right")


def test_continuous_option():
    near = at(Colour.GREEN, 0.1, 0.0)
    far = at(Colour.GREEN, 0.3, 5.0)
    world = scene([far, near])
    diagonal = math.hypot(SIDE, SIDE)
    vec = sector_input(world, 0, continuous=True)
    # The nearest object of the colour in the sector counts.
    assert vec[1] == pytest.approx(1.0 - 0.1 / diagonal)
    assert vec[[0, 2, 3, 4, 5]].tolist() == [0.0] * 5
    vec = sector_input(world, 0, continuous=True, max_range=0.2)
    assert vec[1] == pytest.approx(1.0 - 0.1 / 0.2)


def test_pose_override_reads_from_another_place():
    # Green to the north of the robot: left of it as it faces east.
    world = scene([ObjectSpec(Colour.GREEN, X0, Y0 + 0.2)])
    assert sector_input(world, 0).tolist() == one_hot("green-left")
    # Facing north from the same spot, the object is in front.
    assert sector_input(world, 0, pose=(X0, Y0, math.pi / 2)).tolist() == one_hot("green-front")
    # From a point north of the object looking east, it is to the right.
    assert sector_input(world, 0, pose=(X0, Y0 + 0.4, 0.0)).tolist() == one_hot("green-right")
    # The robot itself has not moved.
    assert world.robots[0].pose == (X0, Y0, 0.0)


def test_a_held_object_is_not_in_any_sector():
    g = constants.GRASP_DISTANCE
    world = scene([ObjectSpec(Colour.RED, X0 + g, Y0)])
    assert sector_input(world, 0).tolist() == one_hot("red-front")
    for _ in range(round(constants.FINGER_TRAVEL_TIME / constants.DT)):  # a whole move
        world.step([Action(fingers=1.0)])
    assert world.robots[0].held == 0
    assert not sector_input(world, 0).any()
