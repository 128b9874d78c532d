"""Summary statistics shared by the experiments: mean, spread and a bootstrap interval."""

from __future__ import annotations

from collections.abc import Sequence

import numpy as np
from scipy import stats

__all__ = ["BOOTSTRAP_RESAMPLES", "summarise"]

#: Bootstrap resamples for the 95 % interval (our choice).
BOOTSTRAP_RESAMPLES = 2000


def summarise(
    values: Sequence[float], rng: np.random.Generator, level: float = 0.95
) -> dict[str, float | int]:
    """Mean, standard deviation, n and a percentile-bootstrap interval of the mean.

    With fewer than two distinct values the interval collapses onto the mean.
    """
    data = np.asarray(values, dtype=np.float64)
    if data.size == 0:
        nan = float("nan")
        return {"n": 0, "mean": nan, "std": nan, "ci_low": nan, "ci_high": nan}
    mean = float(data.mean())
    std = float(data.std(ddof=1)) if data.size > 1 else 0.0
    if np.unique(data).size < 2:
        low = high = mean
    else:
        res = stats.bootstrap(
            (data,),
            np.mean,
            confidence_level=level,
            n_resamples=BOOTSTRAP_RESAMPLES,
            method="percentile",
            rng=rng,
        )
        low, high = float(res.confidence_interval.low), float(res.confidence_interval.high)
    return {"n": int(data.size), "mean": mean, "std": std, "ci_low": low, "ci_high": high}
