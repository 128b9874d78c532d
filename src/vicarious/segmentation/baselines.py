"""Established change-point methods from ``ruptures``, in the same ``fit(x).predict()`` shape."""

from __future__ import annotations

import math
from typing import Any

import numpy as np
import numpy.typing as npt
import ruptures as rpt

from vicarious.segmentation._checks import SegmentationError, check_stream

__all__ = [
    "BottomUpSegmenter",
    "KernelLinearSegmenter",
    "KernelRbfSegmenter",
    "PeltSegmenter",
    "RupturesSegmenter",
    "WindowSegmenter",
    "starts_from_ends",
]


def starts_from_ends(ends: list[int], n_samples: int) -> npt.NDArray[np.int64]:
    """ruptures' segment ends (the last is ``n_samples``) as starts of new segments."""
    arr = np.array(sorted(set(int(e) for e in ends)), dtype=np.int64)
    return arr[(arr > 0) & (arr < n_samples)]


def _zscore(x: npt.NDArray[np.float64]) -> npt.NDArray[np.float64]:
    """Each dimension to mean 0, standard deviation 1; constant dimensions to 0."""
    std = x.std(axis=0)
    out = np.zeros_like(x)
    live = std > 0
    out[:, live] = (x[:, live] - x[:, live].mean(axis=0)) / std[live]
    return out


class RupturesSegmenter:
    """A ruptures search method with a penalty: the number of boundaries is never given.

    Every baseline sees the stream z-scored per dimension (the usual practice) and is
    stopped by a BIC-like penalty: ``penalty_factor`` × d × log n_samples for the squared-error
    and linear-kernel costs (d dimensions), ``penalty_factor`` × log n_samples for the
    rbf kernel, whose cost per sample is at most 1. One setting for every data set:
    nothing here is tuned to a data set (spec §5).

    Args:
        penalty_factor: Multiplier of the penalty above; None for the method's
            ``default_penalty_factor``.
        min_size: Shortest segment, samples (ruptures' default 2).

    Attributes:
        penalty_: The penalty used.
        boundaries_: Starts of new segments, int64.
    """

    #: Whether the cost is bounded per sample (rbf): the penalty then drops the d.
    bounded_cost = False
    #: Default ``penalty_factor``: for each method, the one of 0.03, 0.1, 0.3, 1, 3 with
    #: the best mean F1 at ±2 over the Khepera (first 800 samples), arm and sailboat
    #: streams of root seeds 1000-1002, chosen once (docs/decisions/segmentation-change.md).
    #: This favours the baselines; it is never changed per data set.
    default_penalty_factor = 0.1

    def __init__(self, *, penalty_factor: float | None = None, min_size: int = 2) -> None:
        self.penalty_factor = penalty_factor
        self.min_size = min_size
        self._n_samples = 0

    def _algorithm(self) -> Any:
        raise NotImplementedError

    def fit(self, x: Any) -> RupturesSegmenter:
        """Run the search on the z-scored stream; return self.

        Raises:
            SegmentationError: for a bad stream.
        """
        data = check_stream(x, type(self).__name__, min_samples=2 * int(self.min_size))
        n_samples, d = data.shape
        per = 1 if self.bounded_cost else d
        factor = self.default_penalty_factor if self.penalty_factor is None else self.penalty_factor
        if not math.isfinite(float(factor)) or factor <= 0:
            raise SegmentationError(f"{type(self).__name__}: penalty_factor must be > 0")
        self.penalty_ = float(factor) * per * math.log(n_samples)
        self._n_samples = n_samples
        ends = self._algorithm().fit(_zscore(data)).predict(pen=self.penalty_)
        self.boundaries_ = starts_from_ends(ends, n_samples)
        return self

    def predict(self) -> npt.NDArray[np.int64]:
        """The boundaries found by ``fit``."""
        return self.boundaries_.copy()


class KernelLinearSegmenter(RupturesSegmenter):
    """ruptures ``KernelCPD(kernel="linear")``: exact penalised search, squared-error cost."""

    def _algorithm(self) -> Any:
        return rpt.KernelCPD(kernel="linear", min_size=self.min_size)


class KernelRbfSegmenter(RupturesSegmenter):
    """ruptures ``KernelCPD(kernel="rbf")``: exact penalised search, Gaussian-kernel cost."""

    bounded_cost = True
    default_penalty_factor = 0.1

    def _algorithm(self) -> Any:
        return rpt.KernelCPD(kernel="rbf", min_size=self.min_size)


#: Longest stream ``PeltSegmenter`` searches at every sample; beyond it the candidate grid
#: thins so that it has at most this many points (ruptures' Pelt is pure Python and
#: O(n²) when boundaries are few: 11,532 samples at ``jump=1`` took over 5 minutes).
PELT_FULL_GRID = 2000


class PeltSegmenter(RupturesSegmenter):
    """ruptures ``Pelt(model="l2")``; ``jump=1`` (boundaries anywhere) up to ``PELT_FULL_GRID``
    samples, a grid of that many candidates beyond."""

    def _algorithm(self) -> Any:
        jump = max(1, -(-self._n_samples // PELT_FULL_GRID))
        return rpt.Pelt(model="l2", min_size=self.min_size, jump=jump)


class BottomUpSegmenter(RupturesSegmenter):
    """ruptures ``BottomUp(model="l2")`` with ``jump=1``: greedy merging of a fine grid."""

    default_penalty_factor = 0.3

    def _algorithm(self) -> Any:
        return rpt.BottomUp(model="l2", min_size=self.min_size, jump=1)


class WindowSegmenter(RupturesSegmenter):
    """ruptures ``Window(model="l2")``, two windows of 5 samples (``width=10``), ``jump=1``.

    ruptures' default width of 100 samples is longer than many of our steps.
    """

    default_penalty_factor = 0.03

    def _algorithm(self) -> Any:
        return rpt.Window(width=10, model="l2", min_size=self.min_size, jump=1)
