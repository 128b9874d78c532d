"""The segmenters: faithful tango against the spec's formula, rest-change, baselines, errors."""

from __future__ import annotations

import numpy as np
import numpy.typing as npt
import pytest

from vicarious.segmentation import (
    INDUCED,
    SEGMENTERS,
    NormalChangeSegmenter,
    RestChangeSegmenter,
    SegmentationError,
    SignalSegmenter,
    TangoSegmenter,
    datasets,
    f1_score,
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


def test_rest_change_uses_rests_and_ignores_turns() -> None:
    go = np.r_[np.tile([0.03, -0.03, 0, 0], (8, 1)), np.tile([0.04, 0.04, 0, 0], (20, 1))]
    still = np.zeros((1, 4))
    grip = np.array([[0, 0, 0, 1.0], [0, 0, 1.0, 0]])
    X = np.vstack([go, still, grip, still] * 4 + [go])
    seg = RestChangeSegmenter().fit(X)
    step = len(go) + 4
    expected = sorted([step * i + len(go) + 1 for i in range(4)] + [step * i for i in range(1, 5)])
    assert seg.mode_ == "rest"
    assert seg.predict().tolist() == expected


def test_rest_change_cuts_changes_when_no_rests() -> None:
    X, truth = datasets.robix_arm(3)
    seg = RestChangeSegmenter().fit(X)
    assert seg.mode_ == "change"
    assert f1_score(truth, seg.predict(), 2, len(X)) >= 0.95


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


def test_the_normal_cost_finds_a_change_of_agitation_the_mean_cost_shatters() -> None:
    rng = np.random.default_rng(4)
    # Same mean, ten times the spread from sample 300: walking, then running.
    x = np.vstack([rng.normal(0, 1, (300, 3)), rng.normal(0, 10, (300, 3))])
    mean_cuts = RestChangeSegmenter(mode="change", cost="mean").fit(x).predict()
    normal_cuts = RestChangeSegmenter(mode="change").fit(x).predict()
    # In noise units the agitated half looks like a string of level changes to the
    # squared-error cost, cut over and over; the Gaussian cost sees one change.
    assert mean_cuts.size > 10
    assert normal_cuts.size == 1 and abs(int(normal_cuts[0]) - 300) <= 2
    assert np.array_equal(NormalChangeSegmenter().fit(x).predict(), normal_cuts)
    # A plain change of level is still found by both.
    y = np.vstack([rng.normal(0, 1, (200, 2)), rng.normal(8, 1, (200, 2))])
    for seg in (RestChangeSegmenter(mode="change", cost="mean"), NormalChangeSegmenter()):
        assert [abs(int(c) - 200) <= 1 for c in seg.fit(y).predict()] == [True]


def test_rest_change_modes_can_be_forced() -> None:
    x = np.zeros((60, 2))
    x[10:25, 0] = 1.0
    x[30:50, 1] = -1.0
    seg = RestChangeSegmenter(mode="rest").fit(x)
    assert seg.mode_ == "rest" and seg.predict().tolist() == [10, 30]
    assert RestChangeSegmenter(mode="change").fit(x).mode_ == "change"
    with pytest.raises(SegmentationError, match="mode"):
        RestChangeSegmenter(mode="sometimes").fit(x)
    with pytest.raises(SegmentationError, match="cost"):
        RestChangeSegmenter(cost="l1").fit(x)


def test_auto_mode_cuts_at_rests_only_when_stillness_stands_apart() -> None:
    rng = np.random.default_rng(7)
    # A robot that stops: commands far above the noise, then exactly still.
    stops = np.zeros((400, 2))
    for start in (0, 100, 200, 300):
        stops[start + 5 : start + 95] = rng.uniform(0.5, 1.0, 2) * rng.choice([-1, 1], 2)
    stops += rng.normal(0.0, 0.001, stops.shape)
    seg = RestChangeSegmenter().fit(stops)
    assert seg.mode_ == "rest" and seg.margin_share_ < 0.1
    assert seg.predict().tolist() == [5, 105, 205, 305]
    # A swinging wrist passes through the still band twice a period: many "rests",
    # but as many samples just outside the band as in it, so they are not steps.
    t = np.arange(600)
    swing = np.column_stack([np.sin(t / 2.0), 0.5 * np.sin(t / 2.0 + 0.3)])
    swing[300:] *= 4.0  # then it swings harder: the one true change
    swing += rng.normal(0.0, 0.05, swing.shape)
    seg = RestChangeSegmenter().fit(swing)
    assert seg.n_rests_ >= 3 and seg.margin_share_ > 0.1
    assert seg.mode_ == "change" and seg.predict().tolist() == [300]
    assert RestChangeSegmenter(max_margin_share=1e9).fit(swing).mode_ == "rest"
    with pytest.raises(SegmentationError, match="max_margin_share"):
        RestChangeSegmenter(max_margin_share=-1.0).fit(swing)
