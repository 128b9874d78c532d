"""``wall-building``: CH §4.3 — watch one cycle of the wall builder, then build the wall alone.

CH §4.3: the demonstrator builds a wall of blocks between two markers with its hand-coded
plan (go to a block, pick it up, bring it to the wall, move to the end of the wall,
drop); the imitator observes one cycle, then learns each step by reinforcement and
repeats the memorised sequence until the wall stands. Both are timed over 10 runs
(paper: 1015.2 s and 1596.9 s).

Each run k builds in one scene: the demonstrator builds the whole wall there, and each
imitator condition builds it there from scratch after watching the same one-cycle
demonstration (recorded in a scene of its own). Conditions:

- spec §10's three imitators (``recipes.IMITATORS``): ``faithful-wall`` as written,
  ``ch-completed-wall`` (CH, completed: the one judged against the paper) and
  ``improved-wall`` (ours, beyond the paper);
- beside them (``BESIDE``, or any wall recipe by name): ours reading the nearest block
  alone, after two watched cycles, both; and ``demonstrator-primitives``, the
  demonstrator's own policy held to the imitator's motor primitives
  (``primitive_bound``), which tells the time the primitives cost from the time the
  imitator's learning costs.
"""

from __future__ import annotations

import dataclasses
from collections.abc import Callable
from dataclasses import dataclass
from typing import Any, Self

import numpy as np
from PIL import Image

from vicarious.behaviours import run_demonstration, wall_builder
from vicarious.demonstration import RecordingWorld, Trace, record
from vicarious.errors import ConfigError
from vicarious.execution import (
    MAX_TIME,
    ImitatorOutcome,
    Observed,
    SequenceImitator,
    record_run,
    segments_of,
)
from vicarious.execution.primitive_bound import PrimitiveDemonstrator
from vicarious.execution.recipes import IMITATORS, JUDGED, RECIPES, Recipe, ablate, parse_change
from vicarious.execution.settings import check_imitator_settings
from vicarious.perception import (
    wall_complete,
    wall_condition_vocabulary,
    wall_conditions,
)
from vicarious.runner.base import Experiment, ExperimentResult, TaskKey, register
from vicarious.runner.judging import Doc, Row, Verdict, level_of, pooled_mean, stat_row
from vicarious.runner.stats import summarise
from vicarious.world import (
    WALL_LENGTH,
    Colour,
    World,
    WorldConfig,
    ch_wall_scene,
    compose_panels,
)
from vicarious.world import constants as WC

__all__ = [
    "ABLATED",
    "ABLATIONS",
    "BESIDE",
    "CONDITIONS",
    "WallBuildingConfig",
    "WallCondition",
    "build_scene",
    "collect",
    "imitator_for",
    "learn_from",
    "record_wall_run",
    "run",
    "run_condition",
    "run_task",
    "tasks",
    "watch_cycles",
]

#: Step cap of the one-cycle demonstration and of the demonstrator's whole wall.
DEMO_MAX_STEPS = 12_000
#: CH §4.3's times, simulated seconds.
PAPER_DEMONSTRATOR_S = 1015.2
PAPER_IMITATOR_S = 1596.9


@dataclass(frozen=True)
class WallCondition:
    """Who builds the wall in a condition, and how.

    Attributes:
        name: The condition's name in the records, metrics and report.
        recipe: The imitator's recipe (``execution.recipes``); None for a demonstrator.
        watched: Cycles the imitator watches (CH §4.3: one). Beyond the paper, more:
            the same step seen in each cycle makes one operator of what all its
            instances share and one module primed on all of them
            (``ObserveOptions(merge_every=…)``).
        primitives: For a demonstrator: its own policy held to the imitator's motor
            primitives (``PrimitiveDemonstrator``), which tells the time the primitives
            cost from the time the imitator's learning costs.
    """

    name: str
    recipe: Recipe | None = None
    watched: int = 1
    primitives: bool = False

    def __post_init__(self) -> None:
        if not 1 <= self.watched <= WALL_LENGTH:
            raise ConfigError(
                f"wall-building: {self.name} watches 1-{WALL_LENGTH} cycles, not {self.watched}"
            )


