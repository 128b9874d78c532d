"""Standard scenes of both papers as ``WorldConfig`` builders (spec §1)."""

from __future__ import annotations

import math

import numpy as np

from vicarious.errors import ConfigError
from vicarious.world import constants as C
from vicarious.world.arena import (
    Arena,
    Room,
    ch_arena,
    gmmh_arena,
    gmmh_corridor,
    gmmh_twin_corridors,
)
from vicarious.world.config import ObjectSpec, RobotSpec, WorldConfig
from vicarious.world.types import Colour, FoodType, Kind

__all__ = [
    "VL_COLOURS",
    "VL_LAYOUTS",
    "WALL_LENGTH",
    "ch_demo1_scene",
    "ch_demo2_scene",
    "ch_vl_scene",
    "ch_wall_scene",
    "gmmh_recall_scene",
    "gmmh_training_scene",
    "random_free_point",
    "wall_markers",
    "wall_slots",
]

#: CH §4.2: "five differently colored objects" (spec §1: one of each).
VL_COLOURS = (Colour.GREEN, Colour.RED, Colour.BLUE, Colour.YELLOW, Colour.WHITE)
#: CH VL scene: objects at least this far apart, centre to centre (spec §1: 15 cm).
VL_MIN_SPACING = 0.15
#: GMMH recall: robot and food at least this far from home and each other (spec §8: 100 mm).
RECALL_MIN_SPACING = 0.100
_MAX_TRIES = 10_000


def random_free_point(
    rng: np.random.Generator,
    room: Room,
    radius: float,
    taken: list[tuple[float, float]],
    spacing: float,
) -> tuple[float, float]:
    """Draw a point for a disc of ``radius`` inside ``room``, ``spacing`` from every taken point.

    Raises:
        ConfigError: if no such point turns up (the room is too crowded).
    """
    margin = radius + 0.005
    for _ in range(_MAX_TRIES):
        x = float(rng.uniform(room.x0 + margin, room.x1 - margin))
        y = float(rng.uniform(room.y0 + margin, room.y1 - margin))
        if all(math.hypot(x - tx, y - ty) >= spacing for tx, ty in taken):
            return x, y
    raise ConfigError(
        f"cannot place a body {spacing:.3f} m from {len(taken)} others in a "
        f"{room.width:.3f} x {room.height:.3f} m room"
    )


#: CH §4.2's scene layouts (``ch_vl_scene(layout=…)``): every object at random (spec §1),
#: or, for CH Figure 4, red on the robot's way to green (spec §1 revised).
VL_LAYOUTS = ("random", "red-on-way")
#: Spec §1 revised, CH Fig. 4's scene: green at least this far from the robot's start …
RED_ON_WAY_GREEN_DISTANCE = 0.60
#: … red's centre this share of the way from the start to green …
RED_ON_WAY_SHARE = (0.35, 0.65)
#: … and at most this far off the line between them. Why: CH's +1-primed imitator
#: touched red 3.2 times in 7 episodes and kept about half a random point's distance
#: from it; with red at random ours touches it 0.1-1.1 times, so there is nothing to
#: avoid (docs/decisions/negative-signal-scenes.md).
RED_ON_WAY_OFFSET = 0.05


def ch_vl_scene(
    rng: np.random.Generator,
    *,
    layout: str = "random",
    motor_noise: float = C.MOTOR_NOISE_SIGMA,
    ir: bool = False,
) -> WorldConfig:
    """CH §4.2: the 4 ft arena with five objects of different colours and one robot.

    Objects and the robot are re-drawn from ``rng`` for every run (spec §1). ``layout``
    (``VL_LAYOUTS``): ``random`` draws every object, then the robot, ≥ 15 cm apart;
    ``red-on-way`` (CH Fig. 4, spec §1 revised) draws the robot, then green ≥ 60 cm from
    it, red on the segment between them at 35-65 % of the way and ≤ 5 cm off it, then
    the other three objects at random.

    Raises:
        ConfigError: for an unknown layout.
    """
    arena = ch_arena()
    room = arena.rooms[0]
    if layout == "red-on-way":
        return _red_on_way(rng, arena, motor_noise, ir)
    if layout != "random":
        raise ConfigError(f"CH VL scene: layout must be one of {VL_LAYOUTS}, got {layout!r}")
    taken: list[tuple[float, float]] = []
    objects = []
    for colour in VL_COLOURS:
        x, y = random_free_point(rng, room, C.OBJECT_RADIUS, taken, VL_MIN_SPACING)
        taken.append((x, y))
        objects.append(ObjectSpec(colour, x, y))
    x, y = random_free_point(rng, room, C.ROBOT_RADIUS, taken, VL_MIN_SPACING)
    theta = float(rng.uniform(-math.pi, math.pi))
    return WorldConfig(
        arena, (RobotSpec(x, y, theta, name="imitator"),), tuple(objects), motor_noise, ir
    )


