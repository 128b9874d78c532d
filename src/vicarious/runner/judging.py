"""What an experiment's comparison with the paper is made of: rows and a verdict.

Each experiment declares its own comparison (``Experiment.compare``) and verdict
(``Experiment.judge``), read from its own results and ``paper_values``; the report only
renders them. Every verdict comes from an explicit test on the results, never from a
hand-written conclusion.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Any

__all__ = ["Doc", "Row", "Verdict", "finite", "level_of", "pooled_mean", "stat_row"]


@dataclass(frozen=True)
class Row:
    """One quantity: the paper's value beside ours.

    Attributes:
        label: What is measured.
        paper: The paper's value (number or words); None when the paper gives none.
        ours: Our value (number or words); None when not measured.
        sd: Standard deviation over the runs behind ``ours``.
        ci: 95 % bootstrap interval of the mean.
        n: Runs behind ``ours``.
        headline: The row states the paper's main claim for one imitator; the report's
            overview lists every headline row of an experiment (else its first row with
            both the paper's value and ours).
    """

    label: str
    paper: float | str | None
    ours: float | str | None
    sd: float | None = None
    ci: tuple[float, float] | None = None
    n: int | None = None
    headline: bool = False


@dataclass(frozen=True)
class Verdict:
    """``level`` is reproduced, partly, not, n/a or not judged; ``reason`` says why."""

    level: str
    reason: str


Doc = dict[str, Any]


def stat_row(
    label: str, paper: float | str | None, summary: dict[str, Any], scale: float = 1.0
) -> Row:
    mean = summary.get("mean")
    if mean is None:
        return Row(label, paper, None, n=summary.get("n"))
    low, high = summary.get("ci_low"), summary.get("ci_high")
    ci = (low * scale, high * scale) if low is not None and high is not None else None
    sd = summary.get("std")
    return Row(label, paper, mean * scale, None if sd is None else sd * scale, ci, summary.get("n"))


def finite(value: Any) -> float | None:
    """``value`` as a float when it is a finite number (results write NaN as None)."""
    if isinstance(value, bool) or not isinstance(value, int | float):
        return None
    return float(value) if math.isfinite(value) else None


def pooled_mean(summaries: list[dict[str, Any]]) -> float | None:
    """The mean over every value behind several ``summarise`` results (each mean × n)."""
    pairs = [(finite(s.get("mean")), int(s.get("n") or 0)) for s in summaries]
    n = sum(k for m, k in pairs if m is not None)
    return sum(m * k for m, k in pairs if m is not None) / n if n else None


def level_of(ok: list[bool]) -> str:
    return "reproduced" if all(ok) else "partly" if any(ok) else "not"


# -- GMMH foraging series -------------------------------------------------------------