_IMPROVED = RECIPES["improved-wall"]
#: The task of this experiment's recipes.
TASK = "wall-building"
#: The conditions every run has: the demonstrator and spec §10's three imitators.
CONDITIONS = (
    WallCondition("demonstrator"),
    *(WallCondition(name, RECIPES[name]) for name in IMITATORS[TASK].values()),
)
#: Conditions beside them (``WallBuildingConfig.beside``, which also takes any wall
#: recipe's name): ours after two watched cycles (beyond CH's one), and the
#: demonstrator held to the imitator's primitives.
BESIDE = {
    c.name: c
    for c in (
        WallCondition("improved-wall-watched-2", _IMPROVED, watched=2),
        WallCondition("demonstrator-primitives", primitives=True),
    )
}
#: The improved imitator's parts that ``ablation`` puts back as CH has them, one at a
#: time (``recipes.ablate``; a guard goes with safe exploration, replay with replay
#: across siblings).
ABLATED = (
    "observe.replay",
    "observe.cross_replay",
    "observe.shaping",
    "rules.success",
    "rules.safe_exploration",
    "rules.guard",
    "observe.inputs",
    "rules.reflex",
    "observe.alpha",
    "observe.gamma",
    "sensors.sides",
    "sensors.nearest",
    "rules.greedy_for",
)
#: With ``ablation``: each part of ``ABLATED`` put back, and two variations: every
#: primitive primed alike (spec §6's first form) and the changes waited for instead of
#: the goal (beside the goal test's ablation). The order is the report's, and the
#: bootstrap intervals are drawn in it.
_PUT_BACK = {field: ablate(_IMPROVED, field) for field in ABLATED}
ABLATIONS = (
    WallCondition(
        "improved-wall-point-priming",
        _IMPROVED.changed({"observe.priming": "point"}, "improved-wall-point-priming"),
    ),
    *(WallCondition(_PUT_BACK[f].name, _PUT_BACK[f]) for f in ABLATED[:4]),
    WallCondition(
        "improved-wall-changes-test",
        _IMPROVED.changed({"rules.success": "changes"}, "improved-wall-changes-test"),
    ),
    *(WallCondition(_PUT_BACK[f].name, _PUT_BACK[f]) for f in ABLATED[4:]),
)


@dataclass(frozen=True)
class WallBuildingConfig:
    """Settings of ``wall-building``."""

    seed: int = 0
    """Root seed: scenes, demonstrations and the modules' exploration."""
    quick: bool = False
    """Shrink for tests: 1 run, a 1-hour cap."""
    runs: int = 10
    """Runs per condition (CH §4.3: 10)."""
    max_time: float = MAX_TIME
    """An imitator gives up after this many simulated seconds."""
    changes: tuple[str, ...] = ()
    """``PART.FIELD=VALUE`` changes made to every imitator's recipe (``recipes.Recipe``),
    e.g. ``timing.t0=300``."""
    beside: tuple[str, ...] = tuple(BESIDE)
    """Conditions run beside the demonstrator, CH's imitator and ours (``BESIDE``)."""
    ablation: bool = False
    """Also run the improved imitator with each of its parts put back as CH has it
    (``ABLATIONS``)."""

    @property
    def conditions(self) -> dict[str, WallCondition]:
        """The conditions this config runs, in order, each recipe with ``changes``."""
        chosen = [*CONDITIONS, *(_beside(name) for name in self.beside)]
        if self.ablation:
            chosen += ABLATIONS
        changes = dict(parse_change(c, "wall-building") for c in self.changes)
        return {
            c.name: c
            if c.recipe is None
            else dataclasses.replace(c, recipe=c.recipe.changed(changes))
            for c in chosen
        }

    @property
    def n_runs(self) -> int:
        """Runs after the quick flag."""
        return min(self.runs, 1) if self.quick else self.runs

    @property
    def cap(self) -> float:
        """The imitator's time cap after the quick flag."""
        return min(self.max_time, 3600.0) if self.quick else self.max_time

    def scaled(self) -> Self:
        """The config after the quick flag: the fields hold what the run used."""
        return dataclasses.replace(self, runs=self.n_runs, max_time=self.cap)