def _red_on_way(
    rng: np.random.Generator, arena: Arena, motor_noise: float, ir: bool
) -> WorldConfig:
    """Spec §1 revised: robot, then green ≥ 60 cm away, red on the way, then the rest."""
    room = arena.rooms[0]
    margin = C.OBJECT_RADIUS + 0.005
    for _ in range(_MAX_TRIES):
        rx, ry = random_free_point(rng, room, C.ROBOT_RADIUS, [], 0.0)
        gx, gy = random_free_point(rng, room, C.OBJECT_RADIUS, [], 0.0)
        length = math.hypot(gx - rx, gy - ry)
        if length < RED_ON_WAY_GREEN_DISTANCE:
            continue
        share = float(rng.uniform(*RED_ON_WAY_SHARE))
        off = float(rng.uniform(-RED_ON_WAY_OFFSET, RED_ON_WAY_OFFSET))
        ux, uy = (gx - rx) / length, (gy - ry) / length
        x, y = rx + share * (gx - rx) - off * uy, ry + share * (gy - ry) + off * ux
        if room.contains_disc(x, y, margin):
            break
    else:
        raise ConfigError("CH VL scene: no red-on-way layout fits the room")
    taken = [(gx, gy), (x, y), (rx, ry)]
    objects = [ObjectSpec(Colour.GREEN, gx, gy), ObjectSpec(Colour.RED, x, y)]
    for colour in VL_COLOURS[2:]:
        ox, oy = random_free_point(rng, room, C.OBJECT_RADIUS, taken, VL_MIN_SPACING)
        taken.append((ox, oy))
        objects.append(ObjectSpec(colour, ox, oy))
    theta = float(rng.uniform(-math.pi, math.pi))
    return WorldConfig(
        arena, (RobotSpec(rx, ry, theta, name="imitator"),), tuple(objects), motor_noise, ir
    )


#: GMMH training setups: Figure 1's (A), robot and food swapped (B), and, beyond the
#: paper, robot and food at random places (R) for the "spatial variety" of GMMH §7-§8.
TRAINING_SETUPS = ("A", "B", "R")


def training_places_rng(seed: int) -> np.random.Generator:
    """The generator that draws setup R's places for an episode with world seed ``seed``.

    A stream of its own, (seed, 11), so the places do not take numbers from the world's.
    """
    return np.random.default_rng(np.random.SeedSequence([seed, 11]))


def gmmh_training_scene(
    setup: str = "A",
    *,
    food_type: FoodType = FoodType.LIFTABLE,
    motor_noise: float = C.MOTOR_NOISE_SIGMA,
    rng: np.random.Generator | None = None,
) -> WorldConfig:
    """GMMH §5, Figure 1: teacher (robot 0) and learner (robot 1) in twin corridors.

    Setup A: home at one end, robot mid-corridor facing the far end, food at the far
    end. Setup B swaps the robot and the food (spec §1). Setup R, beyond the paper:
    the food and the robot (with its heading) drawn from ``rng`` as a recall scene
    draws them (≥ 100 mm from home and each other), the same in both corridors.

    Raises:
        ConfigError: for an unknown setup, or setup R without ``rng``.
    """
    if setup not in TRAINING_SETUPS:
        raise ConfigError(f"GMMH training setup must be one of {TRAINING_SETUPS}, got {setup!r}")
    if setup == "R" and rng is None:
        raise ConfigError("GMMH training setup 'R' draws its places: pass rng")
    arena = gmmh_twin_corridors()
    robots, objects = [], []
    placed: tuple[float, float, float, float, float] | None = None
    if setup == "R":
        assert rng is not None  # checked above
        first = arena.rooms[0]
        assert first.home is not None
        taken = [(first.home.cx, first.home.cy)]
        fx, fy = random_free_point(rng, first, C.OBJECT_RADIUS, taken, RECALL_MIN_SPACING)
        taken.append((fx, fy))
        rx, ry = random_free_point(rng, first, C.ROBOT_RADIUS, taken, RECALL_MIN_SPACING)
        theta = float(rng.uniform(-math.pi, math.pi))
        # Offsets from the first corridor's corner, repeated in the twin.
        placed = (rx - first.x0, ry - first.y0, theta, fx - first.x0, fy - first.y0)
    for k, (room, name) in enumerate(zip(arena.rooms, ("teacher", "learner"), strict=True)):
        if placed is not None:
            rx, ry, theta, fx, fy = placed
            robots.append(RobotSpec(room.x0 + rx, room.y0 + ry, theta, k, name))
            objects.append(
                ObjectSpec(Colour.GREEN, room.x0 + fx, room.y0 + fy, Kind.FOOD, food_type, k)
            )
            continue
        cx = room.x0 + room.width / 2.0
        mid = room.y0 + room.height / 2.0
        far = room.y1 - 0.06
        robot_y, food_y = (mid, far) if setup == "A" else (far, mid)
        robots.append(RobotSpec(cx, robot_y, math.pi / 2.0, k, name))
        objects.append(ObjectSpec(Colour.GREEN, cx, food_y, Kind.FOOD, food_type, k))
    return WorldConfig(arena, tuple(robots), tuple(objects), motor_noise, True, camera=True)


