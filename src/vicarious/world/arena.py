"""Arenas: one or more walled rectangular rooms, each with an optional elliptical home (spec §1)."""

from __future__ import annotations

import math
from dataclasses import dataclass

from vicarious.errors import ConfigError
from vicarious.world import constants as C

__all__ = [
    "Arena",
    "Home",
    "Room",
    "ch_arena",
    "gmmh_arena",
    "gmmh_corridor",
    "gmmh_twin_corridors",
]


@dataclass(frozen=True, slots=True)
class Home:
    """An elliptical home area (GMMH §5, Figure 1): centre and semi-axes in metres."""

    cx: float
    cy: float
    semi_x: float = C.HOME_SEMI_X
    semi_y: float = C.HOME_SEMI_Y

    def contains(self, x: float, y: float) -> bool:
        """Whether the point (x, y) lies inside the ellipse."""
        dx = (x - self.cx) / self.semi_x
        dy = (y - self.cy) / self.semi_y
        return dx * dx + dy * dy <= 1.0

    def distance(self, x: float, y: float) -> float:
        """Euclidean distance from (x, y) to the home's centre."""
        return math.hypot(x - self.cx, y - self.cy)


@dataclass(frozen=True, slots=True)
class Room:
    """An axis-aligned walled rectangle; bodies in one room never meet those in another."""

    x0: float
    y0: float
    width: float
    height: float
    home: Home | None = None

    @property
    def x1(self) -> float:
        """Right wall."""
        return self.x0 + self.width

    @property
    def y1(self) -> float:
        """Top wall."""
        return self.y0 + self.height

    @property
    def diagonal(self) -> float:
        """Length of the room's diagonal, the scale for normalised distances."""
        return math.hypot(self.width, self.height)

    def contains_disc(self, x: float, y: float, radius: float) -> bool:
        """Whether a disc of ``radius`` at (x, y) lies wholly inside the walls."""
        return (
            self.x0 + radius <= x <= self.x1 - radius and self.y0 + radius <= y <= self.y1 - radius
        )


@dataclass(frozen=True, slots=True)
class Arena:
    """A named set of rooms. Validated on construction."""

    name: str
    rooms: tuple[Room, ...]

    def __post_init__(self) -> None:
        if not self.rooms:
            raise ConfigError(f"arena {self.name!r}: needs at least one room")
        for i, room in enumerate(self.rooms):
            where = f"arena {self.name!r} room {i}"
            for label, value in (("width", room.width), ("height", room.height)):
                if not math.isfinite(value) or value <= 0:
                    raise ConfigError(f"{where}: {label} must be a positive number, got {value}")
            if not (math.isfinite(room.x0) and math.isfinite(room.y0)):
                raise ConfigError(f"{where}: corner must be finite, got ({room.x0}, {room.y0})")
            home = room.home
            if home is not None:
                if home.semi_x <= 0 or home.semi_y <= 0:
                    raise ConfigError(
                        f"{where}: home semi-axes must be positive, got "
                        f"({home.semi_x}, {home.semi_y})"
                    )
                if not (room.x0 <= home.cx <= room.x1 and room.y0 <= home.cy <= room.y1):
                    raise ConfigError(f"{where}: home centre ({home.cx}, {home.cy}) is outside")
        for i, a in enumerate(self.rooms):
            for j in range(i + 1, len(self.rooms)):
                b = self.rooms[j]
                if a.x0 < b.x1 and b.x0 < a.x1 and a.y0 < b.y1 and b.y0 < a.y1:
                    raise ConfigError(f"arena {self.name!r}: rooms {i} and {j} overlap")

    @property
    def width(self) -> float:
        """Width of the bounding box of all rooms."""
        return max(r.x1 for r in self.rooms) - min(r.x0 for r in self.rooms)

    @property
    def height(self) -> float:
        """Height of the bounding box of all rooms."""
        return max(r.y1 for r in self.rooms) - min(r.y0 for r in self.rooms)

    @property
    def origin(self) -> tuple[float, float]:
        """Lower-left corner of the bounding box."""
        return min(r.x0 for r in self.rooms), min(r.y0 for r in self.rooms)


def _home_at_end(x0: float, y0: float, width: float) -> Home:
    # Home touching the near end wall, centred across the room (spec §1, our choice).
    return Home(cx=x0 + width / 2.0, cy=y0 + C.HOME_SEMI_Y)


def ch_arena() -> Arena:
    """CH §4.2: the four-foot-square arena, no home."""
    return Arena("ch", (Room(0.0, 0.0, C.CH_ARENA_SIDE, C.CH_ARENA_SIDE),))


def gmmh_corridor() -> Arena:
    """GMMH §3: one 230 x 650 mm training corridor with its home at one end (series 1 recall)."""
    w, h = C.GMMH_CORRIDOR_WIDTH, C.GMMH_CORRIDOR_LENGTH
    return Arena("gmmh-corridor", (Room(0.0, 0.0, w, h, _home_at_end(0.0, 0.0, w)),))


def gmmh_twin_corridors() -> Arena:
    """GMMH §5, Figure 1: two identical corridors side by side, teacher's (0) and learner's (1)."""
    w, h = C.GMMH_CORRIDOR_WIDTH, C.GMMH_CORRIDOR_LENGTH
    x1 = w + C.CORRIDOR_GAP
    return Arena(
        "gmmh-twin-corridors",
        (
            Room(0.0, 0.0, w, h, _home_at_end(0.0, 0.0, w)),
            Room(x1, 0.0, w, h, _home_at_end(x1, 0.0, w)),
        ),
    )


def gmmh_arena() -> Arena:
    """GMMH §3: the 600 x 650 mm recall arena with its home at one end."""
    w, h = C.GMMH_ARENA_WIDTH, C.GMMH_ARENA_LENGTH
    return Arena("gmmh-arena", (Room(0.0, 0.0, w, h, _home_at_end(0.0, 0.0, w)),))
