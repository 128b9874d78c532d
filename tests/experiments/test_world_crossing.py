"""world-crossing: a world check with numbers that can be reasoned about."""

from __future__ import annotations

import dataclasses

import pytest

from vicarious.errors import ConfigError
from vicarious.experiments import EXPERIMENTS, make_config, world_crossing
from vicarious.experiments.world_crossing import WorldCrossingConfig, run
from vicarious.report import verdict
from vicarious.runner.results import run_experiment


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


def test_the_verdict_is_n_a_whether_or_not_the_crossings_reach_their_goals() -> None:
    # n/a by design: neither paper reports crossing times or crossings (a check of our
    # world), so no result can miss a paper claim; the reason still names the misses.
    exp = EXPERIMENTS["world-crossing"]
    doc = run_experiment(exp, make_config(exp, quick=True), None)
    for entry in doc["metrics"].values():
        entry["reached"] = entry["runs"]
    passed = verdict(doc)
    assert passed.level == "n/a" and passed.reason.endswith("every crossing reached its goal")
    for entry in doc["metrics"].values():
        entry["reached"] = 0
    failed = verdict(doc)
    assert failed.level == "n/a"
    assert failed.reason.endswith("missed goals in " + ", ".join(world_crossing.ARENAS))
