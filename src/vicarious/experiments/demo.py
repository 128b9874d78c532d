"""``vicarious demo``: robots at work in each arena, and each demonstrator recorded and animated."""

from __future__ import annotations

import json
import math
import time
from collections.abc import Callable
from dataclasses import dataclass
from pathlib import Path

import numpy as np
import numpy.typing as npt

from vicarious.behaviours import (
    SCENARIOS,
    ForagingAgent,
    correct_behaviour,
    scenario_seeds,
    steer_to,
)
from vicarious.demonstration import RecordingWorld, Trace, animate, annotation, record, save_trace
from vicarious.errors import ConfigError, check_seed
from vicarious.execution import MAX_TIME, event_panel, record_run, save_run
from vicarious.execution.ch_task import GOAL, distinct_plans
from vicarious.execution.recipes import JUDGED, RECIPES
from vicarious.fileio import atomic_write_text
from vicarious.foraging import PENALTIES, RecallLearner, encode, score, training_pool
from vicarious.planning import operator_table
from vicarious.world import (
    Action,
    Colour,
    World,
    ch_demo2_scene,
    ch_vl_scene,
    compose_panels,
    gmmh_recall_scene,
    gmmh_training_scene,
    with_side_panel,
    write_gif,
)
from vicarious.world import constants as WC

__all__ = ["DemoReport", "run_demo"]

#: The demo gives up on a scene after this many steps (our choice: 90 simulated seconds).
DEMO_MAX_STEPS = 900
#: One GIF frame every this many steps (our choice).
FRAME_EVERY = 3
#: Slow down within this distance of the goal, metres (our choice).
_SLOW_RADIUS = 0.10


@dataclass
class _Scene:
    title: str
    world: World
    policy: Callable[[World], list[Action]]
    done: Callable[[World], bool]
    outcome: Callable[[World], str]
    finished_at: int | None = None


def _go_to_green(world: World) -> list[Action]:
    robot = world.robots[0]
    green = next(o for o in world.objects if o.colour is Colour.GREEN)
    far = math.hypot(green.x - robot.x, green.y - robot.y) > _SLOW_RADIUS
    return [steer_to(robot.pose, green.x, green.y, WC.FAST_SPEED if far else WC.SLOW_SPEED)]


def _ch_scene(seed: int) -> _Scene:
    world = World(ch_vl_scene(np.random.default_rng(seed)), seed=seed)

    def touched_green(w: World) -> bool:
        return any(w.objects[j].colour is Colour.GREEN for j in w.touching[0])

    return _Scene(
        "CH: go to green",
        world,
        _go_to_green,
        touched_green,
        lambda w: "touched green" if touched_green(w) else "did not reach green",
    )


def _forage_policy(agents: list[ForagingAgent], imitate: bool) -> Callable[[World], list[Action]]:
    def policy(world: World) -> list[Action]:
        shout = correct_behaviour(agents[0].state(world))
        actions = [agents[0].act(world, shout)]
        for agent in agents[1:]:
            # GMMH §5: the learner executes the behaviour the teacher shouted.
            own = shout if imitate else correct_behaviour(agent.state(world))
            actions.append(agent.act(world, own))
        return actions

    return policy


def _collected(world: World) -> str:
    n = sum(o.collected for o in world.objects)
    return f"{n}/{len(world.objects)} food home"


def _twin_scene(seed: int) -> _Scene:
    world = World(gmmh_training_scene("A"), seed=seed)
    agents = [ForagingAgent(0), ForagingAgent(1)]
    return _Scene(
        "GMMH: learner follows shouts",
        world,
        _forage_policy(agents, imitate=True),
        lambda w: all(o.collected for o in w.objects),
        _collected,
    )


def _arena_scene(seed: int) -> _Scene:
    world = World(gmmh_recall_scene(np.random.default_rng(seed)), seed=seed)
    return _Scene(
        "GMMH: teacher forages",
        world,
        _forage_policy([ForagingAgent(0)], imitate=False),
        lambda w: all(o.collected for o in w.objects),
        _collected,
    )


def _scale(world: World) -> float:
    # The 4 ft CH arena is twice the size of the GMMH ones: draw it at fewer pixels per metre.
    return 300.0 if world.arena.width > 1.0 else 500.0


