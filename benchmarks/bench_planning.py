"""Planning speed: our regression searches vs pyperplan's breadth-first search, same run."""

from __future__ import annotations

import compileall
import logging
import math
import re
import shutil
import subprocess
import sys
import tempfile
import time
from pathlib import Path
from typing import Any

from vicarious.planning import SEARCHES, STRONGEST, load_pddl

NAME = "planning"

#: The standard tasks (spec §7 [B]; data/pddl/README.md).
DATA = Path(__file__).resolve().parents[1] / "data" / "pddl"
TASKS = [("blocks", k) for k in range(1, 13)] + [("gripper", k) for k in range(1, 5)]
QUICK_TASKS = [("blocks", 1), ("blocks", 2), ("blocks", 3), ("gripper", 1)]
#: The issue's bar: every task within 60 s.
TIME_CAP_S = 60.0
QUICK_CAP_S = 10.0
#: Plan-length bound given to the faithful DFID here (its CH default is 12).
DFID_BOUND = 40
#: Timings of our strong search and of pyperplan's BFS: best of this many runs (both
#: take milliseconds, where one run is mostly noise).
REPEATS = 3


class _Expanded(logging.Handler):
    """Catches pyperplan's "N Nodes expanded" log line."""

    def __init__(self) -> None:
        super().__init__(logging.INFO)
        self.count = -1

    def emit(self, record: logging.LogRecord) -> None:
        m = re.match(r"(\d+) Nodes expanded", record.getMessage())
        if m:
            self.count = int(m.group(1))


def _pyperplan_bfs(domain: Path, problem: Path) -> dict[str, Any]:
    # pyperplan is GPL: used as an external program's library here, never copied.
    from pyperplan.grounding import ground  # noqa: PLC0415 (optional bench dependency)
    from pyperplan.pddl.parser import Parser  # noqa: PLC0415
    from pyperplan.search import breadth_first_search  # noqa: PLC0415

    parser = Parser(str(domain), str(problem))
    task = ground(parser.parse_problem(parser.parse_domain()))
    handler = _Expanded()
    root = logging.getLogger()
    old_level, old_handlers = root.level, root.handlers[:]
    root.handlers = [handler]  # count pyperplan's log line without printing it
    root.setLevel(logging.INFO)
    seconds = math.inf
    try:
        for _ in range(REPEATS):
            start = time.perf_counter()
            plan = breadth_first_search(task)
            seconds = min(seconds, time.perf_counter() - start)
    finally:
        root.handlers = old_handlers
        root.setLevel(old_level)
    return {
        "seconds": seconds,
        "length": None if plan is None else len(plan),
        "expansions": handler.count,
        "expansions_per_s": handler.count / seconds if seconds > 0 else 0.0,
        "plan": None if plan is None else [op.name for op in plan],
    }


def _ours(task: Any, name: str, cap: float, repeats: int = 1) -> dict[str, Any]:
    kwargs: dict[str, Any] = {"time_limit": cap}
    if name == "dfid":
        kwargs["max_depth"] = DFID_BOUND
    out = SEARCHES[name](task.task, **kwargs)
    seconds = out.stats.seconds
    for _ in range(repeats - 1):
        seconds = min(seconds, SEARCHES[name](task.task, **kwargs).stats.seconds)
    st = out.stats
    return {
        "seconds": seconds,
        "length": None if out.plan is None else len(out.plan),
        "expansions": st.expansions,
        "expansions_per_s": st.expansions / seconds if seconds > 0 else 0.0,
        "timed_out": out.timed_out,
        "valid": None if out.plan is None else task.validate(out.plan.operators),
    }


def _process_seconds(cmd: list[str], cwd: Path, repeats: int) -> float:
    """Best wall time of ``repeats`` runs of ``cmd`` as a whole process."""
    best = math.inf
    for _ in range(repeats):
        start = time.perf_counter()
        subprocess.run(cmd, cwd=cwd, capture_output=True, check=True, timeout=600)
        best = min(best, time.perf_counter() - start)
    return best


#: The package's source, compiled before it is timed as a process.
_SOURCE = Path(__file__).resolve().parents[1] / "src" / "vicarious"


