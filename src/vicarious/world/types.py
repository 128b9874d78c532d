"""Enumerations of the world: colours, object kinds, food types and gripper states."""

from __future__ import annotations

from enum import Enum, IntEnum
from typing import TypeVar

from vicarious.errors import ConfigError

__all__ = ["Arm", "Colour", "Fingers", "FoodType", "Kind", "parse_enum"]

E = TypeVar("E", bound=Enum)


class Colour(IntEnum):
    """Colour of an object; the order also fixes how collection names are spelt."""

    GREEN = 0
    RED = 1
    BLUE = 2
    YELLOW = 3
    WHITE = 4
    ORANGE = 5
    BLACK = 6

    @property
    def title(self) -> str:
        """The colour as it appears in condition names, e.g. ``Green``."""
        return self.name.capitalize()


class Kind(IntEnum):
    """What an object is: a CH building block or a GMMH food item."""

    BLOCK = 0
    FOOD = 1


class FoodType(IntEnum):
    """GMMH §4 food types; blocks have no food type."""

    LIFTABLE = 0
    PUSHABLE = 1
    POISONOUS = 2


class Arm(IntEnum):
    """Height of the gripper arm."""

    DOWN = 0
    UP = 1


class Fingers(IntEnum):
    """State of the gripper fingers; HOLDING means closed on an object."""

    OPEN = 0
    CLOSED = 1
    HOLDING = 2


def parse_enum(enum: type[E], value: object, where: str) -> E:
    """Turn ``value`` (a member, its name in any case, or its integer) into a member.

    Raises:
        ConfigError: naming ``where`` and the allowed names when ``value`` is unknown.
    """
    if isinstance(value, enum):
        return value
    if isinstance(value, str):
        try:
            return enum[value.strip().upper()]
        except KeyError:
            pass
    elif isinstance(value, int) and not isinstance(value, bool):
        try:
            return enum(value)
        except ValueError:
            pass
    allowed = ", ".join(m.name.lower() for m in enum)
    raise ConfigError(f"{where}: unknown {enum.__name__.lower()} {value!r} (allowed: {allowed})")
