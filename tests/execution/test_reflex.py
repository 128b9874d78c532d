"""The back-off reflex: which side a contact is on, backing off, and its place in a step."""

from __future__ import annotations

import math

import pytest

from vicarious.execution import EventLog, ReactiveModule, execute_step
from vicarious.execution.reflex import BACK_STEPS, TURN_AWAY_STEPS, back_off, contact_side
from vicarious.perception import conditions
from vicarious.planning import Operator
from vicarious.world import Arena, Colour, ObjectSpec, RobotSpec, Room, World, WorldConfig
from vicarious.world import constants as WC

R = WC.ROBOT_RADIUS
OR = WC.OBJECT_RADIUS


def box(robot: RobotSpec, objects: tuple[ObjectSpec, ...] = ()) -> World:
    arena = Arena("test", (Room(0.0, 0.0, 0.5, 0.5),))
    return World(WorldConfig(arena, (robot,), objects, motor_noise=0.0, ir=False), 0)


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


def stuck_step(reflex: bool) -> tuple[World, EventLog]:
    """A forward-only module facing the arena wall, with an effect that never comes."""
    world = box(RobotSpec(0.5 - R - 0.001, 0.25, 0.0))
    op = Operator("Op0", frozenset(), frozenset({"Near-Green"}))
    module = ReactiveModule.create("Op0", (Colour.GREEN,), seed=0, primitives=(0,))
    log = EventLog()
    execute_step(
        op,
        module,
        world,
        0,
        t0=20.0,
        rho=0.5,
        perceive=conditions,
        log=log,
        deadline=1e9,
        reflex=reflex,
    )
    return world, log


def test_a_stalled_forward_primitive_triggers_the_reflex_only_when_asked() -> None:
    world, log = stuck_step(reflex=False)
    assert not log.of("reflex")
    assert world.robots[0].x == pytest.approx(0.5 - R)  # pressed into the wall all along
    world, log = stuck_step(reflex=True)
    reflexes = log.of("reflex")
    assert reflexes and reflexes[0].detail == {"operator": "Op0"}
    assert world.robots[0].x < 0.5 - R - 0.01  # it got away from the wall
