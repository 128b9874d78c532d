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
    GUARDS,
    MAX_TIME,
    RHO,
    T0,
    ColourSensor,
    Imitator,
    ImitatorOutcome,
    Observed,
    ObserveOptions,
    Perceive,
    StepRules,
    observe,
    record_run,
)
from vicarious.execution.ch_task import (
    COLOURS,
    FIGURE7,
    GOAL,
    distinct_plans,
    implied_aside,
    record_demonstration,
)
from vicarious.execution.settings import check_imitator_settings, check_step_options
from vicarious.fileio import atomic_path
from vicarious.perception import (
    HAND_EMPTY,
    REACH_PREFIX,
    conditions,
    conditions_with_hand,
    reach_conditions,
)
from vicarious.planning import NOT_PREFIX
from vicarious.reactive import ALPHA, GAMMA
from vicarious.runner.base import Experiment, ExperimentResult, register
from vicarious.runner.judging import Doc, Row, Verdict, level_of, stat_row
from vicarious.runner.stats import summarise
from vicarious.world import Colour, World, WorldConfig, ch_demo2_scene

__all__ = [
    "CH_PLANS_T0",
    "FIGURE7",
    "ROUTES",
    "FullPlanningConfig",
    "figure7_rows",
    "improved",
    "plan_targets",
    "record_imitator_run",
    "route",
    "run",
]

#: The colours the imitator's modules see.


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
    t0: float = T0
    """Initial operator timeout, simulated seconds (spec §7)."""
    rho: float = RHO
    """Timeout factor per newly true effect (spec §7)."""
    max_time: float = MAX_TIME
    """A run gives up after this many simulated seconds."""
    effectors: str = "all"
    """Which primitives each module drives (``execution.EFFECTORS``): ``all`` is CH's;
    ``observed``, beyond the paper, lets a module work the gripper only as its segment's
    demonstrator did, so that a go-to step cannot pick up or drop what it meets;
    ``gripper-steps``, beyond the paper, as ``observed`` but a step that worked the
    gripper may grasp and release, so that a pick-up can open the claw after a miss."""
    guard: str = "off"
    """Beyond the paper, as in ``wall-building`` (``execution.GUARDS``): ``off`` (CH),
    ``gripper``, a step that drops what it must carry ends at once with reward −1, or
    ``all`` kept conditions."""
    safe_exploration: bool = False
    """Beyond the paper, as in ``wall-building``: no random grasp or release while a
    guarded condition is kept."""
    beside_improved: bool = True
    """Also run the improved imitator (``improved``: guard, safe exploration, action
    priming) on the same runs, and report it beside this one under ``metrics["improved"]``."""
    beside_ch_plans: bool = True
    """Also run the imitator that makes CH's plans (``ch_plans``) on the same runs, and
    report it beside this one under ``metrics["ch_plans"]``."""
    priming: str = "action"
    """How a demonstrator's signal primes a module (``execution.PRIMINGS``): ``action``,
    the primitive the demonstrator was seen taking (spec §6, CH §3.2), or ``point``,
    every primitive alike (spec §6's first form)."""
    focus: bool = False
    """Beyond the paper, as in ``wall-building``: each module reads only the colours its
    operator's changed effects name (``ObserveOptions(focus=…)``)."""
    focus_goal: bool = False
    """Beyond the paper, with ``focus``: each module reads only the colours of its
    step's goal, the changed effects that came true last (``ObserveOptions(focus_goal=…)``)."""
    gamma: float = GAMMA
    """The modules' discount per decision (CH §4.2: 0.8)."""
    alpha: float = ALPHA
    """The modules' step size (CH §4.2: 0.15)."""
    reflex: bool = False
    """Beyond the paper, as in ``wall-building``: the back-off reflex after a stalled
    forward primitive (``execution.reflex``)."""
    gripper_final: bool = False
    """Beyond the paper, as in ``wall-building``: a step's gripper change ends it, as a
    failure unless its effects hold (``execute_step``)."""
    greedy_for: float = 0.0
    """Beyond the paper, as in ``wall-building``: seconds of each attempt in which the
    module chooses greedily before it explores (``StepRules.greedy_for``)."""
    front_sides: bool = False
    """Beyond the paper, as in ``wall-building``: the modules also read on which side of
    "dead ahead" an object in front lies (``ColourSensor(sides=True)``)."""
    reach: bool = False
    """Beyond the paper: the imitator perceives which objects are within the claw's
    reach, so close that a block set down from the claw would stand with them: as an
    input of its modules (``ColourSensor(reach=True)``) and, while it holds a block, as
    conditions ``Reach-X`` (``perception.reach_conditions``). Go-Blue then learns from
    the demonstrator to carry green up to blue, not just to Near-Blue."""
    gripper_replay: int = 0
    """Beyond the paper: replay passes for each segment whose demonstrator worked the
    gripper (``ObserveOptions(gripper_replay=…)``); 0 is CH's priming alone."""
    hand_empty: bool = False
    """Beyond the paper: the imitator also perceives ``Hand-Empty``
    (``perception.conditions_with_hand``), so that its operators learn whether a step
    needs an empty gripper; CH's imitator knows Figure 6's conditions only."""
    negative_preconditions: bool = False
    """Beyond the paper: each operator also needs false what the step before it in its
    demonstration made false (``ObserveOptions(negative_preconditions=…)``), so that Drop-Red
    needs red taken away from green first, and Pull-Away is planned to do it."""
    undo_wrong_grasp: bool = False
    """Beyond the paper: a grasp that takes an object the step is not meant to hold is
    undone at once by a release (``StepRules.undo_wrong_grasp``)."""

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

    def rules(self) -> StepRules:
        """What runs around each step's module under these settings (all off: CH)."""
        return StepRules(
            guard=GUARDS[self.guard],
            safe_exploration=self.safe_exploration,
            reflex=self.reflex,
            gripper_final=self.gripper_final,
            greedy_for=self.greedy_for,
            undo_wrong_grasp=self.undo_wrong_grasp,
        )


