"""Commands ``learn`` and ``plan``: operators from demonstrations, plans for PDDL tasks."""

from __future__ import annotations

import argparse
from pathlib import Path
from typing import Any

from vicarious.cli import COMMANDS
from vicarious.cli._args import output_dir, output_file
from vicarious.demonstration import load_trace
from vicarious.errors import DataError, VicariousError
from vicarious.experiments.planning_ch import segments_from_trace
from vicarious.fileio import atomic_write_text
from vicarious.planning import (
    SEARCHES,
    STRONGEST,
    OperatorLearner,
    PDDLError,
    PlanningError,
    export_pddl,
    load_pddl,
    operator_table,
    plan_text,
    search,
)
from vicarious.segmentation import SEGMENTERS

__all__ = ["METHODS", "add_commands"]

#: Segmentation methods ``learn`` accepts: the demonstrator's own step signal (CH §3.1.1).
METHODS = tuple(SEGMENTERS)


def add_commands(sub: Any) -> None:
    """Add ``learn`` and ``plan`` to the subparsers ``sub``."""
    learn = sub.add_parser("learn", help=COMMANDS["learn"][1])
    learn.add_argument("demos", nargs="+", type=Path, metavar="DEMO", help="recorded demos")
    learn.add_argument("--out", type=output_dir, required=True, help="directory for domain.pddl …")
    learn.add_argument(
        "--method",
        default="signal",
        help="segmenter: signal (the demonstrator's, default) or an induced one on the "
        "4-dim Khepera stream (" + ", ".join(n for n in SEGMENTERS if n != "signal") + ")",
    )
    learn.set_defaults(handler=_learn)

    plan = sub.add_parser("plan", help=COMMANDS["plan"][1])
    plan.add_argument("domain", type=Path, help="the PDDL domain")
    plan.add_argument("problem", type=Path, help="the PDDL problem")
    plan.add_argument(
        "--search",
        default=STRONGEST,
        help=f"one of {', '.join(SEARCHES)} (default {STRONGEST}; dfid is CH's faithful one)",
    )
    plan.add_argument("--max-depth", type=int, default=None, help="plan length bound")
    plan.add_argument("--time-limit", type=float, default=None, help="seconds to give up after")
    plan.add_argument("--out", type=output_file, help="write the plan here as well")
    plan.set_defaults(handler=_plan)


def _learn(args: argparse.Namespace) -> None:
    if args.method not in METHODS:
        raise VicariousError(
            f"learn: unknown --method {args.method!r} (known: {', '.join(METHODS)})"
        )
    segments: list[tuple[frozenset[str], frozenset[str]]] = []
    labels: list[str] = []
    init: frozenset[str] = frozenset()
    goal: frozenset[str] = frozenset()
    for k, demo in enumerate(args.demos):
        trace = load_trace(demo)
        if args.method == "signal":
            bounds = trace.boundaries()
        else:
            # CH §3.2: with an induced segmenter the end of a segment counts as the signal.
            stream = trace.khepera_stream()
            bounds = SEGMENTERS[args.method]().fit(stream).predict()
        found = segments_from_trace(trace, bounds)
        if k == 0:
            init, goal = trace.conditions_at(0), found[-1][1]
        segments += found
        labels += [trace.label_at(s) for s in [0, *bounds]]
    try:
        ops = OperatorLearner().fit(segments).operators_
        domain, problem, _ = export_pddl(ops, init, goal, domain="learned", problem="demo")
    except PlanningError as err:
        raise DataError(f"learn: {err}") from None
    args.out.mkdir(parents=True, exist_ok=True)
    table = operator_table(ops, labels=labels)
    atomic_write_text(args.out / "domain.pddl", domain)
    # The problem: what the first demonstration did, from its start state to its end.
    atomic_write_text(args.out / "problem.pddl", problem)
    atomic_write_text(args.out / "operators.md", table)
    print(table, end="")
    print(f"{len(ops)} operators from {len(args.demos)} demonstrations -> {args.out}")


def _plan(args: argparse.Namespace) -> int:
    try:
        task = load_pddl(args.domain, args.problem)
        out = search(task.task, args.search, max_depth=args.max_depth, time_limit=args.time_limit)
    except PDDLError as err:
        raise DataError(str(err)) from None
    except PlanningError as err:
        raise VicariousError(str(err)) from None
    st = out.stats
    stats = (
        f"; search {args.search}: {st.expansions} expansions, {st.generated} generated, "
        f"{st.seconds:.3f} s, {st.expansions_per_second:.0f} expansions/s"
    )
    if out.plan is None:
        why = "time limit reached" if out.timed_out else "no plan within the bound"
        print(f"no plan: {why}{stats}")
        return 1
    lines = plan_text(out.plan.operators)
    text = "\n".join(lines) + "\n"
    print(text, end="")
    print(f"; plan length {len(lines)}{stats}")
    if args.out is not None:
        atomic_write_text(args.out, text)
    return 0
