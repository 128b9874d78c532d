"""What a world is made of: the arena, the robots and objects in it, and the noise settings."""

from __future__ import annotations

import math
from dataclasses import dataclass

from vicarious.errors import ConfigError
from vicarious.world import constants as C
from vicarious.world.arena import Arena
from vicarious.world.types import Colour, FoodType, Kind, parse_enum

__all__ = ["ObjectSpec", "RobotSpec", "WorldConfig"]


@dataclass(frozen=True, slots=True)
class RobotSpec:
    """Where a robot starts: position (m), heading (rad), its room and a name."""

    x: float
    y: float
    theta: float = 0.0
    room: int = 0
    name: str = ""


@dataclass(frozen=True, slots=True)
class ObjectSpec:
    """An object on the floor. Colour, kind and food type may be given as names."""

    colour: Colour
    x: float
    y: float
    kind: Kind = Kind.BLOCK
    food_type: FoodType | None = None
    room: int = 0
    radius: float = C.OBJECT_RADIUS

    def __post_init__(self) -> None:
        where = f"object at ({self.x}, {self.y})"
        object.__setattr__(self, "colour", parse_enum(Colour, self.colour, where))
        object.__setattr__(self, "kind", parse_enum(Kind, self.kind, where))
        if self.food_type is not None:
            object.__setattr__(self, "food_type", parse_enum(FoodType, self.food_type, where))
        if self.kind is Kind.FOOD and self.food_type is None:
            object.__setattr__(self, "food_type", FoodType.LIFTABLE)
        if self.kind is Kind.BLOCK and self.food_type is not None:
            raise ConfigError(f"{where}: a block has no food type, got {self.food_type.name}")


@dataclass(frozen=True)
class WorldConfig:
    """A whole scene. ``World(config, seed)`` validates it and builds the world.

    Attributes:
        arena: The rooms.
        robots: Starting robots, in index order.
        objects: Objects, in index order.
        motor_noise: Multiplicative wheel-speed noise, standard deviation (spec §1: 5 %).
        ir: Whether to compute the 8 IR sensors every step.
        ir_noise: Relative IR reading noise, standard deviation (spec §1: 1 %).
        camera: Whether to run the GMMH overhead camera (stale, quantised views).
    """

    arena: Arena
    robots: tuple[RobotSpec, ...] = ()
    objects: tuple[ObjectSpec, ...] = ()
    motor_noise: float = C.MOTOR_NOISE_SIGMA
    ir: bool = True
    ir_noise: float = C.IR_NOISE_SIGMA
    camera: bool = False

    def validate(self) -> None:
        """Check that every body fits its room and no two bodies overlap.

        Raises:
            ConfigError: naming the offending robot or object.
        """
        for label, sigma in (("motor_noise", self.motor_noise), ("ir_noise", self.ir_noise)):
            if not math.isfinite(sigma) or sigma < 0:
                raise ConfigError(f"world config: {label} must be ≥ 0, got {sigma}")
        rooms = self.arena.rooms
        discs: list[tuple[str, int, float, float, float]] = []
        for i, r in enumerate(self.robots):
            where = f"robot {i}{f' ({r.name})' if r.name else ''}"
            if not all(math.isfinite(v) for v in (r.x, r.y, r.theta)):
                raise ConfigError(f"{where}: pose must be finite, got ({r.x}, {r.y}, {r.theta})")
            discs.append((where, r.room, r.x, r.y, C.ROBOT_RADIUS))
        for i, o in enumerate(self.objects):
            where = f"object {i} ({o.colour.name.lower()} {o.kind.name.lower()})"
            if not (math.isfinite(o.radius) and o.radius > 0):
                raise ConfigError(f"{where}: radius must be positive, got {o.radius}")
            if not (math.isfinite(o.x) and math.isfinite(o.y)):
                raise ConfigError(f"{where}: position must be finite, got ({o.x}, {o.y})")
            discs.append((where, o.room, o.x, o.y, o.radius))
        for where, room, x, y, radius in discs:
            if not 0 <= room < len(rooms):
                raise ConfigError(f"{where}: room {room} does not exist (arena has {len(rooms)})")
            if not rooms[room].contains_disc(x, y, radius):
                raise ConfigError(
                    f"{where}: at ({x:.3f}, {y:.3f}) it is outside the walls of room {room}"
                )
        for i, (wa, ra, xa, ya, rad_a) in enumerate(discs):
            for wb, rb, xb, yb, rad_b in discs[i + 1 :]:
                if ra == rb and math.hypot(xa - xb, ya - yb) < rad_a + rad_b - 1e-9:
                    raise ConfigError(f"{wa} and {wb} overlap")
