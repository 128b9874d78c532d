"""Differential-drive kinematics of the world: straight lines, spins and exact arcs."""

from __future__ import annotations

import math

import pytest

from vicarious.world import (
    IDLE,
    Action,
    constants,
    wrap_angle,
)
from worlds import room_world

DT = constants.DT


def one_robot(x: float, y: float, theta: float = 0.0, *, noise: float = 0.0, seed: int = 0):
    return room_world(((x, y, theta),), width=1.0, motor_noise=noise, seed=seed)


@pytest.mark.parametrize("theta", [0.0, math.radians(30.0), math.pi / 2, -2.5])
def test_straight_drive_covers_v_dt_per_step_along_the_heading(theta: float) -> None:
    world = one_robot(0.5, 0.5, theta)
    v = 0.04
    for k in range(1, 6):
        before = world.robots[0].pose
        world.step([Action(v, v)])
        x, y, th = world.robots[0].pose
        assert th == before[2]
        assert x - before[0] == pytest.approx(v * DT * math.cos(theta), abs=1e-12)
        assert y - before[1] == pytest.approx(v * DT * math.sin(theta), abs=1e-12)
        assert math.hypot(x - 0.5, y - 0.5) == pytest.approx(k * v * DT, abs=1e-12)


def test_spinning_in_place_keeps_position_and_turns_by_omega_dt() -> None:
    world = one_robot(0.5, 0.5, 0.3)
    v = 0.05
    omega = 2 * v / constants.AXLE_LENGTH
    for k in range(1, 8):
        world.step([Action(-v, v)])
        x, y, th = world.robots[0].pose
        assert (x, y) == (0.5, 0.5)
        assert th == pytest.approx(wrap_angle(0.3 + k * omega * DT), abs=1e-12)
        assert -math.pi <= th < math.pi


def test_reverse_spin_turns_clockwise() -> None:
    world = one_robot(0.5, 0.5, 0.0)
    world.step([Action(0.02, -0.02)])
    assert world.robots[0].theta < 0.0
    assert world.robots[0].pose[:2] == (0.5, 0.5)


def test_arc_matches_closed_form_circle() -> None:
    """Constant unequal wheel speeds trace a circle about the instantaneous centre."""
    x0, y0, th0 = 0.5, 0.4, 0.2
    left, right = 0.02, 0.04
    v = 0.5 * (left + right)
    omega = (right - left) / constants.AXLE_LENGTH
    radius = v / omega
    # Centre of curvature: to the left of the heading for a left turn.
    cx, cy = x0 - radius * math.sin(th0), y0 + radius * math.cos(th0)
    world = one_robot(x0, y0, th0)
    for k in range(1, 31):
        world.step([Action(left, right)])
        x, y, th = world.robots[0].pose
        t = k * DT
        expected_th = th0 + omega * t
        assert th == pytest.approx(wrap_angle(expected_th), abs=1e-9)
        assert x == pytest.approx(cx + radius * math.sin(expected_th), abs=1e-9)
        assert y == pytest.approx(cy - radius * math.cos(expected_th), abs=1e-9)
        assert math.hypot(x - cx, y - cy) == pytest.approx(radius, abs=1e-9)


def test_idle_robot_does_not_move_even_with_motor_noise() -> None:
    world = one_robot(0.3, 0.6, 1.0, noise=0.05)
    for _ in range(5):
        world.step([IDLE])
    assert world.robots[0].pose == (0.3, 0.6, 1.0)


def test_noisy_wheels_never_exceed_the_speed_limit() -> None:
    vmax = constants.MAX_WHEEL_SPEED
    world = one_robot(0.1, 0.5, 0.0, noise=0.5, seed=3)
    steps = []
    for _ in range(30):
        before = world.robots[0].pose
        world.step([Action(vmax, vmax)])
        x, y, _ = world.robots[0].pose
        steps.append(math.hypot(x - before[0], y - before[1]))
    assert max(steps) <= vmax * DT + 1e-12
    # With σ = 0.5 some draws are slower than the command: the noise is really applied.
    assert min(steps) < vmax * DT - 1e-4


def test_motor_noise_perturbs_a_straight_drive() -> None:
    quiet = one_robot(0.2, 0.5, 0.0)
    noisy = one_robot(0.2, 0.5, 0.0, noise=0.05, seed=1)
    for _ in range(10):
        quiet.step([Action(0.04, 0.04)])
        noisy.step([Action(0.04, 0.04)])
    assert quiet.robots[0].pose != noisy.robots[0].pose
    # 5 % noise keeps the robot close to the noise-free path.
    assert abs(noisy.robots[0].x - quiet.robots[0].x) < 0.01


def test_time_counts_steps() -> None:
    world = one_robot(0.5, 0.5)
    assert world.t == 0
    assert world.time == 0.0
    for _ in range(7):
        world.step([IDLE])
    assert world.t == 7
    assert world.time == pytest.approx(0.7)
