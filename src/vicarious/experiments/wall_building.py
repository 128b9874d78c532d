"""``wall-building``: CH §4.3 — watch one cycle of the wall builder, then build the wall alone.

CH §4.3: the demonstrator builds a wall of blocks between two markers with its hand-coded
plan (go to a block, pick it up, bring it to the wall, move to the end of the wall,
drop); the imitator observes one cycle, then learns each step by reinforcement and
repeats the memorised sequence until the wall stands. Both are timed over 10 runs
(paper: 1015.2 s and 1596.9 s).

Each run k builds in one scene: the demonstrator builds the whole wall there, and each
imitator condition builds it there from scratch after watching the same one-cycle
demonstration (recorded in a scene of its own). Conditions:

- ``faithful``: CH's imitator — priming at the demonstrator's signals only (spec §6);
- ``improved``: beyond the paper, vicarious replay of the demonstrator's inferred
  primitives, similarity shaping, guarding the conditions a step must keep, priming
  the primitive the demonstrator was seen taking, and modules that read only the
  objects their step changes (``IMPROVED``), compared beside it;
- ``demonstrator-primitives`` (beside, diagnostic): the demonstrator's own policy held
  to the imitator's motor primitives (``primitive_bound``), which tells the time the
  primitives cost from the time the imitator's learning costs.
"""

from __future__ import annotations

import dataclasses
import math
from collections.abc import Callable
from dataclasses import dataclass
from typing import Any, Self

import numpy as np
from PIL import Image