def _beside(name: str) -> WallCondition:
    """The condition ``name`` of ``BESIDE``, or any wall recipe's of ``RECIPES``.

    Raises:
        ConfigError: for a name that is neither, or a recipe made for another task.
    """
    if name in BESIDE:
        return BESIDE[name]
    recipe = RECIPES.get(name)
    if recipe is None:
        raise ConfigError(
            f"wall-building: beside names {name!r}; known: {list(BESIDE)} or a wall recipe"
        )
    if recipe.task != TASK:
        raise ConfigError(f"wall-building: recipe {name!r} is made for {recipe.task}, not {TASK}")
    return WallCondition(name, recipe)


def _check(config: WallBuildingConfig) -> None:
    check_imitator_settings("wall-building", config)
    config.conditions  # noqa: B018 - the names and the recipes' changes check themselves


def _seeded(config: WallBuildingConfig, purpose: int, k: int) -> tuple[WorldConfig, int]:
    rng = np.random.default_rng(np.random.SeedSequence([config.seed, purpose, k]))
    scene = ch_wall_scene(rng)
    return scene, int(rng.integers(2**63 - 1))


def watch_cycles(config: WallBuildingConfig, k: int, cycles: int = 1) -> Trace:
    """Run k's demonstration: the builder places ``cycles`` blocks.

    CH §4.3 watches "through one cycle", the default; more is beyond the paper.
    """
    scene, world_seed = _seeded(config, 61, k)
    builder = wall_builder(cycles=cycles)
    return record(scene, builder, seed=world_seed, max_steps=DEMO_MAX_STEPS, scenario="ch-wall")


def build_scene(config: WallBuildingConfig, k: int) -> tuple[WorldConfig, int]:
    """Run k's building scene and world seed, the same for every condition."""
    return _seeded(config, 62, k)


def learn_from(trace: Trace, recipe: Recipe, seed: int, watched: int = 1) -> Observed:
    """The imitator's operators and modules from ``watched`` cycles in ``trace``."""
    steps, rest = divmod(len(segments_of(trace)), watched)
    if rest:
        raise ConfigError(
            f"wall-building: the demonstration shows {len(segments_of(trace))} steps, not "
            f"{watched} whole cycles"
        )
    merge = steps if watched > 1 else 0
    return recipe.observed(
        [trace], seed, options=dataclasses.replace(recipe.observe, merge_every=merge)
    )


def imitator_for(config: WallBuildingConfig, k: int, condition: WallCondition) -> SequenceImitator:
    """Run k's imitator of ``condition``, its modules primed by run k's watched cycles."""
    recipe = condition.recipe
    if recipe is None:
        raise ConfigError(f"wall-building: {condition.name} is a demonstrator, not an imitator")
    seed = int(np.random.SeedSequence([config.seed, 63, k]).generate_state(1)[0])
    trace = watch_cycles(config, k, condition.watched)
    return SequenceImitator(
        learn_from(trace, recipe, seed, condition.watched),
        wall_complete,
        perceive=recipe.perceive(),
        timing=recipe.timing,
        max_time=config.cap,
        rules=recipe.rules,
    )


