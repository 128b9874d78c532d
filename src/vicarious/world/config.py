"""What a world is made of: the arena, the robots and objects in it, and the noise settings."""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Any

from vicarious.errors import ConfigError
from vicarious.world import constants as C
from vicarious.world.arena import Arena, Home, Room
from vicarious.world.types import Colour, FoodType, Kind, parse_enum

__all__ = ["ObjectSpec", "RobotSpec", "WorldConfig", "config_from_dict", "config_to_dict"]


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


def config_to_dict(config: WorldConfig) -> dict[str, Any]:
    """A JSON-ready description of ``config``; ``config_from_dict`` reads it back exactly."""
    return {
        "arena": {
            "name": config.arena.name,
            "rooms": [
                {
                    "x0": r.x0,
                    "y0": r.y0,
                    "width": r.width,
                    "height": r.height,
                    "home": None
                    if r.home is None
                    else {
                        "cx": r.home.cx,
                        "cy": r.home.cy,
                        "semi_x": r.home.semi_x,
                        "semi_y": r.home.semi_y,
                    },
                }
                for r in config.arena.rooms
            ],
        },
        "robots": [
            {"x": r.x, "y": r.y, "theta": r.theta, "room": r.room, "name": r.name}
            for r in config.robots
        ],
        "objects": [
            {
                "colour": o.colour.name.lower(),
                "x": o.x,
                "y": o.y,
                "kind": o.kind.name.lower(),
                "food_type": None if o.food_type is None else o.food_type.name.lower(),
                "room": o.room,
                "radius": o.radius,
            }
            for o in config.objects
        ],
        "motor_noise": config.motor_noise,
        "ir": config.ir,
        "ir_noise": config.ir_noise,
        "camera": config.camera,
    }


def config_from_dict(data: Any, where: str = "world config") -> WorldConfig:
    """Build a ``WorldConfig`` from ``config_to_dict`` output.

    Raises:
        ConfigError: naming ``where`` and the first missing or malformed field.
    """
    try:
        arena = data["arena"]
        rooms = tuple(
            Room(
                float(r["x0"]),
                float(r["y0"]),
                float(r["width"]),
                float(r["height"]),
                None
                if r.get("home") is None
                else Home(**{k: float(v) for k, v in r["home"].items()}),
            )
            for r in arena["rooms"]
        )
        robots = tuple(
            RobotSpec(
                float(r["x"]), float(r["y"]), float(r["theta"]), int(r["room"]), str(r["name"])
            )
            for r in data["robots"]
        )
        objects = tuple(
            ObjectSpec(
                o["colour"],
                float(o["x"]),
                float(o["y"]),
                o["kind"],
                o["food_type"],
                int(o["room"]),
                float(o["radius"]),
            )
            for o in data["objects"]
        )
        config = WorldConfig(
            Arena(str(arena["name"]), rooms),
            robots,
            objects,
            float(data["motor_noise"]),
            bool(data["ir"]),
            float(data["ir_noise"]),
            bool(data["camera"]),
        )
    except ConfigError as exc:
        raise ConfigError(f"{where}: {exc}") from exc
    except (KeyError, TypeError, ValueError, AttributeError) as exc:
        raise ConfigError(f"{where}: malformed or missing field ({exc!r})") from exc
    config.validate()
    return config
