"""The ``ch-planning-operators`` experiment, quick."""

from __future__ import annotations

from vicarious.experiments.planning_ch import PlanningCHConfig, run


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
