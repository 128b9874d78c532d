"""Start-up of the command line: ``vicarious --version`` and ``--help`` as whole processes."""

from __future__ import annotations

import shutil
import statistics
import subprocess
import sys
import time
from typing import Any

NAME = "cli"

#: Goal of the newcomer issue: each under 0.3 s as a whole process (median of 5).
GOAL_S = 0.3


def _command() -> list[str]:
    """The installed ``vicarious`` script, or the module run by this interpreter."""
    script = shutil.which("vicarious")
    return [script] if script else [sys.executable, "-m", "vicarious"]


def _median_seconds(args: list[str], repeats: int) -> float:
    times = []
    for _ in range(repeats):
        t0 = time.perf_counter()
        subprocess.run([*_command(), *args], capture_output=True, check=True)
        times.append(time.perf_counter() - t0)
    return statistics.median(times)


def run(quick: bool) -> dict[str, Any]:
    """Median wall time of 5 (quick: 3) runs of each."""
    repeats = 3 if quick else 5
    version = _median_seconds(["--version"], repeats)
    help_s = _median_seconds(["--help"], repeats)
    return {
        "repeats": repeats,
        "version_median_s": round(version, 3),
        "help_median_s": round(help_s, 3),
        "goal_s": GOAL_S,
        "meets_goal": max(version, help_s) < GOAL_S,
    }
