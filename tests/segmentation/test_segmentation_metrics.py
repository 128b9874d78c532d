"""Boundary metrics: hand cases, and agreement with ruptures.metrics.precision_recall."""

from __future__ import annotations

import numpy as np
import pytest
from ruptures.metrics import precision_recall as rpt_precision_recall

from vicarious.segmentation import (
    SegmentationError,
    covering,
    f1_score,
    f1_within_fraction,
    matched_pairs,
    precision_recall,
)


def test_exact_and_pm2_by_hand() -> None:
    true, pred = [10, 20, 30], [10, 22, 33, 50]
    assert precision_recall(true, pred, 0, 100) == (0.25, 1 / 3)
    assert precision_recall(true, pred, 2, 100) == (0.5, 2 / 3)
    assert f1_score(true, pred, 3, 100) == pytest.approx(2 * 0.75 * 1.0 / 1.75)


def test_matching_is_one_to_one() -> None:
    # Two predictions near one true boundary count once; greedy keeps the best pairing.
    assert matched_pairs([10], [9, 11], 2, 50) == [(10, 9)]
    assert matched_pairs([10, 13], [12, 14], 2, 50) == [(10, 12), (13, 14)]


def test_empty_cases() -> None:
    assert precision_recall([5], [], 2, 10) == (0.0, 0.0)
    assert precision_recall([], [], 2, 10) == (1.0, 1.0)
    assert precision_recall([], [3], 2, 10) == (0.0, 1.0)


def test_one_percent_tolerance() -> None:
    assert f1_within_fraction([500], [511], 1000) == 0.0
    assert f1_within_fraction([500], [510], 1000) == 1.0


@pytest.mark.parametrize("seed", range(20))
def test_agrees_with_ruptures(seed: int) -> None:
    rng = np.random.default_rng(seed)
    n = 1000
    # Well-separated true boundaries, so ruptures' greedy product order is also optimal.
    true = np.sort(rng.choice(np.arange(1, 100), 8, replace=False)) * 10
    pred = np.unique(np.clip(true + rng.integers(-4, 5, true.size), 1, n - 1))
    extra = rng.choice(np.arange(1, n), 3, replace=False)
    pred = np.unique(np.concatenate([pred, extra[np.min(np.abs(extra[:, None] - true), 1) > 6]]))
    for tau, margin in ((0, 1), (2, 3)):
        ours = precision_recall(true, pred, tau, n)
        theirs = rpt_precision_recall([*true.tolist(), n], [*pred.tolist(), n], margin=margin)
        assert ours == pytest.approx(theirs)


@pytest.mark.parametrize(
    ("true", "pred", "tau", "message"),
    [
        ([0], [5], 2, "out of range"),
        ([5], [10], 2, "out of range"),
        ([5], [-1], 2, "out of range"),
        ([5, 5], [3], 2, "repeat"),
        ([5], [3], -1, "tolerance"),
        ([5.5], [3], 1, "whole"),
    ],
)
def test_bad_input(true: list[float], pred: list[int], tau: int, message: str) -> None:
    with pytest.raises(SegmentationError, match=message):
        precision_recall(true, pred, tau, 10)


def test_covering_is_one_for_the_truth_and_weighs_each_true_segment_by_its_length() -> None:
    assert covering([30, 60], [30, 60], 100) == 1.0
    assert covering([], [], 10) == 1.0
    # One true segment [0, 100) found as two halves: its best overlap is one half.
    assert covering([], [50], 100) == 0.5
    # True [0, 50) and [50, 100), nothing found: each overlaps the whole stream by half.
    assert covering([50], [], 100) == 0.5
    # A boundary 10 late: [0, 50) best overlaps [0, 60) by 50/60, [50, 100) [60, 100) by 40/50.
    assert covering([50], [60], 100) == pytest.approx((50 * 50 / 60 + 50 * 40 / 50) / 100)
    with pytest.raises(SegmentationError, match="out of range"):
        covering([0], [], 10)