def record_wall_run(
    config: WallBuildingConfig, k: int = 0, condition: str | WallCondition = JUDGED[TASK]
) -> tuple[ImitatorOutcome, Trace]:
    """Run k of an imitator condition with every frame kept: its outcome and its Trace.

    It is the experiment's own run (same demonstration, scene and seeds), so
    ``save_run`` on the result lets ``vicarious show`` draw it with its event log.

    Raises:
        ConfigError: for a bad config, a negative run or a condition that is not an imitator.
    """
    _check(config)
    chosen = config.conditions.get(condition) if isinstance(condition, str) else condition
    if chosen is None or chosen.recipe is None:
        imitators = [name for name, c in config.conditions.items() if c.recipe is not None]
        raise ConfigError(f"wall-building: condition must be one of {imitators}, got {condition!r}")
    if k < 0:
        raise ConfigError(f"wall-building: run index must be ≥ 0, got {k}")
    imitator = imitator_for(config, k, chosen)
    scene, world_seed = build_scene(config, k)
    world = RecordingWorld(
        scene,
        world_seed,
        robot=imitator.robot,
        perceive=wall_conditions,
        vocabulary=wall_condition_vocabulary(),
    )
    return record_run(imitator, world, f"wall-building {chosen.name} run {k}")


def _blocks(world: World) -> list[list[float]]:
    return [[o.x, o.y] for o in world.objects if o.colour is Colour.WHITE and o.active]


def _imitator_record(out: ImitatorOutcome, imitator: SequenceImitator) -> dict[str, Any]:
    attempts = out.log.of("step-started")
    return {
        "success": out.success,
        "time_s": out.time,
        "cycles": imitator.cycles_completed,
        "attempts": len(attempts),
        "failures": len(out.log.of("step-failed")),
        "operators": [
            {"name": op.name, "pre": sorted(op.pre), "effects": sorted(op.add)}
            for op in imitator.cycle
        ],
    }


def tasks(config: WallBuildingConfig) -> list[TaskKey]:
    """One task per (condition, run)."""
    _check(config)
    return [TaskKey(name, k) for name in config.conditions for k in range(config.n_runs)]


def run_task(config: WallBuildingConfig, key: TaskKey) -> dict[str, Any]:
    """Run ``key.seed`` of one condition; its randomness comes from (seed, run) alone."""
    _check(config)
    if key.condition not in config.conditions:
        raise ConfigError(f"wall-building: unknown condition {key.condition!r}")
    return run_condition(config, config.conditions[key.condition], key.seed)


def run_condition(config: WallBuildingConfig, condition: WallCondition, k: int) -> dict[str, Any]:
    """Run k of any ``condition`` (a demonstrator or any wall recipe) in run k's scene."""
    scene, world_seed = build_scene(config, k)
    if condition.recipe is None:
        builder = wall_builder()
        demonstrator = PrimitiveDemonstrator(builder) if condition.primitives else builder
        world, steps = run_demonstration(scene, demonstrator, world_seed, DEMO_MAX_STEPS)
        rec: dict[str, Any] = {"success": wall_complete(world), "time_s": steps * WC.DT}
    else:
        imitator = imitator_for(config, k, condition)
        world = World(scene, seed=world_seed)
        rec = _imitator_record(imitator.run(world), imitator)
    return {"condition": condition.name, "seed": k, **rec, "blocks": _blocks(world)}


def _walls_figure(
    config: WallBuildingConfig, records: dict[str, dict[str, Any]]
) -> Callable[[str], None]:
    """CH Figure 5: run 0's finished walls side by side (blocks where each builder left them)."""

    def write(path: str) -> None:
        scene, world_seed = build_scene(config, 0)
        panels, captions = [], []
        for name, rec in records.items():
            world = World(scene, seed=world_seed)
            whites = [o for o in world.objects if o.colour is Colour.WHITE]
            for o in whites:
                o.held_by = -1
            for o, (x, y) in zip(whites, rec["blocks"], strict=False):
                o.x, o.y = x, y
            for o in whites[len(rec["blocks"]) :]:
                o.collected = True  # held at the end: not on the floor
            world.robots[0].x = -1.0  # the builder is not drawn over the wall
            panels.append(world.render(scale=400.0))
            status = "complete" if rec["success"] else "incomplete"
            captions.append(f"{name}: {status}, {rec['time_s']:.0f} s")
        Image.fromarray(compose_panels(panels, captions)).save(path, format="PNG")

    return write


