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
    record_run,
)
from vicarious.execution.ch_task import (
    FIGURE7,
    GOAL,
    distinct_plans,
    implied_aside,
    record_demonstration,
)
from vicarious.execution.recipes import IMITATORS, JUDGED, Recipe, recipe_named
from vicarious.execution.settings import check_imitator_settings
from vicarious.fileio import atomic_path
from vicarious.perception import HAND_EMPTY, REACH_PREFIX
from vicarious.planning import NOT_PREFIX
from vicarious.runner.base import Experiment, ExperimentResult, TaskKey, register
from vicarious.runner.judging import Doc, Row, Verdict, finite, level_of, pooled_mean, stat_row
from vicarious.runner.stats import summarise
from vicarious.world import Colour, World, WorldConfig, ch_demo2_scene

__all__ = [
    "FIGURE7",
    "ROUTES",
    "TARGET_LABELS",
    "TASK",
    "FullPlanningConfig",
    "collect",
    "figure7_rows",
    "plan_targets",
    "record_imitator_run",
    "route",
    "run",
    "run_recipe",
    "run_task",
    "tasks",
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
    beside: tuple[str, ...] = ("improved",)
    """Recipes run on the same runs beside spec §10's three imitators (``IMITATORS``),
    each reported under ``metrics["imitators"][name]``; none is judged."""
    changes: tuple[str, ...] = ()
    """``PART.FIELD=VALUE`` changes made to every recipe the run runs
    (``recipes.Recipe``), e.g. ``timing.t0=300``; the verdict names them."""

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
        """The recipes this config runs: the three imitators, then ``beside``, each with
        ``changes``.

        Raises:
            ConfigError: for an unknown recipe, one made for another task, or a bad change.
        """
        out: dict[str, Recipe] = {}
        for name in (*IMITATORS[TASK].values(), *self.beside):
            recipe = recipe_named(name, self.changes)
            if recipe.task != TASK:
                raise ConfigError(
                    f"full-planning: recipe {name!r} is made for {recipe.task}, not {TASK}"
                )
            out.setdefault(name, recipe)
        return out


#: The task of this experiment's recipes.
TASK = "full-planning"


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
    return recipe.observed(traces, seed)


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
    return recipe.imitator(observed, GOAL, max_time=cap), scene, world_seed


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


def record_imitator_run(
    config: FullPlanningConfig, k: int = 0, recipe: Recipe | str | None = None
) -> tuple[ImitatorOutcome, Trace]:
    """Run k of a ``full-planning`` recipe with every frame kept: its outcome and Trace.

    ``recipe``: a recipe or its name (default: the judged one, ``JUDGED``), with
    ``config.changes``. The run is the experiment's own run k (same demonstrations,
    scene and seeds), so ``save_run`` on the result lets ``vicarious show`` draw it
    with its event log.

    Raises:
        ConfigError: for a bad config, recipe or run index.
    """
    _check(config)
    if k < 0:
        raise ConfigError(f"full-planning: run index must be ≥ 0, got {k}")
    chosen = _recipe(config, recipe)
    traces = _demonstrations(config.seed)
    imitator, scene, world_seed = _imitator_and_scene(config, chosen, traces, k)
    world = RecordingWorld(scene, world_seed, robot=imitator.robot)
    return record_run(imitator, world, f"full-planning {chosen.name} run {k}")


def _recipe(config: FullPlanningConfig, recipe: Recipe | str | None) -> Recipe:
    """``recipe`` as a recipe for the task with ``config.changes`` (default: the judged one)."""
    if isinstance(recipe, Recipe):
        if recipe.task != TASK:
            raise ConfigError(f"full-planning: recipe {recipe.name!r} is made for {recipe.task}")
        return recipe
    chosen = recipe_named(JUDGED[TASK] if recipe is None else recipe, config.changes)
    if chosen.task != TASK:
        raise ConfigError(f"full-planning: recipe {chosen.name!r} is made for {chosen.task}")
    return chosen


def run_recipe(
    config: FullPlanningConfig, recipe: Recipe, traces: list[Trace] | None = None
) -> list[dict[str, Any]]:
    """One record per run of ``recipe`` (any recipe for the task), labelled with its name.

    ``traces``: the demonstrations (default: recorded from ``config.seed``, as ``run``
    records them).
    """
    if traces is None:
        traces = _demonstrations(config.seed)
    return [_record(config, recipe, traces, k) for k in range(config.n_runs)]


def _record(
    config: FullPlanningConfig, recipe: Recipe, traces: list[Trace], k: int
) -> dict[str, Any]:
    """Run k of ``recipe``: success, time, plans, repairs, spec §7's targets, the route."""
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
    return {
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


def tasks(config: FullPlanningConfig) -> list[TaskKey]:
    """One task per (recipe, run)."""
    _check(config)
    return [TaskKey(name, k) for name in config.recipes() for k in range(config.n_runs)]


def run_task(config: FullPlanningConfig, key: TaskKey) -> dict[str, Any]:
    """Run ``key.seed`` of recipe ``key.condition``; its randomness is (seed, run)'s alone."""
    recipes = config.recipes()
    if key.condition not in recipes:
        raise ConfigError(f"full-planning: unknown recipe {key.condition!r}; runs {list(recipes)}")
    if not 0 <= key.seed < config.n_runs:
        raise ConfigError(f"full-planning: run {key.seed} is outside 0..{config.n_runs - 1}")
    return _record(config, recipes[key.condition], _demonstrations(config.seed), key.seed)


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


def collect(config: FullPlanningConfig, records: list[dict[str, Any]]) -> ExperimentResult:
    """Figure 7's table from the judged recipe, and each imitator's outcomes."""
    keys = tasks(config)
    if len(records) != len(keys):
        raise ConfigError(f"full-planning: {len(records)} task records for {len(keys)} tasks")
    recipes = config.recipes()
    judged = JUDGED[TASK]
    observed = _observe(recipes[judged], _demonstrations(config.seed), config.seed)
    rows = figure7_rows(observed.operators, observed.sources)
    roles = {name: role for role, name in IMITATORS[TASK].items()}
    imitators: dict[str, Any] = {}
    for i, name in enumerate(recipes):
        mine = [r for r in records if r["condition"] == name]
        rng = np.random.default_rng(np.random.SeedSequence([config.seed, 45 + i]))
        imitators[name] = {
            "role": roles.get(name, "beside"),
            **_outcomes(mine, rng),
            "first_run_plans": mine[0]["plans"] if mine else [],
        }
    metrics: dict[str, Any] = {
        "operators": rows,
        "figure7_rows_matching": sum(r["pre_matches"] and r["effects_match"] for r in rows),
        "judged": judged,
        "imitators": imitators,
        # Every part of every recipe run, so that the results say what ran.
        "recipes": {r.name: r.to_json() for r in recipes.values()},
        "changes": list(config.changes),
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
        "time_s_mean": PAPER_TIME_S,
    }
    return ExperimentResult(
        metrics=metrics,
        paper_values=paper,
        records=list(records),
        figures={"full_planning.png": _figure(records, PAPER_TIME_S)},
    )


def run(config: FullPlanningConfig) -> ExperimentResult:
    """Observe both demonstrators, then run each imitator ``n_runs`` times in the blocked
    scene (``collect`` over every ``run_task``)."""
    return collect(config, [run_task(config, key) for key in tasks(config)])


#: CH §4.4: the imitator's mean time to the goal over its 10 runs.
PAPER_TIME_S = 3496.3
#: The judged imitator's mean time may exceed the paper's by this factor (the issue's
#: goal: 1.25 × 3,496.3 s = 4,370 s); CH gives no spread to judge against.
TIME_TOLERANCE = 1.25
#: A plan target of spec §7 holds when this share of the runs meets it.
TARGET_SHARE = 0.8
#: Spec §7's plan targets, as the report words them.
TARGET_LABELS = {
    "plan1_is_op0_op1_op2_op3": "plan 1 = Op0 Op1 Op2 Op3",
    "first_repair_deletes_clear_green_from_op0": "first repair: Clear-Green deleted from Op0",
    "plan2_begins_op4_uses_op8": "plan 2 begins Op4 and uses Op8",
    "plan3_has_op5_op7_before_op8": "plan 3 has Op5 and Op7 before Op8",
    "final_has_op5_op7_before_op8": "final plan has Op5 and Op7 before Op8",
}


def _drawn(records: list[dict[str, Any]]) -> list[tuple[str, str]]:
    """The recipes of ``records`` in run order, each with its role (spec §10) as its label."""
    roles = {name: role for role, name in IMITATORS[TASK].items()}
    names = list(dict.fromkeys(r["condition"] for r in records))
    return [(name, f"{roles.get(name, 'beside')}: {name}") for name in names]


def _figure(records: list[dict[str, Any]], paper_time: float) -> Callable[[str], None]:
    """CH §4.4 beside ours: each imitator's time to the goal per run, against the paper's
    3,496.3 s, and how many runs met each of spec §7's plan targets."""

    def write(path: str) -> None:
        fig = Figure(figsize=(10.0, 4.4))
        times_ax, targets_ax = fig.subplots(1, 2, width_ratios=(2, 3))
        shown = _drawn(records)
        targets = list(TARGET_LABELS)
        width = 0.8 / max(len(shown), 1)
        for i, (condition, label) in enumerate(shown):
            runs = [r for r in records if r["condition"] == condition]
            done = [r["time_s"] for r in runs if r["success"]]
            xs = i + np.linspace(-0.15, 0.15, max(len(done), 1))[: len(done)]
            times_ax.plot(xs, done, "o", alpha=0.7, label=f"{len(done)}/{len(runs)} reached")
            if done:
                times_ax.plot([i - 0.25, i + 0.25], [np.mean(done)] * 2, "k-", lw=2)
            met = [sum(bool(r[t]) for r in runs) for t in targets]
            offset = width * (i - (len(shown) - 1) / 2)
            targets_ax.barh(np.arange(len(targets)) + offset, met, width, label=label)
        times_ax.axhline(paper_time, color="tab:red", ls="--", label=f"CH: {paper_time:,.0f} s")
        times_ax.set_xticks(
            range(len(shown)), [label.replace(": ", "\n") for _, label in shown], fontsize=7
        )
        times_ax.set_ylabel("simulated seconds to the goal (runs; bar: mean)")
        times_ax.legend(fontsize=7)
        targets_ax.set_yticks(range(len(targets)), list(TARGET_LABELS.values()), fontsize=7)
        targets_ax.set_xlabel("runs meeting spec §7's plan target (CH: the paper's run)")
        # Below the axes, clear of the bars.
        targets_ax.legend(fontsize=7, loc="upper center", bbox_to_anchor=(0.5, -0.2), ncols=2)
        fig.suptitle("Full planning (CH §4.4): CH 10/10 runs in 3,496.3 s", fontsize=10)
        fig.tight_layout()
        with atomic_path(path) as tmp:
            fig.savefig(tmp, format="png", dpi=100)

    return write


# -- the comparison with the paper (report) ----------------------------------------


def _targets_held(outcome: Doc) -> int:
    """How many of spec §7's targets held in ≥ ``TARGET_SHARE`` of ``outcome``'s runs."""
    runs = outcome["runs"]
    return sum(v >= TARGET_SHARE * runs for v in outcome["plan_targets_met"].values())


def _claim(outcome: Doc) -> str:
    """An imitator's answer to CH §4.4's claim: goals reached, mean time, targets held."""
    mean = finite(outcome["time_s"].get("mean"))
    took = "—" if mean is None else f"{mean:,.0f} s"
    held = f"{_targets_held(outcome)}/{len(outcome['plan_targets_met'])} targets"
    return f"{outcome['succeeded']}/{outcome['runs']}; {took}; {held}"


def _ordered(m: Doc) -> list[tuple[str, Doc]]:
    """The imitators of ``m``: the judged one first, then as written and ours, then beside."""
    imitators: dict[str, Doc] = m["imitators"]
    first = [m["judged"], *(n for n in IMITATORS[TASK].values() if n != m["judged"])]
    names = [n for n in first if n in imitators] + [n for n in imitators if n not in first]
    return [(n, imitators[n]) for n in names]


def _full_rows(doc: Doc) -> list[Row]:
    m, paper = doc["metrics"], doc.get("paper_values", {})
    claim = f"{paper.get('succeeded')}; {paper.get('time_s_mean'):,} s; CH's plans (5 targets)"
    rows = [
        Row(
            f"{o['role']} ({name}): goals reached; mean time; spec §7 targets in "
            f"≥ {TARGET_SHARE:.0%} of runs",
            claim if o["role"] != "beside" else None,
            _claim(o),
            headline=o["role"] != "beside",
        )
        for name, o in _ordered(m)
    ]
    rows.append(
        Row(
            "Figure 7 rows matching (implied Near-X aside)",
            "9/9",
            f"{m['figure7_rows_matching']}/9",
        )
    )
    for name, o in _ordered(m):
        who = f"{o['role']} ({name})"
        runs = o["runs"]
        rows += [
            Row(
                f"{who}: runs that reached the goal",
                paper.get("succeeded"),
                f"{o['succeeded']}/{runs}",
            ),
            stat_row(
                f"{who}: time to complete, simulated s", paper.get("time_s_mean"), o["time_s"]
            ),
            *(
                Row(
                    f"{who}: runs where {label}",
                    "the paper's run",
                    f"{o['plan_targets_met'][key]}/{runs}",
                )
                for key, label in TARGET_LABELS.items()
            ),
            # CH's imitator moved red and carried green to blue; the goal also holds when
            # blue is brought to green where it stands blocked.
            Row(
                f"{who}: runs that carried green to blue (CH's route)",
                f"{runs}/{runs}",
                f"{o['routes']['green carried']}/{runs}",
            ),
        ]
    return rows


def _checks(outcome: Doc, limit: float) -> list[tuple[bool, str]]:
    """CH §4.4's claim on one imitator's runs: every run reaches the goal, the mean time is
    within ``TIME_TOLERANCE`` of the paper's, and each of spec §7's targets holds in
    ≥ ``TARGET_SHARE`` of the runs."""
    runs, met = outcome["runs"], outcome["plan_targets_met"]
    mean = finite(outcome["time_s"].get("mean"))
    bar = TIME_TOLERANCE * limit
    checks = [
        (outcome["succeeded"] == runs, f"{outcome['succeeded']}/{runs} runs reached the goal"),
        (
            mean is not None and mean <= bar,
            ("no run finished" if mean is None else f"in {mean:,.0f} s on average")
            + f" (≤ {bar:,.0f} s)",
        ),
    ]
    checks += [
        (met[k] >= TARGET_SHARE * runs, f"'{label}' in {met[k]}/{runs}")
        for k, label in TARGET_LABELS.items()
    ]
    return checks


def _changed(doc: Doc) -> str:
    changes = doc["metrics"].get("changes") or []
    return f" with {', '.join(changes)}" if changes else ""


def _full_verdict(doc: Doc) -> Verdict:
    """CH, completed against CH §4.4 (``_checks``); as written and ours named beside."""
    m, paper = doc["metrics"], doc["paper_values"]
    judged = m["imitators"][m["judged"]]
    checks = _checks(judged, paper["time_s_mean"])
    said = "; ".join(("meets: " if ok else "misses: ") + text for ok, text in checks)
    others = "; ".join(
        f"{o['role']} ({name}): {_claim(o)}"
        for name, o in _ordered(m)
        if name != m["judged"] and o["role"] != "beside"
    )
    return Verdict(
        level_of([ok for ok, _ in checks]),
        f"judged: CH, completed ({m['judged']}{_changed(doc)}): {said} (beside it, {others})",
    )


def _pooled_verdict(docs: list[Doc]) -> Verdict:
    """CH, completed over several root seeds: every run of every seed reaches the goal,
    the mean time over all runs is within ``TIME_TOLERANCE`` of the paper's, and each
    target holds in ≥ ``TARGET_SHARE`` of the runs of every seed."""
    outcomes = [d["metrics"]["imitators"][d["metrics"]["judged"]] for d in docs]
    limit = float(docs[0]["paper_values"]["time_s_mean"])
    mean = pooled_mean([o["time_s"] for o in outcomes])
    reached = sum(o["succeeded"] for o in outcomes)
    runs = sum(o["runs"] for o in outcomes)
    held = [
        all(o["plan_targets_met"][k] >= TARGET_SHARE * o["runs"] for o in outcomes)
        for k in TARGET_LABELS
    ]
    bar = TIME_TOLERANCE * limit
    checks = [
        (
            all(o["succeeded"] == o["runs"] for o in outcomes),
            f"{reached}/{runs} runs reached the goal",
        ),
        (
            mean is not None and mean <= bar,
            ("no run finished" if mean is None else f"pooled mean {mean:,.0f} s")
            + f" (≤ {bar:,.0f} s)",
        ),
        *(
            (ok, f"'{label}' in ≥ {TARGET_SHARE:.0%} of the runs of every seed")
            for ok, label in zip(held, TARGET_LABELS.values(), strict=True)
        ),
    ]
    said = "; ".join(("meets: " if ok else "misses: ") + text for ok, text in checks)
    name = docs[0]["metrics"]["judged"]
    return Verdict(
        level_of([ok for ok, _ in checks]),
        f"judged: CH, completed ({name}{_changed(docs[0])}) over {len(docs)} root seeds: {said}",
    )


EXPERIMENT = register(
    Experiment(
        compare=_full_rows,
        judge=_full_verdict,
        judge_seeds=_pooled_verdict,
        tasks=tasks,
        run_task=run_task,
        collect=collect,
        name="full-planning",
        paper="CH §4.4, Figures 7 and 8 (3496.3 s)",
        summary="The imitator plans with learned operators, learns each step, repairs, succeeds.",
        config_type=FullPlanningConfig,
        run=run,
    )
)