def improved(config: FullPlanningConfig) -> FullPlanningConfig:
    """``config`` with the improved imitator, measured beside CH's.

    The measurements are in docs/decisions/execution-trials.md.

    The gripper's load guarded (``guard="gripper"``), no random grasp or release
    while carrying (``safe_exploration``) and each module primed for the primitive the
    demonstrator was seen taking (``priming="action"``), as in the improved wall builder.
    """
    return dataclasses.replace(config, guard="gripper", safe_exploration=True, priming="action")


def _figure6_only(names: frozenset[str]) -> frozenset[str]:
    beyond = (NOT_PREFIX, REACH_PREFIX)
    return frozenset(c for c in names if c != HAND_EMPTY and not c.startswith(beyond))


#: ``ch_plans``'s timeout: every attempt gets this long, however many effects come true.
CH_PLANS_T0 = 2400.0


def ch_plans(config: FullPlanningConfig) -> FullPlanningConfig:
    """``config`` with the imitator that makes CH's sequence of plans.

    The measurements are in docs/decisions/execution-trials.md.

    The improved imitator's three parts (``improved``), and eight more, all beyond the
    paper: the imitator perceives ``Hand-Empty``; a module works the gripper only in a
    step whose demonstrator did, both ways there (``effectors="gripper-steps"``);
    operators need false what the step before them made false
    (``negative_preconditions``), so that Pull-Away is planned and red is set down away
    from green; a wrong grasp is undone; the imitator perceives the claw's reach
    (``reach``), so that Go-Blue carries green up to blue; the steps that work the
    gripper are replayed 10 passes (``gripper_replay``), so that Pickup-Green has learnt
    a grasp before its first attempt; a stalled forward move is followed by the back-off
    reflex (``reflex``), so that a module pressed against a wall with its target behind
    it gets free; and every attempt has ``CH_PLANS_T0`` (2400 s) whatever comes true
    (``rho=1``). Plan 3 succeeds only if Pickup-Green, Go-Blue and Drop-Green, none of
    them practised before, each succeed at their first attempt; spec §7's shrinking
    timeout (ρ = 0.5: a seven-effect Go-Red has 9.4 s) ends most of those attempts
    first. The cost is the two timeouts CH's sequence needs to run out, Op0's in plan 1
    and Op8's in plan 2: 2400 s each.
    """
    return dataclasses.replace(
        improved(config),
        hand_empty=True,
        effectors="gripper-steps",
        t0=CH_PLANS_T0,
        rho=1.0,
        negative_preconditions=True,
        undo_wrong_grasp=True,
        reach=True,
        gripper_replay=10,
        reflex=True,
    )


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
    check_step_options(
        "full-planning",
        config.guard,
        config.effectors,
        config.priming,
        config.gamma,
        config.alpha,
    )
    if config.focus_goal and not config.focus:
        raise ConfigError("full-planning: focus_goal narrows the focus; it needs focus=true")