from vicarious.behaviours import run_demonstration, wall_builder
from vicarious.demonstration import RecordingWorld, Trace, record
from vicarious.errors import ConfigError
from vicarious.execution import (
    GUARDS,
    MAX_TIME,
    RHO,
    SUCCESS_TESTS,
    T0,
    ImitatorOutcome,
    Observed,
    ObserveOptions,
    SequenceImitator,
    StepRules,
    WallSensor,
    observe,
    record_run,
    segments_of,
)
from vicarious.execution.primitive_bound import PrimitiveDemonstrator
from vicarious.execution.settings import check_imitator_settings, check_step_options
from vicarious.perception import (
    wall_complete,
    wall_condition_vocabulary,
    wall_conditions,
)
from vicarious.reactive import ALPHA, GAMMA
from vicarious.runner.base import Experiment, ExperimentResult, TaskKey, register
from vicarious.runner.judging import Doc, Row, Verdict, level_of, stat_row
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
    "ABLATIONS",
    "CONDITIONS",
    "IMPROVED",
    "NEAREST_CONDITION",
    "PRIMITIVES_CONDITION",
    "WallBuildingConfig",
    "WallOptions",
    "build_scene",
    "collect",
    "imitator_for",
    "learn_from",
    "record_wall_run",
    "run",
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
class WallOptions:
    """How the imitator learns its steps (all off: CH's imitator)."""

    replay: int = 0
    """Passes of vicarious replay of each demonstrated step (``observe``)."""
    cross_replay: int = 0
    """With ``focus``, passes of each approach step's module on its siblings' segments
    ("go to a block" and "move to the end of the wall", ``ObserveOptions(cross_replay=…)``)."""
    shaping: float = 0.0
    """Similarity shaping toward the demonstrator's input at its +1 (``WatkinsQLambda``)."""
    success: str = "effects"
    """What a step waits for (``success_test``): all its ``effects``, its ``changes`` or
    its ``goal`` (the changes that came true last)."""
    safe_exploration: bool = False
    """No random grasp or release while carrying (``execute_step``)."""
    guard: str = "off"
    """Guarded conditions (``execute_step``): ``off``, ``gripper`` (what it holds) or ``all``."""
    effectors: str = "all"
    """Which primitives each module drives (``observe``): ``all`` or the ``observed`` ones."""
    priming: str = "action"
    """How a signal primes a module (``observe``): the primitive the demonstrator was
    seen taking (``action``, spec §6) or every primitive alike (``point``)."""
    focus: bool = False
    """Each module reads only the objects its step changes (``ObserveOptions(focus=…)``)."""
    focus_goal: bool = False
    """With ``focus``, each module reads only the objects of its step's goal, the
    changed effects that came true last (``ObserveOptions(focus_goal=…)``)."""
    gamma: float = GAMMA
    """The modules' discount per decision (CH §4.2: 0.8)."""
    alpha: float = ALPHA
    """The modules' step size (CH §4.2: 0.15)."""
    reflex: bool = False
    """The back-off reflex after a stalled forward primitive (``execution.reflex``)."""
    gripper_final: bool = False
    """A step's gripper change ends it, as a failure unless its effects hold (``execute_step``)."""
    front_sides: bool = False
    """The modules also read on which side of "dead ahead" an object in front lies
    (``WallSensor(sides=True)``, ``execution.inputs.SIDE_PARTS``)."""
    nearest_block: bool = False
    """The modules read the nearest loose block alone instead of every loose block
    (``WallSensor(nearest=True)``): far faster walls, but fewer finished after one
    watched cycle (docs/decisions/execution-trials.md), so not part of ``IMPROVED``."""
    greedy_for: float = 0.0
    """Seconds of each attempt in which the module chooses greedily before it explores
    (``StepRules.greedy_for``; 0: CH, exploring throughout)."""
    watched: int = 1
    """Cycles watched (CH §4.3: one). Beyond the paper, more: the same step seen in
    each cycle makes one operator of what all its instances share and one module
    primed on all of them (``ObserveOptions(merge_every=…)``)."""

    def rules(self) -> StepRules:
        """What runs around each step's module: these options, and drive primitives
        stopped as soon as the step's effects hold (a 4 cm move overshoots a slot)."""
        return StepRules(
            stop_early=True,
            guard=GUARDS[self.guard],
            safe_exploration=self.safe_exploration,
            reflex=self.reflex,
            gripper_final=self.gripper_final,
            greedy_for=self.greedy_for,
        )

    def __post_init__(self) -> None:
        check_step_options(
            "wall-building", self.guard, self.effectors, self.priming, self.gamma, self.alpha
        )
        if self.success not in SUCCESS_TESTS:
            raise ConfigError(f"wall-building: success must be one of {SUCCESS_TESTS}")
        if self.focus_goal and not self.focus:
            raise ConfigError("wall-building: focus_goal narrows the focus; it needs focus=true")
        if self.replay < 0 or self.cross_replay < 0 or not self.shaping >= 0:
            raise ConfigError(
                f"wall-building: replay, cross_replay and shaping must be ≥ 0, got {self}"
            )
        if self.cross_replay and not self.focus:
            raise ConfigError(
                "wall-building: cross_replay reads each step's target with its own focused "
                "sensor; it needs focus=true"
            )
        if not 0.0 <= self.greedy_for < math.inf:
            raise ConfigError(
                f"wall-building: greedy_for must be a finite number ≥ 0, got {self.greedy_for!r}"
            )
        if not 1 <= self.watched <= WALL_LENGTH:
            raise ConfigError(
                f"wall-building: watched must be 1-{WALL_LENGTH} cycles, got {self.watched}"
            )


