"""The report's data: sections of rows and verdicts, and how a row's difference is shown."""

from __future__ import annotations

import math
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

from vicarious.report.criteria import Row, Verdict

__all__ = ["Report", "Section", "difference", "number"]


@dataclass
class Section:
    """One experiment in the report.

    Attributes:
        name: The experiment.
        paper: Which paper result it reproduces.
        did: What the paper did.
        found: What the paper found.
        config: Our configuration (root seed 0's).
        seeds: Root seeds run.
        rows: Paper beside ours; with several root seeds, ours is the mean over them.
        verdict: The coded verdict.
        figures: PNG files in the report directory.
        status: ``done`` or what is missing.
        runtime_s: Task seconds summed over root seeds.
    """

    name: str
    paper: str
    did: str
    found: str
    config: dict[str, Any]
    seeds: list[int]
    rows: list[Row]
    verdict: Verdict
    figures: list[Path] = field(default_factory=list)
    status: str = "done"
    runtime_s: float = 0.0


@dataclass
class Report:
    """The whole report: sections, §9 numbers nobody ran, and whether the run was quick."""

    sections: list[Section]
    not_run: list[tuple[str, str, str, str]]
    quick: bool


def number(value: Any) -> float | None:
    """``value`` as a finite float, or None for words, booleans and NaN."""
    if isinstance(value, bool) or not isinstance(value, int | float):
        return None
    return float(value) if math.isfinite(value) else None


def _share(value: Any) -> float | None:
    if isinstance(value, str) and value.count("/") == 1:
        top, bottom = value.split("/")
        if top.strip().isdigit() and bottom.strip().isdigit() and int(bottom) > 0:
            return 100.0 * int(top) / int(bottom)
    return None


def difference(row: Row) -> str:
    """Ours − paper where both are numbers (or shares "a/b", in percentage points)."""
    p, o = number(row.paper), number(row.ours)
    if p is not None and o is not None:
        return f"{o - p:+.3g}"
    ps, os_ = _share(row.paper), _share(row.ours)
    if ps is not None and os_ is not None:
        return f"{os_ - ps:+.0f} pp"
    return ""