#: The demonstrations the demo records, and the frame stride of their animations.
RECORDED = {"ch-demo1": 3, "ch-demo2": 3, "ch-wall": 10, "gmmh-setup-a": 3, "gmmh-setup-b": 3}


@dataclass(frozen=True)
class DemoReport:
    """What the demo did: one line per scene and recording, the files, and the wall time."""

    lines: tuple[str, ...]
    gif: Path
    summary: Path
    wall_s: float

    def text(self) -> str:
        """The one-screen summary."""
        return "\n".join(
            [
                "vicarious demo: robots in the simulated Khepera world",
                *self.lines,
                f"overview animation: {self.gif}",
                f"wall time: {self.wall_s:.1f} s",
            ]
        )


def _overview(out: Path, seed: int, max_steps: int) -> tuple[Path, list[str]]:
    scenes = [_ch_scene(seed), _twin_scene(seed), _arena_scene(seed)]
    sheets = []
    for step in range(max_steps + 1):
        if step % FRAME_EVERY == 0 or all(s.finished_at is not None for s in scenes):
            panels = [s.world.render(scale=_scale(s.world)) for s in scenes]
            captions = [f"{s.title}  t={s.world.time:5.1f} s" for s in scenes]
            sheets.append(compose_panels(panels, captions))
        if all(s.finished_at is not None for s in scenes) or step == max_steps:
            break
        for s in scenes:
            if s.finished_at is None:
                s.world.step(s.policy(s.world))
                if s.done(s.world):
                    s.finished_at = s.world.t
    gif = write_gif(out / "demo.gif", sheets, fps=10.0 / FRAME_EVERY * 2)
    lines = [
        f"- {s.title}: {s.outcome(s.world)} after {s.world.t} steps "
        f"({s.world.time:.1f} s simulated)"
        for s in scenes
    ]
    return gif, lines


#: One frame of the imitator's animation every this many world steps (our choice: 60 s).
IMITATOR_FRAME_EVERY = 600


def _imitator_pass(out: Path, seed: int, traces: dict[str, Trace], max_time: float) -> list[str]:
    """CH §4.4 once, by the imitator the paper's claims are judged on (CH, completed,
    spec §10): observe both demonstrators; plan, learn and repair in the blocked scene.

    The run is kept frame by frame in ``imitator/`` with its event log, so
    ``vicarious show out/imitator`` draws it again; ``imitator.gif`` is that drawing.
    """
    recipe = RECIPES[JUDGED["full-planning"]]
    observed = recipe.observed([traces["ch-demo1"], traces["ch-demo2"]], seed)
    rng = np.random.default_rng(np.random.SeedSequence([seed, 44, 0]))
    world = RecordingWorld(ch_demo2_scene(rng), int(rng.integers(2**63 - 1)))
    imitator = recipe.imitator(observed, GOAL, max_time=max_time)
    outcome, trace = record_run(imitator, world, f"CH imitator ({recipe.name}, full planning)")
    save_run(trace, outcome.log, out / "imitator")
    animate(
        trace,
        out / "imitator.gif",
        every=IMITATOR_FRAME_EVERY,
        fps=8.0,
        annotate=event_panel(outcome.log, annotation),
    )
    atomic_write_text(out / "operators.md", operator_table(observed.operators) + "\n")
    atomic_write_text(
        out / "imitator_events.json", json.dumps(outcome.log.to_json(), indent=1) + "\n"
    )
    status = "reached the goal" if outcome.success else "did not reach the goal"
    plans = " | ".join(" ".join(p) for p in distinct_plans(outcome.plans)[:4])
    return [
        f"CH imitator, CH completed (recipe {recipe.name}: {recipe.summary}): {status} after "
        f"{outcome.time:.0f} s simulated, {outcome.log.summary()} -> imitator.gif "
        f"(vicarious show {out / 'imitator'} --out FILE.gif redraws it)",
        f"  plans: {plans}",
    ]


#: Training episodes the demo's GMMH learner follows before foraging alone (our choice).
RECALL_TRAINING = (3, 2)


