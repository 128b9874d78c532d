"""``ch-planning-operators``: Figure 7's operators learned from the CH demonstrators, and plans.

Anchors: CH §4.4 and Figure 7 (the nine operators the imitator infers); spec §7
(plan 1 = Op0 Op1 Op2 Op3; with Clear-Green deleted from Op0, plan 2 = Op4 Op8 Op1
Op2 Op3; plan 3 contains Op5 and Op7 before Op8).
"""

from __future__ import annotations

import dataclasses
import itertools
from collections.abc import Iterable
from dataclasses import dataclass
from typing import Any, Self

from vicarious.behaviours import scenario, scenario_seeds
from vicarious.demonstration import Trace, record
from vicarious.errors import ConfigError
from vicarious.experiments.base import Experiment, ExperimentResult, register
from vicarious.planning import Operator, OperatorLearner, Task, backtrack, regression_plan

__all__ = [
    "FIGURE7",
    "GOAL",
    "PlanningCHConfig",
    "figure7_operators",
    "implied_aside",
    "matches_figure7",
    "record_demonstration",
    "run",
    "segments_from_trace",
]

#: CH Figure 7: (demonstrator's step, imitator's name, preconditions, effects).
FIGURE7: tuple[tuple[str, str, tuple[str, ...], tuple[str, ...]], ...] = (
    ("Go-Green", "Op0", (), ("Nextto-Green", "Facing-Green", "Clear-Green")),
    ("Pickup-Green", "Op1", ("Nextto-Green", "Facing-Green", "Clear-Green"), ("Holding-Green",)),
    ("Go-Blue", "Op2", ("Holding-Green",), ("Holding-Green", "Near-Blue", "Clear-Blue")),
    (
        "Drop-Green",
        "Op3",
        ("Holding-Green", "Near-Blue", "Clear-Blue"),
        ("Nextto-Green", "Facing-Green", "Clear-Green", "Clear-Blue", "Near-GreenBlue-Collection"),
    ),
    (
        "Go-Red",
        "Op4",
        (),
        ("Near-Green", "Nextto-Red", "Facing-Red", "Clear-Red", "Near-GreenRed-Collection"),
    ),
    (
        "Pickup-Red",
        "Op5",
        ("Near-Green", "Nextto-Red", "Facing-Red", "Clear-Red", "Near-GreenRed-Collection"),
        ("Near-Green", "Holding-Red", "Clear-Green"),
    ),
    ("Pull-Away", "Op6", ("Near-Green", "Holding-Red", "Clear-Green"), ("Holding-Red",)),
    ("Drop-Red", "Op7", ("Holding-Red",), ("Nextto-Red", "Facing-Red", "Clear-Red")),
    (
        "Go-Green",
        "Op8",
        ("Nextto-Red", "Facing-Red"),
        ("Nextto-Green", "Facing-Green", "Clear-Green"),
    ),
)

#: The goal of CH §4.4, green next to blue: the condition only Op3 adds.
GOAL = frozenset({"Near-GreenBlue-Collection"})

_COLOURS = ("Green", "Red", "Blue")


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


def figure7_operators() -> list[Operator]:
    """Figure 7 read as spec §7 says: add = effects, delete = preconditions − effects."""
    out = []
    for _, name, pre, eff in FIGURE7:
        p, e = frozenset(pre), frozenset(eff)
        out.append(Operator(name, p, e, p - e))
    return out


def segments_from_trace(
    trace: Trace, boundaries: Iterable[int]
) -> list[tuple[frozenset[str], frozenset[str]]]:
    """(start state, end state) of each segment: segment k runs from b_k to b_{k+1} − 1.

    The boundaries may come from any segmenter (frames where a segment starts, as
    ``Trace.boundaries()`` gives them); the first segment starts at frame 0.

    Raises:
        ConfigError: for boundaries outside the trace or not increasing.
    """
    given = [int(b) for b in boundaries]
    starts = [0, *(b for b in given if b != 0)]
    if any(b <= a for a, b in itertools.pairwise(starts)) or starts[-1] >= len(trace):
        raise ConfigError(
            f"segment boundaries {given} are not increasing frames of a {len(trace)}-frame trace"
        )
    ends = [s - 1 for s in starts[1:]] + [len(trace) - 1]
    return [
        (trace.conditions_at(s), trace.conditions_at(e)) for s, e in zip(starts, ends, strict=True)
    ]


def implied_aside(conds: frozenset[str]) -> frozenset[str]:
    return frozenset(
        c for c in conds if not any(c == f"Near-{x}" and f"Nextto-{x}" in conds for x in _COLOURS)
    )


def matches_figure7(op: Operator, row: int) -> bool:
    """Whether ``op`` equals Figure 7's row ``row``, Near-X entries implied by Nextto-X aside."""
    _, _, pre, eff = FIGURE7[row]
    return (implied_aside(op.pre), implied_aside(op.add)) == (frozenset(pre), frozenset(eff))


def record_demonstration(name: str, seed: int) -> Trace:
    sc = scenario(name)
    rng, world_seed = scenario_seeds(seed)
    return record(
        sc.scene(rng), sc.demonstrator(), seed=world_seed, max_steps=sc.max_steps, scenario=name
    )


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
    repaired[0] = dataclasses.replace(ops[0], add=ops[0].add - {"Clear-Green"})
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


EXPERIMENT = register(
    Experiment(
        name="ch-planning-operators",
        paper="CH §4.4, Figure 7",
        summary="operators learned from the two CH demonstrators vs Figure 7, and the plans",
        config_type=PlanningCHConfig,
        run=run,
    )
)