def gmmh_recall_scene(
    rng: np.random.Generator,
    *,
    corridor: bool = False,
    n_food: int = 2,
    food_types: tuple[FoodType, ...] = (FoodType.LIFTABLE,),
    motor_noise: float = C.MOTOR_NOISE_SIGMA,
) -> WorldConfig:
    """GMMH §6 recall: one learner and ``n_food`` foods at random places (spec §8).

    Args:
        rng: Draws the places (≥ 100 mm from home and from each other) and food types.
        corridor: Use the 230 x 650 mm corridor (series 1) instead of the 600 x 650 arena.
        n_food: Number of food items.
        food_types: Types to draw from, uniformly.
    """
    if n_food < 0:
        raise ConfigError(f"n_food must be ≥ 0, got {n_food}")
    arena = gmmh_corridor() if corridor else gmmh_arena()
    room = arena.rooms[0]
    assert room.home is not None
    taken = [(room.home.cx, room.home.cy)]
    objects = []
    for _ in range(n_food):
        x, y = random_free_point(rng, room, C.OBJECT_RADIUS, taken, RECALL_MIN_SPACING)
        taken.append((x, y))
        ftype = food_types[int(rng.integers(len(food_types)))]
        objects.append(ObjectSpec(Colour.GREEN, x, y, Kind.FOOD, ftype))
    x, y = random_free_point(rng, room, C.ROBOT_RADIUS, taken, RECALL_MIN_SPACING)
    theta = float(rng.uniform(-math.pi, math.pi))
    return WorldConfig(
        arena,
        (RobotSpec(x, y, theta, name="learner"),),
        tuple(objects),
        motor_noise,
        True,
        camera=True,
    )


#: CH demonstrator scenes: objects at least this far apart (our choice, 25 cm).
DEMO_MIN_SPACING = 0.25
#: CH §4.3 wall: the two markers' distance, centre to centre (spec §3: 30 cm).
WALL_MARKER_SPACING = 0.30
#: Blocks in the wall (spec §3: 5) and scattered in the arena (spec §3: 8).
WALL_LENGTH = 5
WALL_BLOCKS = 8
#: Where the wall stands: its centre as fractions of the arena side (our choice).
WALL_CENTRE = (0.5, 0.75)
#: Blocks are scattered at least this far below the wall line, metres (our choice).
WALL_CLEAR_BAND = 0.25
#: Gap between the red blocker and the green object it blocks, metres (our choice).
BLOCKER_GAP = 0.005


def _ch_robot(
    rng: np.random.Generator,
    room: Room,
    taken: list[tuple[float, float]],
    name: str,
    spacing: float = DEMO_MIN_SPACING,
) -> RobotSpec:
    x, y = random_free_point(rng, room, C.ROBOT_RADIUS + 0.05, taken, spacing)
    return RobotSpec(x, y, float(rng.uniform(-math.pi, math.pi)), name=name)


