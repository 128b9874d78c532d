"""Tables and figures from experiment results: the reproduction report."""

from __future__ import annotations

from vicarious.report.build import build_report, write_report
from vicarious.report.criteria import Row, Verdict, compare, verdict

__all__ = ["Row", "Verdict", "build_report", "compare", "verdict", "write_report"]
