"""Commands ``list``, ``run`` and ``demo``: the registered experiments and the main job."""

from __future__ import annotations

import argparse
import dataclasses
import json
import sys
from pathlib import Path
from typing import Any

from vicarious.cli import COMMANDS
from vicarious.cli._args import config_setting, output_dir, seed
from vicarious.errors import VicariousError
from vicarious.experiments import EXPERIMENTS, make_config, run_experiment
from vicarious.experiments.demo import run_demo
from vicarious.report import compare, verdict
from vicarious.report.render import fmt

__all__ = ["add_commands"]


def add_commands(sub: Any) -> None:
    """Add ``list``, ``run`` and ``demo`` to the subparsers ``sub``."""
    lst = sub.add_parser("list", help=COMMANDS["list"][1])
    lst.set_defaults(handler=_list)

    run = sub.add_parser("run", help=COMMANDS["run"][1])
    run.add_argument("experiment", help="experiment name (see `vicarious list`)")
    run.add_argument("--quick", action="store_true", help="a small version, for a quick look")
    run.add_argument("--seed", type=seed, default=None, help="root seed (default: the config's)")
    run.add_argument(
        "--out", type=output_dir, default=Path("runs"), help="output folder (default: runs)"
    )
    run.add_argument(
        "--set",
        action="append",
        default=[],
        metavar="NAME=VALUE",
        help="set a config field, e.g. --set runs=3, or for the imitator experiments a recipe "
        "part, e.g. --set timing.t0=300 (repeatable; see the config in results.json)",
    )
    run.add_argument(
        "--recipe",
        metavar="NAME",
        action="append",
        default=[],
        help="full-planning, wall-building: also run this recipe (`vicarious recipes`) beside "
        "the three imitators, unjudged (repeatable); the verdict always judges CH, completed",
    )
    run.add_argument(
        "--json", action="store_true", help="print the whole metrics as JSON, not a summary"
    )
    run.add_argument("--no-progress", action="store_true", help="no progress bar on stderr")
    run.set_defaults(handler=_run)

    demo = sub.add_parser("demo", help=COMMANDS["demo"][1])
    demo.add_argument(
        "--out", type=output_dir, default=Path("runs/demo"), help="default: runs/demo"
    )
    demo.add_argument("--seed", type=seed, default=0, help="seed of the scenes (default: 0)")
    demo.set_defaults(handler=_demo)


def _list(args: argparse.Namespace) -> None:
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
    changes: list[str] = []
    fields = {f.name for f in dataclasses.fields(exp.config_type)}
    takes_changes = "changes" in fields
    for item in args.set:
        if takes_changes and "." in item.partition("=")[0]:
            changes.append(item)  # PART.FIELD=VALUE: a change to the recipes it runs
            continue
        name, value = config_setting(f"run {exp.name}", exp.config_type, item)
        overrides[name] = value
    if changes:
        overrides["changes"] = (*overrides.get("changes", ()), *changes)  # type: ignore[misc]
    if args.recipe:
        if "beside" not in fields or "changes" not in fields:
            raise VicariousError(
                f"run {exp.name}: --recipe runs a recipe beside the imitators of "
                "full-planning or wall-building; this experiment runs none"
            )
        beside = overrides.get("beside", make_config(exp).beside)
        overrides["beside"] = (*beside, *args.recipe)  # type: ignore[misc]
    config = make_config(exp, **overrides)
    progress = not args.no_progress and sys.stderr.isatty()
    doc = run_experiment(exp, config, args.out, progress=progress)
    print(f"{exp.name}: {exp.paper}")
    if args.json:
        print(f"config: {json.dumps(dataclasses.asdict(config))}")
        print(json.dumps(doc["metrics"], indent=2))
        if doc["paper_values"]:
            print(f"paper: {json.dumps(doc['paper_values'])}")
    else:
        print(_summary(doc))
    print(f"wrote {args.out / exp.name / 'results.json'} ({doc['runtime_s']:.1f} s)")


#: Rows of the comparison with the paper that the summary prints at most.
SUMMARY_ROWS = 12


def _summary(doc: dict[str, Any]) -> str:
    """The verdict and the first rows of the comparison with the paper, as text."""
    judged = verdict(doc)
    rows = compare(doc)
    lines = [f"verdict: {judged.level} — {judged.reason}"]
    if rows:
        width = min(60, max(len(r.label) for r in rows[:SUMMARY_ROWS]))
        lines.append(f"  {'quantity':<{width}}  {'ours':>10}  paper")
        for row in rows[:SUMMARY_ROWS]:
            label = row.label if len(row.label) <= width else row.label[: width - 1] + "…"
            paper, ours = fmt(row.paper), fmt(row.ours)
            lines.append(f"  {label:<{width}}  {ours:>10}  {paper}")
        if len(rows) > SUMMARY_ROWS:
            lines.append(f"  … {len(rows) - SUMMARY_ROWS} more rows in the report (--json: all)")
    return "\n".join(lines)


def _demo(args: argparse.Namespace) -> None:
    print(run_demo(args.out, seed=args.seed).text())
