"""Our strongest search against pyperplan's GBF with h_FF on AMLGym's 210 solving problems.

The reference domains of AMLGym's 21 domains, ten solving problems each. Both planners
run as whole processes, as a user meets them (start-up, parsing and grounding count),
each killed at ``TIME_LIMIT_S`` of wall time: ``vicarious plan --search ff`` and
``pyperplan -s gbf -H hff``. Every plan either returns is checked in the reference
domain by unified-planning's validator (``PDDLTask.validate``). Fast Downward's count on
the same problems (AMLGym's ``problem_solving`` on the reference domain, through
``up-fast-downward``) is written beside, as the limit to close in on.

Goals (issue #30): more problems solved than pyperplan within the limit, every plan
valid; over the problems both solve, plans no longer in total and no more states
expanded in total. Needs the amlgym extra (``make amlgym``); without it the result
says so and has no figures.
"""

from __future__ import annotations

import compileall
import re
import shutil
import subprocess
import sys
import tempfile
import time
from pathlib import Path
from typing import Any

from vicarious.planning import load_pddl, parse_plan_text
from vicarious.planning.amlgym import AMLGYM_DOMAINS, amlgym_available, benchmark_paths, evaluate

NAME = "amlgym-solving"

#: The issue's limit per problem, wall seconds of a whole process.
TIME_LIMIT_S = 10.0
#: Quick mode solves this many problems of each domain, without Fast Downward.
QUICK_PROBLEMS = 1
#: The package's source, compiled before it is timed as a process (as pip compiled
#: pyperplan when it installed it).
_SOURCE = Path(__file__).resolve().parents[1] / "src" / "vicarious"

_OUR_EXPANSIONS = re.compile(r"; plan length \d+; search \S+: (\d+) expansions")
_PYPERPLAN_EXPANSIONS = re.compile(r"(\d+) Nodes expanded")


def _run(cmd: list[str], cwd: Path) -> tuple[subprocess.CompletedProcess[str] | None, float]:
    start = time.perf_counter()
    try:
        proc = subprocess.run(
            cmd, cwd=cwd, capture_output=True, text=True, timeout=TIME_LIMIT_S, check=False
        )
    except subprocess.TimeoutExpired:
        return None, TIME_LIMIT_S
    return proc, time.perf_counter() - start


def _outcome(
    steps: list[str] | None, expansions: int | None, seconds: float, domain: Path, problem: Path
) -> dict[str, Any]:
    if steps is None:
        return {"solved": False, "seconds": round(seconds, 3)}
    try:
        valid = load_pddl(domain, problem).validate(steps)
    except ValueError:  # PlanningError: a step naming no action or object of the task
        valid = False
    return {
        "solved": True,
        "valid": valid,
        "length": len(steps),
        "expansions": expansions,
        "seconds": round(seconds, 3),
    }


def _ours(domain: Path, problem: Path, where: Path) -> dict[str, Any]:
    cmd = [sys.executable, "-m", "vicarious", "plan", "domain.pddl", "problem.pddl"]
    cmd += ["--search", "ff", "--time-limit", str(TIME_LIMIT_S)]
    proc, seconds = _run(cmd, where)
    if proc is None or proc.returncode != 0:
        return _outcome(None, None, seconds, domain, problem)
    found = _OUR_EXPANSIONS.search(proc.stdout)
    steps = parse_plan_text(proc.stdout)
    return _outcome(steps, int(found.group(1)) if found else None, seconds, domain, problem)


def _pyperplan(domain: Path, problem: Path, where: Path) -> dict[str, Any]:
    solution = where / "problem.pddl.soln"
    solution.unlink(missing_ok=True)
    cmd = [sys.executable, "-m", "pyperplan", "-s", "gbf", "-H", "hff"]
    proc, seconds = _run([*cmd, "domain.pddl", "problem.pddl"], where)
    if proc is None or proc.returncode != 0 or not solution.exists():
        return _outcome(None, None, seconds, domain, problem)
    found = _PYPERPLAN_EXPANSIONS.search(proc.stderr + proc.stdout)
    steps = parse_plan_text(solution.read_text())
    return _outcome(steps, int(found.group(1)) if found else None, seconds, domain, problem)


