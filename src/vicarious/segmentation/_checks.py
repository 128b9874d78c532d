"""Input checks shared by the segmenters and metrics: one exception, messages that say where."""

from __future__ import annotations

from typing import Any

import numpy as np
import numpy.typing as npt

__all__ = ["SegmentationError", "check_boundaries", "check_stream"]


class SegmentationError(ValueError):
    """Bad input to a segmenter or a metric: the message names what is wrong and where."""


def check_stream(x: Any, who: str, *, min_samples: int = 2) -> npt.NDArray[np.float64]:
    """Return ``x`` as a finite (T, d) float64 array with T ≥ ``min_samples`` and d ≥ 1.

    Raises:
        SegmentationError: for a non-2-D, empty, too short or non-finite stream,
            naming ``who`` and the first bad sample.
    """
    try:
        arr = np.asarray(x, dtype=np.float64)
    except (TypeError, ValueError) as exc:
        raise SegmentationError(f"{who}: the stream is not numeric ({exc})") from None
    if arr.ndim != 2:
        raise SegmentationError(
            f"{who}: the stream must be 2-D (samples, dimensions), got shape {arr.shape}"
        )
    if arr.shape[1] < 1:
        raise SegmentationError(f"{who}: the stream has no dimensions (shape {arr.shape})")
    if arr.shape[0] < min_samples:
        raise SegmentationError(
            f"{who}: the stream has {arr.shape[0]} sample(s); at least {min_samples} are needed"
        )
    bad = ~np.isfinite(arr)
    if bad.any():
        row, col = (int(v) for v in np.argwhere(bad)[0])
        raise SegmentationError(
            f"{who}: the stream holds {arr[row, col]} at sample {row}, dimension {col}; "
            "every value must be finite"
        )
    return arr


def check_boundaries(b: Any, n_samples: int, who: str) -> npt.NDArray[np.int64]:
    """Return boundary indices ``b`` as a sorted unique int64 array inside [1, n_samples - 1].

    Raises:
        SegmentationError: for non-integer, out-of-range or repeated indices.
    """
    arr = np.asarray(b)
    if arr.ndim != 1:
        raise SegmentationError(f"{who}: boundaries must be a 1-D list, got shape {arr.shape}")
    whole = np.issubdtype(arr.dtype, np.integer)
    if arr.size and not whole and not (np.all(np.isfinite(arr)) and np.all(arr == np.round(arr))):
        raise SegmentationError(f"{who}: boundaries must be whole sample indices")
    out = arr.astype(np.int64)
    if out.size:
        bad = (out < 1) | (out > n_samples - 1)
        if bad.any():
            first = int(out[np.flatnonzero(bad)[0]])
            raise SegmentationError(
                f"{who}: boundary {first} is out of range; a new segment can start only at "
                f"samples 1..{n_samples - 1} of a {n_samples}-sample stream"
            )
        if np.unique(out).size != out.size:
            raise SegmentationError(f"{who}: boundaries repeat an index")
    return np.sort(out)
