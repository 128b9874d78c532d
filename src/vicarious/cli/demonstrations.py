"""Commands ``record`` and ``show``: recorded demonstrations."""

from __future__ import annotations

import argparse
import math
import sys
from pathlib import Path
from typing import Any

from vicarious.behaviours import SCENARIOS, scenario, scenario_seeds
from vicarious.cli import COMMANDS
from vicarious.cli._args import output_dir, output_file, seed
from vicarious.demonstration import FPS, animate, annotation, load_trace, record, save_trace
from vicarious.errors import VicariousError
from vicarious.execution import event_panel, load_events

__all__ = ["MAX_SHOWN", "add_commands", "default_stride"]

#: ``show`` draws at most about this many frames unless ``--every`` is given.
MAX_SHOWN = 1000


def add_commands(sub: Any) -> None:
    """Add ``record`` and ``show`` to the subparsers ``sub``."""
    rec = sub.add_parser("record", help=COMMANDS["record"][1])
    rec.add_argument("scenario", nargs="?", help="scenario name (see `vicarious record --list`)")
    rec.add_argument("--list", action="store_true", help="list the scenarios and exit")
    rec.add_argument("--seed", type=seed, default=0, help="seed of the scene and world (default 0)")
    rec.add_argument("--out", type=output_dir, help="directory to write the demonstration to")
    rec.add_argument("--max-steps", type=int, default=None, help="step cap (default: scenario's)")
    rec.add_argument(
        "--force", action="store_true", help="replace a recording already in --out (kept otherwise)"
    )
    rec.set_defaults(handler=_record)

    show = sub.add_parser("show", help=COMMANDS["show"][1])
    show.add_argument(
        "demo", type=Path, help="a directory written by `vicarious record` or `vicarious imitate`"
    )
    show.add_argument("--out", type=output_file, required=True, help="the GIF to write")
    show.add_argument(
        "--every",
        type=int,
        default=None,
        help=f"draw every N-th frame (default 2, or more to draw at most {MAX_SHOWN:,} frames)",
    )
    show.add_argument("--fps", type=float, default=10.0, help="GIF frames per second (default 10)")
    show.set_defaults(handler=_show)


def default_stride(n_frames: int) -> int:
    """``show``'s frame stride: 2, or more so that at most ``MAX_SHOWN`` frames are drawn.

    An imitator run is about 150,000 frames; drawing every other one would take an hour.
    """
    return max(2, math.ceil(n_frames / MAX_SHOWN))


def _record(args: argparse.Namespace) -> None:
    if args.list:
        width = max(len(name) for name in SCENARIOS)
        for name, sc in SCENARIOS.items():
            print(f"{name:<{width}}  {sc.description}")
        return
    if args.scenario is None or args.out is None:
        raise VicariousError("record: give a SCENARIO and --out DIR (or --list)")
    if (args.out / "meta" / "info.json").exists() and not args.force:
        raise VicariousError(f"record: {str(args.out)!r} holds a recording; --force replaces it")
    sc = scenario(args.scenario)
    max_steps = sc.max_steps if args.max_steps is None else args.max_steps
    rng, world_seed = scenario_seeds(args.seed)
    trace = record(
        sc.scene(rng),
        sc.demonstrator(),
        seed=world_seed,
        max_steps=max_steps,
        scenario=sc.name,
        progress=sys.stderr.isatty(),
    )
    path = save_trace(trace, args.out)
    done = "completed" if trace.completed else f"stopped at the {max_steps}-step cap"
    print(
        f"{sc.name} (seed {args.seed}): {len(trace)} frames ({len(trace) / FPS:.1f} s), {done}, "
        f"{int((trace.signal == 1).sum())} step signals, {int((trace.signal == -1).sum())} "
        f"negative frames"
    )
    print(f"wrote {path}")


def _show(args: argparse.Namespace) -> None:
    if args.out.suffix.lower() != ".gif":
        raise VicariousError(f"show: --out {str(args.out)!r} must end in .gif (it writes a GIF)")
    trace = load_trace(args.demo)
    # An imitator run carries its event log: the plan and the latest events are drawn
    # beside each frame (CH §3.6's failures, backtracks and repairs, as they happen).
    log = load_events(args.demo)
    annotate = annotation if log is None else event_panel(log, annotation)
    every = default_stride(len(trace)) if args.every is None else args.every
    path = animate(
        trace,
        args.out,
        every=every,
        fps=args.fps,
        progress=sys.stderr.isatty(),
        annotate=annotate,
    )
    extra = "" if log is None else f" and {len(log.events)} events"
    print(f"{trace.scenario}: {len(trace)} frames{extra}, every {every} drawn -> {path}")
