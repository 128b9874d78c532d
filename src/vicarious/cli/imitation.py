"""Command ``imitate``: one CH imitator run (§4.4 or §4.3), kept frame by frame with its events."""

from __future__ import annotations

import argparse
import json
import sys
from typing import Any

from vicarious.cli import COMMANDS
from vicarious.cli._args import output_dir, output_file, seed
from vicarious.demonstration import animate, annotation
from vicarious.errors import ConfigError
from vicarious.execution import MAX_TIME, event_panel, save_run
from vicarious.execution.recipes import IMITATORS, JUDGED, RECIPES, TASKS, recipe_named
from vicarious.experiments.full_planning import FullPlanningConfig, record_imitator_run
from vicarious.experiments.wall_building import WallBuildingConfig, WallCondition, record_wall_run

__all__ = ["add_commands"]


def add_commands(sub: Any) -> None:
    """Add ``imitate`` and ``recipes`` to the subparsers ``sub``."""
    recipes = sub.add_parser("recipes", help=COMMANDS["recipes"][1])
    recipes.add_argument("name", nargs="?", help="a recipe to show part by part")
    recipes.add_argument("--json", action="store_true", help="print the recipe(s) as JSON")
    recipes.add_argument(
        "--set",
        action="append",
        default=[],
        metavar="PART.FIELD=VALUE",
        help="show the recipe with this change (repeatable), as imitate --set makes it",
    )
    recipes.set_defaults(handler=_recipes)
    cmd = sub.add_parser(
        "imitate",
        help=COMMANDS["imitate"][1],
    )
    cmd.add_argument(
        "--recipe",
        choices=tuple(RECIPES),
        help="the imitator (execution.recipes; default the task's CH, completed: "
        "ch-completed, or ch-completed-wall with --task wall-building); see docs/execution.md",
    )
    cmd.add_argument(
        "--task",
        choices=TASKS,
        help="which experiment's task (default: the recipe's own, else full-planning)",
    )
    cmd.add_argument(
        "--watched",
        type=int,
        default=1,
        help="wall-building: cycles watched before building (default 1, CH §4.3; more "
        "merge each step's instances, beyond the paper)",
    )
    cmd.add_argument("--out", type=output_dir, required=True, help="run directory to write")
    cmd.add_argument("--seed", type=seed, default=0, help="the experiment's root seed (default 0)")
    cmd.add_argument(
        "--run", type=int, default=0, help="which of the experiment's runs (default 0)"
    )
    cmd.add_argument(
        "--max-time",
        type=float,
        default=MAX_TIME,
        help=f"give up after this many simulated seconds (default {MAX_TIME:.0f})",
    )
    cmd.add_argument(
        "--set",
        action="append",
        default=[],
        metavar="PART.FIELD=VALUE",
        help="change the recipe, e.g. --set timing.t0=300 or --set observe.replay=3 "
        "(repeatable; parts: observe, rules, sensors, timing)",
    )
    cmd.add_argument("--gif", type=output_file, help="also write the animation with its event log")
    cmd.add_argument("--every", type=int, default=300, help="GIF: every N-th frame (default 300)")
    cmd.set_defaults(handler=_imitate)


def _recipes(args: argparse.Namespace) -> None:
    if args.name is None:
        if args.set:
            raise ConfigError("recipes: --set changes a named recipe; give its name")
        if args.json:
            print(json.dumps({name: r.to_json() for name, r in RECIPES.items()}, indent=1))
            return
        width = max(len(name) for name in RECIPES)
        for name, recipe in RECIPES.items():
            role = _role(name)
            print(f"{name:<{width}}  {recipe.task:<13}  {role:<13}  {recipe.summary}")
        return
    recipe = recipe_named(args.name, args.set)
    if args.json:
        print(json.dumps(recipe.to_json(), indent=1))
        return
    beyond = recipe.beyond_paper()
    print(f"{recipe.name} ({recipe.task}, {_role(args.name)}): {recipe.summary}")
    print(f"beyond the imitator as written ({IMITATORS[recipe.task]['as written']}):")
    if not beyond:
        print("  (nothing)")
    for key, kind in recipe.departures().items():
        how = "reads" if kind.kind == "P" else "goes beyond"
        print(f"  {key} = {beyond[key]}  [{kind.kind}] {kind.why}; {how} {kind.reads}")
    for part, fields in recipe.to_json().items():
        if isinstance(fields, dict):
            print(f"{part}: " + " ".join(f"{k}={v}" for k, v in fields.items()))


def _role(name: str) -> str:
    """The recipe's role among spec §10's three imitators of its task, or ``beside``."""
    return next(
        (role for roles in IMITATORS.values() for role, n in roles.items() if n == name),
        "beside",
    )


def _imitate(args: argparse.Namespace) -> None:
    if args.every < 1:
        raise ConfigError(f"imitate: --every must be ≥ 1, got {args.every}")
    task = args.task or (RECIPES[args.recipe].task if args.recipe else "full-planning")
    name = args.recipe or JUDGED[task]
    recipe = recipe_named(name, args.set)
    if recipe.task != task:
        raise ConfigError(f"imitate: recipe {name!r} is made for {recipe.task}, not {task}")
    if args.watched != 1 and task != "wall-building":
        raise ConfigError("imitate: --watched is for --task wall-building")
    if task == "wall-building":
        wall = WallBuildingConfig(seed=args.seed, max_time=args.max_time)
        watched = f"-watched-{args.watched}" if args.watched != 1 else ""
        condition = WallCondition(f"{name}{watched}", recipe, watched=args.watched)
        name = condition.name
        outcome, trace = record_wall_run(wall, args.run, condition)
        done = "built the wall"
    else:
        config = FullPlanningConfig(seed=args.seed, max_time=args.max_time)
        outcome, trace = record_imitator_run(config, args.run, recipe)
        done = "reached the goal"
    what = f"{name} imitator" + (f" ({len(args.set)} change(s))" if args.set else "")
    path = save_run(trace, outcome.log, args.out)
    status = done if outcome.success else "gave up"
    print(
        f"{task} run {args.run} (seed {args.seed}): {status} after {outcome.time:.0f} s "
        f"simulated, {what}: {outcome.log.summary()}"
    )
    print(f"wrote {path.parent.parent} ({len(trace)} frames)")
    if args.gif is not None:
        gif = animate(
            trace,
            args.gif,
            every=args.every,
            annotate=event_panel(outcome.log, annotation),
            progress=sys.stderr.isatty(),
        )
        print(f"wrote {gif}")