def _whole_processes(domain: Path, problem: Path, repeats: int) -> dict[str, float]:
    """``vicarious plan`` against pyperplan's BFS and its GBF with h_FF, as commands.

    Start-up, parsing and grounding count, as a user meets them. pyperplan writes its
    plan beside the problem, so both run on copies in a scratch folder. pip compiled
    pyperplan to bytecode when it installed it; our editable source is compiled here
    the same way, so that a process with ``PYTHONDONTWRITEBYTECODE`` set does not
    compile it again on every start.
    """
    compileall.compile_dir(str(_SOURCE), quiet=1)
    with tempfile.TemporaryDirectory() as scratch:
        where = Path(scratch)
        shutil.copy(domain, where / "domain.pddl")
        shutil.copy(problem, where / "problem.pddl")
        files = ["domain.pddl", "problem.pddl"]
        py = [sys.executable, "-m"]
        return {
            "vicarious_plan_s": _process_seconds(
                [*py, "vicarious", "plan", *files], where, repeats
            ),
            "pyperplan_bfs_s": _process_seconds([*py, "pyperplan", "-s", "bfs", *files], where, 1),
            "pyperplan_gbf_hff_s": _process_seconds(
                [*py, "pyperplan", "-s", "gbf", "-H", "hff", *files], where, repeats
            ),
        }


def run(quick: bool) -> dict[str, Any]:
    """Every task: our strong search, IDA*, the faithful DFID and pyperplan's BFS."""
    cap = QUICK_CAP_S if quick else TIME_CAP_S
    rows = []
    for domain, k in QUICK_TASKS if quick else TASKS:
        dom, prob = DATA / domain / "domain.pddl", DATA / domain / f"task{k:02d}.pddl"
        task = load_pddl(dom, prob)
        row: dict[str, Any] = {"task": f"{domain} task{k:02d}"}
        row["pyperplan_bfs"] = _pyperplan_bfs(dom, prob)
        row[STRONGEST] = _ours(task, STRONGEST, cap, REPEATS)
        for name in ("ida", "dfid"):
            row[name] = _ours(task, name, cap)
        bfs_s, ours_s = row["pyperplan_bfs"]["seconds"], row[STRONGEST]["seconds"]
        row["time_ratio_ours_over_bfs"] = ours_s / bfs_s if bfs_s > 0 else None
        row["whole_process"] = _whole_processes(dom, prob, REPEATS)
        rows.append(row)
        print(
            f"{row['task']:<15} {STRONGEST} {ours_s:8.4f} s len {row[STRONGEST]['length']} "
            f"valid {row[STRONGEST]['valid']} | ida {row['ida']['seconds']:7.3f} s len "
            f"{row['ida']['length']} | dfid {row['dfid']['seconds']:7.3f} s len "
            f"{row['dfid']['length']} | bfs {bfs_s:8.4f} s len "
            f"{row['pyperplan_bfs']['length']} | ratio {row['time_ratio_ours_over_bfs']:.3f}",
            flush=True,
        )
    strong = [r[STRONGEST] for r in rows]
    whole = [r["whole_process"] for r in rows]
    return {
        "strongest": STRONGEST,
        "time_cap_s": cap,
        "timing": f"search only (parse and grounding excluded), best of {REPEATS} for "
        f"{STRONGEST} and pyperplan BFS, one time-capped run for ida and dfid",
        "dfid_bound": DFID_BOUND,
        "tasks": rows,
        "all_solved_valid_within_cap": all(
            s["length"] is not None and s["valid"] and s["seconds"] <= cap for s in strong
        ),
        "max_time_ratio_vs_bfs": max(
            r["time_ratio_ours_over_bfs"] for r in rows if r["time_ratio_ours_over_bfs"]
        ),
        "no_slower_than_bfs_on_every_task": all(
            r["time_ratio_ours_over_bfs"] is not None and r["time_ratio_ours_over_bfs"] <= 1.0
            for r in rows
        ),
        "whole_process_timing": f"each command as a process, best of {REPEATS} "
        "(pyperplan's BFS: one run)",
        "whole_process_no_slower_than_bfs_on_every_task": all(
            w["vicarious_plan_s"] <= w["pyperplan_bfs_s"] for w in whole
        ),
        "whole_process_total_s": {key: round(sum(w[key] for w in whole), 3) for key in whole[0]},
        "whole_process_total_no_slower_than_gbf_hff": sum(w["vicarious_plan_s"] for w in whole)
        <= sum(w["pyperplan_gbf_hff_s"] for w in whole),
    }


if __name__ == "__main__":
    import json
    import sys

    print(json.dumps(run("--quick" in sys.argv), indent=1, default=str)[:2000])