def _recall_pass(out: Path, seed: int) -> list[str]:
    """GMMH once: train on a few episodes, then forage alone in the arena (series 3 rules)."""
    pool = training_pool(seed, *RECALL_TRAINING)
    files = [episode.experience().unique() for episode in pool]
    learner = RecallLearner().fit(files)
    rng = np.random.default_rng(np.random.SeedSequence([seed, 61]))
    scene = gmmh_recall_scene(rng)
    world = World(scene, seed=int(rng.integers(2**63 - 1)))
    agent = ForagingAgent(0)
    frames: list[npt.NDArray[np.uint8]] = []
    correct = 0
    while world.t < 800 and not all(o.collected for o in world.objects):
        state = agent.state(world)
        chosen = learner.predict(encode(state, learner.variant_), rng)
        teacher = correct_behaviour(state)
        correct += chosen is teacher
        if world.t % 4 == 0:
            lines = [
                "GMMH learner, recall",
                f"step {world.t}",
                f"recalled: {chosen.name}",
                f"teacher would: {teacher.name}",
                f"correct so far: {correct}/{world.t + 1}",
            ]
            frames.append(with_side_panel(world.render(scale=500.0), lines, width=240))
        world.step([agent.act(world, chosen)])
    collected = sum(o.collected for o in world.objects)
    value = score(correct, max(world.t, 1), PENALTIES[3](len(world.objects) - collected, 2))
    write_gif(out / "recall.gif", frames, fps=10.0)
    return [
        f"GMMH learner ({len(files)} filtered experience files): score {value:.1f}, "
        f"food {collected}/{len(world.objects)} in {world.t} steps -> recall.gif"
    ]


def _recordings(
    out: Path, seed: int, max_steps: int | None, recorded: dict[str, int]
) -> tuple[list[str], dict[str, Trace]]:
    lines = ["recorded demonstrations (vicarious show DIR --out FILE.gif redraws them):"]
    traces: dict[str, Trace] = {}
    for name, every in recorded.items():
        sc = SCENARIOS[name]
        rng, world_seed = scenario_seeds(seed)
        cap = sc.max_steps if max_steps is None else min(max_steps, sc.max_steps)
        trace = record(
            sc.scene(rng), sc.demonstrator(), seed=world_seed, max_steps=cap, scenario=name
        )
        save_trace(trace, out / "demonstrations" / name)
        traces[name] = trace
        gif = animate(trace, out / f"{name}.gif", every=every)
        status = "completed" if trace.completed else "stopped at the cap"
        steps = int((trace.signal == 1).sum())
        lines.append(
            f"- {name}: {len(trace)} frames ({len(trace) / 10:.1f} s), {status}, "
            f"{steps} step signals -> {gif.name}"
        )
    return lines, traces


def run_demo(
    out: Path,
    seed: int = 0,
    max_steps: int = DEMO_MAX_STEPS,
    record_cap: int | None = None,
    imitator_time: float = MAX_TIME,
    recorded: dict[str, int] | None = None,
) -> DemoReport:
    """Drive a robot in each arena and record every demonstrator; write it all under ``out``.

    Writes ``demo.gif`` (the three arenas side by side), one animation per recorded
    demonstration, the recordings under ``demonstrations/``, one pass of the CH
    imitator (the run in ``imitator/``, ``imitator.gif`` with its event log,
    ``operators.md``, ``imitator_events.json``), one GMMH recall episode (``recall.gif``), and
    ``summary.txt``.

    Args:
        out: Output folder.
        seed: Seed of every scene.
        max_steps: Step cap of the overview scenes.
        record_cap: Step cap of the recordings (default: each scenario's own).
        imitator_time: Simulated seconds the imitator may take.
        recorded: Scenarios to record, each with its animation's frame stride
            (default ``RECORDED``; must include ch-demo1 and ch-demo2).
    """
    if max_steps < 1:
        raise ConfigError(f"demo: max_steps must be ≥ 1, got {max_steps}")
    seed = check_seed(seed, "demo")
    start = time.perf_counter()
    gif, lines = _overview(out, seed, max_steps)
    chosen = RECORDED if recorded is None else recorded
    if not {"ch-demo1", "ch-demo2"} <= set(chosen):
        raise ConfigError("demo: the imitator needs the ch-demo1 and ch-demo2 recordings")
    more, traces = _recordings(out, seed, record_cap, chosen)
    lines += more
    lines += _imitator_pass(out, seed, traces, imitator_time)
    lines += _recall_pass(out, seed)
    report = DemoReport(tuple(lines), gif, out / "summary.txt", time.perf_counter() - start)
    atomic_write_text(report.summary, report.text() + "\n")
    return report
