"""CH imitator speed: the whole full-planning experiment on one core (issue 7's goal: < 60 s),
and how many simulated seconds the wall builder runs per wall-clock second."""

from __future__ import annotations

import time
from typing import Any

from vicarious.experiments.full_planning import FullPlanningConfig
from vicarious.experiments.full_planning import run as run_full_planning
from vicarious.experiments.wall_building import (
    IMPROVED,
    WallBuildingConfig,
    build_scene,
    imitator_for,
)
from vicarious.world import World

NAME = "imitator"

#: Issue 7: the whole full-planning experiment (10 runs) in under a minute on one core.
GOAL_FULL_PLANNING_S = 60.0


def time_full_planning(quick: bool) -> tuple[float, int, int, int, int]:
    """Wall seconds of ``full-planning`` in this process (CH's imitator, and the improved
    one and the one that makes CH's plans beside it, as the experiment runs by default),
    each one's successes, and runs."""
    config = FullPlanningConfig(quick=quick)
    t0 = time.perf_counter()
    result = run_full_planning(config)
    m = result.metrics
    seconds = time.perf_counter() - t0
    beside = m["improved"]["succeeded"], m["ch_plans"]["succeeded"]
    return seconds, m["succeeded"], *beside, m["runs"]


def time_wall_builder(max_time: float) -> tuple[float, float]:
    """Wall seconds and simulated seconds of run 0 of the improved wall builder."""
    config = WallBuildingConfig(max_time=max_time)
    imitator = imitator_for(config, 0, IMPROVED)
    scene, world_seed = build_scene(config, 0)
    world = World(scene, seed=world_seed)
    t0 = time.perf_counter()
    outcome = imitator.run(world)
    return time.perf_counter() - t0, outcome.time


def run(quick: bool) -> dict[str, Any]:
    """Full-planning's wall time (2 runs when quick) and the wall builder's simulation rate."""
    seconds, succeeded, improved_succeeded, planned_succeeded, runs = time_full_planning(quick)
    wall_s, simulated_s = time_wall_builder(600.0 if quick else 3600.0)
    figures: dict[str, Any] = {
        "full_planning_runs": runs,
        "full_planning_succeeded": succeeded,
        "full_planning_improved_succeeded": improved_succeeded,
        "full_planning_ch_plans_succeeded": planned_succeeded,
        "full_planning_wall_s": round(seconds, 2),
        "wall_builder_simulated_s": round(simulated_s, 1),
        "wall_builder_wall_s": round(wall_s, 2),
        "wall_builder_simulated_s_per_s": round(simulated_s / wall_s, 1),
    }
    if not quick:
        figures["goal_full_planning_s"] = GOAL_FULL_PLANNING_S
        figures["meets_goal"] = seconds < GOAL_FULL_PLANNING_S
    return figures
