"""Boundary precision, recall and F1 with one-to-one matching within a tolerance (CH §4.1)."""

from __future__ import annotations

import math
from typing import Any

import numpy as np

from vicarious.segmentation._checks import SegmentationError, check_boundaries

__all__ = ["covering", "f1_score", "f1_within_fraction", "matched_pairs", "precision_recall"]


def _check_tau(tau: int) -> int:
    if isinstance(tau, bool) or not isinstance(tau, int | np.integer) or tau < 0:
        raise SegmentationError(f"tolerance tau must be a whole number ≥ 0, got {tau!r}")
    return int(tau)


def matched_pairs(true: Any, pred: Any, tau: int, n_samples: int) -> list[tuple[int, int]]:
    """One-to-one matching of predicted to true boundaries within ``tau`` samples.

    Greedy left to right: on a line, with one tolerance for every boundary, it finds a
    largest matching (spec §5). ``tau = 0`` is CH's "exact", ``tau = 2`` its "±2".

    Args:
        true: True boundary indices (a new segment starts there), in 1..n_samples-1.
        pred: Predicted boundary indices, same convention.
        tau: Tolerance in samples, ≥ 0.
        n_samples: Length of the stream.

    Returns:
        The (true, predicted) index pairs matched.

    Raises:
        SegmentationError: for a bad tolerance or boundaries out of range.
    """
    tau = _check_tau(tau)
    t = check_boundaries(true, n_samples, "true boundaries")
    p = check_boundaries(pred, n_samples, "predicted boundaries")
    pairs: list[tuple[int, int]] = []
    i = j = 0
    while i < t.size and j < p.size:
        if abs(int(t[i]) - int(p[j])) <= tau:
            pairs.append((int(t[i]), int(p[j])))
            i += 1
            j += 1
        elif p[j] < t[i]:
            j += 1  # this prediction is too early for every true boundary left
        else:
            i += 1  # this true boundary is too early for every prediction left
    return pairs


def precision_recall(true: Any, pred: Any, tau: int, n_samples: int) -> tuple[float, float]:
    """Precision and recall (fractions in [0, 1]) of ``pred`` against ``true`` within ``tau``.

    With no prediction precision is 0 (an empty answer earns nothing) unless there is
    also no true boundary; with no true boundary recall is 1 (nothing was missed).
    """
    hits = len(matched_pairs(true, pred, tau, n_samples))
    n_true, n_pred = len(np.asarray(true)), len(np.asarray(pred))
    precision = hits / n_pred if n_pred else float(n_true == 0)
    recall = hits / n_true if n_true else 1.0
    return precision, recall


def f1_score(true: Any, pred: Any, tau: int, n_samples: int) -> float:
    """Harmonic mean of precision and recall within ``tau`` samples (0 when both are 0)."""
    p, r = precision_recall(true, pred, tau, n_samples)
    return 0.0 if p + r == 0 else 2.0 * p * r / (p + r)


def f1_within_fraction(true: Any, pred: Any, n_samples: int, fraction: float = 0.01) -> float:
    """F1 with the tolerance ``floor(fraction × n_samples)`` samples: ±1 % of length by default."""
    if not 0.0 <= fraction < 1.0 or math.isnan(fraction):
        raise SegmentationError(f"fraction must be in [0, 1), got {fraction!r}")
    return f1_score(true, pred, int(fraction * n_samples), n_samples)


def covering(true: Any, pred: Any, n_samples: int) -> float:
    """How well the predicted segments cover the true ones, in [0, 1] (1: the same).

    The covering metric of change-point evaluation (van den Burg & Williams 2020, after
    Arbelaez et al. 2011): each true segment's best Jaccard overlap with a predicted
    segment, weighted by its length. Unlike F1 it needs no tolerance, and it credits
    a boundary placed near the truth by how little it moves the segments.

    Raises:
        SegmentationError: for boundaries out of range.
    """
    t = check_boundaries(true, n_samples, "true boundaries")
    p = check_boundaries(pred, n_samples, "predicted boundaries")
    true_edges = np.concatenate([[0], t, [n_samples]])
    pred_edges = np.concatenate([[0], p, [n_samples]])
    total = 0.0
    for a, b in zip(true_edges[:-1].tolist(), true_edges[1:].tolist(), strict=True):
        # The predicted segments that overlap [a, b): from the one holding a to the one
        # holding b - 1.
        first = int(np.searchsorted(pred_edges, a, side="right")) - 1
        last = int(np.searchsorted(pred_edges, b - 1, side="right")) - 1
        best = 0.0
        for k in range(first, last + 1):
            c, d = int(pred_edges[k]), int(pred_edges[k + 1])
            best = max(best, (min(b, d) - max(a, c)) / (max(b, d) - min(a, c)))
        total += (b - a) * best
    return total / n_samples
