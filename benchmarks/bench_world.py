"""World speed: simulated robot-steps per second, CH and GMMH scenes, with IR-SIM beside it."""

from __future__ import annotations

import contextlib
import importlib
import inspect
import io
import json
import math
import os
import statistics
import tempfile
import time
from collections.abc import Callable, Sequence
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import numpy as np

from vicarious.world import (
    Action,
    World,
    WorldConfig,
    ch_vl_scene,
    gmmh_training_scene,
)
from vicarious.world import constants as C

NAME = "world"

#: GMMH scene target: robot-steps per second, one process, no rendering.
GOAL_ROBOT_STEPS_PER_S = 30_000
#: Target ratio of our GMMH speed to IR-SIM's on the equivalent scene.
GOAL_RATIO_VS_IRSIM = 10.0
#: Seed of every generator here: the policy, the CH scene draw and the worlds.
SEED = 20240601
#: Length of the cyclic action schedule, in steps.
SCHEDULE_LEN = 1200
#: A robot counts as "at a wall" when its disc is this close to one (m).
WALL_SLACK = 0.001

#: One step's wheel speeds and gripper command for one robot: (left, right, arm, fingers).
Command = tuple[float, float, float, float]


@dataclass(frozen=True)
class Sizes:
    """How long to run: world steps per timed repeat, repeats, and warm-up steps."""

    steps: int
    repeats: int
    warmup: int
    irsim_steps: int
    irsim_repeats: int


FULL = Sizes(steps=20_000, repeats=5, warmup=2_000, irsim_steps=1_500, irsim_repeats=3)
QUICK = Sizes(steps=3_000, repeats=3, warmup=500, irsim_steps=200, irsim_repeats=2)


# -- the policy --------------------------------------------------------------
def schedule(length: int = SCHEDULE_LEN, seed: int = SEED) -> list[Command]:
    """A fixed cycle of wheel commands that keeps a robot moving and turning.

    Segments of 10-40 steps of straight runs, arcs both ways, spins on the spot
    and short reversals, drawn once from a seeded generator. The gripper is left
    as the scenes start it (arm down, fingers open), so the optical barrier is
    computed every step, as while a GMMH robot searches for food.
    """
    rng = np.random.default_rng(seed)
    vmax = C.MAX_WHEEL_SPEED
    out: list[Command] = []
    while len(out) < length:
        kind = int(rng.choice(5, p=[0.35, 0.2, 0.2, 0.15, 0.1]))
        v = float(rng.uniform(0.4, 1.0)) * vmax
        wheels = {
            0: (v, v),  # straight ahead
            1: (0.3 * v, v),  # arc left
            2: (v, 0.3 * v),  # arc right
            3: (v, -v) if rng.random() < 0.5 else (-v, v),  # spin on the spot
            4: (-0.5 * v, -0.5 * v),  # back off
        }[kind]
        out.extend([(wheels[0], wheels[1], 0.0, 0.0)] * int(rng.integers(10, 41)))
    return out[:length]