#: The improved imitator (our choice, measured beside the faithful one): 10 replay
#: passes, shaping 1.0, steps waiting for the effects they change, the gripper's load
#: guarded, no random grasp or release while carrying (chosen on runs of root seed
#: 100), each module primed for the primitive the demonstrator was seen taking (added
#: later: as many walls over root seeds 0, 100 and 200, in about half the time), and
#: each module focused on the objects its step changes (chosen on root seeds 0-900 and
#: checked on 1000-1400: as many walls, in about half the time), and last the back-off
#: reflex with half CH's step size (chosen on root seeds 0-400 and checked on 500-1400:
#: as many walls or more, in about half the time again), the gripper's change final
#: (the same walls, the median time a few per cent lower on every set of seeds), and
#: a discount of 0.95 instead of CH's 0.8 (chosen on root seeds 0-400 and checked
#: on 500-1400: one wall more of 300, the median time lower on every set of seeds), and
#: the front's sides as inputs (chosen on root seeds 0-1400 and checked on
#: 1500-1900: the median time lower in 7 of 8 sets of seeds and watched cycles, three
#: walls fewer of 400), then the first 10 s of each attempt greedy (chosen on
#: root seeds 0-4900 in steps of 100 with one and two watched cycles and the nearest
#: block alone: more or as many walls, the mean 8-23 % lower; checked on 5000-9900),
#: and last each step's goal, waited for and read instead of all its changes (chosen
#: on root seeds 0-4900 in steps of 100 with one and two watched cycles: after one,
#: 498 walls of 500 against 449 in half the time; checked on 5000-9900), then each
#: approach step also replayed 5 passes on the other's segment (chosen on root seeds
#: 0-4900 in steps of 100: after one watched cycle the mean 22 % lower, 18 % with the
#: nearest block alone, after two about the same; checked on 5000-9900).
IMPROVED = WallOptions(
    replay=10,
    cross_replay=5,
    shaping=1.0,
    success="goal",
    guard="gripper",
    safe_exploration=True,
    priming="action",
    focus=True,
    reflex=True,
    alpha=ALPHA / 2,
    gripper_final=True,
    gamma=0.95,
    front_sides=True,
    greedy_for=10.0,
    focus_goal=True,
)
#: The improved imitator reading the nearest loose block alone after one watched cycle
#: (``WallBuildingConfig.nearest_beside``).
NEAREST_CONDITION = "improved-nearest"
#: The demonstrator held to the imitator's primitives (``WallBuildingConfig.primitives_beside``).
PRIMITIVES_CONDITION = "demonstrator-primitives"
#: The conditions: who builds the wall, and how (None: a demonstrator).
CONDITIONS: dict[str, WallOptions | None] = {
    "demonstrator": None,
    "faithful": WallOptions(),
    "improved": IMPROVED,
}
#: With ``ablation``: the improved imitator with one part taken out at a time (the
#: guard goes with safe exploration, which works through it, and the goal focus with
#: the focus it narrows).
ABLATIONS: dict[str, WallOptions] = {
    "improved-point-priming": dataclasses.replace(IMPROVED, priming="point"),
    "improved-no-replay": dataclasses.replace(IMPROVED, replay=0, cross_replay=0),
    "improved-no-cross-replay": dataclasses.replace(IMPROVED, cross_replay=0),
    "improved-no-shaping": dataclasses.replace(IMPROVED, shaping=0.0),
    "improved-all-effects": dataclasses.replace(IMPROVED, success="effects"),
    "improved-changes-test": dataclasses.replace(IMPROVED, success="changes"),
    "improved-changes-focus": dataclasses.replace(IMPROVED, focus_goal=False),
    "improved-no-safe-exploration": dataclasses.replace(IMPROVED, safe_exploration=False),
    "improved-no-guard": dataclasses.replace(IMPROVED, guard="off", safe_exploration=False),
    "improved-no-focus": dataclasses.replace(
        IMPROVED, focus=False, focus_goal=False, cross_replay=0
    ),
    "improved-no-reflex": dataclasses.replace(IMPROVED, reflex=False),
    "improved-ch-alpha": dataclasses.replace(IMPROVED, alpha=ALPHA),
    "improved-gripper-not-final": dataclasses.replace(IMPROVED, gripper_final=False),
    "improved-ch-gamma": dataclasses.replace(IMPROVED, gamma=GAMMA),
    "improved-no-front-sides": dataclasses.replace(IMPROVED, front_sides=False),
    "improved-explore-throughout": dataclasses.replace(IMPROVED, greedy_for=0.0),
}


