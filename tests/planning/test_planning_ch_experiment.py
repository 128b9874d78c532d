"""The ``ch-planning-operators`` experiment, quick, and its verdict."""

from __future__ import annotations

import copy
from typing import Any

import pytest

from vicarious.experiments import EXPERIMENTS, make_config
from vicarious.experiments.planning_ch import PlanningCHConfig, run
from vicarious.report import verdict
from vicarious.runner.results import run_experiment


@pytest.fixture(scope="module")
def quick_doc() -> dict[str, Any]:
    exp = EXPERIMENTS["ch-planning-operators"]
    return run_experiment(exp, make_config(exp, quick=True), None)


def test_quick_run_reports_rows_and_plans() -> None:
    result = run(PlanningCHConfig(quick=True))
    m = result.metrics
    assert len(m["operators"]) == 9
    assert [k for k, v in m["row_matches"].items() if v] == [
        "Op0",
        "Op1",
        "Op4",
        "Op5",
        "Op6",
        "Op7",
    ]
    plans = m["plans_on_figure7"]
    assert plans["plan1"] == result.paper_values["plans"]["plan1"]
    assert plans["plan2"] == result.paper_values["plans"]["plan2"]
    assert plans["plan3"] == ["Op4", "Op5", "Op7", "Op8", "Op1", "Op2", "Op3"]


def test_no_row_as_in_figure_7_and_no_plan_is_not_reproduced(quick_doc: dict[str, Any]) -> None:
    doc = copy.deepcopy(quick_doc)
    m = doc["metrics"]
    m["row_matches"] = dict.fromkeys(m["row_matches"], False)
    # What the run writes when fewer than Figure 7's nine operators are learned: no plans.
    m["plans_on_learned"] = {}
    judged = verdict(doc)
    assert judged.level == "not"
    assert judged.reason.startswith("0/9 learned operator rows") and "0/3 plans" in judged.reason


def test_every_row_and_plan_as_the_paper_is_reproduced(quick_doc: dict[str, Any]) -> None:
    doc = copy.deepcopy(quick_doc)
    m = doc["metrics"]
    m["row_matches"] = dict.fromkeys(m["row_matches"], True)
    # On Figure 7's own operators the planner makes CH §4.4's plans.
    m["plans_on_learned"] = m["plans_on_figure7"]
    assert verdict(doc).level == "reproduced"
