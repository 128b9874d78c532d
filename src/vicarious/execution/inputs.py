"""The reactive modules' input: where each colour is, what is in the claw, the gripper (CH §3.2)."""

from __future__ import annotations

import functools
import math
from dataclasses import dataclass
from typing import NamedTuple, Protocol

import numpy as np
import numpy.typing as npt

from vicarious.errors import ConfigError
from vicarious.perception import NEAR_RADIUS, SECTORS, named_colours, within_reach
from vicarious.perception.wall import AT_WALL, AT_WALL_END, WALL, wall_state
from vicarious.world import Arm, Colour, Robot, World
from vicarious.world.physics import wrap_angle

__all__ = [
    "INPUTS_PER_COLOUR",
    "REACH_PARTS",
    "SIDE_PARTS",
    "WALL_GROUPS",
    "ColourSensor",
    "ModuleSensor",
    "WallSensor",
    "input_names",
    "inputs_per_group",
    "module_input",
]

#: Per colour: object left / front / right (CH §4.2's sectors), dead ahead (±10°), near
#: (within 15 cm), in the claw (at the grasp point), held. The VL task's input extended
#: to every colour of the scene and to the gripper, so that one input serves every
#: operator's module [P]; "dead ahead" lets a module learn to line up for a grasp.
INPUTS_PER_COLOUR = 7
_CLAW = 0.015
_AHEAD = math.radians(10.0)
_PARTS = ("left", "front", "right", "ahead", "near", "claw", "held")
#: Beyond the paper (``sides=True``): the front sector's two sides outside "dead ahead",
#: front-left (10°, 30°] and front-right [−30°, −10°). With "front" and "ahead" alone, an
#: object 12° to the left and one 12° to the right give the same input, so a linear
#: module cannot learn which way to turn to line up: it turns the wrong way half the
#: time and then turns back and forth between the two bearings (docs/decisions/ours.md).
SIDE_PARTS = ("front-left", "front-right")
_FRONT_LO, _FRONT_HI = SECTORS[1]
#: Beyond the paper (``reach=True``): an object close enough to the claw that a block set
#: down from it would stand with the object as a collection (edge gap ≤ ``COLLECTION_GAP``).
#: "Near" (15 cm) and "dead ahead" are the same at 5 cm and at 14 cm, so a module carrying
#: green to blue cannot tell where to release it (docs/decisions/ours.md).
REACH_PARTS = ("reach",)


def inputs_per_group(sides: bool = False, reach: bool = False) -> int:
    """Inputs per colour or group: ``INPUTS_PER_COLOUR``, the front's sides if ``sides``
    and the claw's reach if ``reach``."""
    return INPUTS_PER_COLOUR + (len(SIDE_PARTS) if sides else 0) + (1 if reach else 0)


def _parts(sides: bool, reach: bool = False) -> tuple[str, ...]:
    return _PARTS + (SIDE_PARTS if sides else ()) + (REACH_PARTS if reach else ())


class ModuleSensor(Protocol):
    """What a reactive module reads: a fixed-length vector for a robot of a world."""

    @property
    def n_inputs(self) -> int:
        """Length of the vector."""
        ...

    def __call__(self, world: World, robot: int) -> npt.NDArray[np.float64]:
        """The input of robot ``robot``."""
        ...

    def focused(self, names: frozenset[str]) -> ModuleSensor:
        """This sensor restricted to the objects that conditions ``names`` are about
        (itself when they name none of its objects)."""
        ...


def input_names(
    colours: tuple[Colour, ...], sides: bool = False, reach: bool = False
) -> tuple[str, ...]:
    """Names of the input's components for ``colours`` (with the front's sides if ``sides``,
    the claw's reach if ``reach``)."""
    names = [f"{c.name.lower()}-{p}" for c in colours for p in _parts(sides, reach)]
    return (*names, "barrier", "arm-up")


class _Reading(NamedTuple):
    """How a group's inputs read a point: the front's sides, the claw's reach, and
    ``scale``, with which the directions (left/front/right, ahead, the front's sides)
    read 1 − d/scale for the nearest such point rather than 1 (``graded``)."""

    sides: bool = False
    reach: bool = False
    scale: float | None = None


#: A point read plainly: no sides, no reach, presence alone.
_PLAIN = _Reading()


