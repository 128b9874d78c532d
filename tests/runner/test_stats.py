"""Summary statistics: the bootstrap interval brackets the mean and is seeded."""

from __future__ import annotations

import math

import numpy as np

from vicarious.runner.stats import summarise


def test_interval_brackets_mean_and_is_reproducible() -> None:
    data = np.random.default_rng(0).normal(10.0, 2.0, size=40)
    a = summarise(data.tolist(), np.random.default_rng(1))
    b = summarise(data.tolist(), np.random.default_rng(1))
    assert a == b
    assert a["ci_low"] < a["mean"] < a["ci_high"]
    assert a["mean"] == float(data.mean())
    assert a["n"] == 40


def test_constant_and_empty_data() -> None:
    s = summarise([3.0, 3.0, 3.0], np.random.default_rng(0))
    assert s["ci_low"] == s["ci_high"] == 3.0 and s["std"] == 0.0
    e = summarise([], np.random.default_rng(0))
    assert e["n"] == 0 and math.isnan(e["mean"])
