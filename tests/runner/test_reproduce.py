"""``vicarious reproduce``: the quick run of everything, kill -9 and resume, --jobs 2, Dask."""

from __future__ import annotations

import dataclasses
import json
import os
import signal
import subprocess
import sys
import time
from pathlib import Path
from typing import Any

import pytest

from registry_cases import DEFAULT_EXPERIMENTS
from vicarious.errors import ConfigError
from vicarious.experiments import EXPERIMENTS
from vicarious.runner.reproduce import plan_jobs
from vicarious.runner.store import STORE_NAME

#: Split experiments with several tasks each, cheap in quick mode.
SUBSET = ("forage-series3", "vl-curves", "negative-signal")


def reproduce(out: Path, *args: str, check: bool = True) -> subprocess.CompletedProcess[str]:
    """Run ``vicarious reproduce --quick --out OUT ARGS`` in a subprocess."""
    cmd = [sys.executable, "-m", "vicarious", "reproduce", "--quick", "--out", str(out)]
    proc = subprocess.run(
        [*cmd, "--no-progress", *args], capture_output=True, text=True, check=False
    )
    if check:
        assert proc.returncode == 0, proc.stderr
    return proc


def results(out: Path, names: tuple[str, ...]) -> dict[str, Any]:
    """Each experiment's metrics and records, as written."""
    found = {}
    for name in names:
        folder = out / "results" / name / "seed-0"
        doc = json.loads((folder / "results.json").read_text())
        found[name] = (doc["metrics"], doc["paper_values"], (folder / "records.jsonl").read_text())
    return found


def store_idents(out: Path) -> list[tuple[str, int, str, int]]:
    """The key of every line of the task store."""
    lines = (out / STORE_NAME).read_text().splitlines()
    return [
        (d["experiment"], d["root_seed"], d["condition"], d["seed"]) for d in map(json.loads, lines)
    ]


@pytest.fixture(scope="module")
def quick_all(tmp_path_factory: pytest.TempPathFactory) -> Path:
    """One uninterrupted quick reproduction of every registered experiment."""
    out = tmp_path_factory.mktemp("quick-all")
    start = time.perf_counter()
    proc = reproduce(out, "--jobs", "1")
    elapsed = time.perf_counter() - start
    # A loose floor only: the 90 s goal is measured by benchmarks/bench_reproduce.py.
    assert elapsed < 600, f"quick reproduce took {elapsed:.0f} s"
    assert "wrote" in proc.stdout
    return out


def test_quick_runs_every_experiment_and_writes_the_report(quick_all: Path) -> None:
    for name in DEFAULT_EXPERIMENTS:
        assert (quick_all / "results" / name / "seed-0" / "results.json").exists(), name
    assert (quick_all / "report" / "index.html").exists()
    assert (quick_all / "report" / "REPORT.md").exists()
    idents = store_idents(quick_all)
    assert len(idents) == len(set(idents))


def test_rerun_skips_everything(quick_all: Path) -> None:
    before = (quick_all / STORE_NAME).read_text()
    proc = reproduce(quick_all)
    assert "resumed" in proc.stdout
    assert (quick_all / STORE_NAME).read_text() == before