@dataclass(frozen=True)
class WallBuildingConfig:
    """Settings of ``wall-building``."""

    seed: int = 0
    """Root seed: scenes, demonstrations and the modules' exploration."""
    quick: bool = False
    """Shrink for tests: 1 run, a 1-hour cap."""
    runs: int = 10
    """Runs per condition (CH §4.3: 10)."""
    t0: float = T0
    """Initial step timeout, simulated seconds (spec §7)."""
    rho: float = RHO
    """Timeout factor per newly true effect (spec §7)."""
    max_time: float = MAX_TIME
    """An imitator gives up after this many simulated seconds."""
    ablation: bool = False
    """Also run the improved imitator with each of its parts taken out (``ABLATIONS``)."""
    watched_beside: int = 2
    """Also run the improved imitator after watching this many cycles instead of one
    (``WallOptions.watched``), as condition ``improved-watched-N``; 1 or 0: not."""
    nearest_beside: bool = True
    """Also run the improved imitator reading the nearest loose block alone
    (``WallOptions.nearest_block``), as ``improved-nearest``, and with
    ``watched_beside`` the same after N watched cycles, as ``improved-watched-N-nearest``."""
    primitives_beside: bool = True
    """Also run the demonstrator held to the imitator's motor primitives
    (``PrimitiveDemonstrator``), as ``demonstrator-primitives``."""

    @property
    def conditions(self) -> dict[str, WallOptions | None]:
        """The conditions this config runs, in order."""
        out: dict[str, WallOptions | None] = dict(CONDITIONS)
        if self.nearest_beside:
            out[NEAREST_CONDITION] = dataclasses.replace(IMPROVED, nearest_block=True)
        if self.watched_beside > 1:
            watched = dataclasses.replace(IMPROVED, watched=self.watched_beside)
            out[f"improved-watched-{self.watched_beside}"] = watched
            if self.nearest_beside:
                nearest = dataclasses.replace(watched, nearest_block=True)
                out[f"improved-watched-{self.watched_beside}-nearest"] = nearest
        if self.primitives_beside:
            out[PRIMITIVES_CONDITION] = None
        return {**out, **ABLATIONS} if self.ablation else out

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


def _check(config: WallBuildingConfig) -> None:
    check_imitator_settings("wall-building", config)
    if not 0 <= config.watched_beside <= WALL_LENGTH:
        raise ConfigError(
            f"wall-building: watched_beside must be 0-{WALL_LENGTH}, got {config.watched_beside}"
        )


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


def learn_from(trace: Trace, options: WallOptions, seed: int) -> Observed:
    """The imitator's operators and modules from the watched cycles (``options.watched``)."""
    steps, rest = divmod(len(segments_of(trace)), options.watched)
    if rest:
        raise ConfigError(
            f"wall-building: the demonstration shows {len(segments_of(trace))} steps, not "
            f"{options.watched} whole cycles"
        )
    return observe(
        [trace],
        WallSensor(sides=options.front_sides, nearest=options.nearest_block),
        seed,
        perceive=wall_conditions,
        options=ObserveOptions(
            replay=options.replay,
            cross_replay=options.cross_replay,
            shaping=options.shaping,
            effectors=options.effectors,
            priming=options.priming,
            merge_every=steps if options.watched > 1 else 0,
            focus=options.focus,
            focus_goal=options.focus_goal,
            gamma=options.gamma,
            alpha=options.alpha,
        ),
    )


def imitator_for(
    config: WallBuildingConfig,
    k: int,
    options: WallOptions,
    watch: Callable[[World, SequenceImitator], None] | None = None,
) -> SequenceImitator:
    """Run k's imitator with ``options``, its modules primed by run k's watched cycle."""
    seed = int(np.random.SeedSequence([config.seed, 63, k]).generate_state(1)[0])
    observed = learn_from(watch_cycles(config, k, options.watched), options, seed)
    return SequenceImitator(
        observed,
        wall_complete,
        perceive=wall_conditions,
        t0=config.t0,
        rho=config.rho,
        max_time=config.cap,
        success=options.success,
        rules=options.rules(),
        watch=watch,
    )


