"""Recall decisions per second with 20 filtered training episodes loaded (GMMH §6)."""

from __future__ import annotations

import time
from typing import Any

import numpy as np

from vicarious.foraging import RecallLearner, training_pool
from vicarious.perception import StateVariant

NAME = "foraging"
#: Goal of the issue: recall decisions per second on one core.
GOAL_DECISIONS_PER_S = 20_000


def _rate(learner: RecallLearner, queries: np.ndarray, repeats: int) -> list[float]:
    rng = np.random.default_rng(0)
    rates = []
    for _ in range(repeats):
        start = time.perf_counter()
        for q in queries:
            learner.predict(q, rng)
        rates.append(len(queries) / (time.perf_counter() - start))
    return rates


def run(quick: bool) -> dict[str, Any]:
    """Load 10 complete + 10 incomplete filtered episodes; time predict() on recorded states."""
    pool = training_pool(0, 10, 10)
    figures: dict[str, Any] = {"goal_decisions_per_s": GOAL_DECISIONS_PER_S}
    n_queries = 2000 if quick else 20000
    for variant in (StateVariant.EUCLIDEAN, StateVariant.DISCRETISED):
        files = [e.experience(variant).unique() for e in pool]
        stored = np.concatenate([f.vectors for f in files])
        rng = np.random.default_rng(1)
        # Queries: stored states jittered as a recall episode would see them.
        queries = stored[rng.integers(len(stored), size=n_queries)]
        if variant is StateVariant.EUCLIDEAN:
            queries = queries + rng.normal(0.0, 0.01, size=queries.shape) * (queries > 0)
        for vote, cache in (("nearest", False), ("nearest", True), ("knn", False)):
            learner = RecallLearner(vote=vote, cache=cache).fit(files)
            learner.predict(queries[0], rng)
            rates = _rate(learner, queries, 2 if quick else 5)
            label = f"{variant.value}/{vote}" + ("/cached" if cache else "")
            figures[label] = {
                "stored_vectors": int(stored.shape[0]),
                "distinct_vectors": int(learner.vectors_.shape[0]),
                "best_decisions_per_s": round(max(rates)),
                "median_decisions_per_s": round(float(np.median(rates))),
                "meets_goal": max(rates) >= GOAL_DECISIONS_PER_S,
            }
    return figures
