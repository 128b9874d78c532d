"""Segmentation from the demonstrator's own signals (CH §3.1.1)."""

from __future__ import annotations

from typing import Any

import numpy as np
import numpy.typing as npt

from vicarious.segmentation._checks import SegmentationError, check_stream

__all__ = ["SignalSegmenter"]


class SignalSegmenter:
    """Boundaries where the demonstrator said a step was done.

    The input is the demonstrator's signal as a (T,) or (T, 1) array over {-1, 0, +1}:
    +1 at the frame that completes a step, -1 while it is somewhere to avoid (CH §3.1.1).
    A new segment starts at t + 1 after each +1 at t (a +1 on the last frame ends the
    stream and starts nothing). Negative signals do not cut; they are kept as
    annotations in ``negative_frames_``.

    Attributes:
        boundaries_: Starts of new segments, int64, in 1..n_samples-1.
        negative_frames_: Frames that carry a -1 signal, int64.
        n_samples_: n_samples.
    """

    def fit(self, x: Any) -> SignalSegmenter:
        """Read the signal ``x``; return self.

        Raises:
            SegmentationError: for a stream that is not one column of -1/0/+1 values.
        """
        arr = np.asarray(x)
        if arr.ndim == 1:
            arr = arr[:, None]
        sig = check_stream(arr, "signal segmenter", min_samples=1)
        if sig.shape[1] != 1:
            raise SegmentationError(
                f"signal segmenter: the signal must be one column, got shape {sig.shape}"
            )
        values = sig[:, 0]
        bad = ~np.isin(values, (-1.0, 0.0, 1.0))
        if bad.any():
            row = int(np.flatnonzero(bad)[0])
            raise SegmentationError(
                f"signal segmenter: sample {row} holds {values[row]}; signals are -1, 0 or +1"
            )
        n = values.shape[0]
        starts = np.flatnonzero(values == 1.0) + 1
        self.boundaries_: npt.NDArray[np.int64] = starts[starts < n].astype(np.int64)
        self.negative_frames_: npt.NDArray[np.int64] = np.flatnonzero(values == -1.0).astype(
            np.int64
        )
        self.n_samples_ = n
        return self

    def predict(self) -> npt.NDArray[np.int64]:
        """The boundaries found by ``fit``."""
        return self.boundaries_.copy()
