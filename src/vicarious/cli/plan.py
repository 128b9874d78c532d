"""Command ``plan``: a plan for a STRIPS PDDL task, by goal regression.

It imports the planner alone (no numpy, no unified-planning), so that a plan for a
small task costs about what the search costs.
"""

from __future__ import annotations

import argparse
from pathlib import Path
from typing import Any

from vicarious.cli import COMMANDS
from vicarious.cli._args import output_file
from vicarious.fileio import atomic_write_text
from vicarious.planning.pddl import load_pddl, plan_text
from vicarious.planning.search import SEARCHES, STRONGEST, search

__all__ = ["add_commands"]


def add_commands(sub: Any) -> None:
    """Add ``plan`` to the subparsers ``sub``."""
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


def _plan(args: argparse.Namespace) -> int:
    # A PDDLError or PlanningError is bad input, which main() reports in one line.
    task = load_pddl(args.domain, args.problem)
    out = search(task.task, args.search, max_depth=args.max_depth, time_limit=args.time_limit)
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
