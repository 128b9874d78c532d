"""Our induced segmenter: a stream is cut where its mean or its agitation changes (CH §3.1 [B])."""

from __future__ import annotations

import math
from collections.abc import Callable
from typing import Any

import numpy as np
import numpy.typing as npt

from vicarious.segmentation._checks import SegmentationError, check_stream

__all__ = ["COSTS", "ChangeSegmenter", "noise_scale"]

#: Segment costs: squared error about the mean (a change of level), or
#: the Gaussian cost of mean and variance (a change of level or of agitation).
COSTS = ("mean", "normal")
#: 1.4826 × MAD estimates a Gaussian σ; first differences of white noise have σ√2.
_MAD_TO_SIGMA = 1.4826 / math.sqrt(2.0)


def noise_scale(x: npt.NDArray[np.float64], floor: float) -> npt.NDArray[np.float64]:
    """Per-dimension noise σ: MAD of first differences, floored by a share of the range.

    Steps and jumps are rare among the differences, so their median absolute value
    measures the sample-to-sample noise alone. A dimension that is exactly constant
    between jumps (quantised servo ticks, gripper commands) has a MAD of 0; the floor,
    ``floor`` × its largest deviation from its median, keeps its jumps finite. A
    dimension that never changes gets 0 and is ignored.
    """
    diffs = np.diff(x, axis=0)
    mad = np.median(np.abs(diffs - np.median(diffs, axis=0)), axis=0) * _MAD_TO_SIGMA
    spread = np.abs(x - np.median(x, axis=0)).max(axis=0)
    scale: npt.NDArray[np.float64] = np.maximum(mad, floor * spread)
    return scale


class ChangeSegmenter:
    """Cut a stream where its statistics change: Gaussian cost, BIC penalty, no count given.

    Every choice is scale-free, so that the defaults hold for data of any rate, length
    and unit (nothing in it knows our 10 Hz robot streams):

    1. Each dimension is divided by its noise σ (``noise_scale``: the MAD of first
       differences, floored at ``scale_floor`` × its spread), so that a jump means the
       same in every unit. A dimension that never changes is ignored.
    2. Binary segmentation splits a segment at the point of largest gain while the gain
       beats the BIC penalty, ``penalty_factor`` × the parameters per boundary × log
       n_samples. The default cost, ``"normal"``, is Gaussian in mean *and* variance
       (each dimension's variance floored at its noise variance; 2d + 1 parameters for
       the d dimensions that vary): a change of agitation (walking to running) counts
       as well as a change of level (a gripper starting to move). ``"mean"`` is the
       squared error about the mean (d + 1 parameters).
    3. A segment has at least ``min_size`` samples: 2, the fewest that have a variance.

    The number of boundaries is never given. It reads no rests: a demonstrator that
    stood still to signal would write its labels into the stream (spec §3).

    Args:
        penalty_factor: Multiplier of the BIC penalty.
        min_size: Shortest segment, samples.
        scale_floor: Floor of a dimension's noise σ as a share of its largest deviation.
        cost: ``"normal"`` or ``"mean"`` (see 2).

    Attributes:
        scale_: Noise σ per dimension.
        penalty_: The penalty a split had to beat.
        boundaries_: Starts of new segments, int64.
    """

    def __init__(
        self,
        *,
        penalty_factor: float = 1.0,
        min_size: int = 2,
        scale_floor: float = 0.01,
        cost: str = "normal",
    ) -> None:
        self.penalty_factor = penalty_factor
        self.min_size = min_size
        self.scale_floor = scale_floor
        self.cost = cost

    def _check(self) -> None:
        if self.cost not in COSTS:
            raise SegmentationError(f"change: cost must be one of {COSTS}, got {self.cost!r}")
        value = self.min_size
        if isinstance(value, bool) or not isinstance(value, int | np.integer) or value < 1:
            raise SegmentationError("change: min_size must be a whole number ≥ 1")
        for name in ("penalty_factor", "scale_floor"):
            number = float(getattr(self, name))
            if not math.isfinite(number) or number < 0:
                raise SegmentationError(f"change: {name} must be finite and ≥ 0")

    def fit(self, x: Any) -> ChangeSegmenter:
        """Standardise and cut; return self.

        Raises:
            SegmentationError: for a bad stream or bad settings.
        """
        self._check()
        data = check_stream(x, "change")
        n_samples = data.shape[0]
        scale = noise_scale(data, float(self.scale_floor))
        active = scale > 0
        z = data[:, active] / scale[active]
        d = max(int(active.sum()), 1)
        params = 2 * d + 1 if self.cost == "normal" else d + 1
        self.scale_ = scale
        self.penalty_ = float(self.penalty_factor) * params * math.log(n_samples)
        gain = _normal_gain if self.cost == "normal" else _mean_gain
        cuts = _binary_segmentation(z, self.penalty_, int(self.min_size), gain)
        self.boundaries_ = _enforce_min_size(cuts, n_samples, int(self.min_size))
        return self

    def predict(self) -> npt.NDArray[np.int64]:
        """The boundaries found by ``fit``."""
        return self.boundaries_.copy()


