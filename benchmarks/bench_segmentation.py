"""Segmentation speed: tango and change against ruptures' KernelCPD-linear; ClaSP's time beside."""

from __future__ import annotations

import statistics
import time
from collections.abc import Callable
from typing import Any

import numpy as np
import numpy.typing as npt
import ruptures as rpt

from vicarious.segmentation import (
    ChangeSegmenter,
    ClaSPSegmenter,
    SegmentationError,
    TangoSegmenter,
)

NAME = "segmentation"

#: The stream of the goal: 10,000 samples of 4 dimensions (issue 4).
SAMPLES, DIMS = 10_000, 4
#: Goal: seconds for one fit + predict of the 10,000 x 4 stream.
GOAL_SECONDS = 0.1
#: Goal: at most this many times KernelCPD-linear's time in the same run.
GOAL_RATIO = 4.0
SEED = 20240604


def clean(seed: int = SEED) -> npt.NDArray[np.float64]:
    """Piecewise-constant 4-D stream, steps of 10-200 samples, before noise."""
    rng = np.random.default_rng(seed)
    rows = []
    total = 0
    while total < SAMPLES:
        length = int(rng.integers(10, 201))
        rows.append(np.repeat(rng.normal(0.0, 1.0, (1, DIMS)), length, axis=0))
        total += length
    return np.vstack(rows)[:SAMPLES]


def stream(seed: int = SEED) -> npt.NDArray[np.float64]:
    """``clean`` with Gaussian noise σ 0.1."""
    x = clean(seed)
    rng = np.random.default_rng(seed + 1)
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
        "change": best_time(lambda: ChangeSegmenter().fit(x).predict(), repeats),
        "kernelcpd_linear": best_time(
            lambda: rpt.KernelCPD(kernel="linear", min_size=2).fit(z).predict(pen=pen), repeats
        ),
    }
    ref = timings["kernelcpd_linear"][0]
    out: dict[str, Any] = {"samples": SAMPLES, "dims": DIMS, "repeats": repeats}
    for name, (best, median) in timings.items():
        out[name] = {"best_s": round(best, 5), "median_s": round(median, 5)}
    for name in ("tango", "change"):
        best = timings[name][0]
        out[name]["ratio_vs_kernelcpd_linear"] = round(best / ref, 3)
        out[name]["meets_goal"] = best < GOAL_SECONDS and best <= GOAL_RATIO * ref
    out["goal_seconds"], out["goal_ratio"] = GOAL_SECONDS, GOAL_RATIO
    out["change_boundaries"] = int(ChangeSegmenter().fit(x).boundaries_.size)
    out["true_boundaries"] = int(np.count_nonzero(np.any(np.diff(clean(), axis=0) != 0, axis=1)))
    # ClaSP (aeon, the segment extra) on the same stream, told the true count: once
    # compiled (its first call compiles with numba, timed apart), then best of a few.
    n_true = out["true_boundaries"]
    try:
        t0 = time.perf_counter()
        ClaSPSegmenter(n_boundaries=n_true).fit(x[:500])
        compile_s = time.perf_counter() - t0
        clasp = best_time(lambda: ClaSPSegmenter(n_boundaries=n_true).fit(x), 1 if quick else 3)
        out["clasp"] = {
            "best_s": round(clasp[0], 3),
            "median_s": round(clasp[1], 3),
            "first_call_s": round(compile_s, 1),
            "ratio_vs_kernelcpd_linear": round(clasp[0] / ref, 1),
        }
    except SegmentationError as err:
        out["clasp"] = f"not run: {err}"
    return out
