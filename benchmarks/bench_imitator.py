"""CH imitator speed: the full-planning experiment on one core (issue 7's goal: its 10 runs
in < 60 s), each imitator it runs timed on its own, and how many simulated seconds the wall
builder runs per wall-clock second."""

from __future__ import annotations

import time
from typing import Any

from vicarious.experiments.full_planning import FullPlanningConfig
from vicarious.experiments.full_planning import run as run_full_planning
from vicarious.experiments.wall_building import WallBuildingConfig, build_scene, imitator_for
from vicarious.world import World

NAME = "imitator"

#: Issue 7: the whole full-planning experiment (10 runs) in under a minute on one core.
GOAL_FULL_PLANNING_S = 60.0


def time_full_planning(quick: bool) -> dict[str, tuple[float, int, int]]:
    """Wall seconds, successes and runs of ``full-planning``'s imitators, each on its own.

    ``ch``: the experiment as CH §4.4 and the issue describe it, CH's imitator alone;
    ``improved`` and ``ch_plans``: the two recipes the experiment runs beside it by
    default, on the same runs. The default experiment costs about their sum.
    """
    out: dict[str, tuple[float, int, int]] = {}
    for name, recipe in (("ch", "faithful"), ("improved", "improved"), ("ch_plans", "ch-plans")):
        config = FullPlanningConfig(quick=quick, recipe=recipe, beside=())
        t0 = time.perf_counter()
        m = run_full_planning(config).metrics
        out[name] = (time.perf_counter() - t0, m["succeeded"], m["runs"])
    return out


def time_wall_builder(max_time: float) -> tuple[float, float]:
    """Wall seconds and simulated seconds of run 0 of the improved wall builder."""
    config = WallBuildingConfig(max_time=max_time)
    imitator = imitator_for(config, 0, config.conditions["improved-wall"])
    scene, world_seed = build_scene(config, 0)
    world = World(scene, seed=world_seed)
    t0 = time.perf_counter()
    outcome = imitator.run(world)
    return time.perf_counter() - t0, outcome.time


def run(quick: bool) -> dict[str, Any]:
    """Full-planning's wall time (2 runs when quick) and the wall builder's simulation rate."""
    timed = time_full_planning(quick)
    wall_s, simulated_s = time_wall_builder(600.0 if quick else 3600.0)
    seconds = timed["ch"][0]
    everything = sum(t for t, _, _ in timed.values())
    figures: dict[str, Any] = {
        "full_planning_runs": timed["ch"][2],
        "full_planning_succeeded": timed["ch"][1],
        "full_planning_improved_succeeded": timed["improved"][1],
        "full_planning_ch_plans_succeeded": timed["ch_plans"][1],
        "full_planning_wall_s": round(seconds, 2),
        "full_planning_improved_wall_s": round(timed["improved"][0], 2),
        "full_planning_ch_plans_wall_s": round(timed["ch_plans"][0], 2),
        "full_planning_with_beside_wall_s": round(everything, 2),
        "wall_builder_simulated_s": round(simulated_s, 1),
        "wall_builder_wall_s": round(wall_s, 2),
        "wall_builder_simulated_s_per_s": round(simulated_s / wall_s, 1),
    }
    if not quick:
        figures["goal_full_planning_s"] = GOAL_FULL_PLANNING_S
        figures["meets_goal"] = seconds < GOAL_FULL_PLANNING_S
        figures["meets_goal_with_beside"] = everything < GOAL_FULL_PLANNING_S
    return figures
