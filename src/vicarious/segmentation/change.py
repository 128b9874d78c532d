"""Our induced segmenter: rests delimit steps; a stream that never rests is cut where it changes."""

from __future__ import annotations

import math
from collections.abc import Callable
from typing import Any

import numpy as np
import numpy.typing as npt

from vicarious.segmentation._checks import SegmentationError, check_stream

__all__ = ["COSTS", "MODES", "NormalChangeSegmenter", "RestChangeSegmenter", "noise_scale"]

#: How a stream is cut: by its rests when it rests often enough and stillness stands apart
#: from movement ("auto"), or always one way.
MODES = ("auto", "rest", "change")
#: Segment costs of the change mode: squared error about the mean (a change of level), or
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


class RestChangeSegmenter:
    """Cut an action stream at the ends of its rests, or else at its changes of regime.

    A plan step ends when its goal is reached (CH §3.1); a demonstrator that stops
    there leaves a rest, a stretch where every dimension is still. So:

    1. Each dimension is divided by its noise σ (``noise_scale``), so that "still" and
       "a jump" mean the same in every unit.
    2. A sample is *at rest* when every standardised |x| ≤ ``rest_level``. The rests
       delimit the steps when the stream rests at least ``min_rests`` times between
       movements *and* stillness is a state of its own: a robot or a crew that stops
       leaves a gap between still and moving, while a body-worn sensor only passes
       through the still band on its way between swings. So at most
       ``max_margin_share`` times as many samples may lie in the margin just above
       the band, rest_level < max |x| ≤ 2 rest_level, as inside it. Then a new
       segment starts where movement resumes after a rest. Changes of regime inside
       a movement (turning, slowing down) are not cut: they are how a step is
       carried out, not where it ends.
    3. Any other stream is cut where its statistics change: binary segmentation with
       a BIC penalty, ``penalty_factor`` × the parameters per boundary × log
       n_samples, in noise units (d the dimensions that vary). The default cost,
       ``"normal"``, is Gaussian in mean *and* variance (each dimension's variance
       floored at its noise variance; 2d + 1 parameters): a change of agitation
       (walking to running) counts as well as a change of level. ``"mean"`` is the
       squared error about the mean (d + 1 parameters).

    Segments shorter than ``min_size`` are merged into the one before. The number of
    boundaries is never given. Expects speeds, commands or sensor readings whose 0 means
    still, as in CH §4.1.

    Args:
        rest_level: Still-band half-width in noise σ.
        min_rests: Interior rests needed to segment by rests.
        penalty_factor: Multiplier of the BIC penalty of the change-point mode.
        min_size: Shortest segment, samples.
        scale_floor: Floor of a dimension's noise σ as a share of its largest deviation.
        mode: ``"auto"`` (rests if there are ``min_rests`` and stillness stands apart,
            else changes), ``"rest"`` or ``"change"``.
        cost: Change-mode cost, ``"normal"`` or ``"mean"`` (see 3).
        max_margin_share: Most samples in the margin above the still band, as a share
            of those inside it, for the rests to delimit steps (see 2).

    Attributes:
        scale_: Noise σ per dimension.
        mode_: ``"rest"`` or ``"change"``, how the stream was cut.
        n_rests_: Interior rests found.
        margin_share_: Samples in the margin above the still band per sample inside it.
        boundaries_: Starts of new segments, int64.
    """

    def __init__(
        self,
        *,
        rest_level: float = 4.0,
        min_rests: int = 3,
        penalty_factor: float = 1.0,
        min_size: int = 2,
        scale_floor: float = 0.01,
        mode: str = "auto",
        cost: str = "normal",
        max_margin_share: float = 0.1,
    ) -> None:
        self.rest_level = rest_level
        self.min_rests = min_rests
        self.penalty_factor = penalty_factor
        self.min_size = min_size
        self.scale_floor = scale_floor
        self.mode = mode
        self.cost = cost
        self.max_margin_share = max_margin_share

    def _check(self) -> None:
        if self.mode not in MODES:
            raise SegmentationError(f"rest-change: mode must be one of {MODES}, got {self.mode!r}")
        if self.cost not in COSTS:
            raise SegmentationError(f"rest-change: cost must be one of {COSTS}, got {self.cost!r}")
        for name in ("min_rests", "min_size"):
            value = getattr(self, name)
            if isinstance(value, bool) or not isinstance(value, int | np.integer) or value < 1:
                raise SegmentationError(f"rest-change: {name} must be a whole number ≥ 1")
        for name in ("rest_level", "penalty_factor", "scale_floor", "max_margin_share"):
            value = float(getattr(self, name))
            if not math.isfinite(value) or value < 0:
                raise SegmentationError(f"rest-change: {name} must be finite and ≥ 0")

    def fit(self, x: Any) -> RestChangeSegmenter:
        """Standardise, look for rests, cut; return self.

        Raises:
            SegmentationError: for a bad stream or bad settings.
        """
        self._check()
        data = check_stream(x, "rest-change")
        n_samples = data.shape[0]
        scale = noise_scale(data, float(self.scale_floor))
        active = scale > 0
        z = np.zeros_like(data)
        z[:, active] = data[:, active] / scale[active]
        level = float(self.rest_level)
        magnitude = np.abs(z).max(axis=1)
        rest = magnitude <= level
        margin = int(np.count_nonzero((magnitude > level) & (magnitude <= 2.0 * level)))
        self.margin_share_ = margin / max(int(rest.sum()), 1)
        # A movement resumes at t when t moves and t - 1 rests.
        onsets = np.flatnonzero(~rest[1:] & rest[:-1]) + 1
        first_move = np.flatnonzero(~rest)
        interior = int(np.sum(onsets > first_move[0])) if first_move.size else 0
        self.scale_ = scale
        self.n_rests_ = interior
        if self.mode == "auto":
            by_rests = interior >= self.min_rests and self.margin_share_ <= self.max_margin_share
        else:
            by_rests = self.mode == "rest"
        if by_rests:
            self.mode_ = "rest"
            cuts = onsets
        else:
            self.mode_ = "change"
            d = max(int(active.sum()), 1)
            params = 2 * d + 1 if self.cost == "normal" else d + 1
            penalty = float(self.penalty_factor) * params * math.log(n_samples)
            gain = _normal_gain if self.cost == "normal" else _mean_gain
            cuts = _binary_segmentation(z[:, active], penalty, int(self.min_size), gain)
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


class NormalChangeSegmenter(RestChangeSegmenter):
    """``rest-change`` held in the change mode, for streams known never to rest (IMUs).

    ``rest-change``'s margin test already sends such streams to the change mode; this
    setting skips the test and keeps segments to at least 5 samples (half a second at
    10 Hz). The same noise standardisation, Gaussian cost and BIC penalty.
    """

    # Explicit keyword settings with their defaults, as every learner here has
    # (architecture: scikit-learn's estimator shape), rather than **kwargs.
    def __init__(
        self,
        *,
        rest_level: float = 4.0,
        min_rests: int = 3,
        penalty_factor: float = 1.0,
        min_size: int = 5,
        scale_floor: float = 0.01,
        mode: str = "change",
        cost: str = "normal",
        max_margin_share: float = 0.1,
    ) -> None:
        super().__init__(
            rest_level=rest_level,
            min_rests=min_rests,
            penalty_factor=penalty_factor,
            min_size=min_size,
            scale_floor=scale_floor,
            mode=mode,
            cost=cost,
            max_margin_share=max_margin_share,
        )
