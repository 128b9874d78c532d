"""Sensors: the 8 infrared proximity sensors and the GMMH overhead camera (spec §1)."""

from __future__ import annotations

import math
from bisect import bisect_right
from collections.abc import Sequence

from vicarious.world import constants as C
from vicarious.world.arena import Room

__all__ = ["IR_MOUNTS", "camera_quantise", "ir_distances", "ir_response"]

_R = C.ROBOT_RADIUS
#: Per sensor: (mount angle, pointing angle) relative to the heading, radians.
IR_MOUNTS: tuple[tuple[float, float], ...] = tuple(
    (math.radians(m), math.radians(d))
    for m, d in zip(C.IR_MOUNTS_DEG, C.IR_DIRECTIONS_DEG, strict=True)
)
#: Per sensor: cos/sin of the mount and of the pointing angle, so a step rotates them by
#: the heading with one cos/sin pair instead of 32 trigonometric calls.
_MOUNT_TRIG = tuple((math.cos(m), math.sin(m), math.cos(d), math.sin(d)) for m, d in IR_MOUNTS)
_TABLE_D = C.IR_TABLE_DISTANCE
_TABLE_V = C.IR_TABLE_VALUE
_RANGE = C.IR_RANGE
_REACH = _R + _RANGE


def ir_response(distance: float) -> float:
    """Noise-free IR reading for an obstacle ``distance`` metres from the sensor.

    Linear interpolation in the lookup table (Webots/Enki style).
    """
    if distance >= _RANGE:
        return 0.0
    if distance <= 0.0:
        return _TABLE_V[0]
    k = bisect_right(_TABLE_D, distance)
    d0, d1 = _TABLE_D[k - 1], _TABLE_D[k]
    v0, v1 = _TABLE_V[k - 1], _TABLE_V[k]
    return v0 + (v1 - v0) * (distance - d0) / (d1 - d0)


def ir_distances(
    x: float, y: float, theta: float, room: Room, circles: Sequence[tuple[float, float, float]]
) -> list[float]:
    """Distance each IR ray travels before it meets a wall or a circle, capped at the range.

    Args:
        x, y, theta: The robot's pose.
        room: The robot's room; its walls face inwards.
        circles: (x, y, radius) of every obstacle the rays may hit; the caller passes
            only those within reach, which is what keeps this cheap.

    Returns:
        One distance per sensor, in metres; ``IR_RANGE`` where nothing is in range.
    """
    x0, y0, x1, y1 = room.x0, room.y0, room.x1, room.y1
    near_wall = x - x0 < _REACH or x1 - x < _REACH or y - y0 < _REACH or y1 - y < _REACH
    out = [_RANGE] * len(IR_MOUNTS)
    if not near_wall and not circles:
        return out
    ct = math.cos(theta)
    st = math.sin(theta)
    for k, (cm, sm, cd, sd) in enumerate(_MOUNT_TRIG):
        px = x + _R * (ct * cm - st * sm)
        py = y + _R * (st * cm + ct * sm)
        c = ct * cd - st * sd
        s = st * cd + ct * sd
        best = _RANGE
        if near_wall:
            if c > 1e-12:
                t = (x1 - px) / c
                if t < best:
                    best = t
            elif c < -1e-12:
                t = (x0 - px) / c
                if t < best:
                    best = t
            if s > 1e-12:
                t = (y1 - py) / s
                if t < best:
                    best = t
            elif s < -1e-12:
                t = (y0 - py) / s
                if t < best:
                    best = t
        for cx, cy, cr in circles:
            dx = cx - px
            dy = cy - py
            proj = dx * c + dy * s
            if proj < -cr:
                continue
            perp2 = dx * dx + dy * dy - proj * proj
            r2 = cr * cr
            if perp2 > r2:
                continue
            t = proj - math.sqrt(r2 - perp2)
            if t < best:
                best = t
        out[k] = max(best, 0.0)
    return out


def camera_quantise(value: float) -> float:
    """Round a position to the camera's 1 mm grid (spec §1)."""
    return round(value / C.CAMERA_QUANTUM) * C.CAMERA_QUANTUM
