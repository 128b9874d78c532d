"""The checks every CH imitator experiment's settings share: each names what is wrong."""

from __future__ import annotations

from dataclasses import dataclass, replace

import pytest

from vicarious.errors import ConfigError
from vicarious.execution.settings import check_imitator_settings, check_step_options


@dataclass(frozen=True)
class Settings:
    seed: int = 0
    runs: int = 10
    t0: float = 600.0
    rho: float = 0.5
    max_time: float = 28800.0


def test_good_settings_pass() -> None:
    check_imitator_settings("x", Settings())
    check_step_options("x", "off", "all")


@pytest.mark.parametrize(
    ("change", "what"),
    [
        ({"seed": -1}, "seed must be ≥ 0"),
        ({"runs": 0}, "runs must be ≥ 1"),
        ({"t0": 0.0}, "t0 must be > 0"),
        ({"rho": 1.5}, "rho must be in"),
        ({"max_time": 0.0}, "max_time must be > 0"),
    ],
)
def test_each_bad_setting_is_named(change: dict[str, float], what: str) -> None:
    with pytest.raises(ConfigError, match=f"wall-building: {what}"):
        check_imitator_settings("wall-building", replace(Settings(), **change))


@pytest.mark.parametrize(
    ("args", "what"),
    [
        (("nope", "all"), "guard must be one of"),
        (("off", "nope"), "effectors must be one of"),
        (("off", "all", "nope"), "priming must be one of"),
        (("off", "all", "action", 1.5), "gamma must be in"),
        (("off", "all", "action", 0.8, 0.0), "alpha must be a positive number"),
    ],
)
def test_each_bad_step_option_is_named(args: tuple[object, ...], what: str) -> None:
    with pytest.raises(ConfigError, match=f"full-planning: {what}"):
        check_step_options("full-planning", *args)  # type: ignore[arg-type]
