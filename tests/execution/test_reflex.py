"""The back-off reflex: which side a contact is on, and backing off (its place in a step:
test_step.py)."""

from __future__ import annotations

import math

import pytest

from vicarious.execution.reflex import BACK_STEPS, TURN_AWAY_STEPS, back_off, contact_side
from vicarious.world import Colour, ObjectSpec, RobotSpec, World
from vicarious.world import constants as WC
from worlds import room_world

R = WC.ROBOT_RADIUS
OR = WC.OBJECT_RADIUS


def box(robot: RobotSpec, objects: tuple[ObjectSpec, ...] = ()) -> World:
    return room_world((robot,), objects)


def touching_block_at(bearing: float) -> World:
    """A robot at the box's centre, heading east, with a block against it at ``bearing``."""
    d = R + OR
    block = ObjectSpec(Colour.WHITE, 0.25 + d * math.cos(bearing), 0.25 + d * math.sin(bearing))
    world = box(RobotSpec(0.25, 0.25, 0.0), (block,))
    world.step([[0.0, 0.0, 0.0, 0.0]])
    return world


def test_contact_side_is_the_sign_of_where_the_robot_touches() -> None:
    assert contact_side(touching_block_at(math.radians(40)), 0) > 0
    assert contact_side(touching_block_at(math.radians(-40)), 0) < 0
    assert contact_side(box(RobotSpec(0.25, 0.25, 0.0)), 0) == 0.0
    # Against the arena's north wall while heading east: the wall is on the left.
    assert contact_side(box(RobotSpec(0.25, 0.5 - R, 0.0)), 0) > 0


def test_back_off_reverses_then_turns_away_from_the_contact() -> None:
    world = box(RobotSpec(0.4, 0.5 - R, math.radians(60)))  # pressed into the north wall
    steps = back_off(world, 0)
    me = world.robots[0]
    assert steps == BACK_STEPS + TURN_AWAY_STEPS
    assert me.y < 0.5 - R - 0.015  # it backed away from the wall
    assert math.degrees(me.theta) == pytest.approx(60 - 90, abs=3)  # turned right, away


def test_back_off_stops_when_until_holds() -> None:
    world = box(RobotSpec(0.25, 0.25, 0.0))
    assert back_off(world, 0, until=lambda w: w.t >= 3) == 3
