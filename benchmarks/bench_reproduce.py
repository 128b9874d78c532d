"""``vicarious reproduce --quick``: every registered experiment at its quick size, one job."""

from __future__ import annotations

import shutil
import subprocess
import sys
import tempfile
import time
from pathlib import Path
from typing import Any

NAME = "reproduce"

#: The quick reproduction is the test suite's largest fixture: it should stay under
#: 90 s on one core so that the default test run stays a few minutes.
GOAL_S = 90.0


def _command() -> list[str]:
    """The installed ``vicarious`` script, or the module run by this interpreter."""
    script = shutil.which("vicarious")
    return [script] if script else [sys.executable, "-m", "vicarious"]


def run(quick: bool) -> dict[str, Any]:
    """Wall time of one quick reproduction into a fresh folder (the same in quick mode)."""
    del quick  # already the smallest run there is
    with tempfile.TemporaryDirectory() as tmp:
        out = Path(tmp) / "run"
        t0 = time.perf_counter()
        subprocess.run(
            [
                *_command(),
                "reproduce",
                "--quick",
                "--jobs",
                "1",
                "--no-progress",
                "--out",
                str(out),
            ],
            capture_output=True,
            check=True,
        )
        seconds = time.perf_counter() - t0
    return {"seconds": round(seconds, 1), "goal_s": GOAL_S, "meets_goal": seconds < GOAL_S}
