"""``full-planning``: CH §4.4 — watch two demonstrators, then plan, learn, fail, repair, succeed."""

from __future__ import annotations

import dataclasses
import math
from collections.abc import Callable
from dataclasses import dataclass
from typing import Any, Self

import numpy as np
from matplotlib.figure import Figure

from vicarious.demonstration import RecordingWorld, Trace
from vicarious.errors import ConfigError
from vicarious.execution import (
    MAX_TIME,
    Imitator,
    ImitatorOutcome,
    Observed,
    observe,
    record_run,
)
from vicarious.execution.ch_task import (
    FIGURE7,
    GOAL,
    distinct_plans,
    implied_aside,
    record_demonstration,
)
from vicarious.execution.recipes import Recipe, recipe_named
from vicarious.execution.settings import check_imitator_settings
from vicarious.fileio import atomic_path
from vicarious.perception import HAND_EMPTY, REACH_PREFIX
from vicarious.planning import NOT_PREFIX
from vicarious.runner.base import Experiment, ExperimentResult, register
from vicarious.runner.judging import Doc, Row, Verdict, level_of, stat_row
from vicarious.runner.stats import summarise
from vicarious.world import Colour, World, WorldConfig, ch_demo2_scene

__all__ = [
    "FIGURE7",
    "ROUTES",
    "FullPlanningConfig",
    "figure7_rows",
    "plan_targets",
    "record_imitator_run",
    "route",
    "run",
]

#: The ways a run can end (``route``).
ROUTES = ("green carried", "blue brought to green", "not reached")


@dataclass(frozen=True)
class FullPlanningConfig:
    """Settings of ``full-planning``."""

    seed: int = 0
    """Root seed: demonstrations, test scenes and the modules' exploration."""
    quick: bool = False
    """Shrink for tests: 2 runs, a 1-hour cap."""
    runs: int = 10
    """Imitator runs (CH §4.4: 10)."""
    max_time: float = MAX_TIME
    """A run gives up after this many simulated seconds."""
    recipe: str = "faithful"
    """The imitator judged against the paper (``execution.recipes.RECIPES``; CH's)."""
    beside: tuple[str, ...] = ("improved", "ch-plans")
    """Recipes also run on the same runs, each reported under ``metrics[name]``."""
    changes: tuple[str, ...] = ()
    """``PART.FIELD=VALUE`` changes made to every recipe the run runs
    (``recipes.Recipe``), e.g. ``timing.t0=300``."""

    @property
    def n_runs(self) -> int:
        """Runs after the quick flag."""
        return min(self.runs, 2) if self.quick else self.runs

    def scaled(self) -> Self:
        """The config after the quick flag: the fields hold what the run used."""
        return dataclasses.replace(
            self,
            runs=self.n_runs,
            max_time=min(self.max_time, 3600.0) if self.quick else self.max_time,
        )

    def recipes(self) -> dict[str, Recipe]:
        """The recipes this config runs, the judged one first, each with ``changes``.

        Raises:
            ConfigError: for an unknown recipe, one made for another task, or a bad change.
        """
        out: dict[str, Recipe] = {}
        for name in (self.recipe, *self.beside):
            recipe = recipe_named(name, self.changes)
            if recipe.task != "full-planning":
                raise ConfigError(
                    f"full-planning: recipe {name!r} is made for {recipe.task}, not full-planning"
                )
            out.setdefault(name, recipe)
        return out


def _figure6_only(names: frozenset[str]) -> frozenset[str]:
    beyond = (NOT_PREFIX, REACH_PREFIX)
    return frozenset(c for c in names if c != HAND_EMPTY and not c.startswith(beyond))


def figure7_rows(observed_ops: Any, sources: dict[str, tuple[str, str]]) -> list[dict[str, Any]]:
    """Our operator table beside Figure 7, row by row (implied Near-X set aside)."""
    rows = []
    for op, (step, _name, pre, eff) in zip(observed_ops, FIGURE7, strict=False):
        # Hand-Empty, Reach-X and the negation facts (Not-c) are not among Figure 6's
        # conditions: they are set aside like implied Near-X.
        ours_pre = implied_aside(_figure6_only(op.pre))
        ours_eff = implied_aside(_figure6_only(op.add))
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


