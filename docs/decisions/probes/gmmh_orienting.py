"""GMMH §7's orienting, probed: spec §3's D_next against where the claw's barrier breaks.

Run from the repository root: ``.venv/bin/python docs/decisions/probes/gmmh_orienting.py``.
It prints, per D_next and root seed (≥ 1000, apart from the experiments' own), each
series' score at its first and last n, the share of training steps at which the teacher
orients, the approach-for-orient share of the unfiltered files and the orienting failures
per recall episode. D_next is set by replacing the module constant, which is what the
tree and the state vector read; nothing here is an option of the library.
"""

from __future__ import annotations

import sys

import vicarious.behaviours.foraging as behaviours
import vicarious.experiments.foraging_series as series_module
import vicarious.perception.foraging as perception
from vicarious.experiments import EXPERIMENTS
from vicarious.runner.base import make_config

PAIR = "MOVE_SLOWLY heard, ORIENT_WITH_FOOD true"


def set_d_next(metres: float) -> None:
    """Every reader of D_next: the state vector, the tree and the orient behaviour's reach."""
    perception.D_NEXT = metres
    behaviours.D_NEXT = metres
    behaviours._ORIENT_REACH = metres + 0.010
    for cached in (series_module._pool, series_module._episodes):
        cached.cache_clear()  # the training pools are kept per process


def row(series: int, seed: int) -> str:
    exp = EXPERIMENTS[f"forage-series{series}"]
    config = make_config(exp, seed=seed, beside_setup=None)
    metrics = exp.collect(config, [exp.run_task(config, key) for key in exp.tasks(config)]).metrics
    by_n = metrics["by_n"]
    first, last = by_n[min(by_n, key=int)], by_n[max(by_n, key=int)]
    orient = metrics["pool"]["orient_share"]["heard"]
    return (
        f"{series} | {seed} | {first['score']['mean']:.1f} → {last['score']['mean']:.1f} | "
        f"{100 * orient:.1f} % | {100 * last['noisy_pairs_unfiltered'].get(PAIR, 0.0):.1f} % | "
        f"{first['orienting_failures_per_episode']:.1f} → "
        f"{last['orienting_failures_per_episode']:.1f}"
    )


if __name__ == "__main__":
    seeds = [int(s) for s in sys.argv[1:]] or [1000, 1001, 1002]
    print("D_next mm | series | seed | score, first n → last n | teacher orients | "
          "approach heard, orient true | orienting failures / episode")
    for d_next in (0.050, 0.080):
        set_d_next(d_next)
        for series in (1, 2, 3, 4):
            for seed in seeds:
                print(f"{1000 * d_next:.0f} | {row(series, seed)}", flush=True)
