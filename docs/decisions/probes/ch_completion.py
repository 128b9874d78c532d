"""CH's imitators completed: run any recipe, with changes, on root seeds, and count.

Run from the repository root, e.g.::

    .venv/bin/python docs/decisions/probes/ch_completion.py planning faithful 1000 1001 \\
        --set timing.t0=1200
    .venv/bin/python docs/decisions/probes/ch_completion.py wall faithful-wall 1000 --cap 3600

For each root seed it runs the experiment's own runs (``full-planning``'s 10 runs in the
blocked scene, or ``wall-building``'s 10 scenes, the demonstrator beside) of the recipe
with the changes, two seeds at a time, and prints one JSON line per seed:
- planning: goals reached, the mean time of those, each of spec §7's five plan targets;
- wall: walls completed, their mean time, the demonstrator's mean time in the same
  scenes and the ratio of the two means, the cycles completed per run.
``--ablate`` runs, instead, the recipe with each part that differs from CH's (as
written) put back one at a time (``recipes.ablate``), one line per part and seed.
Nothing here is an option of the library: it calls the experiments' own run functions.
"""

from __future__ import annotations

import argparse
import json
import sys
from typing import Any

import numpy as np
from joblib import Parallel, delayed

from vicarious.execution.recipes import Recipe, ablate, recipe_named
from vicarious.experiments import full_planning as fp
from vicarious.experiments import wall_building as wb
from vicarious.runner.base import TaskKey


def planning(recipe: Recipe, seed: int, runs: int, cap: float) -> dict[str, Any]:
    """``recipe``'s runs of ``full-planning`` on root seed ``seed``: goals, time, targets."""
    config = fp.FullPlanningConfig(seed=seed, runs=runs, max_time=cap, beside=())
    records = fp.run_recipe(config, recipe)
    done = [r["time_s"] for r in records if r["success"]]
    targets = [sum(bool(r[k]) for r in records) for k in fp.plan_targets((), None)]
    return {
        "recipe": recipe.name,
        "seed": seed,
        "goals": len(done),
        "runs": len(records),
        "mean_s": round(float(np.mean(done)), 1) if done else None,
        "targets": targets,
    }


def wall(recipe: Recipe, seed: int, runs: int, cap: float) -> dict[str, Any]:
    """``recipe``'s runs of ``wall-building`` on root seed ``seed``, the demonstrator beside."""
    config = wb.WallBuildingConfig(seed=seed, runs=runs, max_time=cap, beside=())
    condition = wb.WallCondition(recipe.name, recipe)
    demo, built, cycles = [], [], []
    for k in range(runs):
        demo.append(wb.run_task(config, TaskKey("demonstrator", k)))
        built.append(wb.run_condition(config, condition, k))
        cycles.append(built[-1]["cycles"])
    done = [r["time_s"] for r in built if r["success"]]
    demo_s = [r["time_s"] for r in demo if r["success"]]
    mean = float(np.mean(done)) if done else None
    return {
        "recipe": recipe.name,
        "seed": seed,
        "walls": len(done),
        "runs": runs,
        "mean_s": None if mean is None else round(mean, 1),
        "demonstrator_s": round(float(np.mean(demo_s)), 1),
        "ratio": None if mean is None else round(mean / float(np.mean(demo_s)), 3),
        "cycles": cycles,
    }


def main(argv: list[str]) -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("task", choices=("planning", "wall"))
    parser.add_argument("recipe")
    parser.add_argument("seeds", nargs="+", type=int)
    parser.add_argument("--set", action="append", default=[], dest="changes")
    parser.add_argument("--runs", type=int, default=10)
    parser.add_argument("--cap", type=float, default=8 * 3600.0)
    parser.add_argument("--ablate", action="store_true")
    parser.add_argument("--jobs", type=int, default=2)
    args = parser.parse_args(argv)
    recipe = recipe_named(args.recipe, args.changes)
    recipes = [recipe]
    if args.ablate:
        recipes = [ablate(recipe, field) for field in recipe.beyond_paper()]
    run = planning if args.task == "planning" else wall
    jobs = [(r, s) for r in recipes for s in args.seeds]
    for line in Parallel(n_jobs=args.jobs, return_as="generator")(
        delayed(run)(r, s, args.runs, args.cap) for r, s in jobs
    ):
        print(json.dumps(line), flush=True)


if __name__ == "__main__":
    main(sys.argv[1:])
