"""The checks every CH imitator experiment's settings share: each names what is wrong."""

from __future__ import annotations

from dataclasses import dataclass, replace

import pytest

from vicarious.errors import ConfigError
from vicarious.execution.settings import check_imitator_settings


@dataclass(frozen=True)
class Settings:
    seed: int = 0
    runs: int = 10
    max_time: float = 28800.0


def test_good_settings_pass() -> None:
    check_imitator_settings("x", Settings())


@pytest.mark.parametrize(
    ("change", "what"),
    [
        ({"seed": -1}, "seed must be ≥ 0"),
        ({"runs": 0}, "runs must be ≥ 1"),
        ({"max_time": 0.0}, "max_time must be > 0"),
    ],
)
def test_each_bad_setting_is_named(change: dict[str, float], what: str) -> None:
    with pytest.raises(ConfigError, match=f"wall-building: {what}"):
        check_imitator_settings("wall-building", replace(Settings(), **change))