def _kind(name: str) -> str:
    """A condition's place in the report: ``main``, ``beside`` or ``ablation``."""
    if any(c.name == name for c in CONDITIONS):
        return "main"
    return "ablation" if any(c.name == name for c in ABLATIONS) else "beside"


def _role(name: str) -> str | None:
    """The condition's role among spec §10's three imitators, if it is one."""
    return next((role for role, n in IMITATORS[TASK].items() if n == name), None)


def _ratio_same_runs(recs: list[dict[str, Any]], demo: list[dict[str, Any]]) -> float | None:
    """Mean time over the demonstrator's on the runs both finished (the same scenes)."""
    finished = {r["seed"]: r["time_s"] for r in demo if r["success"]}
    pairs = [
        (r["time_s"], finished[r["seed"]]) for r in recs if r["success"] and r["seed"] in finished
    ]
    if not pairs:
        return None
    return float(np.mean([a for a, _ in pairs]) / np.mean([b for _, b in pairs]))


def collect(config: WallBuildingConfig, task_records: list[dict[str, Any]]) -> ExperimentResult:
    """Times, success and ratios per condition, the operators, and Figure 5's walls."""
    keys = tasks(config)
    if len(task_records) != len(keys):
        raise ConfigError(f"wall-building: {len(task_records)} task records for {len(keys)} tasks")
    stats_rng = np.random.default_rng(np.random.SeedSequence([config.seed, 64]))
    by: dict[str, list[dict[str, Any]]] = {name: [] for name in config.conditions}
    for rec in task_records:
        by[rec["condition"]].append(rec)
    metrics: dict[str, Any] = {}
    for name, recs in by.items():
        done = [r["time_s"] for r in recs if r["success"]]
        metrics[name] = {
            "succeeded": sum(bool(r["success"]) for r in recs),
            "runs": len(recs),
            "time_s": summarise(done, stats_rng),
            # every run, a wall not finished counted at the cap: comparable across
            # conditions that fail in different numbers of runs
            "median_s_failures_at_cap": float(np.median([r["time_s"] for r in recs]))
            if recs
            else None,
        }
    demo_mean = metrics["demonstrator"]["time_s"]["mean"]
    for name in (n for n in config.conditions if n != "demonstrator"):
        mean = metrics[name]["time_s"]["mean"]
        ok = metrics[name]["succeeded"] > 0 and demo_mean > 0
        metrics[name]["ratio_to_demonstrator"] = mean / demo_mean if ok else None
        metrics[name]["ratio_same_runs"] = _ratio_same_runs(by[name], by["demonstrator"])
        if config.conditions[name].recipe is not None:
            metrics[name]["cycles_mean"] = float(np.mean([r["cycles"] for r in by[name]]))
    for name in config.conditions:
        metrics[name]["kind"] = _kind(name)
        role = _role(name)
        if role is not None:
            metrics[name]["role"] = role
    judged = JUDGED[TASK]
    metrics["judged"] = judged
    metrics["operators"] = by[judged][0]["operators"] if by[judged] else []
    metrics["changes"] = list(config.changes)
    metrics["max_time_s"] = config.cap
    # Every part of every recipe run, so that the results say what ran.
    metrics["recipes"] = {
        c.name: c.recipe.to_json() for c in config.conditions.values() if c.recipe is not None
    }
    paper = {
        "demonstrator": {"time_s_mean": PAPER_DEMONSTRATOR_S},
        "imitator": {"time_s_mean": PAPER_IMITATOR_S},
        "ratio": PAPER_IMITATOR_S / PAPER_DEMONSTRATOR_S,
        "runs": 10,
    }
    first = {c.name: by[c.name][0] for c in CONDITIONS if by[c.name]}
    records = [{k: v for k, v in r.items() if k != "operators"} for r in task_records]
    return ExperimentResult(
        metrics=metrics,
        paper_values=paper,
        records=records,
        figures={"walls.png": _walls_figure(config, first)},
    )


