"""The segmenters: faithful tango against the spec's formula, baselines, errors."""

from __future__ import annotations

import numpy as np
import numpy.typing as npt
import pytest

from vicarious.segmentation import (
    INDUCED,
    SEGMENTERS,
    SegmentationError,
    SignalSegmenter,
    TangoSegmenter,
    datasets,
    make_segmenter,
    starts_from_ends,
)


def _naive_tango(X: npt.NDArray[np.float64], n: int = 4) -> list[int]:
    """Spec §5 written out loop by loop, 0-based: k is the first sample of a new segment."""

    def c(a: int) -> float:
        w = X[a : a + n]
        return float(np.mean(np.linalg.norm(w - w.mean(axis=0), axis=1)))

    T = len(X)
    v: dict[int, float] = {}
    for k in range(n, T - n + 1):
        total = 0
        for side in (k - n, k):
            total += sum(c(side) < c(k - j) for j in range(1, n))
        v[k] = total / (2 * (n - 1))
    out = []
    for k, vk in v.items():
        local = k - 1 in v and k + 1 in v and vk > v[k - 1] and vk > v[k + 1]
        if local or vk >= 1.0:
            out.append(k)
    return out


@pytest.mark.parametrize("seed", range(5))
def test_tango_matches_the_spec_formula(seed: int) -> None:
    rng = np.random.default_rng(seed)
    X = np.repeat(rng.normal(size=(8, 3)), rng.integers(2, 9, 8), axis=0)
    X = X + rng.normal(0, 0.05, X.shape) * (seed % 2)
    assert TangoSegmenter().fit(X).predict().tolist() == _naive_tango(X)


def test_tango_cuts_clean_steps_exactly() -> None:
    X = np.repeat(np.array([[0.0, 1.0], [1.0, 1.0], [1.0, -1.0]]), 10, axis=0)
    assert TangoSegmenter().fit(X).predict().tolist() == [10, 20]


def test_signal_segmenter() -> None:
    sig = np.array([0, 0, 1, 0, -1, -1, 1, 0, 1])
    seg = SignalSegmenter().fit(sig)
    assert seg.predict().tolist() == [3, 7]
    assert seg.negative_frames_.tolist() == [4, 5]
    with pytest.raises(SegmentationError, match="-1, 0 or \\+1"):
        SignalSegmenter().fit(np.array([0, 2]))


@pytest.mark.parametrize("name", INDUCED)
def test_every_segmenter_shape(name: str) -> None:
    X, _ = datasets.robix_arm(1, n_programs=2, runs=2)
    seg = make_segmenter(name)
    assert seg is not None
    out = SEGMENTERS[name]().fit(X).predict()
    assert out.dtype == np.int64
    assert np.all(np.diff(out) > 0)
    assert out.size == 0 or (out[0] >= 1 and out[-1] <= len(X) - 1)


@pytest.mark.parametrize("name", INDUCED)
@pytest.mark.parametrize(
    ("X", "message"),
    [
        (np.zeros((0, 3)), "sample"),
        (np.zeros((1, 3)), "sample"),
        (np.zeros(20), "2-D"),
        (np.zeros((20, 2, 2)), "2-D"),
        (np.where(np.arange(40).reshape(20, 2) == 7, np.nan, 1.0), "sample 3, dimension 1"),
        (np.where(np.arange(40).reshape(20, 2) == 8, np.inf, 1.0), "finite"),
    ],
)
def test_bad_streams(name: str, X: npt.NDArray[np.float64], message: str) -> None:
    with pytest.raises(SegmentationError, match=message):
        SEGMENTERS[name]().fit(X)


def test_tango_window_longer_than_stream() -> None:
    with pytest.raises(SegmentationError, match="shorter than the two windows"):
        TangoSegmenter().fit(np.zeros((7, 2)))
    with pytest.raises(SegmentationError, match="window"):
        TangoSegmenter(window=1).fit(np.zeros((7, 2)))


def test_unknown_segmenter() -> None:
    with pytest.raises(SegmentationError, match="known: signal"):
        make_segmenter("nope")


def test_starts_from_ends() -> None:
    assert starts_from_ends([5, 9, 12], 12).tolist() == [5, 9]


def test_datasets_are_seeded_and_plausible() -> None:
    a, ta = datasets.robix_arm(7)
    b, tb = datasets.robix_arm(7)
    assert np.array_equal(a, b) and np.array_equal(ta, tb)
    assert a.shape[1] == datasets.ARM_SERVOS
    s, ts = datasets.sailboat(7)
    assert s.shape == (360, len(datasets.SAILBOAT_CHANNELS))
    assert np.array_equal(s, datasets.sailboat(7)[0])
    assert not np.array_equal(s, datasets.sailboat(8)[0])
    assert 10 < ts.size < 80 and np.all(np.diff(ts) > 0)
    with pytest.raises(SegmentationError, match="seed"):
        datasets.sailboat(-1)


def test_faithful_tango_over_segments_sailboat_proxy() -> None:
    X, truth = datasets.sailboat(0)
    pred = TangoSegmenter().fit(X).predict()
    assert pred.size > 2 * truth.size