def _point(
    out: npt.NDArray[np.float64],
    base: int,
    me: Robot,
    x: float,
    y: float,
    radius: float,
    how: _Reading = _PLAIN,
) -> None:
    """Set group ``base``'s left/front/right, ahead, near and claw inputs for a point
    (and its front-left or front-right input with ``how.sides``, its reach input with
    ``how.reach``)."""
    sides, reach, scale = how
    d = math.hypot(x - me.x, y - me.y)
    seen = 1.0 if scale is None else max(0.0, 1.0 - d / scale)

    def mark(k: int) -> None:
        out[k] = max(out[k], seen)

    bearing = wrap_angle(math.atan2(y - me.y, x - me.x) - me.theta)
    for s, (lo, hi) in enumerate(SECTORS):
        if lo <= bearing <= hi:
            mark(base + s)
    if abs(bearing) <= _AHEAD:
        mark(base + 3)
    if d - radius <= NEAR_RADIUS:
        out[base + 4] = 1.0
    gx, gy = me.grasp_point
    if math.hypot(x - gx, y - gy) <= _CLAW:
        out[base + 5] = 1.0
    if sides:
        if _AHEAD < bearing <= _FRONT_HI:
            mark(base + INPUTS_PER_COLOUR)
        elif _FRONT_LO <= bearing < -_AHEAD:
            mark(base + INPUTS_PER_COLOUR + 1)
    if reach and within_reach(me, x, y, radius):
        out[base + inputs_per_group(sides, reach) - 1] = 1.0


def _gripper(out: npt.NDArray[np.float64], me: Robot) -> None:
    out[-2] = 1.0 if me.barrier >= 0 else 0.0
    out[-1] = 1.0 if me.arm is Arm.UP else 0.0


def module_input(
    world: World,
    robot: int,
    colours: tuple[Colour, ...],
    *,
    exclude: frozenset[int] = frozenset(),
    sides: bool = False,
    reach: bool = False,
    graded: bool = False,
) -> npt.NDArray[np.float64]:
    """The input of robot ``robot``'s modules, read with the map sensor (CH §4).

    Applied to the demonstrator's index it is the imitator's own sensor model placed at
    the demonstrator's pose, which is what vicarious priming feeds (CH §3.2). Objects in
    ``exclude`` are not seen. ``sides`` adds the front's two sides (``SIDE_PARTS``,
    beyond the paper) to every colour, ``reach`` the claw's reach (``REACH_PARTS``).
    ``graded`` [P]: the directions read 1 − d/R for the nearest object of a colour, R
    the room's diagonal, as the vicarious-learning task's graded sectors do
    (``GoToGreenConfig.sector_input``), rather than its presence alone.
    """
    me = world.robots[robot]
    scale = world.arena.rooms[me.room].diagonal if graded else None
    stride = inputs_per_group(sides, reach)
    out = np.zeros(len(colours) * stride + 2)
    index = {c: k for k, c in enumerate(colours)}
    for j in world.objects_in_room(me.room):
        o = world.objects[j]
        k = index.get(o.colour)
        if k is None or j in exclude:
            continue
        base = k * stride
        if o.held_by == robot:
            out[base + 6] = 1.0
        elif o.active:
            _point(out, base, me, o.x, o.y, o.radius, _Reading(sides, reach, scale))
    _gripper(out, me)
    return out


@dataclass(frozen=True)
class ColourSensor:
    """``module_input`` for a fixed tuple of colours (the full-planning modules)."""

    colours: tuple[Colour, ...]
    sides: bool = False
    """Also read the front's two sides (``SIDE_PARTS``, beyond the paper)."""
    reach: bool = False
    """Also read what is within the claw's reach (``REACH_PARTS``, beyond the paper)."""
    graded: bool = False
    """The directions read 1 − d/R rather than 1 (``module_input``)."""

    @property
    def n_inputs(self) -> int:
        """Seven inputs per colour (two more with ``sides``, one with ``reach``) and two
        for the gripper."""
        return len(self.colours) * inputs_per_group(self.sides, self.reach) + 2

    def __call__(self, world: World, robot: int) -> npt.NDArray[np.float64]:
        """The input of robot ``robot``."""
        return module_input(
            world, robot, self.colours, sides=self.sides, reach=self.reach, graded=self.graded
        )

    def focused(self, names: frozenset[str]) -> ColourSensor:
        """The colours that ``names`` are about, in this sensor's order."""
        named = frozenset().union(*(named_colours(n) for n in names))
        kept = tuple(c for c in self.colours if c in named)
        return ColourSensor(kept, self.sides, self.reach, self.graded) if kept else self


def _all_but_nearest_loose(world: World, robot: int, in_wall: frozenset[int]) -> frozenset[int]:
    """The loose white blocks (on the floor, not in the wall) other than the nearest one."""
    me = world.robots[robot]
    loose = [
        j
        for j in world.objects_in_room(me.room)
        if world.objects[j].colour is Colour.WHITE
        and world.objects[j].active
        and world.objects[j].held_by != robot
        and j not in in_wall
    ]
    if len(loose) < 2:
        return frozenset()
    nearest = min(
        loose, key=lambda j: math.hypot(world.objects[j].x - me.x, world.objects[j].y - me.y)
    )
    return frozenset(j for j in loose if j != nearest)


