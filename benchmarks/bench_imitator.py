"""CH imitator speed: each of full-planning's imitators timed on its own over the
experiment's 10 runs (the goal: CH, completed's 10 runs in ≤ 60 s on one core), and how
many simulated seconds the wall builder runs per wall-clock second."""

from __future__ import annotations

import time
from typing import Any

from vicarious.execution.recipes import IMITATORS, RECIPES
from vicarious.experiments.full_planning import TASK, FullPlanningConfig, run_recipe
from vicarious.experiments.wall_building import WallBuildingConfig, build_scene, imitator_for
from vicarious.world import World

NAME = "imitator"

#: The judged imitator's 10 full-planning runs in at most a minute on one core.
GOAL_FULL_PLANNING_S = 60.0
#: The keys of the figures, by spec §10's role.
_KEYS = {"as written": "as_written", "CH, completed": "ch_completed", "ours": "ours"}


def time_full_planning(quick: bool) -> dict[str, tuple[float, int, int]]:
    """Wall seconds, successes and runs of each of ``full-planning``'s three imitators
    (``recipes.IMITATORS``), each on its own over the same runs."""
    out: dict[str, tuple[float, int, int]] = {}
    config = FullPlanningConfig(quick=quick, beside=())
    for role, name in IMITATORS[TASK].items():
        t0 = time.perf_counter()
        records = run_recipe(config, RECIPES[name])
        out[_KEYS[role]] = (
            time.perf_counter() - t0,
            sum(bool(r["success"]) for r in records),
            len(records),
        )
    return out


def time_wall_builder(max_time: float) -> tuple[float, float]:
    """Wall seconds and simulated seconds of run 0 of our wall builder."""
    config = WallBuildingConfig(max_time=max_time)
    imitator = imitator_for(config, 0, config.conditions[IMITATORS["wall-building"]["ours"]])
    scene, world_seed = build_scene(config, 0)
    world = World(scene, seed=world_seed)
    t0 = time.perf_counter()
    outcome = imitator.run(world)
    return time.perf_counter() - t0, outcome.time


def run(quick: bool) -> dict[str, Any]:
    """Full-planning's wall time per imitator (2 runs when quick) and the wall builder's
    simulation rate."""
    timed = time_full_planning(quick)
    wall_s, simulated_s = time_wall_builder(600.0 if quick else 3600.0)
    figures: dict[str, Any] = {"full_planning_runs": timed["ch_completed"][2]}
    for key, (seconds, succeeded, _) in timed.items():
        figures[f"full_planning_{key}_succeeded"] = succeeded
        figures[f"full_planning_{key}_wall_s"] = round(seconds, 2)
    figures["full_planning_all_wall_s"] = round(sum(t for t, _, _ in timed.values()), 2)
    figures |= {
        "wall_builder_simulated_s": round(simulated_s, 1),
        "wall_builder_wall_s": round(wall_s, 2),
        "wall_builder_simulated_s_per_s": round(simulated_s / wall_s, 1),
    }
    if not quick:
        figures["goal_full_planning_s"] = GOAL_FULL_PLANNING_S
        figures["meets_goal"] = timed["ch_completed"][0] <= GOAL_FULL_PLANNING_S
    return figures
