"""``ch-planning-operators``: Figure 7's operators learned from the CH demonstrators, and plans.

Anchors: CH §4.4 and Figure 7 (the nine operators the imitator infers); spec §7
(plan 1 = Op0 Op1 Op2 Op3; with Clear-Green deleted from Op0, plan 2 = Op4 Op8 Op1
Op2 Op3; plan 3 contains Op5 and Op7 before Op8).
"""

from __future__ import annotations

import dataclasses
from dataclasses import dataclass
from typing import Any, Self

from vicarious.errors import ConfigError
from vicarious.execution.ch_task import (
    FIGURE7,
    GOAL,
    figure7_operators,
    matches_figure7,
    record_demonstration,
    segments_from_trace,
)
from vicarious.planning import Operator, OperatorLearner, Task, backtrack, regression_plan
from vicarious.runner.base import Experiment, ExperimentResult, register
from vicarious.runner.judging import Doc, Row, Verdict, level_of

__all__ = ["PlanningCHConfig", "run"]


@dataclass(frozen=True)
class PlanningCHConfig:
    """Settings of ``ch-planning-operators``."""

    seed: int = 0
    """Root seed of the first recording of each demonstrator (``scenario_seeds``)."""
    quick: bool = False
    """Shrink the experiment for tests: one recording per demonstrator."""
    recordings: int = 10
    """Recordings per demonstrator (seeds seed … seed + recordings − 1), for row match rates."""

    def scaled(self) -> Self:
        """The config after the quick flag: the fields hold what the run used."""
        return dataclasses.replace(self, recordings=1) if self.quick else self


def _learn(seed: int) -> tuple[tuple[Operator, ...], list[str]]:
    segments, labels = [], []
    for name in ("ch-demo1", "ch-demo2"):
        trace = record_demonstration(name, seed)
        starts = [0, *trace.boundaries()]
        segments += segments_from_trace(trace, trace.boundaries())
        labels += [trace.label_at(s) for s in starts]
    return OperatorLearner().fit(segments).operators_, labels


def _row(op: Operator) -> dict[str, Any]:
    return {"name": op.name, "pre": sorted(op.pre), "effects": sorted(op.add)}


def _plans(ops: list[Operator]) -> dict[str, Any]:
    """The faithful planner's plan sequence of CH §4.4 on the operator set ``ops``."""
    out: dict[str, Any] = {}
    plan1 = regression_plan(Task.of(ops, (), GOAL))
    out["plan1"] = None if plan1 is None else list(plan1.names)
    repaired = list(ops)
    repaired[0] = ops[0].replace(add=ops[0].add - {"Clear-Green"})
    plan2 = regression_plan(Task.of(repaired, (), GOAL))
    out["plan2"] = None if plan2 is None else list(plan2.names)
    after_op0 = repaired[0].add | {"Near-Green"}
    from_state = regression_plan(Task.of(repaired, after_op0, GOAL))
    out["plan2_from_state_after_op0"] = None if from_state is None else list(from_state.names)
    if plan2 is not None and len(plan2) > 1:
        # Op4 ran, its effects hold; the next step fails: backtrack below it (CH §3.6).
        plan3 = backtrack(plan2, 1, plan2.operators[0].add, repaired)
        out["plan3"] = None if plan3 is None else [plan2.names[0], *plan3.names]
    return out


def run(config: PlanningCHConfig) -> ExperimentResult:
    """Record both demonstrators, learn the operators, compare with Figure 7, and plan."""
    if config.recordings < 1:
        raise ConfigError(f"ch-planning-operators: recordings {config.recordings} is below 1")
    n = 1 if config.quick else config.recordings
    records = []
    match_counts = [0] * len(FIGURE7)
    first: tuple[Operator, ...] = ()
    labels: list[str] = []
    for k in range(n):
        ops, labs = _learn(config.seed + k)
        if k == 0:
            first, labels = ops, labs
        match = [i < len(ops) and matches_figure7(ops[i], i) for i in range(len(FIGURE7))]
        match_counts = [c + int(m) for c, m in zip(match_counts, match, strict=True)]
        records.append(
            {
                "condition": "learned",
                "seed": config.seed + k,
                "n_operators": len(ops),
                "rows_matching": [FIGURE7[i][1] for i, m in enumerate(match) if m],
            }
        )
    table = [_row(op) | {"step": lab} for op, lab in zip(first, labels, strict=False)]
    learned_plans = _plans(list(first)) if len(first) == len(FIGURE7) else {}
    metrics = {
        "operators": table,
        "row_matches": {
            FIGURE7[i][1]: i < len(first) and matches_figure7(first[i], i)
            for i in range(len(FIGURE7))
        },
        "row_match_rate": {FIGURE7[i][1]: c / n for i, c in enumerate(match_counts)},
        "recordings": n,
        "plans_on_figure7": _plans(figure7_operators()),
        "plans_on_learned": learned_plans,
    }
    paper = {
        "operators": [
            {"step": s, "name": nm, "pre": sorted(p), "effects": sorted(e)}
            for s, nm, p, e in FIGURE7
        ],
        "plans": {
            "plan1": ["Op0", "Op1", "Op2", "Op3"],
            "plan2": ["Op4", "Op8", "Op1", "Op2", "Op3"],
            "plan3": "contains Op5 and Op7 before Op8 (minimal: Op4 Op5 Op7 Op8 Op1 Op2 Op3)",
        },
    }
    return ExperimentResult(metrics=metrics, paper_values=paper, records=records)


# -- the comparison with the paper (report) ----------------------------------------


_SPEC_PLANS = {
    "plan1": "Op0 Op1 Op2 Op3",
    "plan2": "Op4 Op8 Op1 Op2 Op3",
    "plan3": "Op4 Op5 Op7 Op8 Op1 Op2 Op3",
}


def _ops_rows(doc: Doc) -> list[Row]:
    m = doc["metrics"]
    rows = [
        Row(
            f"Figure 7 row {name} (implied Near-X aside)",
            "as in Figure 7",
            "matches" if ok else "differs",
        )
        for name, ok in m["row_matches"].items()
    ]
    for key, target in _SPEC_PLANS.items():
        for where in ("plans_on_figure7", "plans_on_learned"):
            got = " ".join(m[where][key]) if m[where].get(key) else "none"
            rows.append(Row(f"{key} on {where[9:]} operators", target, got))
    return rows


def _ops_verdict(doc: Doc) -> Verdict:
    """Judged on the learned operators alone: their rows and the plans made from them."""
    m = doc["metrics"]
    rows = [bool(v) for v in m["row_matches"].values()]
    plans = [" ".join(m["plans_on_learned"].get(k) or []) == t for k, t in _SPEC_PLANS.items()]
    return Verdict(
        level_of(rows + plans),
        f"{sum(rows)}/{len(rows)} learned operator rows as in Figure 7; "
        f"{sum(plans)}/{len(plans)} plans on the learned operators as CH §4.4 describes them "
        "(plan 2 from the empty state)",
    )


EXPERIMENT = register(
    Experiment(
        compare=_ops_rows,
        judge=_ops_verdict,
        name="ch-planning-operators",
        paper="CH §4.4, Figure 7",
        summary="operators learned from the two CH demonstrators vs Figure 7, and the plans",
        config_type=PlanningCHConfig,
        run=run,
    )
)
