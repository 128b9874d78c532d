"""Commands ``reproduce`` and ``report``: every experiment, resumable, and the report of it."""

from __future__ import annotations

import argparse
import sys
import time
from pathlib import Path
from typing import Any

from vicarious.cli import COMMANDS
from vicarious.cli._args import output_dir
from vicarious.report.build import write_report
from vicarious.runner.backends import BACKENDS
from vicarious.runner.reproduce import ReproduceOptions, finalize, reproduce

__all__ = ["add_commands"]


def add_commands(sub: Any) -> None:
    """Add ``reproduce`` and ``report`` to the subparsers ``sub``."""
    rep = sub.add_parser(
        "reproduce",
        help=COMMANDS["reproduce"][1],
        description="Run every registered experiment (or those named with --only; those "
        "that need an extra only with --all) as tasks; "
        "each finished task is appended to DIR/tasks.jsonl, so a rerun with the same DIR "
        "continues where an interrupted one stopped. Ends by writing DIR/report/.",
    )
    rep.add_argument("--out", type=output_dir, required=True, help="output directory")
    rep.add_argument("--quick", action="store_true", help="each experiment's small version")
    rep.add_argument(
        "--only", nargs="+", default=[], metavar="EXP", help="run only these experiments"
    )
    rep.add_argument(
        "--all",
        action="store_true",
        dest="everything",
        help="also the experiments that need an extra and do not run by default (amlgym)",
    )
    rep.add_argument(
        "--seeds",
        type=int,
        default=1,
        metavar="N",
        help="replicas: run every experiment with N root seeds from --first-seed (default: 1)",
    )
    rep.add_argument(
        "--first-seed",
        type=int,
        default=0,
        metavar="S",
        help="the first root seed (default 0; 1000 and up for seeds that chose nothing)",
    )
    rep.add_argument("--jobs", type=int, default=1, metavar="N", help="tasks at once (default 1)")
    rep.add_argument("--backend", choices=BACKENDS, default="local", help="default: local")
    rep.add_argument(
        "--scheduler",
        default=None,
        metavar="ADDRESS",
        help="Dask scheduler, e.g. tcp://host:8786 (default: start a LocalCluster)",
    )
    rep.add_argument(
        "--fresh", action="store_true", help="delete an earlier run in DIR and start over"
    )
    rep.add_argument("--no-progress", action="store_true", help="no progress bars on stderr")
    rep.set_defaults(handler=_reproduce)

    report = sub.add_parser("report", help=COMMANDS["report"][1])
    report.add_argument("dir", type=Path, help="the --out directory of `vicarious reproduce`")
    report.set_defaults(handler=_report)


def _reproduce(args: argparse.Namespace) -> None:
    options = ReproduceOptions(
        out=args.out,
        only=tuple(args.only),
        quick=args.quick,
        seeds=args.seeds,
        first_seed=args.first_seed,
        jobs=args.jobs,
        backend=args.backend,
        scheduler=args.scheduler,
        fresh=args.fresh,
        progress=not args.no_progress,
        everything=args.everything,
    )
    start = time.perf_counter()
    entries, notes = reproduce(options)
    for note in notes:
        print(note)
    for entry in entries:
        state = "done" if entry.path else f"incomplete ({entry.done}/{entry.total} tasks)"
        print(f"{entry.experiment} seed {entry.root_seed}: {state}, {entry.total} task(s)")
    index = write_report(args.out, entries)
    print(f"wrote {index} ({time.perf_counter() - start:.1f} s)")


def _report(args: argparse.Namespace) -> None:
    entries = finalize(args.dir)
    for entry in entries:
        if entry.rebuilt and entry.path is not None:
            print(f"{entry.path}: could not be read; written anew from the task store")
    missing = [e for e in entries if e.path is None]
    if missing:
        print(
            f"{len(missing)} experiment(s) incomplete: rerun `vicarious reproduce` with the "
            "same flags to finish them",
            file=sys.stderr,
        )
    print(f"wrote {write_report(args.dir, entries)}")