def plan_targets(
    plans: tuple[tuple[str, ...], ...], first_deletion: tuple[str, tuple[str, ...]] | None
) -> dict[str, bool]:
    """Spec §7's targets on a run's sequence of distinct plans and its first repair."""
    seq = distinct_plans(plans)
    first = seq[0] if seq else ()
    second = seq[1] if len(seq) > 1 else ()
    third = seq[2] if len(seq) > 2 else ()
    final = seq[-1] if seq else ()

    def before(plan: tuple[str, ...], a: str, b: str) -> bool:
        return a in plan and b in plan and plan.index(a) < plan.index(b)

    return {
        "plan1_is_op0_op1_op2_op3": first == ("Op0", "Op1", "Op2", "Op3"),
        "first_repair_deletes_clear_green_from_op0": first_deletion == ("Op0", ("Clear-Green",)),
        "plan2_begins_op4_uses_op8": bool(second) and second[0] == "Op4" and "Op8" in second,
        # Spec §7: "plan 3 succeeds and contains Op5 and Op7 before Op8"; the issue asks it
        # of the final plan, which is plan 3 only in a run that needs no later repair.
        "plan3_has_op5_op7_before_op8": before(third, "Op5", "Op8") and before(third, "Op7", "Op8"),
        "final_has_op5_op7_before_op8": before(final, "Op5", "Op8") and before(final, "Op7", "Op8"),
    }


def _check(config: FullPlanningConfig) -> None:
    check_imitator_settings("full-planning", config)
    config.recipes()


def _observe(recipe: Recipe, traces: list[Trace], seed: int) -> Observed:
    """The operators and primed modules from both demonstrations under ``recipe``."""
    beyond = recipe.sensors.hand_empty or recipe.sensors.reach
    return observe(
        traces,
        recipe.sensor(),
        seed=seed,
        perceive=recipe.perceive() if beyond else None,
        options=recipe.observe,
    )


def _demonstrations(seed: int) -> list[Trace]:
    return [record_demonstration(name, seed) for name in ("ch-demo1", "ch-demo2")]


def _imitator_and_scene(
    config: FullPlanningConfig, recipe: Recipe, traces: list[Trace], k: int
) -> tuple[Imitator, WorldConfig, int]:
    """Run k's imitator (its modules primed by both demonstrations) and blocked scene."""
    observed = _observe(recipe, traces, config.seed * 1000 + k)
    rng = np.random.default_rng(np.random.SeedSequence([config.seed, 44, k]))
    scene = ch_demo2_scene(rng)
    world_seed = int(rng.integers(2**63 - 1))
    cap = min(config.max_time, 3600.0) if config.quick else config.max_time
    imitator = Imitator(
        observed,
        GOAL,
        timing=recipe.timing,
        max_time=cap,
        perceive=recipe.perceive(),
        rules=recipe.rules,
    )
    return imitator, scene, world_seed


def _run_once(
    config: FullPlanningConfig, recipe: Recipe, traces: list[Trace], k: int
) -> tuple[ImitatorOutcome, dict[str, Any]]:
    """Run k's outcome, and what it did with the objects: held green, how far each moved."""
    imitator, scene, world_seed = _imitator_and_scene(config, recipe, traces, k)
    world = World(scene, seed=world_seed)
    green = next(j for j, o in enumerate(scene.objects) if o.colour is Colour.GREEN)
    held_green = False

    def watch(w: World, _: Imitator) -> None:
        nonlocal held_green
        held_green = held_green or w.robots[imitator.robot].held == green

    imitator.watch = watch
    out = imitator.run(world)
    moved = {
        spec.colour.title.lower(): 100.0 * math.hypot(o.x - spec.x, o.y - spec.y)
        for spec, o in zip(scene.objects, world.objects, strict=True)
    }
    return out, {"held_green": held_green, "moved_cm": moved}


