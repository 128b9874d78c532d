"""The 8 IR proximity sensors: lookup-table response, range, noise bounds, rear sensors."""

from __future__ import annotations

import math

import numpy as np
import pytest

from vicarious.world import (
    IDLE,
    Action,
    Arena,
    Colour,
    ObjectSpec,
    RobotSpec,
    Room,
    World,
    WorldConfig,
    constants,
)
from worlds import room_world

R = constants.ROBOT_RADIUS
SIDE = 0.5
LEFT, FRONT_L, FRONT_R, RIGHT, REAR_L, REAR_R = 0, 2, 3, 5, 6, 7


def table(distance: float) -> float:
    if distance >= constants.IR_TABLE_DISTANCE[-1]:
        return 0.0
    return float(np.interp(distance, constants.IR_TABLE_DISTANCE, constants.IR_TABLE_VALUE))


def ir_world(x, y, theta=0.0, objects=(), *, noise=0.0, seed=0) -> World:
    return room_world(((x, y, theta),), objects, width=SIDE, ir=True, ir_noise=noise, seed=seed)


def test_the_table_endpoints_are_those_of_the_spec():
    assert constants.IR_TABLE_VALUE[0] == 1023.0
    assert constants.IR_TABLE_DISTANCE[-1] == pytest.approx(0.05)
    assert constants.IR_TABLE_VALUE[-1] == 0.0
    assert len(constants.IR_DIRECTIONS_DEG) == 8


@pytest.mark.parametrize("gap", [0.001, 0.005, 0.02, 0.033, 0.045])
def test_wall_in_front_reads_the_table_value(gap: float):
    """Front sensors sit at ±10° on the body and point at ±10°."""
    a = math.radians(10.0)
    # Put the robot so that the ±10° rays meet the wall after exactly ``gap`` metres.
    x = SIDE - (R + gap) * math.cos(a)
    world = ir_world(x, 0.25)
    ir = world.robots[0].ir
    assert ir[FRONT_L] == pytest.approx(table(gap), abs=1e-9)
    assert ir[FRONT_R] == pytest.approx(table(gap), abs=1e-9)
    # The 45° sensors see the same wall farther away, along a slanted ray.
    b = math.radians(45.0)
    slant = (SIDE - x - R * math.cos(b)) / math.cos(b)
    assert ir[1] == pytest.approx(table(slant), abs=1e-9)
    assert ir[4] == pytest.approx(table(slant), abs=1e-9)
    # Nothing beside or behind the robot.
    assert ir[LEFT] == ir[RIGHT] == ir[REAR_L] == ir[REAR_R] == 0.0


def test_two_centimetres_reads_400():
    x = SIDE - (R + 0.02) * math.cos(math.radians(10.0))
    assert ir_world(x, 0.25).robots[0].ir[FRONT_L] == pytest.approx(400.0)


def test_nothing_in_range_reads_zero():
    world = ir_world(0.25, 0.25, 0.7)
    assert world.robots[0].ir == (0.0,) * 8
    world.step([Action(-0.02, 0.02)])
    assert world.robots[0].ir == (0.0,) * 8


def test_rear_sensors_see_a_wall_behind():
    # The rear sensors sit at ±160° and point straight back.
    gap = 0.01
    x = R * math.cos(math.radians(20.0)) + gap
    world = ir_world(x, 0.25, 0.0)
    ir = world.robots[0].ir
    assert ir[REAR_L] == pytest.approx(table(gap), abs=1e-9)
    assert ir[REAR_R] == pytest.approx(table(gap), abs=1e-9)
    assert ir[FRONT_L] == ir[FRONT_R] == 0.0


def test_side_sensors_see_a_wall_beside():
    gap = 0.03
    world = ir_world(0.25, R + gap, 0.0)  # wall on the right (below)
    ir = world.robots[0].ir
    assert ir[RIGHT] == pytest.approx(table(gap), abs=1e-9)
    assert ir[LEFT] == 0.0


def test_an_object_in_front_is_seen_and_stops_being_seen_when_held():
    obj = ObjectSpec(Colour.RED, 0.25 + constants.GRASP_DISTANCE, 0.25)
    world = ir_world(0.25, 0.25, 0.0, [obj])
    before = world.robots[0].ir
    assert before[FRONT_L] > 0.0
    assert before[FRONT_R] > 0.0
    assert before[REAR_L] == before[REAR_R] == 0.0
    for _ in range(round(constants.FINGER_TRAVEL_TIME / constants.DT)):
        world.step([Action(fingers=1.0)])
    assert world.robots[0].held == 0
    assert world.robots[0].ir == (0.0,) * 8


def test_another_robot_is_seen():
    arena = Arena("test", (Room(0.0, 0.0, SIDE, SIDE),))
    robots = (RobotSpec(0.2, 0.25, 0.0), RobotSpec(0.2 + 2 * R + 0.01, 0.25, 0.0))
    world = World(WorldConfig(arena, robots, motor_noise=0.0, ir_noise=0.0), 0)
    assert world.robots[0].ir[FRONT_L] > 0.0
    assert world.robots[1].ir[REAR_L] > 0.0


def test_noisy_readings_stay_in_range_and_are_noisy():
    x = SIDE - R  # touching the wall: the readings sit next to the 1023 ceiling
    noisy = ir_world(x, 0.25, noise=0.05, seed=4)
    clean = ir_world(x, 0.25)
    seen = []
    for _ in range(40):
        noisy.step([IDLE])
        seen.append(noisy.robots[0].ir)
    arr = np.array(seen)
    assert arr.min() >= 0.0
    assert arr.max() <= 1023.0
    assert arr.max() == 1023.0  # some draws hit the ceiling and are clipped
    assert not np.all(arr[:, FRONT_L] == clean.robots[0].ir[FRONT_L])
    # Zero readings stay exactly zero: noise is relative.
    assert np.all(arr[:, REAR_L] == 0.0)


def test_ir_off_leaves_readings_at_zero():
    arena = Arena("test", (Room(0.0, 0.0, SIDE, SIDE),))
    world = World(WorldConfig(arena, (RobotSpec(SIDE - R, 0.25),), ir=False), 0)
    world.step([IDLE])
    assert world.robots[0].ir == (0.0,) * 8
