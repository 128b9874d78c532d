"""Command ``imitate``: one CH imitator run (§4.4 or §4.3), kept frame by frame with its events."""

from __future__ import annotations

import argparse
import dataclasses
import sys
from typing import Any

from vicarious.cli import COMMANDS
from vicarious.cli._args import config_setting, output_dir, output_file, seed
from vicarious.demonstration import animate, annotation
from vicarious.errors import ConfigError
from vicarious.execution import MAX_TIME, event_panel, save_run
from vicarious.experiments.full_planning import (
    FullPlanningConfig,
    ch_plans,
    improved,
    record_imitator_run,
)
from vicarious.experiments.wall_building import (
    NEAREST_CONDITION,
    WallBuildingConfig,
    record_wall_run,
)
from vicarious.world import WALL_LENGTH

__all__ = ["add_commands"]


def add_commands(sub: Any) -> None:
    """Add ``imitate`` to the subparsers ``sub``."""
    cmd = sub.add_parser(
        "imitate",
        help=COMMANDS["imitate"][1],
    )
    cmd.add_argument(
        "--task",
        choices=("full-planning", "wall-building"),
        default="full-planning",
        help="which experiment's imitator (default full-planning, CH §4.4)",
    )
    cmd.add_argument(
        "--imitator",
        choices=("faithful", "improved", "ch-plans"),
        default="faithful",
        help="CH's imitator, the improved one of the task, or (full-planning) the one that "
        "makes CH's plans (docs/decisions/execution-trials.md; default faithful)",
    )
    cmd.add_argument(
        "--watched",
        type=int,
        default=1,
        help="wall-building, improved imitator: cycles watched before building (default 1, "
        "CH §4.3; more merge each step's instances, beyond the paper)",
    )
    cmd.add_argument(
        "--nearest",
        action="store_true",
        help="wall-building, improved imitator: its modules read "
        "the nearest loose block alone (WallOptions.nearest_block, beyond the paper)",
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
        metavar="NAME=VALUE",
        help="set a field of the task's config after the imitator's own settings, e.g. "
        "--set t0=600 (repeatable; the fields of FullPlanningConfig or WallBuildingConfig)",
    )
    cmd.add_argument("--gif", type=output_file, help="also write the animation with its event log")
    cmd.add_argument("--every", type=int, default=300, help="GIF: every N-th frame (default 300)")
    cmd.set_defaults(handler=_imitate)


def _imitate(args: argparse.Namespace) -> None:
    if args.every < 1:
        raise ConfigError(f"imitate: --every must be ≥ 1, got {args.every}")
    if args.watched != 1 and (args.task, args.imitator) != ("wall-building", "improved"):
        raise ConfigError("imitate: --watched is for --task wall-building --imitator improved")
    if args.nearest and (args.task, args.imitator) != ("wall-building", "improved"):
        raise ConfigError("imitate: --nearest is for --task wall-building --imitator improved")
    if args.imitator == "ch-plans" and args.task != "full-planning":
        raise ConfigError("imitate: --imitator ch-plans is for --task full-planning")
    config_type = WallBuildingConfig if args.task == "wall-building" else FullPlanningConfig
    settings = dict(config_setting("imitate", config_type, item) for item in args.set)
    if args.task == "wall-building":
        wall = WallBuildingConfig(seed=args.seed, max_time=args.max_time)
        wall = dataclasses.replace(wall, **settings)  # type: ignore[arg-type]
        condition = args.imitator
        if args.watched != 1:
            if not 1 <= args.watched <= WALL_LENGTH:
                raise ConfigError(f"imitate: --watched must be 1-{WALL_LENGTH}, got {args.watched}")
            wall = dataclasses.replace(wall, watched_beside=args.watched)
            condition = f"improved-watched-{args.watched}" + ("-nearest" if args.nearest else "")
        elif args.nearest:
            condition = NEAREST_CONDITION
        outcome, trace = record_wall_run(wall, args.run, condition)
        what = f"{condition} imitator"
        done = "built the wall"
    else:
        config = FullPlanningConfig(seed=args.seed, max_time=args.max_time)
        if args.imitator == "improved":
            config = improved(config)
        elif args.imitator == "ch-plans":
            config = ch_plans(config)
        config = dataclasses.replace(config, **settings)  # type: ignore[arg-type]
        outcome, trace = record_imitator_run(config, args.run)
        what = f"{args.imitator} imitator"
        done = "reached the goal"
    path = save_run(trace, outcome.log, args.out)
    status = done if outcome.success else "gave up"
    print(
        f"{args.task} run {args.run} (seed {args.seed}): {status} after {outcome.time:.0f} s "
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