def _perceive(config: FullPlanningConfig) -> Perceive:
    base = conditions_with_hand if config.hand_empty else conditions
    if not config.reach:
        return base

    def with_reach(world: World, robot: int) -> frozenset[str]:
        return base(world, robot) | reach_conditions(world, robot)

    return with_reach


def _observe(config: FullPlanningConfig, traces: list[Trace], seed: int) -> Observed:
    """The operators and primed modules from both demonstrations under ``config``."""
    return observe(
        traces,
        ColourSensor(COLOURS, sides=config.front_sides, reach=config.reach),
        seed=seed,
        perceive=_perceive(config) if config.hand_empty or config.reach else None,
        options=ObserveOptions(
            effectors=config.effectors,
            priming=config.priming,
            focus=config.focus,
            focus_goal=config.focus_goal,
            gamma=config.gamma,
            alpha=config.alpha,
            negative_preconditions=config.negative_preconditions,
            gripper_replay=config.gripper_replay,
        ),
    )


def _demonstrations(seed: int) -> list[Trace]:
    return [record_demonstration(name, seed) for name in ("ch-demo1", "ch-demo2")]


def _imitator_and_scene(
    config: FullPlanningConfig, traces: list[Trace], k: int
) -> tuple[Imitator, WorldConfig, int]:
    """Run k's imitator (its modules primed by both demonstrations) and blocked scene."""
    observed = _observe(config, traces, config.seed * 1000 + k)
    rng = np.random.default_rng(np.random.SeedSequence([config.seed, 44, k]))
    scene = ch_demo2_scene(rng)
    world_seed = int(rng.integers(2**63 - 1))
    cap = min(config.max_time, 3600.0) if config.quick else config.max_time
    imitator = Imitator(
        observed,
        GOAL,
        t0=config.t0,
        rho=config.rho,
        max_time=cap,
        perceive=_perceive(config),
        rules=config.rules(),
    )
    return imitator, scene, world_seed


def _run_once(
    config: FullPlanningConfig, traces: list[Trace], k: int
) -> tuple[ImitatorOutcome, dict[str, Any]]:
    """Run k's outcome, and what it did with the objects: held green, how far each moved."""
    imitator, scene, world_seed = _imitator_and_scene(config, traces, k)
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


def _run_records(
    config: FullPlanningConfig, traces: list[Trace], condition: str
) -> list[dict[str, Any]]:
    """One record per run of the imitator ``config`` describes, labelled ``condition``."""
    records: list[dict[str, Any]] = []
    for k in range(config.n_runs):
        out, handled = _run_once(config, traces, k)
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
                "condition": condition,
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

    With ``beside_improved`` the improved imitator (``improved``) runs the same runs
    too, reported under ``metrics["improved"]``; with ``beside_ch_plans`` the imitator
    that makes CH's plans (``ch_plans``), under ``metrics["ch_plans"]``.
    """
    _check(config)
    traces = _demonstrations(config.seed)
    observed = _observe(config, traces, config.seed)
    records = _run_records(config, traces, "imitator")
    rows = figure7_rows(observed.operators, observed.sources)
    metrics: dict[str, Any] = {
        "operators": rows,
        "figure7_rows_matching": sum(r["pre_matches"] and r["effects_match"] for r in rows),
        **_outcomes(records, np.random.default_rng(np.random.SeedSequence([config.seed, 45]))),
        "first_run_plans": records[0]["plans"] if records else [],
    }
    if config.beside_improved and improved(config) != config:
        better = _run_records(improved(config), traces, "improved")
        rng = np.random.default_rng(np.random.SeedSequence([config.seed, 46]))
        metrics["improved"] = _outcomes(better, rng)
        records += better
    if config.beside_ch_plans and ch_plans(config) != config:
        planned = _run_records(ch_plans(config), traces, "ch-plans")
        rng = np.random.default_rng(np.random.SeedSequence([config.seed, 47]))
        metrics["ch_plans"] = _outcomes(planned, rng)
        records += planned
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
_DRAWN = (("imitator", "CH's imitator"), ("improved", "improved"), ("ch-plans", "makes CH's plans"))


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
        ("improved", "improved imitator (guard, safe exploration, action priming)", False),
        ("ch_plans", "imitator that makes CH's plans", True),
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
    planned = m.get("ch_plans")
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