def route(success: bool, held_green: bool) -> str:
    """How a run reached the goal: by carrying green (CH's route) or by bringing blue to it.

    Near-GreenBlue-Collection asks only that green and blue stand together, so an
    imitator may also carry blue to green where it stands blocked.
    """
    if not success:
        return "not reached"
    return "green carried" if held_green else "blue brought to green"


def record_imitator_run(config: FullPlanningConfig, k: int = 0) -> tuple[ImitatorOutcome, Trace]:
    """Run k of ``full-planning``'s judged recipe with every frame kept: outcome and Trace.

    The run is the experiment's own run k (same demonstrations, scene and seeds), so
    ``save_run`` on the result lets ``vicarious show`` draw it with its event log.
    """
    _check(config)
    if k < 0:
        raise ConfigError(f"full-planning: run index must be ≥ 0, got {k}")
    recipe = config.recipes()[config.recipe]
    traces = _demonstrations(config.seed)
    imitator, scene, world_seed = _imitator_and_scene(config, recipe, traces, k)
    world = RecordingWorld(scene, world_seed, robot=imitator.robot)
    return record_run(imitator, world, f"full-planning run {k}")


def _run_records(
    config: FullPlanningConfig, recipe: Recipe, traces: list[Trace]
) -> list[dict[str, Any]]:
    """One record per run of ``recipe``, labelled with its name."""
    records: list[dict[str, Any]] = []
    for k in range(config.n_runs):
        out, handled = _run_once(config, recipe, traces, k)
        deletions = out.log.of("effect-deleted")
        first_deletion = (
            (deletions[0].detail["operator"], tuple(deletions[0].detail["effects"]))
            if deletions
            else None
        )
        repairs = [
            {"kind": e.kind, "time": e.time, **e.detail}
            for e in out.log.events
            if e.kind in ("step-failed", "backtrack", "effect-deleted", "operator-deprecated")
        ]
        records.append(
            {
                "condition": recipe.name,
                "seed": k,
                "success": out.success,
                "time_s": out.time,
                "plans": [list(p) for p in distinct_plans(out.plans)],
                "attempts": len(out.log.of("step-started")),
                **handled,
                "route": route(out.success, handled["held_green"]),
                "repairs": repairs,
                **plan_targets(out.plans, first_deletion),
            }
        )
    return records


def _outcomes(records: list[dict[str, Any]], stats_rng: np.random.Generator) -> dict[str, Any]:
    """Success, time, plan targets and routes over one imitator's runs."""
    return {
        "succeeded": sum(r["success"] for r in records),
        "runs": len(records),
        "time_s": summarise([r["time_s"] for r in records if r["success"]], stats_rng),
        "plan_targets_met": {
            key: sum(bool(r[key]) for r in records) for key in plan_targets((), None)
        },
        "routes": {name: sum(r["route"] == name for r in records) for name in ROUTES},
    }


def run(config: FullPlanningConfig) -> ExperimentResult:
    """Observe both demonstrators, then run the imitator ``n_runs`` times in the blocked scene.

    The judged recipe's metrics are at the top; each recipe ``beside`` runs the same
    runs too, reported under ``metrics[name]``.
    """
    _check(config)
    recipes = config.recipes()
    judged = recipes.pop(config.recipe)
    traces = _demonstrations(config.seed)
    observed = _observe(judged, traces, config.seed)
    records = _run_records(config, judged, traces)
    rows = figure7_rows(observed.operators, observed.sources)
    metrics: dict[str, Any] = {
        "operators": rows,
        "figure7_rows_matching": sum(r["pre_matches"] and r["effects_match"] for r in rows),
        **_outcomes(records, np.random.default_rng(np.random.SeedSequence([config.seed, 45]))),
        "first_run_plans": records[0]["plans"] if records else [],
        # Every part of every recipe run, so that the results say what ran.
        "recipes": {r.name: r.to_json() for r in config.recipes().values()},
    }
    for i, (name, recipe) in enumerate(recipes.items()):
        beside = _run_records(config, recipe, traces)
        rng = np.random.default_rng(np.random.SeedSequence([config.seed, 46 + i]))
        metrics[name] = _outcomes(beside, rng)
        records += beside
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
        "time_s_mean": PAPER_TIME_S,
    }
    return ExperimentResult(
        metrics=metrics,
        paper_values=paper,
        records=records,
        figures={"full_planning.png": _figure(records, PAPER_TIME_S)},
    )