#: A split's gain: cost(a, b) − cost(a, k) − cost(k, b) for every candidate k at once,
#: from the prefix sums of z and z².
Gain = Callable[
    [npt.NDArray[np.float64], npt.NDArray[np.float64], int, int, npt.NDArray[np.int64]],
    npt.NDArray[np.float64],
]


def _mean_gain(
    c1: npt.NDArray[np.float64],
    c2: npt.NDArray[np.float64],
    a: int,
    b: int,
    k: npt.NDArray[np.int64],
) -> npt.NDArray[np.float64]:
    """Squared-error gain: the drop in the sum of squares about each segment's mean."""
    left = c1[k] - c1[a]
    right = c1[b] - c1[k]
    whole = c1[b] - c1[a]
    gain: npt.NDArray[np.float64] = (
        (left**2).sum(axis=1) / (k - a)
        + (right**2).sum(axis=1) / (b - k)
        - float((whole**2).sum()) / (b - a)
    )
    return gain


def _log_var_sum(
    s: npt.NDArray[np.float64], q: npt.NDArray[np.float64], m: npt.NDArray[np.float64]
) -> npt.NDArray[np.float64]:
    """Σ_d log(var_d + 1) of segments of m samples with sums s and q of z and z², in place."""
    s /= m  # the mean
    q /= m
    s *= s
    q -= s  # the variance
    np.maximum(q, 0.0, out=q)
    q += 1.0
    np.log(q, out=q)
    out: npt.NDArray[np.float64] = q.sum(axis=1)
    return out


def _normal_gain(
    c1: npt.NDArray[np.float64],
    c2: npt.NDArray[np.float64],
    a: int,
    b: int,
    k: npt.NDArray[np.int64],
) -> npt.NDArray[np.float64]:
    """Gaussian gain in mean and variance; the + 1 floors each variance at the noise's.

    The cost of a segment of m samples is m Σ_d log(var_d + 1). ``k`` is a run of
    consecutive candidates, so the prefix sums are read as slices, not gathered.
    """
    lo, hi = int(k[0]), int(k[-1]) + 1
    s_all, q_all = c1[b] - c1[a], c2[b] - c2[a]
    s_left, q_left = c1[lo:hi] - c1[a], c2[lo:hi] - c2[a]
    s_right, q_right = s_all - s_left, q_all - q_left
    m_left = (k - a).astype(np.float64)
    m_right = (b - k).astype(np.float64)
    whole = (b - a) * _log_var_sum(s_all[None, :], q_all[None, :], np.array([[float(b - a)]]))
    left = m_left * _log_var_sum(s_left, q_left, m_left[:, None])
    right = m_right * _log_var_sum(s_right, q_right, m_right[:, None])
    gain: npt.NDArray[np.float64] = whole[0] - left - right
    return gain


def _binary_segmentation(
    z: npt.NDArray[np.float64], penalty: float, min_size: int, gain_of: Gain = _mean_gain
) -> npt.NDArray[np.int64]:
    """Split segments at their best gain while the gain beats ``penalty``."""
    n_samples = z.shape[0]
    zero = np.zeros((1, z.shape[1]))
    c1 = np.vstack([zero, np.cumsum(z, axis=0)])
    c2 = np.vstack([zero, np.cumsum(z * z, axis=0)])
    cuts: list[int] = []
    stack = [(0, n_samples)]
    while stack:
        a, b = stack.pop()
        if b - a < 2 * min_size:
            continue
        k = np.arange(a + min_size, b - min_size + 1)
        gain = gain_of(c1, c2, a, b, k)
        best = int(np.argmax(gain))
        if gain[best] > penalty:
            split = int(k[best])
            cuts.append(split)
            stack.extend([(a, split), (split, b)])
    return np.array(sorted(cuts), dtype=np.int64)


def _enforce_min_size(
    cuts: npt.NDArray[np.int64], n_samples: int, min_size: int
) -> npt.NDArray[np.int64]:
    """Drop each cut that would leave a segment shorter than ``min_size``."""
    kept: list[int] = []
    last = 0
    for c in cuts.tolist():
        if c - last >= min_size and n_samples - c >= min_size:
            kept.append(c)
            last = c
    return np.array(kept, dtype=np.int64)
