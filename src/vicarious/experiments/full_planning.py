"""``full-planning``: CH §4.4 — watch two demonstrators, then plan, learn, fail, repair, succeed."""

from __future__ import annotations

from dataclasses import dataclass
from typing import Any, Protocol

import numpy as np

from vicarious.demonstration import RecordingWorld, Trace
from vicarious.errors import ConfigError
from vicarious.execution import (
    MAX_TIME,
    RHO,
    T0,
    Imitator,
    ImitatorOutcome,
    observe,
    record_run,
)
from vicarious.experiments.base import Experiment, ExperimentResult, register
from vicarious.experiments.planning_ch import FIGURE7, GOAL, implied_aside, record_demonstration
from vicarious.experiments.stats import summarise
from vicarious.world import Colour, World, WorldConfig, ch_demo2_scene

__all__ = [
    "FIGURE7",
    "FullPlanningConfig",
    "ImitatorSettings",
    "check_imitator_settings",
    "distinct_plans",
    "figure7_rows",
    "plan_targets",
    "record_imitator_run",
    "run",
]

#: The colours the imitator's modules see.
COLOURS = (Colour.GREEN, Colour.RED, Colour.BLUE)


@dataclass(frozen=True)
class FullPlanningConfig:
    """Settings of ``full-planning``."""

    seed: int = 0
    """Root seed: demonstrations, test scenes and the modules' exploration."""
    quick: bool = False
    """Shrink for tests: 2 runs, a 1-hour cap."""
    runs: int = 10
    """Imitator runs (CH §4.4: 10)."""
    t0: float = T0
    """Initial operator timeout, simulated seconds (spec §7)."""
    rho: float = RHO
    """Timeout factor per newly true effect (spec §7)."""
    max_time: float = MAX_TIME
    """A run gives up after this many simulated seconds."""

    @property
    def n_runs(self) -> int:
        """Runs after the quick flag."""
        return min(self.runs, 2) if self.quick else self.runs


def figure7_rows(observed_ops: Any, sources: dict[str, tuple[str, str]]) -> list[dict[str, Any]]:
    """Our operator table beside Figure 7, row by row (implied Near-X set aside)."""
    rows = []
    for op, (step, _name, pre, eff) in zip(observed_ops, FIGURE7, strict=False):
        ours_pre, ours_eff = implied_aside(op.pre), implied_aside(op.add)
        rows.append(
            {
                "operator": op.name,
                "from": sources[op.name][1],
                "paper_step": step,
                "preconditions": sorted(op.pre),
                "effects": sorted(op.add),
                "pre_matches": ours_pre == frozenset(pre),
                "effects_match": ours_eff == frozenset(eff),
                "extra_pre": sorted(ours_pre - frozenset(pre)),
                "missing_pre": sorted(frozenset(pre) - ours_pre),
                "extra_effects": sorted(ours_eff - frozenset(eff)),
                "missing_effects": sorted(frozenset(eff) - ours_eff),
            }
        )
    return rows


def distinct_plans(plans: tuple[tuple[str, ...], ...]) -> list[tuple[str, ...]]:
    """The plans with consecutive repeats (retries of the same plan) folded together."""
    out: list[tuple[str, ...]] = []
    for plan in plans:
        if not out or out[-1] != plan:
            out.append(plan)
    return out


def plan_targets(
    plans: tuple[tuple[str, ...], ...], first_deletion: tuple[str, tuple[str, ...]] | None
) -> dict[str, bool]:
    """Spec §7's targets on a run's sequence of distinct plans and its first repair."""
    seq = distinct_plans(plans)
    first = seq[0] if seq else ()
    second = seq[1] if len(seq) > 1 else ()
    final = seq[-1] if seq else ()

    def before(plan: tuple[str, ...], a: str, b: str) -> bool:
        return a in plan and b in plan and plan.index(a) < plan.index(b)

    return {
        "plan1_is_op0_op1_op2_op3": first == ("Op0", "Op1", "Op2", "Op3"),
        "first_repair_deletes_clear_green_from_op0": first_deletion == ("Op0", ("Clear-Green",)),
        "plan2_begins_op4_uses_op8": bool(second) and second[0] == "Op4" and "Op8" in second,
        "final_has_op5_op7_before_op8": before(final, "Op5", "Op8") and before(final, "Op7", "Op8"),
    }


class ImitatorSettings(Protocol):
    """The settings every CH imitator experiment shares (read-only, as in a frozen config)."""

    @property
    def seed(self) -> int: ...
    @property
    def runs(self) -> int: ...
    @property
    def t0(self) -> float: ...
    @property
    def rho(self) -> float: ...
    @property
    def max_time(self) -> float: ...


def check_imitator_settings(experiment: str, config: ImitatorSettings) -> None:
    """ConfigError naming the first setting of ``experiment`` that cannot be run."""
    problems = {
        "seed must be ≥ 0": config.seed < 0,
        "runs must be ≥ 1": config.runs < 1,
        "t0 must be > 0": not config.t0 > 0,
        "rho must be in (0, 1]": not 0 < config.rho <= 1,
        "max_time must be > 0": not config.max_time > 0,
    }
    for what, bad in problems.items():
        if bad:
            raise ConfigError(f"{experiment}: {what} (config {config})")


