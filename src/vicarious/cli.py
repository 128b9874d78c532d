"""The ``vicarious`` command line: list and run experiments, and the demo."""

from __future__ import annotations

import argparse
import dataclasses
import json
import sys
from collections.abc import Sequence
from pathlib import Path

from vicarious import __version__
from vicarious.behaviours import SCENARIOS, scenario, scenario_seeds
from vicarious.demonstration import FPS, animate, load_trace, record, save_trace
from vicarious.errors import VicariousError
from vicarious.experiments import EXPERIMENTS, make_config, run_experiment
from vicarious.experiments.demo import run_demo

__all__ = ["main"]


def _parser() -> argparse.ArgumentParser:
    parser = argparse.ArgumentParser(
        prog="vicarious",
        description="Robots that learn by watching: the CH and GMMH reproductions.",
    )
    parser.add_argument("--version", action="version", version=f"vicarious {__version__}")
    sub = parser.add_subparsers(dest="command", required=True, metavar="COMMAND")

    sub.add_parser("list", help="list the registered experiments and what each reproduces")

    run = sub.add_parser("run", help="run one experiment and write DIR/EXPERIMENT/results.json")
    run.add_argument("experiment", help="experiment name (see `vicarious list`)")
    run.add_argument("--quick", action="store_true", help="a small version, for a quick look")
    run.add_argument("--seed", type=int, default=None, help="root seed (default: the config's)")
    run.add_argument("--out", type=Path, default=Path("runs"), help="output folder (default: runs)")

    rec = sub.add_parser("record", help="record a demonstration to DIR (Parquet + meta/info.json)")
    rec.add_argument("scenario", nargs="?", help="scenario name (see `vicarious record --list`)")
    rec.add_argument("--list", action="store_true", help="list the scenarios and exit")
    rec.add_argument("--seed", type=int, default=0, help="seed of the scene and world (default 0)")
    rec.add_argument("--out", type=Path, help="directory to write the demonstration to")
    rec.add_argument("--max-steps", type=int, default=None, help="step cap (default: scenario's)")

    show = sub.add_parser("show", help="animate a recorded demonstration as a GIF")
    show.add_argument("demo", type=Path, help="a directory written by `vicarious record`")
    show.add_argument("--out", type=Path, required=True, help="the GIF to write")
    show.add_argument("--every", type=int, default=2, help="draw every N-th frame (default 2)")
    show.add_argument("--fps", type=float, default=10.0, help="GIF frames per second (default 10)")

    demo = sub.add_parser("demo", help="robots at work in each arena: a GIF and a summary")
    demo.add_argument("--out", type=Path, default=Path("runs/demo"), help="default: runs/demo")
    demo.add_argument("--seed", type=int, default=0, help="seed of the scenes (default: 0)")
    return parser


def _list() -> None:
    width = max(len(name) for name in EXPERIMENTS)
    for name, exp in EXPERIMENTS.items():
        print(f"{name:<{width}}  {exp.paper}")
        print(f"{'':<{width}}  {exp.summary}")


def _run(args: argparse.Namespace) -> None:
    if args.experiment not in EXPERIMENTS:
        known = ", ".join(EXPERIMENTS)
        raise VicariousError(f"unknown experiment {args.experiment!r} (known: {known})")
    exp = EXPERIMENTS[args.experiment]
    overrides: dict[str, object] = {"quick": args.quick}
    if args.seed is not None:
        overrides["seed"] = args.seed
    config = make_config(exp, **overrides)
    doc = run_experiment(exp, config, args.out)
    print(f"{exp.name}: {exp.paper}")
    print(f"config: {json.dumps(dataclasses.asdict(config))}")
    print(json.dumps(doc["metrics"], indent=2))
    if doc["paper_values"]:
        print(f"paper: {json.dumps(doc['paper_values'])}")
    print(f"wrote {args.out / exp.name / 'results.json'} ({doc['runtime_s']:.1f} s)")


def _record(args: argparse.Namespace) -> None:
    if args.list:
        width = max(len(name) for name in SCENARIOS)
        for name, sc in SCENARIOS.items():
            print(f"{name:<{width}}  {sc.description}")
        return
    if args.scenario is None or args.out is None:
        raise VicariousError("record: give a SCENARIO and --out DIR (or --list)")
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
    trace = load_trace(args.demo)
    path = animate(trace, args.out, every=args.every, fps=args.fps, progress=sys.stderr.isatty())
    print(f"{trace.scenario}: {len(trace)} frames -> {path}")


def main(argv: Sequence[str] | None = None) -> int:
    """Run the command line; return the exit status (2 for bad input, one line on stderr)."""
    args = _parser().parse_args(argv)
    try:
        if args.command == "list":
            _list()
        elif args.command == "run":
            _run(args)
        elif args.command == "record":
            _record(args)
        elif args.command == "show":
            _show(args)
        elif args.command == "demo":
            print(run_demo(args.out, seed=args.seed).text())
    except VicariousError as exc:
        print(f"vicarious: error: {exc}", file=sys.stderr)
        return 2
    except KeyboardInterrupt:
        print("vicarious: interrupted", file=sys.stderr)
        return 130
    return 0


if __name__ == "__main__":
    sys.exit(main())
