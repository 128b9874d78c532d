"""Reactive-module speed: Watkins Q(λ) updates per second on the 6-dim sector task, one core."""

from __future__ import annotations

import statistics
import time
from typing import Any

import numpy as np

from vicarious.reactive import WatkinsQLambda

NAME = "reactive"

#: Goal of issue 5: TD updates per second for the 6-dim task.
GOAL_UPDATES_PER_S = 100_000
#: Seed of the input stream and the learner.
SEED = 20240601


def stream(n: int, graded: bool = True) -> tuple[list[np.ndarray], list[float]]:
    """6-dim sector inputs (30 % non-zero: graded in (0, 1], or 1) and rare rewards, like
    GoToGreen-v0's."""
    rng = np.random.default_rng(SEED)
    seen = rng.random((n, 6)) < 0.3
    grade = rng.random((n, 6)) if graded else np.ones((n, 6))
    xs = list(np.where(seen, np.maximum(grade, 1e-3), 0.0))
    rs = np.where(rng.random(n) < 0.01, 1.0, 0.0).tolist()
    return xs, rs


def time_updates(n: int, vl_module: bool = True) -> float:
    """Updates per second of ``step`` over ``n`` inputs (one episode, no terminal).

    ``vl_module``: the ``vl-curves`` module (graded input, φ = x); otherwise binary input
    with φ = [1, x], the execution modules' form.
    """
    xs, rs = stream(n, graded=vl_module)
    agent = WatkinsQLambda(6, 3, bias=not vl_module, seed=SEED)
    agent.start(xs[0])
    step = agent.step
    t0 = time.perf_counter()
    for k in range(1, n):
        step(rs[k], xs[k])
    return (n - 1) / (time.perf_counter() - t0)


def run(quick: bool) -> dict[str, Any]:
    """Best and median of a few timed repeats."""
    n, repeats = (20_000, 3) if quick else (200_000, 5)
    time_updates(2_000)  # warm-up
    rates = [time_updates(n) for _ in range(repeats)]
    affine = [time_updates(n, vl_module=False) for _ in range(repeats)]
    best = max(rates)
    return {
        "updates_per_repeat": n,
        "best_updates_per_s": round(best, 1),
        "median_updates_per_s": round(statistics.median(rates), 1),
        "binary_bias_best_updates_per_s": round(max(affine), 1),
        "goal_updates_per_s": GOAL_UPDATES_PER_S,
        "meets_goal": best >= GOAL_UPDATES_PER_S,
    }
