"""Validation of the settings every CH imitator experiment shares."""

from __future__ import annotations

import math
from typing import Protocol

from vicarious.errors import ConfigError
from vicarious.execution.observe import EFFECTORS, PRIMINGS
from vicarious.execution.step import GUARDS
from vicarious.reactive import ALPHA, GAMMA

__all__ = ["ImitatorSettings", "check_imitator_settings", "check_step_options"]


class ImitatorSettings(Protocol):
    """The settings every CH imitator experiment shares (read-only, as in a frozen config)."""

    @property
    def seed(self) -> int: ...
    @property
    def runs(self) -> int: ...
    @property
    def t0(self) -> float: ...
    @property
    def rho(self) -> float: ...
    @property
    def max_time(self) -> float: ...


def check_imitator_settings(experiment: str, config: ImitatorSettings) -> None:
    """ConfigError naming the first setting of ``experiment`` that cannot be run."""
    problems = {
        "seed must be ≥ 0": config.seed < 0,
        "runs must be ≥ 1": config.runs < 1,
        "t0 must be > 0": not config.t0 > 0,
        "rho must be in (0, 1]": not 0 < config.rho <= 1,
        "max_time must be > 0": not config.max_time > 0,
    }
    for what, bad in problems.items():
        if bad:
            raise ConfigError(f"{experiment}: {what} (config {config})")


def check_step_options(
    experiment: str,
    guard: str,
    effectors: str,
    priming: str = "action",
    gamma: float = GAMMA,
    alpha: float = ALPHA,
) -> None:
    """ConfigError naming ``experiment`` for an unknown guard, effectors or priming option,
    a discount outside (0, 1] or a step size that is not positive."""
    for what, value, choices in (
        ("guard", guard, tuple(GUARDS)),
        ("effectors", effectors, EFFECTORS),
        ("priming", priming, PRIMINGS),
    ):
        if value not in choices:
            raise ConfigError(f"{experiment}: {what} must be one of {choices}, got {value!r}")
    if not 0.0 < gamma <= 1.0:
        raise ConfigError(f"{experiment}: gamma must be in (0, 1], got {gamma}")
    if not (alpha > 0.0 and math.isfinite(alpha)):
        raise ConfigError(f"{experiment}: alpha must be a positive number, got {alpha}")