def run(config: WallBuildingConfig) -> ExperimentResult:
    """Every condition's runs, then ``collect``."""
    return collect(config, [run_task(config, key) for key in tasks(config)])


# -- the comparison with the paper (report) ----------------------------------------


#: The judged imitator's time ratio to the demonstrator may lie this far either side
#: of the paper's 1.57 (the issue's goal: 1.57 × 0.8 to 1.57 × 1.25); CH gives no spread.
RATIO_BAND = (0.8, 1.25)
#: The judged imitator completes at least this share of its walls (CH: 10 of 10).
WALL_SHARE = 0.9


def _imitators(m: Doc) -> list[tuple[str, Doc]]:
    """The three imitators of ``m``, the judged one first, then as written and ours."""
    names = [m["judged"], *(n for n in IMITATORS[TASK].values() if n != m["judged"])]
    return [(n, m[n]) for n in names if n in m]


def _claim(c: Doc) -> str:
    """An imitator's answer to CH §4.3's claim: walls built, its time over the demonstrator's."""
    ratio = c["ratio_to_demonstrator"]
    return f"{c['succeeded']}/{c['runs']}; " + ("—" if ratio is None else f"{ratio:.2f}×")


def _wall_rows(doc: Doc) -> list[Row]:
    m, paper = doc["metrics"], doc.get("paper_values", {})
    walls = f"{paper['runs']}/{paper['runs']}" if "runs" in paper else None
    claim = None if walls is None else f"{walls}; {paper['ratio']:.2f}×"
    rows = [
        Row(
            f"{c['role']} ({name}): walls completed; mean time / demonstrator's",
            claim,
            _claim(c),
            headline=True,
        )
        for name, c in _imitators(m)
    ]
    rows += [
        stat_row(
            "demonstrator: time to build the wall, s",
            paper.get("demonstrator", {}).get("time_s_mean"),
            m["demonstrator"]["time_s"],
        ),
        Row(
            "demonstrator: walls completed",
            walls,
            f"{m['demonstrator']['succeeded']}/{m['demonstrator']['runs']}",
        ),
    ]
    for name, c in _imitators(m):
        who = f"{c['role']} ({name})"
        rows += [
            Row(f"{who}: walls completed", walls, f"{c['succeeded']}/{c['runs']}"),
            stat_row(
                f"{who}: time to build the wall, s (completed runs)",
                paper.get("imitator", {}).get("time_s_mean"),
                c["time_s"],
            ),
            Row(f"{who}: time / demonstrator's", paper.get("ratio"), c["ratio_to_demonstrator"]),
            Row(f"{who}: cycles completed per run", None, c.get("cycles_mean")),
        ]
    for name, c in m.items():
        kind = c.get("kind") if isinstance(c, dict) else None
        if kind == "ablation" or (kind == "beside" and c.get("cycles_mean") is not None):
            ratio = c.get("ratio_to_demonstrator")
            times = "—" if ratio is None else f"{ratio:.2f}×"
            rows.append(
                Row(
                    f"{kind} {name}: walls completed; median s (unfinished at the cap); "
                    "mean time / demonstrator's",
                    None,
                    f"{c['succeeded']}/{c['runs']}; {c['median_s_failures_at_cap']:.0f}; {times}",
                )
            )
    held = m.get("demonstrator-primitives")
    if held is not None:
        same = held.get("ratio_same_runs")
        rows.append(
            Row(
                "beside demonstrator-primitives (its own policy held to the imitator's motor "
                "primitives): walls completed; time / demonstrator's on the runs both finished",
                None,
                f"{held['succeeded']}/{held['runs']}; " + ("—" if same is None else f"{same:.2f}×"),
            )
        )
    return rows


