"""ClaSP (Schäfer, Ermshaus & Leser 2021) from ``aeon``, in the ``fit(x).predict()`` shape.

ClaSP is today's reference for unsupervised change-point detection in series of
repeated patterns: it scores each split by how well a k-nearest-neighbour classifier
tells the subsequences on its two sides apart. It runs here as a baseline beside our
segmenters, from aeon's implementation (the ``segment`` extra:
``pip install 'vicarious[segment]'``); nothing imports aeon until a ClaSP is fitted.

aeon's ``ClaSPSegmenter`` is univariate and must be told how many change points to
find. So a multivariate stream is reduced to its first principal component (of the
z-scored channels), and the count is a required argument: the experiment gives it the
true count, an advantage no other segmenter here gets, and says so.
"""

from __future__ import annotations

import warnings
from typing import Any

import numpy as np
import numpy.typing as npt

from vicarious.segmentation._checks import SegmentationError, check_stream

__all__ = ["ClaSPSegmenter", "first_component"]


def first_component(x: npt.NDArray[np.float64]) -> npt.NDArray[np.float64]:
    """The stream's first principal component after z-scoring each channel (1-D)."""
    if x.shape[1] == 1:
        return np.ascontiguousarray(x[:, 0])
    std = x.std(axis=0)
    z = (x - x.mean(axis=0)) / np.where(std > 0, std, 1.0)
    _, _, vt = np.linalg.svd(z, full_matrices=False)
    out: npt.NDArray[np.float64] = np.ascontiguousarray(z @ vt[0])
    return out


class ClaSPSegmenter:
    """aeon's ClaSP told the number of boundaries.

    Args:
        n_boundaries: How many change points to find (aeon's ``n_cps``), ≥ 1.
        period_length: ClaSP's window; None for aeon's ``find_dominant_window_sizes``
            of the series.

    Attributes:
        period_length_: The window used.
        boundaries_: Starts of new segments, int64.
    """

    def __init__(self, *, n_boundaries: int = 1, period_length: int | None = None) -> None:
        self.n_boundaries = n_boundaries
        self.period_length = period_length

    def fit(self, x: Any) -> ClaSPSegmenter:
        """Run ClaSP on the stream (its first principal component if multivariate).

        Raises:
            SegmentationError: for a bad stream or setting, or when aeon is missing.
        """
        n = self.n_boundaries
        if isinstance(n, bool) or not isinstance(n, int | np.integer) or n < 1:
            raise SegmentationError(f"clasp: n_boundaries must be a whole number ≥ 1, got {n!r}")
        data = check_stream(x, "clasp")
        series = first_component(data)
        try:
            from aeon.segmentation import (
                ClaSPSegmenter as AeonClaSP,
            )
            from aeon.segmentation import (
                find_dominant_window_sizes,
            )
        except ImportError as exc:
            raise SegmentationError(
                f"clasp needs aeon ({exc}): pip install 'vicarious[segment]'"
            ) from None
        period = self.period_length
        if period is None:
            period = int(find_dominant_window_sizes(series))
        if isinstance(period, bool) or not isinstance(period, int | np.integer) or period < 2:
            raise SegmentationError(f"clasp: period_length must be ≥ 2, got {period!r}")
        self.period_length_ = int(period)
        with warnings.catch_warnings():
            # aeon warns when a series is short for its window, and then finds nothing.
            warnings.simplefilter("ignore")
            found = AeonClaSP(period_length=int(period), n_cps=int(n)).fit_predict(series)
        cps = np.unique(np.asarray(found if found is not None else [], dtype=np.int64))
        self.boundaries_ = cps[(cps > 0) & (cps < len(series))]
        return self

    def predict(self) -> npt.NDArray[np.int64]:
        """The boundaries found by ``fit``."""
        return self.boundaries_.copy()