def _fast_downward(domain: str, count: int | None) -> float:
    """Fast Downward's solving ratio on the reference domain (AMLGym's metric)."""
    reference = benchmark_paths(domain)[0].read_text()
    record = evaluate(
        "reference",
        lambda _signatures, _traces: reference,
        domain,
        solve_timeout=TIME_LIMIT_S,
        problems=count,
    )
    ratio: float = record["solving"]["solving_ratio"]
    return ratio


def _totals(rows: list[dict[str, Any]]) -> dict[str, Any]:
    ours = [r["ours"] for r in rows]
    theirs = [r["pyperplan"] for r in rows]
    both = [(o, t) for o, t in zip(ours, theirs, strict=True) if o["solved"] and t["solved"]]
    counted = [(o, t) for o, t in both if o["expansions"] is not None and t["expansions"]]
    return {
        "problems": len(rows),
        "ours_solved_valid": sum(o["solved"] and o["valid"] for o in ours),
        "ours_invalid": sum(o["solved"] and not o["valid"] for o in ours),
        "pyperplan_solved_valid": sum(t["solved"] and t["valid"] for t in theirs),
        "pyperplan_invalid": sum(t["solved"] and not t["valid"] for t in theirs),
        "both_solved": len(both),
        "length_total_ours": sum(o["length"] for o, _ in both),
        "length_total_pyperplan": sum(t["length"] for _, t in both),
        "expansions_total_ours": sum(o["expansions"] for o, _ in counted),
        "expansions_total_pyperplan": sum(t["expansions"] for _, t in counted),
        "expansions_compared_on": len(counted),
    }


def run(quick: bool) -> dict[str, Any]:
    """Every solving problem (quick: the first of each domain), both planners, validated."""
    if not amlgym_available():
        return {"not_run": "the amlgym extra is not installed (make amlgym)"}
    compileall.compile_dir(str(_SOURCE), quiet=1)
    count = QUICK_PROBLEMS if quick else None
    rows: list[dict[str, Any]] = []
    per_domain: dict[str, Any] = {}
    fast_downward_solved = 0.0
    for domain in AMLGYM_DOMAINS:
        reference, _, problems = benchmark_paths(domain)
        problems = problems[:count] if count else problems
        domain_rows = []
        for problem in problems:
            with tempfile.TemporaryDirectory() as scratch:
                where = Path(scratch)
                shutil.copy(reference, where / "domain.pddl")
                shutil.copy(problem, where / "problem.pddl")
                domain_rows.append(
                    {
                        "problem": f"{domain}/{problem.name}",
                        "ours": _ours(reference, problem, where),
                        "pyperplan": _pyperplan(reference, problem, where),
                    }
                )
        summary = _totals(domain_rows)
        if not quick:
            ratio = _fast_downward(domain, count)
            summary["fast_downward_solved"] = round(ratio * len(problems))
            fast_downward_solved += ratio * len(problems)
        per_domain[domain] = summary
        print(
            f"   {domain}: ours {summary['ours_solved_valid']}, pyperplan "
            f"{summary['pyperplan_solved_valid']} of {len(problems)}",
            file=sys.stderr,
            flush=True,
        )
        rows += domain_rows
    totals = _totals(rows)
    figures: dict[str, Any] = {"time_limit_s": TIME_LIMIT_S, "search": "ff", **totals}
    if not quick:
        figures["fast_downward_solved"] = round(fast_downward_solved)
    figures["more_solved_than_pyperplan"] = (
        totals["ours_solved_valid"] > totals["pyperplan_solved_valid"]
    )
    figures["every_plan_valid"] = totals["ours_invalid"] == 0
    figures["plans_no_longer_in_total"] = (
        totals["length_total_ours"] <= totals["length_total_pyperplan"]
    )
    figures["no_more_expansions_in_total"] = (
        totals["expansions_total_ours"] <= totals["expansions_total_pyperplan"]
    )
    figures["domains"] = per_domain
    figures["problems"] = rows
    return figures
