"""demonstrators: its verdict on a quick run's results document, passing and failing."""

from __future__ import annotations

from typing import Any

import pytest

from vicarious.experiments import EXPERIMENTS, make_config
from vicarious.experiments.demonstrators import MEASURED
from vicarious.report import verdict
from vicarious.runner.results import run_experiment


@pytest.fixture(scope="module")
def quick_doc() -> dict[str, Any]:
    exp = EXPERIMENTS["demonstrators"]
    return run_experiment(exp, make_config(exp, quick=True), None)


def test_the_verdict_is_n_a_even_when_every_demonstrator_fails(
    quick_doc: dict[str, Any],
) -> None:
    # n/a by design (commit 231bea8): the ≥ 19/20 success bar is ours, and the paper
    # numbers shown beside it time the papers' own demonstrators, which ours are not
    # (the teacher's speeds are even calibrated to GMMH's 540 steps), so no result here
    # can miss a paper claim; wall-building judges the wall demonstrator's completion.
    doc = dict(quick_doc, metrics={n: dict(e) for n, e in quick_doc["metrics"].items()})
    for entry in doc["metrics"].values():
        entry["succeeded"] = 0
    judged = verdict(doc)
    assert judged.level == "n/a"
    assert judged.reason.endswith("below 95 % success: " + ", ".join(MEASURED))


def test_the_verdict_says_when_every_demonstrator_meets_our_bar(
    quick_doc: dict[str, Any],
) -> None:
    doc = dict(quick_doc, metrics={n: dict(e) for n, e in quick_doc["metrics"].items()})
    for entry in doc["metrics"].values():
        entry["succeeded"] = entry["runs"]
    judged = verdict(doc)
    assert judged.level == "n/a" and "every demonstrator succeeds" in judged.reason