#: The groups of ``WallSensor``'s input, seven inputs each (nine with the front's sides),
#: in order.
WALL_GROUPS = ("white", "yellow", "wall", "wall-end")
_ALL_GROUPS = tuple(range(len(WALL_GROUPS)))
_WHITE, _YELLOW, _WALL, _WALL_END = _ALL_GROUPS
#: The groups that read a colour of ``module_input``.
_COLOUR_GROUPS = ((_WHITE, Colour.WHITE), (_YELLOW, Colour.YELLOW))


@dataclass(frozen=True)
class WallSensor:
    """The wall builder's input: loose blocks, markers, the wall's blocks, its end [P].

    The colour groups of ``module_input`` for white (blocks not in the wall) and yellow
    (the markers), a group for the wall's blocks, and one for the wall's end (the next
    free slot, "in the claw" when the grasp point is there), then the gripper.

    Attributes:
        groups: The groups it reads, as indices into ``WALL_GROUPS`` (default: all).
        sides: Also read the front's two sides of every group (``SIDE_PARTS``, beyond
            the paper).
        nearest: The loose blocks' group reads the nearest loose block alone (beyond
            the paper). Every loose block sets the group's inputs otherwise, so that
            with one block to the left and one to the right a module is told both,
            and which way to turn depends on weights it learnt for other scenes.
        graded: The directions read 1 − d/R rather than 1 (``module_input``).
    """

    groups: tuple[int, ...] = _ALL_GROUPS
    sides: bool = False
    nearest: bool = False
    graded: bool = False

    def __post_init__(self) -> None:
        groups = set(self.groups)
        if not groups or len(groups) != len(self.groups) or not groups <= set(_ALL_GROUPS):
            raise ConfigError(
                f"WallSensor: groups must be distinct indices into {WALL_GROUPS}, "
                f"got {self.groups!r}"
            )

    @property
    def n_inputs(self) -> int:
        """Seven inputs per group (nine with ``sides``) and two for the gripper."""
        return len(self.groups) * inputs_per_group(self.sides) + 2

    def __call__(self, world: World, robot: int) -> npt.NDArray[np.float64]:
        """The input of robot ``robot``."""
        in_wall, end = wall_state(world)
        stride = inputs_per_group(self.sides)
        out = np.zeros(len(WALL_GROUPS) * stride + 2)
        hidden = in_wall
        if self.nearest:
            hidden |= _all_but_nearest_loose(world, robot, hidden)
        out[: 2 * stride] = module_input(
            world,
            robot,
            (Colour.WHITE, Colour.YELLOW),
            exclude=hidden,
            sides=self.sides,
            graded=self.graded,
        )[:-2]
        me = world.robots[robot]
        scale = world.arena.rooms[me.room].diagonal if self.graded else None
        how = _Reading(self.sides, scale=scale)
        for j in in_wall:
            o = world.objects[j]
            _point(out, _WALL * stride, me, o.x, o.y, o.radius, how)
        if end is not None:
            _point(out, _WALL_END * stride, me, end[0], end[1], 0.0, how)
        _gripper(out, me)
        if self.groups == _ALL_GROUPS:
            return out
        return out[self._kept]

    @functools.cached_property
    def _kept(self) -> npt.NDArray[np.intp]:
        """Where the groups read, in their order, and the gripper lie in the full input."""
        stride = inputs_per_group(self.sides)
        groups = [np.arange(stride) + g * stride for g in self.groups]
        full = len(WALL_GROUPS) * stride
        return np.concatenate([*groups, [full, full + 1]])

    def focused(self, names: frozenset[str]) -> WallSensor:
        """The groups of the objects that ``names`` are about.

        White and yellow by colour, the wall's blocks for ``Near-Wall`` and the like,
        its end for ``At-Wall-End``; ``At-Wall`` (near the line between the markers)
        reads the markers and the wall's blocks.
        """
        wanted: set[int] = set()
        for name in names:
            colours = named_colours(name)
            wanted |= {g for g, c in _COLOUR_GROUPS if c in colours}
            if name == AT_WALL:
                wanted |= {_YELLOW, _WALL}
            elif name == AT_WALL_END:
                wanted.add(_WALL_END)
            elif name.endswith(f"-{WALL}"):
                wanted.add(_WALL)
        kept = tuple(g for g in self.groups if g in wanted)
        return WallSensor(kept, self.sides, self.nearest, self.graded) if kept else self

    def names(self) -> tuple[str, ...]:
        """Names of the input's components."""
        parts = (f"{WALL_GROUPS[g]}-{p}" for g in self.groups for p in _parts(self.sides))
        return (*parts, "barrier", "arm-up")
