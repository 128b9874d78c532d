"""Validation of the settings every CH imitator experiment shares."""

from __future__ import annotations

from typing import Protocol

from vicarious.errors import ConfigError

__all__ = ["ImitatorSettings", "check_imitator_settings"]


class ImitatorSettings(Protocol):
    """The settings every CH imitator experiment shares (read-only, as in a frozen config)."""

    @property
    def seed(self) -> int: ...
    @property
    def runs(self) -> int: ...
    @property
    def max_time(self) -> float: ...


def check_imitator_settings(experiment: str, config: ImitatorSettings) -> None:
    """ConfigError naming the first setting of ``experiment`` that cannot be run."""
    problems = {
        "seed must be ≥ 0": config.seed < 0,
        "runs must be ≥ 1": config.runs < 1,
        "max_time must be > 0": not config.max_time > 0,
    }
    for what, bad in problems.items():
        if bad:
            raise ConfigError(f"{experiment}: {what} (config {config})")