def robot_actions(n_robots: int, cmds: Sequence[Command]) -> list[list[Action]]:
    """Per step, one ``Action`` per robot; robot k runs the cycle shifted by k/n of its length."""
    length = len(cmds)
    shifts = [k * length // n_robots for k in range(n_robots)]
    return [[Action(*cmds[(t + s) % length]) for s in shifts] for t in range(length)]


# -- our world ---------------------------------------------------------------
def ch_config() -> WorldConfig:
    """CH VL scene as the experiments use it (IR off): 1 robot, 5 blocks, 4 ft arena."""
    return ch_vl_scene(np.random.default_rng(SEED))


def ch_ir_config() -> WorldConfig:
    """The CH VL scene with the 8 IR sensors on."""
    return ch_vl_scene(np.random.default_rng(SEED), ir=True)


def gmmh_config() -> WorldConfig:
    """GMMH training setup A: 2 robots in twin corridors, 1 food each, IR and camera on."""
    return gmmh_training_scene("A")


def coverage(config: WorldConfig, steps: int) -> dict[str, float]:
    """What the policy exercises, measured on an untimed run: shares of robot-steps."""
    world = World(config, seed=SEED)
    plan = robot_actions(len(world.robots), schedule())
    n = len(world.robots)
    touching = at_wall = ir_seen = 0
    rooms = world.arena.rooms
    r = C.ROBOT_RADIUS + WALL_SLACK
    for t in range(steps):
        world.step(plan[t % len(plan)])
        for i, robot in enumerate(world.robots):
            room = rooms[robot.room]
            touching += bool(world.touching[i])
            at_wall += (
                robot.x - room.x0 <= r
                or room.x1 - robot.x <= r
                or robot.y - room.y0 <= r
                or room.y1 - robot.y <= r
            )
            ir_seen += any(v > 0.0 for v in robot.ir)
    total = n * steps
    return {
        "touching_object": touching / total,
        "at_wall": at_wall / total,
        "ir_nonzero": ir_seen / total,
    }


def time_world(config: WorldConfig, sizes: Sizes) -> dict[str, Any]:
    """Robot-steps per second of ``World.step`` on ``config``: warm-up, then timed repeats.

    Each repeat builds a fresh world from the same seed (not timed) and times
    ``sizes.steps`` calls of ``step`` with precomputed actions.
    """
    n = len(config.robots)
    plan = robot_actions(n, schedule())
    length = len(plan)

    def one_run(steps: int) -> float:
        world = World(config, seed=SEED)
        step = world.step
        t0 = time.perf_counter()
        for t in range(steps):
            step(plan[t % length])
        return time.perf_counter() - t0

    one_run(sizes.warmup)
    rates = [n * sizes.steps / one_run(sizes.steps) for _ in range(sizes.repeats)]
    best = max(rates)
    return {
        "robots": n,
        "objects": len(config.objects),
        "ir": config.ir,
        "camera": config.camera,
        "world_steps_per_repeat": sizes.steps,
        "repeats": sizes.repeats,
        "best_robot_steps_per_s": round(best, 1),
        "median_robot_steps_per_s": round(statistics.median(rates), 1),
        "all_robot_steps_per_s": [round(x, 1) for x in rates],
        "best_us_per_world_step": round(1e6 * n / best, 2),
        "coverage": {k: round(v, 4) for k, v in coverage(config, sizes.steps).items()},
    }


# -- IR-SIM ------------------------------------------------------------------
def import_irsim() -> Any:
    """Import ``irsim`` headless (Agg backend, its backend chatter swallowed); raise ImportError."""
    os.environ["MPLBACKEND"] = "Agg"
    with contextlib.redirect_stdout(io.StringIO()):
        module = importlib.import_module("irsim")
    # irsim picks an interactive backend at import where one exists; put Agg back.
    importlib.import_module("matplotlib").use("Agg")
    return module


def irsim_scene(config: WorldConfig, collision_mode: str) -> dict[str, Any]:
    """The IR-SIM world equivalent to a vicarious ``config`` (as a YAML-able dict).

    Same rooms (as closed wall linestrings), robots (diff drive, Khepera radius,
    5 % speed noise, wheel-speed limits as (v, w) limits) and objects (static
    circles). The 8 IR rays become an 8-beam lidar2d from the robot centre,
    reaching as far as the IR (body radius + IR range), with small range noise.
    """
    vmax = C.MAX_WHEEL_SPEED
    wmax = 2.0 * vmax / C.AXLE_LENGTH
    reach = C.ROBOT_RADIUS + C.IR_RANGE
    robots = [
        {
            "name": f"robot_{i}",
            "kinematics": {"name": "diff", "noise": True, "alpha": [0.0025, 0.0, 0.0, 0.0025]},
            "shape": {"name": "circle", "radius": C.ROBOT_RADIUS},
            "state": [r.x, r.y, r.theta],
            "vel_min": [-vmax, -wmax],
            "vel_max": [vmax, wmax],
            "sensors": [
                {
                    "type": "lidar2d",
                    "range_min": 0.0,
                    "range_max": reach,
                    "angle_range": 2.0 * math.pi * 7.0 / 8.0,
                    "number": 8,
                    "noise": True,
                    "std": 0.01 * C.IR_RANGE,
                }
            ],
        }
        for i, r in enumerate(config.robots)
    ]
    obstacles: list[dict[str, Any]] = [
        {
            "name": f"object_{j}",
            "shape": {"name": "circle", "radius": o.radius},
            "state": [o.x, o.y, 0.0],
            "static": True,
        }
        for j, o in enumerate(config.objects)
    ]
    for k, room in enumerate(config.arena.rooms):
        corners = [
            [room.x0, room.y0],
            [room.x1, room.y0],
            [room.x1, room.y1],
            [room.x0, room.y1],
            [room.x0, room.y0],
        ]
        obstacles.append(
            {
                "name": f"walls_{k}",
                "shape": {"name": "linestring", "vertices": corners},
                "state": [0.0, 0.0, 0.0],
                "static": True,
            }
        )
    x0, y0 = config.arena.origin
    return {
        "world": {
            "width": config.arena.width,
            "height": config.arena.height,
            "offset": [x0, y0],
            "step_time": C.DT,
            "collision_mode": collision_mode,
            "control_mode": "auto",
        },
        "robot": robots,
        "obstacle": obstacles,
    }


def irsim_actions(n_robots: int, cmds: Sequence[Command]) -> list[list[np.ndarray]]:
    """Our wheel-speed schedule as IR-SIM diff-drive commands (v, w), 2x1 arrays per robot."""
    out = []
    for step in robot_actions(n_robots, cmds):
        row = []
        for a in step:
            v = 0.5 * (a.left + a.right)
            w = (a.right - a.left) / C.AXLE_LENGTH
            row.append(np.array([[v], [w]]))
        out.append(row)
    return out


def time_irsim(
    irsim: Any, config: WorldConfig, collision_mode: str, sizes: Sizes
) -> dict[str, Any]:
    """Robot-steps per second of IR-SIM's ``env.step`` on the scene equivalent to ``config``."""
    n = len(config.robots)
    plan = irsim_actions(n, schedule())
    length = len(plan)
    ids = list(range(n))
    accepted = inspect.signature(irsim.EnvBase.__init__).parameters
    options: dict[str, Any] = {"display": False, "disable_all_plot": True, "log_level": "ERROR"}
    if "headless" in accepted:
        options["headless"] = True
    if "seed" in accepted:
        options["seed"] = SEED

    with tempfile.TemporaryDirectory(prefix="bench-irsim-") as tmp:
        world_file = Path(tmp) / "bench_world.yaml"
        # JSON is YAML: the world file is written with the standard library.
        world_file.write_text(json.dumps(irsim_scene(config, collision_mode), indent=1))

        def make() -> Any:
            with contextlib.redirect_stdout(io.StringIO()):
                return irsim.make(str(world_file), **options)

        def one_run(steps: int, probe: Callable[[Any], None] | None = None) -> float:
            env = make()
            step = env.step
            t0 = time.perf_counter()
            for t in range(steps):
                step(plan[t % length], action_id=ids)
                if probe is not None:
                    probe(env)
            elapsed = time.perf_counter() - t0
            env.end(0)
            return elapsed

        tally = {"lidar_hit": 0, "outside_room": 0, "robot_steps": 0}
        rooms = [config.arena.rooms[r.room] for r in config.robots]

        def count(env: Any) -> None:
            for robot, room in zip(env.robot_list, rooms, strict=True):
                x, y = float(robot.state[0, 0]), float(robot.state[1, 0])
                tally["outside_room"] += not room.contains_disc(x, y, C.ROBOT_RADIUS - 0.005)
                ranges = np.asarray(robot.sensors[0].range_data)
                tally["lidar_hit"] += bool(np.any(ranges < C.ROBOT_RADIUS + C.IR_RANGE - 1e-9))
                tally["robot_steps"] += 1

        one_run(min(sizes.warmup, sizes.irsim_steps), count)  # warm-up, and what it exercises
        rates = [
            n * sizes.irsim_steps / one_run(sizes.irsim_steps) for _ in range(sizes.irsim_repeats)
        ]
    best = max(rates)
    return {
        "collision_mode": collision_mode,
        "world_steps_per_repeat": sizes.irsim_steps,
        "repeats": sizes.irsim_repeats,
        "best_robot_steps_per_s": round(best, 1),
        "median_robot_steps_per_s": round(statistics.median(rates), 1),
        "all_robot_steps_per_s": [round(x, 1) for x in rates],
        "best_us_per_world_step": round(1e6 * n / best, 2),
        "coverage": {
            k: round(tally[k] / max(tally["robot_steps"], 1), 4)
            for k in ("lidar_hit", "outside_room")
        },
    }


def irsim_figures(config: WorldConfig, sizes: Sizes) -> dict[str, Any] | str:
    """IR-SIM on the GMMH-equivalent scene, in two collision modes; a string if it cannot run.

    ``contact`` resolves bodies against walls and each other like our world does;
    ``unobstructed`` skips collision handling altogether: IR-SIM's cheapest mode.
    """
    try:
        irsim = import_irsim()
    except ImportError:
        return "not installed"
    version = str(getattr(irsim, "__version__", "unknown"))
    try:
        # Older releases take collision_mode "contact" as "unobstructed" with a warning.
        importlib.import_module("irsim.lib.algorithm.contact")
    except ImportError:
        return f"error: ir-sim {version} has no contact collision mode (needs >= 2.12)"
    try:
        modes = {m: time_irsim(irsim, config, m, sizes) for m in ("contact", "unobstructed")}
    except Exception as exc:
        return f"error: {type(exc).__name__}: {exc}"
    return {
        "version": version,
        "scene": "GMMH twin corridors as linestring walls, 2 diff robots, 2 static circles, "
        "8-beam lidar2d of IR reach",
        **modes,
    }


def run(quick: bool) -> dict[str, Any]:
    """Time the CH, CH+IR and GMMH scenes and IR-SIM beside GMMH; return the figures."""
    sizes = QUICK if quick else FULL
    ch = time_world(ch_config(), sizes)
    ch_ir = time_world(ch_ir_config(), sizes)
    gmmh_cfg = gmmh_config()
    gmmh = time_world(gmmh_cfg, sizes)
    ours = gmmh["best_robot_steps_per_s"]
    figures: dict[str, Any] = {
        "ch": ch,
        "ch_ir": ch_ir,
        "gmmh": gmmh,
        "goal_robot_steps_per_s": GOAL_ROBOT_STEPS_PER_S,
        "meets_goal": ours >= GOAL_ROBOT_STEPS_PER_S,
    }
    irsim = irsim_figures(gmmh_cfg, sizes)
    figures["irsim"] = irsim
    figures["goal_ratio_vs_irsim"] = GOAL_RATIO_VS_IRSIM
    if isinstance(irsim, dict):
        equivalent = irsim["contact"]["best_robot_steps_per_s"]
        fastest = max(irsim[m]["best_robot_steps_per_s"] for m in ("contact", "unobstructed"))
        figures["ratio_vs_irsim"] = round(ours / equivalent, 2)
        figures["ratio_vs_irsim_fastest_mode"] = round(ours / fastest, 2)
        # Judged against IR-SIM's fastest mode, so the claim holds whichever one compares.
        figures["meets_ratio_goal"] = ours / fastest >= GOAL_RATIO_VS_IRSIM
    else:
        figures["ratio_vs_irsim"] = None
        figures["meets_ratio_goal"] = None
    return figures