def _check(config: FullPlanningConfig) -> None:
    check_imitator_settings("full-planning", config)


def _demonstrations(seed: int) -> list[Trace]:
    return [record_demonstration(name, seed) for name in ("ch-demo1", "ch-demo2")]


def _imitator_and_scene(
    config: FullPlanningConfig, traces: list[Trace], k: int
) -> tuple[Imitator, WorldConfig, int]:
    """Run k's imitator (its modules primed by both demonstrations) and blocked scene."""
    observed = observe(traces, COLOURS, seed=config.seed * 1000 + k)
    rng = np.random.default_rng(np.random.SeedSequence([config.seed, 44, k]))
    scene = ch_demo2_scene(rng)
    world_seed = int(rng.integers(2**63 - 1))
    cap = min(config.max_time, 3600.0) if config.quick else config.max_time
    imitator = Imitator(observed, GOAL, t0=config.t0, rho=config.rho, max_time=cap)
    return imitator, scene, world_seed


def _run_once(config: FullPlanningConfig, traces: list[Trace], k: int) -> ImitatorOutcome:
    imitator, scene, world_seed = _imitator_and_scene(config, traces, k)
    return imitator.run(World(scene, seed=world_seed))


def record_imitator_run(config: FullPlanningConfig, k: int = 0) -> tuple[ImitatorOutcome, Trace]:
    """Run k of ``full-planning`` with every frame kept: its outcome and its Trace.

    The run is the experiment's own run k (same demonstrations, scene and seeds), so
    ``save_run`` on the result lets ``vicarious show`` draw it with its event log.
    """
    _check(config)
    if k < 0:
        raise ConfigError(f"full-planning: run index must be ≥ 0, got {k}")
    imitator, scene, world_seed = _imitator_and_scene(config, _demonstrations(config.seed), k)
    world = RecordingWorld(scene, world_seed, robot=imitator.robot)
    return record_run(imitator, world, f"full-planning run {k}")


def run(config: FullPlanningConfig) -> ExperimentResult:
    """Observe both demonstrators, then run the imitator ``n_runs`` times in the blocked scene."""
    _check(config)
    traces = _demonstrations(config.seed)
    observed = observe(traces, COLOURS, seed=config.seed)
    records: list[dict[str, Any]] = []
    times: list[float] = []
    for k in range(config.n_runs):
        out = _run_once(config, traces, k)
        deletions = out.log.of("effect-deleted")
        first_deletion = (
            (deletions[0].detail["operator"], tuple(deletions[0].detail["effects"]))
            if deletions
            else None
        )
        targets = plan_targets(out.plans, first_deletion)
        repairs = [
            {"kind": e.kind, "time": e.time, **e.detail}
            for e in out.log.events
            if e.kind in ("step-failed", "backtrack", "effect-deleted", "operator-deprecated")
        ]
        records.append(
            {
                "condition": "imitator",
                "seed": k,
                "success": out.success,
                "time_s": out.time,
                "plans": [list(p) for p in distinct_plans(out.plans)],
                "attempts": len(out.log.of("step-started")),
                "repairs": repairs,
                **targets,
            }
        )
        if out.success:
            times.append(out.time)
    stats_rng = np.random.default_rng(np.random.SeedSequence([config.seed, 45]))
    rows = figure7_rows(observed.operators, observed.sources)
    metrics = {
        "operators": rows,
        "figure7_rows_matching": sum(r["pre_matches"] and r["effects_match"] for r in rows),
        "succeeded": sum(r["success"] for r in records),
        "runs": config.n_runs,
        "time_s": summarise(times, stats_rng),
        "plan_targets_met": {
            key: sum(bool(r[key]) for r in records) for key in plan_targets((), None)
        },
        "first_run_plans": records[0]["plans"] if records else [],
    }
    paper = {
        "figure7": [
            {"operator": name, "step": step, "preconditions": list(pre), "effects": list(eff)}
            for step, name, pre, eff in FIGURE7
        ],
        "plans": [
            "Op0 Op1 Op2 Op3",
            "Op4 Op8 Op1 Op2 Op3",
            "a plan with Op5 and Op7 before Op8 (e.g. Op4 Op5 Op7 Op8 Op1 Op2 Op3)",
        ],
        "succeeded": "10/10",
        "time_s_mean": 3496.3,
    }
    return ExperimentResult(metrics=metrics, paper_values=paper, records=records)


EXPERIMENT = register(
    Experiment(
        name="full-planning",
        paper="CH §4.4, Figures 7 and 8 (3496.3 s)",
        summary="The imitator plans with learned operators, learns each step, repairs, succeeds.",
        config_type=FullPlanningConfig,
        run=run,
    )
)