def record_wall_run(
    config: WallBuildingConfig, k: int = 0, condition: str = "faithful"
) -> tuple[ImitatorOutcome, Trace]:
    """Run k of an imitator condition with every frame kept: its outcome and its Trace.

    It is the experiment's own run (same demonstration, scene and seeds), so
    ``save_run`` on the result lets ``vicarious show`` draw it with its event log.

    Raises:
        ConfigError: for a bad config, a negative run or a condition that is not an imitator.
    """
    _check(config)
    options = config.conditions.get(condition)
    if options is None:
        imitators = [name for name, o in config.conditions.items() if o is not None]
        raise ConfigError(f"wall-building: condition must be one of {imitators}, got {condition!r}")
    if k < 0:
        raise ConfigError(f"wall-building: run index must be ≥ 0, got {k}")
    imitator = imitator_for(config, k, options)
    scene, world_seed = build_scene(config, k)
    world = RecordingWorld(
        scene,
        world_seed,
        robot=imitator.robot,
        perceive=wall_conditions,
        vocabulary=wall_condition_vocabulary(),
    )
    return record_run(imitator, world, f"wall-building {condition} run {k}")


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
    options = config.conditions[key.condition]
    scene, world_seed = build_scene(config, key.seed)
    if options is None:
        builder = wall_builder()
        demonstrator = (
            PrimitiveDemonstrator(builder) if key.condition == PRIMITIVES_CONDITION else builder
        )
        world, steps = run_demonstration(scene, demonstrator, world_seed, DEMO_MAX_STEPS)
        rec: dict[str, Any] = {"success": wall_complete(world), "time_s": steps * WC.DT}
    else:
        imitator = imitator_for(config, key.seed, options)
        world = World(scene, seed=world_seed)
        rec = _imitator_record(imitator.run(world), imitator)
    return {"condition": key.condition, "seed": key.seed, **rec, "blocks": _blocks(world)}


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
        if config.conditions[name] is not None:
            metrics[name]["cycles_mean"] = float(np.mean([r["cycles"] for r in by[name]]))
    metrics["operators"] = by["faithful"][0]["operators"] if by["faithful"] else []
    metrics["max_time_s"] = config.cap
    paper = {
        "demonstrator": {"time_s_mean": PAPER_DEMONSTRATOR_S},
        "imitator": {"time_s_mean": PAPER_IMITATOR_S},
        "ratio": PAPER_IMITATOR_S / PAPER_DEMONSTRATOR_S,
        "runs": 10,
    }
    first = {name: by[name][0] for name in CONDITIONS if by[name]}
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


def _wall_rows(doc: Doc) -> list[Row]:
    m, paper = doc["metrics"], doc.get("paper_values", {})
    walls = f"{paper['runs']}/{paper['runs']}" if "runs" in paper else None
    rows = [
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
    for name, label in (("faithful", "imitator (CH)"), ("improved", "imitator, improved")):
        c = m[name]
        faithful = name == "faithful"
        rows += [
            Row(
                f"{label}: walls completed",
                walls if faithful else None,
                f"{c['succeeded']}/{c['runs']}",
            ),
            stat_row(
                f"{label}: time to build the wall, s (completed runs)",
                paper.get("imitator", {}).get("time_s_mean") if faithful else None,
                c["time_s"],
            ),
            Row(
                f"{label}: time / demonstrator's",
                paper.get("ratio") if faithful else None,
                c["ratio_to_demonstrator"],
            ),
        ]
    for name, c in m.items():
        if name.startswith("improved-"):
            beside = name.startswith("improved-watched-") or name == "improved-nearest"
            kind = "beside" if beside else "ablation"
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


def _wall_verdict(doc: Doc) -> Verdict:
    """CH's imitator against the paper: its 10 walls, at most its ratio to the
    demonstrator (1596.9 s / 1015.2 s = 1.57) in the same scenes."""
    m, paper = doc["metrics"], doc["paper_values"]
    faithful, improved = m["faithful"], m["improved"]
    ratio = faithful["ratio_to_demonstrator"]
    bar = paper["ratio"]
    ok = [
        m["demonstrator"]["succeeded"] == m["demonstrator"]["runs"],
        faithful["succeeded"] >= 0.9 * faithful["runs"],
        ratio is not None and ratio <= bar,
    ]
    best = improved["ratio_to_demonstrator"]
    at = "" if ratio is None else f", at {ratio:.2f}× the demonstrator's time"
    return Verdict(
        level_of(ok),
        f"CH's imitator completed {faithful['succeeded']}/{faithful['runs']} walls within "
        f"{m['max_time_s']:.0f} s{at} (the paper: {paper['runs']}/{paper['runs']} at "
        f"{bar:.2f}×); beyond the paper, the improved one "
        f"{improved['succeeded']}/{improved['runs']}"
        + (f", at {best:.2f}×" if best is not None else ""),
    )


# -- registry and fallbacks --------------------------------------------------------------


EXPERIMENT = register(
    Experiment(
        compare=_wall_rows,
        judge=_wall_verdict,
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
