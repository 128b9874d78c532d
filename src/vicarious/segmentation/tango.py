"""The faithful induced segmenter: Ando & Lee's cohesion vote on action windows (CH §3.1.2)."""

from __future__ import annotations

from typing import Any

import numpy as np
import numpy.typing as npt
from numpy.lib.stride_tricks import sliding_window_view

from vicarious.segmentation._checks import SegmentationError, check_stream

__all__ = ["TangoSegmenter", "cohesion", "votes"]

#: Window of four samples (CH §3.1.2: "We used a window of four samples").
WINDOW = 4


def cohesion(x: npt.NDArray[np.float64], n: int) -> npt.NDArray[np.float64]:
    """c(W) of every window of ``n`` samples: mean distance to the window's centroid.

    Entry i is the window x_i..x_{i+n-1}; smaller means more cohesive (CH §3.1.2).
    """
    win = sliding_window_view(x, n, axis=0)  # (n_samples - n + 1, d, n)
    centred = win - win.mean(axis=2, keepdims=True)
    dist: npt.NDArray[np.float64] = np.sqrt((centred**2).sum(axis=1)).mean(axis=1)
    return dist


def votes(x: npt.NDArray[np.float64], n: int, epsilon: float) -> npt.NDArray[np.float64]:
    """v(k) of spec §5 for every k: NaN where the windows do not fit in the stream.

    k indexes the first sample of a would-be new segment. s_L = x_{k-n..k-1} and
    s_R = x_{k..k+n-1} each vote against the n - 1 windows t_j = x_{k-j..k-j+n-1}
    that straddle k; a vote counts when the side window is more cohesive by more than
    ``epsilon``. Defined for k in n..n_samples-n.
    """
    n_samples = x.shape[0]
    c = cohesion(x, n)
    v = np.full(n_samples + 1, np.nan)
    k = np.arange(n, n_samples - n + 1)
    left, right = c[k - n], c[k]
    total = np.zeros(k.size)
    for j in range(1, n):
        straddle = c[k - j]
        total += (left + epsilon < straddle).astype(np.float64)
        total += (right + epsilon < straddle).astype(np.float64)
    v[k] = total / (2.0 * (n - 1))
    return v[:n_samples]


class TangoSegmenter:
    """TANGO adapted to action vectors, exactly as spec §5 pins it down.

    A boundary at k (a new segment starts at sample k) when the vote v(k) is a strict
    local maximum, v(k) > v(k-1) and v(k) > v(k+1), or v(k) ≥ ``threshold``. The
    local-maximum rule is tested only where both neighbours are defined. The paper
    found this far too eager on noisy streams (Khepera precision 1 %, CH Fig. 2);
    that is reproduced, not fixed.

    Args:
        window: n, samples per window (CH §3.1.2: 4).
        epsilon: How much more cohesive a side window must be to vote (spec §5: 0).
        threshold: Votes at or above this always cut (spec §5: 1.0).
        local_max: Whether local maxima of the vote cut (spec §5: on).

    Attributes:
        votes_: v(k) for k = 0..n_samples-1, NaN where undefined.
        boundaries_: Starts of new segments, int64.
    """

    def __init__(
        self,
        *,
        window: int = WINDOW,
        epsilon: float = 0.0,
        threshold: float = 1.0,
        local_max: bool = True,
    ) -> None:
        self.window = window
        self.epsilon = epsilon
        self.threshold = threshold
        self.local_max = local_max

    def fit(self, x: Any) -> TangoSegmenter:
        """Vote on every k of the (n_samples, d) stream ``x``; return self.

        Raises:
            SegmentationError: for a bad stream, a window below 2, or a stream shorter
                than two windows.
        """
        n = self.window
        if isinstance(n, bool) or not isinstance(n, int | np.integer) or n < 2:
            raise SegmentationError(f"tango: window must be a whole number ≥ 2, got {n!r}")
        data = check_stream(x, "tango")
        if data.shape[0] < 2 * n:
            raise SegmentationError(
                f"tango: the stream has {data.shape[0]} samples, shorter than the two "
                f"windows of {n} it compares (needs ≥ {2 * n})"
            )
        v = votes(data, int(n), float(self.epsilon))
        cut = v >= self.threshold
        if self.local_max:
            inner = np.zeros_like(cut)
            inner[1:-1] = (v[1:-1] > v[:-2]) & (v[1:-1] > v[2:])  # NaN compares False
            cut |= inner
        cut[0] = False
        self.votes_ = v
        self.boundaries_: npt.NDArray[np.int64] = np.flatnonzero(cut).astype(np.int64)
        return self

    def predict(self) -> npt.NDArray[np.int64]:
        """The boundaries found by ``fit``."""
        return self.boundaries_.copy()
