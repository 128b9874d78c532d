"""Run the benchmarks/bench_*.py modules, print their figures and write one JSON file each."""

from __future__ import annotations

import argparse
import datetime as dt
import importlib.util
import json
import math
import os
import platform
import subprocess
import sys
import tempfile
import time
import traceback
from collections.abc import Callable, Sequence
from pathlib import Path
from types import ModuleType
from typing import Any

import numpy as np

HERE = Path(__file__).resolve().parent
#: A benchmark's ``run(quick)``: returns its figures as a JSON-able dict.
RunFn = Callable[[bool], dict[str, Any]]


def discover(directory: Path = HERE) -> dict[str, ModuleType]:
    """Import every ``bench_*.py`` in ``directory``; map each module's ``NAME`` to it.

    Raises:
        RuntimeError: if a module lacks ``NAME`` or ``run``, or two share a name.
    """
    found: dict[str, ModuleType] = {}
    for path in sorted(directory.glob("bench_*.py")):
        spec = importlib.util.spec_from_file_location(f"benchmarks_{path.stem}", path)
        if spec is None or spec.loader is None:
            raise RuntimeError(f"{path}: cannot be imported")
        module = importlib.util.module_from_spec(spec)
        sys.modules[spec.name] = module  # dataclasses look their module up here
        spec.loader.exec_module(module)
        name = getattr(module, "NAME", None)
        if not isinstance(name, str) or not name or not callable(getattr(module, "run", None)):
            raise RuntimeError(f"{path}: needs NAME: str and run(quick: bool) -> dict")
        if name in found:
            raise RuntimeError(f"{path}: benchmark name {name!r} is already taken")
        found[name] = module
    return found


def machine_info() -> dict[str, Any]:
    """What the figures were measured on."""
    usable: int | None
    try:
        usable = len(os.sched_getaffinity(0))
    except AttributeError:  # not on every platform
        usable = os.cpu_count()
    return {
        "platform": platform.platform(),
        "machine": platform.machine(),
        "processor": platform.processor() or None,
        "cpu_count": os.cpu_count(),
        "usable_cpus": usable,
    }


def git_commit() -> str | None:
    """The checked-out commit, with ``-dirty`` when the tree has changes; None outside git."""
    try:
        sha = subprocess.run(
            ["git", "rev-parse", "--short", "HEAD"],
            cwd=HERE,
            capture_output=True,
            text=True,
            check=True,
            timeout=10,
        ).stdout.strip()
        dirty = subprocess.run(
            ["git", "status", "--porcelain", "--untracked-files=no"],
            cwd=HERE,
            capture_output=True,
            text=True,
            check=True,
            timeout=10,
        ).stdout.strip()
    except (OSError, subprocess.SubprocessError):
        return None
    return f"{sha}-dirty" if dirty else sha


def jsonable(value: Any) -> Any:
    """``value`` with numpy scalars and arrays, tuples and paths made plain JSON."""
    if isinstance(value, dict):
        return {str(k): jsonable(v) for k, v in value.items()}
    if isinstance(value, list | tuple):
        return [jsonable(v) for v in value]
    if isinstance(value, np.ndarray):
        return jsonable(value.tolist())
    if isinstance(value, np.generic):
        return jsonable(value.item())
    if isinstance(value, float) and not math.isfinite(value):
        return None
    if isinstance(value, Path):
        return str(value)
    return value


def write_json_atomic(path: Path, payload: dict[str, Any]) -> None:
    """Write ``payload`` to ``path`` through a temp file in the same folder and ``os.replace``."""
    path.parent.mkdir(parents=True, exist_ok=True)
    fd, tmp = tempfile.mkstemp(prefix=f".{path.name}.", suffix=".tmp", dir=path.parent)
    try:
        with os.fdopen(fd, "w", encoding="utf-8") as fh:
            json.dump(payload, fh, indent=2, sort_keys=False, allow_nan=False)
            fh.write("\n")
            fh.flush()
            os.fsync(fh.fileno())
        os.chmod(tmp, 0o644)  # mkstemp makes it owner-only
        os.replace(tmp, path)
    except BaseException:
        Path(tmp).unlink(missing_ok=True)
        raise


