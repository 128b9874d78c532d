"""world-crossing: a world check with numbers that can be reasoned about."""

from __future__ import annotations

import dataclasses

import pytest

from vicarious.errors import ConfigError
from vicarious.experiments import world_crossing
from vicarious.experiments.world_crossing import WorldCrossingConfig, run


def test_noise_free_crossing_takes_distance_over_speed() -> None:
    result = run(WorldCrossingConfig(quick=True, motor_noise=0.0, heading_spread_deg=0.0))
    for name in world_crossing.ARENAS:
        m = result.metrics[name]
        assert m["reached"] == m["runs"]
        # Straight at constant speed: it stops within 2 cm of the goal.
        expected = (m["straight_m"] - 0.02) / 0.04
        assert m["seconds"]["mean"] == pytest.approx(expected, abs=0.15)
        assert m["seconds"]["std"] == pytest.approx(0.0, abs=1e-9)


def test_same_seed_same_records_different_seed_different() -> None:
    cfg = WorldCrossingConfig(quick=True)
    a, b = run(cfg), run(cfg)
    assert a.records == b.records
    c = run(dataclasses.replace(cfg, seed=1))
    assert c.records != a.records


def test_bad_config() -> None:
    with pytest.raises(ConfigError):
        run(WorldCrossingConfig(speed=0.5))