def ch_demo1_scene(
    rng: np.random.Generator, *, motor_noise: float = C.MOTOR_NOISE_SIGMA
) -> WorldConfig:
    """CH §4.4, demonstrator one: a green and a blue object (and a red one) in the 4 ft arena."""
    arena = ch_arena()
    room = arena.rooms[0]
    taken: list[tuple[float, float]] = []
    objects = []
    for colour in (Colour.GREEN, Colour.BLUE, Colour.RED):
        x, y = random_free_point(rng, room, 0.10, taken, DEMO_MIN_SPACING)
        taken.append((x, y))
        objects.append(ObjectSpec(colour, x, y))
    robot = _ch_robot(rng, room, taken, "demonstrator")
    return WorldConfig(arena, (robot,), tuple(objects), motor_noise, ir=False)


def ch_demo2_scene(
    rng: np.random.Generator, *, motor_noise: float = C.MOTOR_NOISE_SIGMA
) -> WorldConfig:
    """CH §4.4, demonstrator two: green against a wall, blocked by red on its open side.

    With a wall behind it, the only grasp poses inside the walls approach green from
    the open side; red sits there (edge gap ``BLOCKER_GAP``), so none of the 8 approach
    directions of Clear-X is free and green is not Clear until red is moved. A robot
    can still reach Nextto-Green and Facing-Green at a shallow angle along the wall,
    as CH §4.4's imitator does. A blue object stands elsewhere.
    """
    arena = ch_arena()
    room = arena.rooms[0]
    side = int(rng.integers(4))  # which wall: left, bottom, right, top
    inset = C.OBJECT_RADIUS + 0.003
    along = float(rng.uniform(0.25, 0.75))
    gap = 2 * C.OBJECT_RADIUS + BLOCKER_GAP
    if side in (0, 2):
        gx = room.x0 + inset if side == 0 else room.x1 - inset
        gy = room.y0 + along * room.height
        rx, ry = gx + (gap if side == 0 else -gap), gy
    else:
        gx = room.x0 + along * room.width
        gy = room.y0 + inset if side == 1 else room.y1 - inset
        rx, ry = gx, gy + (gap if side == 1 else -gap)
    taken = [(gx, gy), (rx, ry)]
    bx, by = random_free_point(rng, room, 0.10, taken, 2 * DEMO_MIN_SPACING)
    taken.append((bx, by))
    objects = (
        ObjectSpec(Colour.GREEN, gx, gy),
        ObjectSpec(Colour.RED, rx, ry),
        ObjectSpec(Colour.BLUE, bx, by),
    )
    robot = _ch_robot(rng, room, taken, "demonstrator")
    return WorldConfig(arena, (robot,), objects, motor_noise, ir=False)


def wall_slots(room: Room) -> tuple[tuple[float, float], ...]:
    """Where the wall's blocks go: ``WALL_LENGTH`` evenly spaced points between the markers."""
    cx = room.x0 + WALL_CENTRE[0] * room.width
    cy = room.y0 + WALL_CENTRE[1] * room.height
    left = cx - WALL_MARKER_SPACING / 2.0
    pitch = WALL_MARKER_SPACING / (WALL_LENGTH + 1)
    return tuple((left + pitch * (k + 1), cy) for k in range(WALL_LENGTH))


def wall_markers(room: Room) -> tuple[tuple[float, float], tuple[float, float]]:
    """The two wall markers (CH §4.3), ``WALL_MARKER_SPACING`` apart."""
    cx = room.x0 + WALL_CENTRE[0] * room.width
    cy = room.y0 + WALL_CENTRE[1] * room.height
    half = WALL_MARKER_SPACING / 2.0
    return (cx - half, cy), (cx + half, cy)


def ch_wall_scene(
    rng: np.random.Generator, *, motor_noise: float = C.MOTOR_NOISE_SIGMA
) -> WorldConfig:
    """CH §4.3 wall building: two yellow markers and ``WALL_BLOCKS`` white blocks.

    The blocks are scattered below the wall line, clear of it by 25 cm, so that the
    builder always approaches the wall from the same side.
    """
    arena = ch_arena()
    room = arena.rooms[0]
    markers = wall_markers(room)
    objects = [ObjectSpec(Colour.YELLOW, x, y) for x, y in markers]
    wall_y = markers[0][1]
    lower = Room(room.x0, room.y0, room.width, wall_y - WALL_CLEAR_BAND - room.y0)
    taken: list[tuple[float, float]] = []
    for _ in range(WALL_BLOCKS):
        x, y = random_free_point(rng, lower, 0.08, taken, 0.15)
        taken.append((x, y))
        objects.append(ObjectSpec(Colour.WHITE, x, y))
    robot = _ch_robot(rng, lower, taken, "builder", spacing=0.12)
    return WorldConfig(arena, (robot,), tuple(objects), motor_noise, ir=False)