def _wall_checks(walls: int, runs: int, ratio: float | None, bar: float) -> list[tuple[bool, str]]:
    """CH §4.3's claim: ≥ ``WALL_SHARE`` of the walls complete, at a time ratio to the
    demonstrator within ``RATIO_BAND`` of the paper's ``bar``."""
    low, high = (bar * f for f in RATIO_BAND)
    return [
        (walls >= WALL_SHARE * runs, f"{walls}/{runs} walls completed"),
        (
            ratio is not None and low <= ratio <= high,
            ("no wall finished" if ratio is None else f"at {ratio:.2f}× the demonstrator's time")
            + f" (the paper {bar:.2f}×; {low:.2f}-{high:.2f}×)",
        ),
    ]


def _changed(doc: Doc) -> str:
    changes = doc["metrics"].get("changes") or []
    return f" with {', '.join(changes)}" if changes else ""


def _said(checks: list[tuple[bool, str]]) -> str:
    return "; ".join(("meets: " if ok else "misses: ") + text for ok, text in checks)


def _wall_verdict(doc: Doc) -> Verdict:
    """CH, completed against CH §4.3 (``_wall_checks``); as written and ours named beside.

    The demonstrator's own walls are shown, not judged: the claim is the imitator's.
    """
    m, paper = doc["metrics"], doc["paper_values"]
    judged = m[m["judged"]]
    checks = _wall_checks(
        judged["succeeded"], judged["runs"], judged["ratio_to_demonstrator"], paper["ratio"]
    )
    others = "; ".join(f"{c['role']} ({n}): {_claim(c)}" for n, c in _imitators(m)[1:])
    return Verdict(
        level_of([ok for ok, _ in checks]),
        f"judged: CH, completed ({m['judged']}{_changed(doc)}), within "
        f"{m['max_time_s']:.0f} s: {_said(checks)} (beside it, {others})",
    )


def _pooled_verdict(docs: list[Doc]) -> Verdict:
    """CH, completed over several root seeds: ≥ ``WALL_SHARE`` of the walls on every seed,
    and the time ratio of every finished wall to every demonstrator's within the band."""
    name = docs[0]["metrics"]["judged"]
    judged = [d["metrics"][name] for d in docs]
    demo = [d["metrics"]["demonstrator"]["time_s"] for d in docs]

    mine, theirs = pooled_mean([c["time_s"] for c in judged]), pooled_mean(demo)
    ratio = None if mine is None or not theirs else mine / theirs
    walls = sum(c["succeeded"] for c in judged)
    runs = sum(c["runs"] for c in judged)
    checks = _wall_checks(walls, runs, ratio, docs[0]["paper_values"]["ratio"])
    every = all(c["succeeded"] >= WALL_SHARE * c["runs"] for c in judged)
    checks[0] = (every, f"{checks[0][1]} (≥ {WALL_SHARE:.0%} on every seed)")
    return Verdict(
        level_of([ok for ok, _ in checks]),
        f"judged: CH, completed ({name}{_changed(docs[0])}) over {len(docs)} root seeds, "
        f"pooled: {_said(checks)}",
    )


# -- registry and fallbacks --------------------------------------------------------------


EXPERIMENT = register(
    Experiment(
        compare=_wall_rows,
        judge=_wall_verdict,
        judge_seeds=_pooled_verdict,
        name="wall-building",
        paper="CH §4.3, Figure 5 (demonstrator 1015.2 s, imitator 1596.9 s)",
        summary="Watch one cycle of the wall builder, then learn the steps and build the wall.",
        config_type=WallBuildingConfig,
        run=run,
        tasks=tasks,
        run_task=run_task,
        collect=collect,
    )
)
