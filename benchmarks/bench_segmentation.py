"""Segmentation speed: tango, rest-change and normal-change against ruptures' KernelCPD-linear."""

from __future__ import annotations

import statistics
import time
from collections.abc import Callable
from typing import Any

import numpy as np
import numpy.typing as npt
import ruptures as rpt

from vicarious.segmentation import NormalChangeSegmenter, RestChangeSegmenter, TangoSegmenter

NAME = "segmentation"

#: The stream of the goal: 10,000 samples of 4 dimensions (issue 4).
SAMPLES, DIMS = 10_000, 4
#: Goal: seconds for one fit + predict of the 10,000 x 4 stream.
GOAL_SECONDS = 0.1
#: Goal: at most this many times KernelCPD-linear's time in the same run.
GOAL_RATIO = 4.0
SEED = 20240604


def stream(seed: int = SEED) -> npt.NDArray[np.float64]:
    """Piecewise-constant 4-D stream, steps of 10-200 samples, Gaussian noise σ 0.1."""
    rng = np.random.default_rng(seed)
    rows = []
    total = 0
    while total < SAMPLES:
        length = int(rng.integers(10, 201))
        rows.append(np.repeat(rng.normal(0.0, 1.0, (1, DIMS)), length, axis=0))
        total += length
    x = np.vstack(rows)[:SAMPLES]
    return x + rng.normal(0.0, 0.1, x.shape)


def best_time(fn: Callable[[], Any], repeats: int) -> tuple[float, float]:
    """Best and median wall time of ``fn`` over ``repeats`` calls, after one warm-up."""
    fn()
    times = []
    for _ in range(repeats):
        t0 = time.perf_counter()
        fn()
        times.append(time.perf_counter() - t0)
    return min(times), statistics.median(times)


def run(quick: bool) -> dict[str, Any]:
    """Time the three on the same stream; return seconds, ratios and goal verdicts."""
    x = stream()
    repeats = 3 if quick else 10
    z = (x - x.mean(axis=0)) / x.std(axis=0)
    pen = DIMS * float(np.log(SAMPLES))  # the kernel-linear baseline's penalty

    timings = {
        "tango": best_time(lambda: TangoSegmenter().fit(x).predict(), repeats),
        "rest_change": best_time(lambda: RestChangeSegmenter().fit(x).predict(), repeats),
        # The cheap path, cutting at rests, timed on its own as well.
        "rest_change_rest_mode": best_time(
            lambda: RestChangeSegmenter(mode="rest").fit(x).predict(), repeats
        ),
        "normal_change": best_time(lambda: NormalChangeSegmenter().fit(x).predict(), repeats),
        "kernelcpd_linear": best_time(
            lambda: rpt.KernelCPD(kernel="linear", min_size=2).fit(z).predict(pen=pen), repeats
        ),
    }
    ref = timings["kernelcpd_linear"][0]
    out: dict[str, Any] = {"samples": SAMPLES, "dims": DIMS, "repeats": repeats}
    for name, (best, median) in timings.items():
        out[name] = {"best_s": round(best, 5), "median_s": round(median, 5)}
    for name in ("tango", "rest_change", "rest_change_rest_mode", "normal_change"):
        best = timings[name][0]
        out[name]["ratio_vs_kernelcpd_linear"] = round(best / ref, 3)
        out[name]["meets_goal"] = best < GOAL_SECONDS and best <= GOAL_RATIO * ref
    out["goal_seconds"], out["goal_ratio"] = GOAL_SECONDS, GOAL_RATIO
    # A few of this stream's steps lie near 0 and read as rests, but they are not set
    # apart from the moving steps, so rest-change cuts it by its changes (see docs).
    fitted = RestChangeSegmenter().fit(x)
    out["rest_change_mode"] = fitted.mode_
    out["rest_change_boundaries"] = int(fitted.boundaries_.size)
    return out