#: CH §4.4: the imitator's mean time to the goal over its 10 runs.
PAPER_TIME_S = 3496.3
#: The imitators of the figure, in order, by their records' condition and a label.
_DRAWN = (("faithful", "CH's imitator"), ("improved", "improved"), ("ch-plans", "makes CH's plans"))


def _figure(records: list[dict[str, Any]], paper_time: float) -> Callable[[str], None]:
    """CH §4.4 beside ours: each imitator's time to the goal per run, against the paper's
    3,496.3 s, and how many runs met each of spec §7's plan targets."""

    def write(path: str) -> None:
        fig = Figure(figsize=(10.0, 4.2))
        times_ax, targets_ax = fig.subplots(1, 2, width_ratios=(2, 3))
        shown = [(c, label) for c, label in _DRAWN if any(r["condition"] == c for r in records)]
        targets = list(plan_targets((), None))
        for i, (condition, label) in enumerate(shown):
            runs = [r for r in records if r["condition"] == condition]
            done = [r["time_s"] for r in runs if r["success"]]
            xs = i + np.linspace(-0.15, 0.15, max(len(done), 1))[: len(done)]
            times_ax.plot(xs, done, "o", alpha=0.7, label=f"{label}: {len(done)}/{len(runs)}")
            if done:
                times_ax.plot([i - 0.25, i + 0.25], [np.mean(done)] * 2, "k-", lw=2)
            met = [sum(bool(r[t]) for r in runs) for t in targets]
            targets_ax.barh(
                np.arange(len(targets)) + 0.25 * (i - 1),
                met,
                0.25,
                label=f"{label} (of {len(runs)})",
            )
        times_ax.axhline(paper_time, color="tab:red", ls="--", label=f"CH: {paper_time:,.0f} s")
        times_ax.set_xticks(range(len(shown)), [label for _, label in shown], fontsize=8)
        times_ax.set_ylabel("simulated seconds to the goal (runs; bar: mean)")
        times_ax.legend(fontsize=7)
        targets_ax.set_yticks(
            range(len(targets)), [t.replace("_", " ") for t in targets], fontsize=7
        )
        targets_ax.set_xlabel("runs meeting spec §7's plan target (CH: the paper's run)")
        # Below the axes, clear of the bars.
        targets_ax.legend(fontsize=7, loc="upper center", bbox_to_anchor=(0.5, -0.2), ncols=3)
        fig.suptitle("Full planning (CH §4.4): CH 10/10 runs in 3,496.3 s", fontsize=10)
        fig.tight_layout()
        with atomic_path(path) as tmp:
            fig.savefig(tmp, format="png", dpi=100)

    return write


# -- the comparison with the paper (report) ----------------------------------------


