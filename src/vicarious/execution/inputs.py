"""The reactive modules' input: where each colour is, what is in the claw, the gripper (CH §3.2)."""

from __future__ import annotations

import math

import numpy as np
import numpy.typing as npt

from vicarious.perception import NEAR_RADIUS, SECTORS
from vicarious.world import Arm, Colour, World
from vicarious.world.physics import wrap_angle

__all__ = ["INPUTS_PER_COLOUR", "input_names", "module_input"]

#: Per colour: object left / front / right (CH §4.2's sectors), dead ahead (±10°), near
#: (within 15 cm), in the claw (at the grasp point), held. The VL task's input extended
#: to every colour of the scene and to the gripper, so that one input serves every
#: operator's module [P]; "dead ahead" lets a module learn to line up for a grasp.
INPUTS_PER_COLOUR = 7
_CLAW = 0.015
_AHEAD = math.radians(10.0)


def input_names(colours: tuple[Colour, ...]) -> tuple[str, ...]:
    """Names of the input's components for ``colours``."""
    parts = ("left", "front", "right", "ahead", "near", "claw", "held")
    names = [f"{c.name.lower()}-{p}" for c in colours for p in parts]
    return (*names, "barrier", "arm-up")


def module_input(world: World, robot: int, colours: tuple[Colour, ...]) -> npt.NDArray[np.float64]:
    """The input of robot ``robot``'s modules, read with the map sensor (CH §4).

    Applied to the demonstrator's index it is the imitator's own sensor model placed at
    the demonstrator's pose, which is what vicarious priming feeds (CH §3.2).
    """
    me = world.robots[robot]
    gx, gy = me.grasp_point
    out = np.zeros(len(colours) * INPUTS_PER_COLOUR + 2)
    index = {c: k for k, c in enumerate(colours)}
    for j in world.objects_in_room(me.room):
        o = world.objects[j]
        k = index.get(o.colour)
        if k is None:
            continue
        base = k * INPUTS_PER_COLOUR
        if o.held_by == robot:
            out[base + 6] = 1.0
            continue
        if not o.active:
            continue
        bearing = wrap_angle(math.atan2(o.y - me.y, o.x - me.x) - me.theta)
        for s, (lo, hi) in enumerate(SECTORS):
            if lo <= bearing <= hi:
                out[base + s] = 1.0
        if abs(bearing) <= _AHEAD:
            out[base + 3] = 1.0
        if math.hypot(o.x - me.x, o.y - me.y) - o.radius <= NEAR_RADIUS:
            out[base + 4] = 1.0
        if math.hypot(o.x - gx, o.y - gy) <= _CLAW:
            out[base + 5] = 1.0
    out[-2] = 1.0 if me.barrier >= 0 else 0.0
    out[-1] = 1.0 if me.arm is Arm.UP else 0.0
    return out
