"""The project's exception family: every error a user can cause is a VicariousError."""

from __future__ import annotations

from numbers import Integral

__all__ = [
    "ActionError",
    "ConfigError",
    "DataError",
    "StateError",
    "VicariousError",
    "check_seed",
]


class VicariousError(Exception):
    """Base class of every error that bad input to vicarious can raise.

    The command line catches this class, prints the message on one line and
    exits with status 2.
    """


class ConfigError(VicariousError, ValueError):
    """An arena, scene or experiment configuration is invalid."""


class ActionError(VicariousError, ValueError):
    """An action passed to the world or an environment is invalid (NaN, out of range)."""


class StateError(VicariousError, ValueError):
    """A state given to ``set_state()`` does not fit the world."""


class DataError(VicariousError, ValueError):
    """A file or record on disk is malformed."""


def check_seed(seed: object, where: str) -> int:
    """``seed`` as an int if it is a whole number ≥ 0 (numpy's SeedSequence takes no other).

    Raises:
        ConfigError: naming ``where`` and the bad value.
    """
    # numpy's integer types register as numbers.Integral, so no numpy import is needed.
    if isinstance(seed, bool) or not isinstance(seed, Integral) or int(seed) < 0:
        raise ConfigError(f"{where}: seed must be a whole number ≥ 0, got {seed!r}")
    return int(seed)