def _full_rows(doc: Doc) -> list[Row]:
    m, paper = doc["metrics"], doc.get("paper_values", {})
    runs = m["runs"]
    rows = [
        Row(
            "Figure 7 rows matching (implied Near-X aside)",
            "9/9",
            f"{m['figure7_rows_matching']}/9",
        ),
        Row("runs that reached the goal", paper.get("succeeded"), f"{m['succeeded']}/{runs}"),
        stat_row(
            "time to complete, simulated s (successful runs)", paper.get("time_s_mean"), m["time_s"]
        ),
    ]
    labels = {
        "plan1_is_op0_op1_op2_op3": "plan 1 = Op0 Op1 Op2 Op3",
        "first_repair_deletes_clear_green_from_op0": "first repair: Clear-Green deleted from Op0",
        "plan2_begins_op4_uses_op8": "plan 2 begins Op4 and uses Op8",
        "plan3_has_op5_op7_before_op8": "plan 3 has Op5 and Op7 before Op8",
        "final_has_op5_op7_before_op8": "final plan has Op5 and Op7 before Op8",
    }
    for key, label in labels.items():
        rows.append(
            Row(f"runs where {label}", "the paper's run", f"{m['plan_targets_met'][key]}/{runs}")
        )
    routes = m.get("routes")
    if routes is not None:
        # CH's imitator moved red and carried green to blue; the goal also holds when
        # blue is brought to green where it stands blocked.
        rows.append(
            Row(
                "runs that carried green to blue (CH's route)",
                f"{runs}/{runs}",
                f"{routes['green carried']}/{runs}",
            )
        )
    beside = (
        ("improved", "improved imitator (guard, safe exploration)", False),
        ("ch-plans", "imitator that makes CH's plans", True),
    )
    for key, label, with_targets in beside:
        other = m.get(key)
        if other is not None:
            rows += _beside_rows(other, label, labels if with_targets else {}, paper)
    return rows


def _beside_rows(other: Doc, label: str, targets: dict[str, str], paper: Doc) -> list[Row]:
    """An imitator run beside CH's: its goals, its time and the plan targets named."""
    runs = f"/{other['runs']}"
    rows = [
        Row(
            f"{label}: runs that reached the goal",
            paper.get("succeeded"),
            f"{other['succeeded']}{runs}",
        ),
        stat_row(
            f"{label}: time to complete, simulated s", paper.get("time_s_mean"), other["time_s"]
        ),
    ]
    for key, target in targets.items():
        met = other["plan_targets_met"][key]
        rows.append(Row(f"{label}: runs where {target}", "the paper's run", f"{met}{runs}"))
    return rows


def _full_verdict(doc: Doc) -> Verdict:
    """CH's imitator against the paper: every run reaches the goal, in no more than the
    paper's mean time, and each plan target of spec §7 holds in ≥ 80 % of runs."""
    m, paper = doc["metrics"], doc.get("paper_values", {})
    runs = m["runs"]
    met = m["plan_targets_met"]
    limit = paper.get("time_s_mean")
    mean = m["time_s"].get("mean")
    in_time = limit is not None and mean is not None and mean <= limit
    targets = [met[k] >= 0.8 * runs for k in met]
    ok = [m["succeeded"] == runs, in_time, *targets]
    routes = m.get("routes")
    how = (
        ""
        if routes is None
        else f", {routes['blue brought to green']} of them by bringing blue to the blocked green"
    )
    planned = m.get("ch-plans")
    beside = ""
    if planned is not None:
        held = sum(v >= 0.8 * planned["runs"] for v in planned["plan_targets_met"].values())
        beside = (
            f" (beyond the paper, the imitator that makes CH's plans: "
            f"{planned['succeeded']}/{planned['runs']} reached the goal, targets met in "
            f"≥ 80 % of runs: {held}/{len(planned['plan_targets_met'])})"
        )
    took = "no run finished" if mean is None else f"in {mean:.0f} s on average"
    return Verdict(
        level_of(ok),
        f"{m['succeeded']}/{runs} runs reached the goal{how}, {took} (the paper: "
        f"{limit} s); plan-sequence targets met in ≥ 80 % of runs: "
        f"{sum(targets)}/{len(targets)}{beside}",
    )


EXPERIMENT = register(
    Experiment(
        compare=_full_rows,
        judge=_full_verdict,
        name="full-planning",
        paper="CH §4.4, Figures 7 and 8 (3496.3 s)",
        summary="The imitator plans with learned operators, learns each step, repairs, succeeds.",
        config_type=FullPlanningConfig,
        run=run,
    )
)
