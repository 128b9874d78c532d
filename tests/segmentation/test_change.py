"""Our induced segmenter, ``change``: Gaussian cost, BIC penalty, never told the count."""

from __future__ import annotations

import numpy as np
import pytest

from vicarious.segmentation import (
    ChangeSegmenter,
    SegmentationError,
    datasets,
    f1_score,
)


def test_it_cuts_the_arm_proxy_at_its_moves() -> None:
    X, truth = datasets.robix_arm(3)
    assert f1_score(truth, ChangeSegmenter().fit(X).predict(), 2, len(X)) >= 0.95


def test_the_normal_cost_finds_a_change_of_agitation_the_mean_cost_shatters() -> None:
    rng = np.random.default_rng(4)
    # Same mean, ten times the spread from sample 300: walking, then running.
    x = np.vstack([rng.normal(0, 1, (300, 3)), rng.normal(0, 10, (300, 3))])
    mean_cuts = ChangeSegmenter(cost="mean").fit(x).predict()
    normal_cuts = ChangeSegmenter().fit(x).predict()
    # In noise units the agitated half looks like a string of level changes to the
    # squared-error cost, cut over and over; the Gaussian cost sees one change.
    assert mean_cuts.size > 10
    assert normal_cuts.size == 1 and abs(int(normal_cuts[0]) - 300) <= 2
    # A plain change of level is still found by both.
    y = np.vstack([rng.normal(0, 1, (200, 2)), rng.normal(8, 1, (200, 2))])
    for seg in (ChangeSegmenter(cost="mean"), ChangeSegmenter()):
        assert [abs(int(c) - 200) <= 1 for c in seg.fit(y).predict()] == [True]


def test_the_same_stream_in_other_units_gives_the_same_cuts() -> None:
    X, _ = datasets.robix_arm(5)
    cuts = ChangeSegmenter().fit(X).predict()
    assert np.array_equal(ChangeSegmenter().fit(X * 0.017 + 3.0).predict(), cuts)


def test_a_stream_that_never_changes_has_no_boundary() -> None:
    seg = ChangeSegmenter().fit(np.ones((50, 3)))
    assert seg.predict().size == 0 and np.all(seg.scale_ == 0.0)


def test_a_larger_penalty_never_adds_a_boundary() -> None:
    X, _ = datasets.sailboat(2)
    counts = [ChangeSegmenter(penalty_factor=f).fit(X).predict().size for f in (0.5, 1, 2, 4)]
    assert counts == sorted(counts, reverse=True)


@pytest.mark.parametrize(
    ("kwargs", "what"),
    [
        ({"cost": "l1"}, "cost"),
        ({"min_size": 0}, "min_size"),
        ({"min_size": 2.5}, "min_size"),
        ({"penalty_factor": -1.0}, "penalty_factor"),
        ({"scale_floor": float("nan")}, "scale_floor"),
    ],
)
def test_bad_settings_are_named(kwargs: dict[str, object], what: str) -> None:
    with pytest.raises(SegmentationError, match=what):
        ChangeSegmenter(**kwargs).fit(np.zeros((20, 2)))  # type: ignore[arg-type]
