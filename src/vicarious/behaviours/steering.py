"""Low-level steering shared by the behaviours: turn toward a point and drive."""

from __future__ import annotations

import math

from vicarious.world import Action
from vicarious.world import constants as WC
from vicarious.world.physics import wrap_angle

__all__ = ["TURN_GAIN", "bearing_to", "steer_to", "turn_in_place"]

#: Proportional gain from heading error (rad) to turn rate (rad/s) (our choice).
TURN_GAIN = 3.0


def bearing_to(pose: tuple[float, float, float], x: float, y: float) -> float:
    """Angle of the point (x, y) relative to the heading of ``pose``, in [-π, π)."""
    px, py, th = pose
    return wrap_angle(math.atan2(y - py, x - px) - th)


def _wheels(v: float, w: float) -> tuple[float, float]:
    half = 0.5 * w * WC.AXLE_LENGTH
    vmax = WC.MAX_WHEEL_SPEED
    return min(max(v - half, -vmax), vmax), min(max(v + half, -vmax), vmax)


def steer_to(
    pose: tuple[float, float, float],
    x: float,
    y: float,
    speed: float,
    *,
    arm: float = 0.0,
    fingers: float = 0.0,
    away: bool = False,
) -> Action:
    """Wheel speeds that turn toward (or, with ``away``, from) (x, y) and drive at ``speed``.

    The forward speed falls with the cosine of the heading error, so the robot turns
    on the spot when the target is behind it.
    """
    err = bearing_to(pose, x, y)
    if away:
        err = wrap_angle(err + math.pi)
    w = min(max(TURN_GAIN * err, -WC.MAX_TURN_RATE), WC.MAX_TURN_RATE)
    v = speed * max(0.0, math.cos(err))
    left, right = _wheels(v, w)
    return Action(left, right, arm, fingers)


def turn_in_place(rate: float, *, arm: float = 0.0, fingers: float = 0.0) -> Action:
    """Spin at ``rate`` rad/s (positive: counter-clockwise)."""
    left, right = _wheels(0.0, rate)
    return Action(left, right, arm, fingers)