def _format_value(value: Any) -> str:
    if isinstance(value, bool) or value is None:
        return str(value)
    if isinstance(value, int):
        return f"{value:,}"
    if isinstance(value, float):
        if value != 0.0 and (abs(value) >= 1e4 or abs(value) < 1e-3):
            return f"{value:,.0f}" if abs(value) >= 1e4 else f"{value:.3g}"
        return f"{value:.4g}"
    if isinstance(value, list) and value and all(isinstance(v, dict) for v in value):
        return f"[{len(value)} records, in the JSON file]"
    if isinstance(value, list) and all(isinstance(v, int | float) for v in value):
        return "[" + ", ".join(_format_value(v) for v in value) + "]"
    return str(value)


def format_figures(figures: dict[str, Any], indent: int = 2) -> list[str]:
    """The figures as indented ``key: value`` lines, nested dicts one level deeper."""
    lines: list[str] = []
    width = max((len(str(k)) for k in figures), default=0)
    pad = " " * indent
    for key, value in figures.items():
        if isinstance(value, dict):
            lines.append(f"{pad}{key}:")
            lines.extend(format_figures(value, indent + 2))
        else:
            lines.append(f"{pad}{str(key).ljust(width)}  {_format_value(value)}")
    return lines


def run_one(name: str, run: RunFn, out_dir: Path, quick: bool) -> Path:
    """Run one benchmark, print its figures, write ``out_dir/NAME.json``; return that path."""
    print(f"== {name}{' (quick)' if quick else ''}", flush=True)
    started = dt.datetime.now(dt.UTC)
    t0 = time.perf_counter()
    figures = run(quick)
    elapsed = time.perf_counter() - t0
    payload = {
        "name": name,
        "quick": quick,
        "figures": jsonable(figures),
        "python": platform.python_version(),
        "python_implementation": platform.python_implementation(),
        "numpy": np.__version__,
        "machine": machine_info(),
        "git_commit": git_commit(),
        "timestamp": started.isoformat(timespec="seconds"),
        "elapsed_s": round(elapsed, 3),
    }
    print("\n".join(format_figures(payload["figures"])))
    path = out_dir / f"{name}.json"
    write_json_atomic(path, payload)
    print(f"   ran {elapsed:.1f} s, wrote {path}", flush=True)
    return path


def main(argv: Sequence[str] | None = None) -> int:
    """Command line entry; returns the process exit code (1 if any benchmark failed)."""
    parser = argparse.ArgumentParser(description=__doc__)
    parser.add_argument("--out", type=Path, default=HERE / "results", help="folder for NAME.json")
    parser.add_argument("--only", metavar="NAME", action="append", help="run only this (repeat)")
    parser.add_argument("--quick", action="store_true", help="short runs, a few seconds each")
    args = parser.parse_args(argv)

    benches = discover()
    names = list(benches)
    if args.only:
        unknown = [n for n in args.only if n not in benches]
        if unknown:
            parser.error(f"unknown benchmark(s) {unknown}; available: {', '.join(names)}")
        names = [n for n in names if n in args.only]
    if not names:
        print(f"no benchmarks found in {HERE}", file=sys.stderr)
        return 1

    failed: list[str] = []
    for name in names:
        try:
            run_one(name, benches[name].run, args.out, args.quick)
        except Exception:
            traceback.print_exc()
            print(f"   {name}: FAILED, no result written", file=sys.stderr, flush=True)
            failed.append(name)
    if failed:
        print(f"failed: {', '.join(failed)}", file=sys.stderr)
        return 1
    return 0


if __name__ == "__main__":
    sys.exit(main())