def test_killed_and_resumed_equals_uninterrupted(quick_all: Path, tmp_path: Path) -> None:
    cmd = [sys.executable, "-m", "vicarious", "reproduce", "--quick", "--no-progress"]
    cmd += ["--out", str(tmp_path), "--jobs", "1", "--only", *SUBSET]
    proc = subprocess.Popen(cmd, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    store = tmp_path / STORE_NAME
    deadline = time.monotonic() + 60
    while time.monotonic() < deadline:
        if store.exists() and store.read_text().count("\n") >= 2:
            break
        time.sleep(0.02)
    still_running = proc.poll() is None
    os.kill(proc.pid, signal.SIGKILL)
    proc.wait()
    assert still_running, "the run finished before it could be killed"
    killed_at = store.read_text().count("\n")
    total = sum(1 for ident in store_idents(quick_all) if ident[0] in SUBSET)
    assert 2 <= killed_at < total
    resumed = reproduce(tmp_path, "--jobs", "1", "--only", *SUBSET)
    assert "resumed" in resumed.stdout
    idents = store_idents(tmp_path)
    assert len(idents) == len(set(idents)) == total
    assert results(tmp_path, SUBSET) == results(quick_all, SUBSET)


def test_two_jobs_give_the_same_results_as_one(quick_all: Path, tmp_path: Path) -> None:
    reproduce(tmp_path, "--jobs", "2", "--only", *SUBSET)
    assert results(tmp_path, SUBSET) == results(quick_all, SUBSET)


def test_dask_local_cluster_gives_the_same_results(quick_all: Path, tmp_path: Path) -> None:
    pytest.importorskip("distributed")
    names = ("negative-signal", "world-crossing")
    start = time.perf_counter()
    reproduce(tmp_path, "--backend", "dask", "--jobs", "1", "--only", *names)
    assert time.perf_counter() - start < 60
    assert results(tmp_path, names) == results(quick_all, names)


def test_unreachable_scheduler_is_a_clear_error_within_seconds(tmp_path: Path) -> None:
    pytest.importorskip("distributed")
    start = time.perf_counter()
    proc = reproduce(
        tmp_path,
        "--backend",
        "dask",
        "--scheduler",
        "tcp://127.0.0.1:1",
        "--only",
        "world-crossing",
        check=False,
    )
    assert time.perf_counter() - start < 30
    assert proc.returncode == 2
    assert "cannot reach the Dask scheduler at tcp://127.0.0.1:1" in proc.stderr
    assert "Traceback" not in proc.stderr


GOLDEN = Path(__file__).with_name("golden") / "quick.json"


def _first_difference(a: Any, b: Any, path: str = "") -> str | None:
    """The first path at which ``a`` and ``b`` differ, or None."""
    if isinstance(a, dict) and isinstance(b, dict):
        for key in sorted(set(a) | set(b)):
            if key not in a or key not in b:
                return f"{path}/{key} (only in {'the golden file' if key in a else 'this run'})"
            found = _first_difference(a[key], b[key], f"{path}/{key}")
            if found:
                return found
        return None
    if isinstance(a, list) and isinstance(b, list):
        if len(a) != len(b):
            return f"{path} (length {len(a)} against {len(b)})"
        for i, (x, y) in enumerate(zip(a, b, strict=True)):
            found = _first_difference(x, y, f"{path}[{i}]")
            if found:
                return found
        return None
    return None if a == b else f"{path} ({a!r} against {b!r})"


def test_quick_results_match_the_golden_file_field_by_field(quick_all: Path) -> None:
    # A refactoring must not move a result; a change meant to move one regenerates the
    # file (tests/runner/golden/update.py) and says which fields moved.
    golden = json.loads(GOLDEN.read_text())
    assert sorted(golden) == DEFAULT_EXPERIMENTS
    for name, expected in golden.items():
        doc = json.loads((quick_all / "results" / name / "seed-0" / "results.json").read_text())
        found = {"metrics": doc["metrics"], "paper_values": doc["paper_values"]}
        where = _first_difference(expected, json.loads(json.dumps(found)))
        assert where is None, f"{name}: {where}"


def test_experiments_off_by_default_run_only_when_named_or_with_all(
    monkeypatch: pytest.MonkeyPatch,
) -> None:
    name = "vl-curves"
    off = dataclasses.replace(EXPERIMENTS[name], by_default=False)
    monkeypatch.setitem(EXPERIMENTS, name, off)
    assert name not in {job.experiment for job in plan_jobs([], True, 1)}
    assert name in {job.experiment for job in plan_jobs([], True, 1, everything=True)}
    assert {job.experiment for job in plan_jobs([name], True, 1)} == {name}


def test_root_seeds_start_at_the_first_seed() -> None:
    # Held-out checks run on root seeds that chose nothing (1000 and up).
    jobs = plan_jobs(["negative-signal"], True, 2, first_seed=1000)
    assert {job.root_seed for job in jobs} == {1000, 1001}
    assert all(job.config.seed == job.root_seed for job in jobs)
    with pytest.raises(ConfigError, match="--first-seed must be ≥ 0"):
        plan_jobs(["negative-signal"], True, 1, first_seed=-1)
