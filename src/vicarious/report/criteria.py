"""The report's side of the comparison: each experiment's declared rows and verdict.

An experiment declares its comparison with the paper and its verdict beside its metrics
(``Experiment.compare``, ``Experiment.judge``, built from ``experiments.judging``). An
experiment without them gets a generic table of the paper values it declares and the
verdict "not judged".
"""

from __future__ import annotations

from typing import Any

from vicarious.experiments import EXPERIMENTS
from vicarious.runner.judging import Doc, Row, Verdict

__all__ = ["Row", "Verdict", "compare", "verdict", "verdict_over_seeds"]


def _leaves(value: Any, prefix: str = "") -> list[tuple[str, Any]]:
    if isinstance(value, dict):
        return [leaf for k, v in value.items() for leaf in _leaves(v, f"{prefix}{k}.")]
    return [(prefix.rstrip("."), value)]


def _lookup(metrics: Any, path: str) -> Any:
    for part in path.split("."):
        if not isinstance(metrics, dict) or part not in metrics:
            return None
        metrics = metrics[part]
    if isinstance(metrics, dict) and "mean" in metrics:
        return metrics["mean"]
    return metrics if isinstance(metrics, int | float | str) else None


def compare(doc: Doc) -> list[Row]:
    """The rows of ``doc``'s experiment: coded ones, or paper values matched by key path."""
    experiment = EXPERIMENTS.get(doc["experiment"])
    if experiment is not None and experiment.compare is not None:
        return experiment.compare(doc)
    return [
        Row(path, value, _lookup(doc["metrics"], path))
        for path, value in _leaves(doc.get("paper_values", {}))
        if isinstance(value, int | float | str) and path
    ]


def verdict(doc: Doc) -> Verdict:
    """The coded verdict on ``doc``, or "not judged" when no criteria are coded."""
    experiment = EXPERIMENTS.get(doc["experiment"])
    if experiment is None or experiment.judge is None:
        return Verdict("not judged", "no verdict criteria are coded for this experiment")
    try:
        return experiment.judge(doc)
    except (KeyError, IndexError, TypeError, ZeroDivisionError) as exc:
        return Verdict("not judged", f"its results lack what the criteria test ({exc!r})")


def verdict_over_seeds(docs: list[Doc]) -> Verdict | None:
    """The experiment's own verdict over several root seeds' ``docs`` (``judge_seeds``),
    or None when it has none (the report then counts the seeds' own verdicts)."""
    experiment = EXPERIMENTS.get(docs[0]["experiment"])
    if experiment is None or experiment.judge_seeds is None:
        return None
    try:
        return experiment.judge_seeds(docs)
    except (KeyError, IndexError, TypeError, ZeroDivisionError) as exc:
        return Verdict("not judged", f"its results lack what the criteria test ({exc!r})")
