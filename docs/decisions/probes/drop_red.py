"""CH §4.4's plan 3, probed: where Drop-Red leaves red, and whether green is clear after it.

Run from the repository root, e.g.::

    .venv/bin/python docs/decisions/probes/drop_red.py faithful 1000 1001 1002 1003 1004

For each root seed it runs ``full-planning``'s 10 runs of the recipe (with ``--set``
changes) and, after every attempt of the operator learned from Drop-Red (Figure 7's
Op7) that succeeds, reads how far red then stands from where the scene put it and
whether ``Clear-Green`` holds. It prints one JSON line per seed: the successful
Drop-Red attempts, the median and largest distance red was moved, how many left green
clear, and the three commonest second plans. The runs are the experiment's own (``full_planning.run_recipe``); the
probe only wraps ``execute_step`` to look at the world after each attempt.
"""

from __future__ import annotations

import argparse
import json
import math
import sys
from collections import Counter
from typing import Any

import numpy as np

import vicarious.execution.imitator as imitator_module
from vicarious.execution.recipes import recipe_named
from vicarious.experiments import full_planning as fp
from vicarious.perception import conditions
from vicarious.world import Colour, World


def probe(name: str, changes: list[str], seed: int) -> dict[str, Any]:
    """Drop-Red's successful attempts on root seed ``seed``: red's displacement, green clear."""
    recipe = recipe_named(name, changes)
    config = fp.FullPlanningConfig(seed=seed, beside=())
    traces = [fp.record_demonstration(n, seed) for n in ("ch-demo1", "ch-demo2")]
    sources = recipe.observed(traces, seed).sources
    drop = next(name for name, (_, step) in sources.items() if step == "Drop-Red")
    moved: list[float] = []
    clear = 0
    real = imitator_module.execute_step

    def watched(op: Any, module: Any, world: World, context: Any, **kwargs: Any) -> Any:
        nonlocal clear
        monitor = real(op, module, world, context, **kwargs)
        if op.name.rstrip("*") == drop and op.add <= context.perceive(world, context.robot):
            red = next(o for o in world.objects if o.colour is Colour.RED)
            start = next(o for o in world.config.objects if o.colour is Colour.RED)
            moved.append(100.0 * math.hypot(red.x - start.x, red.y - start.y))
            clear += "Clear-Green" in conditions(world, context.robot)
        return monitor

    imitator_module.execute_step = watched  # type: ignore[assignment]
    try:
        records = fp.run_recipe(config, recipe, traces)
    finally:
        imitator_module.execute_step = real
    second = Counter(" ".join(r["plans"][1]) for r in records if len(r["plans"]) > 1)
    return {
        "recipe": name,
        "seed": seed,
        "drop_red_succeeded": len(moved),
        "red_moved_cm_median": round(float(np.median(moved)), 1) if moved else None,
        "red_moved_cm_max": round(max(moved), 1) if moved else None,
        "green_clear_after": clear,
        "plan2": dict(second.most_common(3)),
    }


def main(argv: list[str]) -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("recipe")
    parser.add_argument("seeds", nargs="+", type=int)
    parser.add_argument("--set", action="append", default=[], dest="changes")
    args = parser.parse_args(argv)
    for seed in args.seeds:
        print(json.dumps(probe(args.recipe, args.changes, seed)), flush=True)


if __name__ == "__main__":
    main(sys.argv[1:])
