"""``vicarious reproduce``: every experiment as resumable tasks, then each result written.

The output directory holds ``manifest.json`` (the version and every experiment's
config per root seed), ``tasks.jsonl`` (the task store) and, once every task of an
experiment is done, ``results/NAME/seed-R/`` (``results.json``, ``records.jsonl`` and
its figures). A rerun with the same directory runs only the missing tasks; a rerun
with another version or config is refused unless ``--fresh`` starts over.
"""

from __future__ import annotations

import json
import shutil
import sys
from collections import Counter
from collections.abc import Sequence
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

from tqdm import tqdm

from vicarious import __version__
from vicarious.errors import ConfigError, DataError
from vicarious.fileio import atomic_write_text
from vicarious.runner.backends import check_backend, run_jobs
from vicarious.runner.base import EXPERIMENTS, make_config, scaled_config
from vicarious.runner.results import RESULTS_SCHEMA_VERSION, to_json, write_results
from vicarious.runner.store import STORE_NAME, STORE_VERSION, TaskStore
from vicarious.runner.tasks import (
    Job,
    collect_result,
    config_from_json,
    config_to_json,
    experiment_named,
    task_keys,
)

__all__ = [
    "MANIFEST_NAME",
    "Finalized",
    "ReproduceOptions",
    "finalize",
    "plan_jobs",
    "reproduce",
]

#: File name of the manifest inside the output directory.
MANIFEST_NAME = "manifest.json"
_FORMAT = "vicarious-reproduce"


@dataclass(frozen=True)
class ReproduceOptions:
    """What ``vicarious reproduce`` was asked to do.

    Attributes:
        out: The output directory.
        only: Experiments to run (when empty: every registered one that runs by default,
            or every one with ``everything``).
        quick: Each experiment's small version.
        seeds: Replicas: every experiment runs with root seeds
            ``first_seed .. first_seed + seeds - 1``.
        first_seed: The first root seed (0: the experiments' own reporting seeds; 1000
            and up choose nothing reported, for a held-out check).
        jobs: Tasks run at once.
        backend: ``local`` (joblib) or ``dask``.
        scheduler: A Dask scheduler address; None starts a LocalCluster.
        fresh: Delete an existing run in ``out`` first.
        progress: Show progress bars on stderr.
        everything: With ``only`` empty, also the experiments that do not run by default
            (``Experiment.by_default``: those that need an extra, such as ``amlgym``).
    """

    out: Path
    only: tuple[str, ...] = ()
    quick: bool = False
    seeds: int = 1
    first_seed: int = 0
    jobs: int = 1
    backend: str = "local"
    scheduler: str | None = None
    fresh: bool = False
    progress: bool = True
    everything: bool = False


@dataclass
class Finalized:
    """One (experiment, root seed) after ``finalize``.

    Attributes:
        experiment: The name.
        root_seed: The config's seed.
        done: Finished tasks.
        total: All its tasks.
        path: Its ``results.json`` when every task is done, else None.
        runtime_s: Its tasks' seconds, summed.
        notes: Why it was not collected, if it was not.
        rebuilt: Its earlier ``results.json`` could not be read and was written anew
            from the task store (which is what results are made from).
    """

    experiment: str
    root_seed: int
    done: int
    total: int
    path: Path | None = None
    runtime_s: float = 0.0
    notes: list[str] = field(default_factory=list)
    rebuilt: bool = False


def plan_jobs(
    names: Sequence[str],
    quick: bool,
    seeds: int,
    *,
    everything: bool = False,
    first_seed: int = 0,
) -> list[Job]:
    """Every task of the named experiments for root seeds ``first_seed`` on, ``seeds`` of them.

    With no names: every experiment that runs by default, or every one with
    ``everything``.

    Experiments that run as one task come first: they cannot be split, and starting the
    long indivisible ones early keeps every worker busy to the end.
    """
    if seeds < 1:
        raise ConfigError(f"--seeds must be ≥ 1, got {seeds}")
    if first_seed < 0:
        raise ConfigError(f"--first-seed must be ≥ 0, got {first_seed}")
    chosen = [experiment_named(n) for n in dict.fromkeys(names)] or [
        e for e in EXPERIMENTS.values() if e.by_default or everything
    ]
    whole: list[Job] = []
    split: list[Job] = []
    for exp in chosen:
        for root in range(first_seed, first_seed + seeds):
            config = make_config(exp, quick=quick, seed=root)
            target = split if exp.split else whole
            target.extend(Job(exp.name, root, config, k) for k in task_keys(exp, config))
    return whole + split


def _read_manifest(out: Path) -> dict[str, Any] | None:
    path = out / MANIFEST_NAME
    if not path.exists():
        if (out / STORE_NAME).exists():
            raise DataError(
                f"{out} has {STORE_NAME} but no {MANIFEST_NAME}: not a run of this version; "
                "start over with `vicarious reproduce --fresh` or choose another --out"
            )
        return None
    try:
        data: dict[str, Any] = json.loads(path.read_text(encoding="utf-8"))
    except (OSError, ValueError) as exc:
        raise DataError(
            f"{path}: unreadable ({exc}); start over with `vicarious reproduce --fresh`"
        ) from exc
    return data


def _open_run(options: ReproduceOptions, jobs: Sequence[Job]) -> TaskStore:
    out = options.out
    if options.fresh:
        for name in (MANIFEST_NAME, STORE_NAME):
            (out / name).unlink(missing_ok=True)
        for name in ("results", "report"):
            shutil.rmtree(out / name, ignore_errors=True)
    manifest = _read_manifest(out) or {
        "format": _FORMAT,
        "store_version": STORE_VERSION,
        "vicarious_version": __version__,
        "runs": {},
    }
    ours = (_FORMAT, STORE_VERSION, __version__)
    theirs = (
        manifest.get("format"),
        manifest.get("store_version"),
        manifest.get("vicarious_version"),
    )
    if theirs != ours:
        raise ConfigError(
            f"{out} was written by vicarious {theirs[2]} (store {theirs[1]}), this is "
            f"{__version__} (store {STORE_VERSION}): results must not mix; rerun with --fresh "
            "to start over or choose another --out"
        )
    runs: dict[str, dict[str, Any]] = manifest["runs"]
    for job in jobs:
        wanted = config_to_json(job.config)
        stored = runs.setdefault(job.experiment, {}).setdefault(str(job.root_seed), wanted)
        if stored != wanted:
            diff = sorted(k for k in set(stored) | set(wanted) if stored.get(k) != wanted.get(k))
            raise ConfigError(
                f"{out} holds {job.experiment} (root seed {job.root_seed}) with another "
                f"config (differs in {', '.join(diff)}): results must not mix; rerun with "
                "--fresh to start over or choose another --out"
            )
    out.mkdir(parents=True, exist_ok=True)
    atomic_write_text(out / MANIFEST_NAME, json.dumps(manifest, indent=2, sort_keys=True) + "\n")
    return TaskStore(out)


class _Progress:
    """An overall bar with time left and, on a terminal, one bar per experiment (stderr)."""

    def __init__(self, totals: Counter[str], done: Counter[str], enabled: bool) -> None:
        self.totals, self.done = totals, done
        self.enabled = enabled
        tty = sys.stderr.isatty()
        self.overall: tqdm[Any] = tqdm(
            total=sum(totals.values()),
            initial=sum(done.values()),
            desc="all experiments",
            unit="task",
            file=sys.stderr,
            disable=not enabled,
            position=0,
            mininterval=0.5 if tty else 5.0,
        )
        self.bars: dict[str, tqdm[Any]] = {}
        if tty:
            for i, name in enumerate(totals, start=1):
                self.bars[name] = tqdm(
                    total=totals[name],
                    initial=done[name],
                    desc=f"  {name}",
                    unit="task",
                    file=sys.stderr,
                    disable=not enabled,
                    position=i,
                )

    def update(self, experiment: str) -> None:
        """Count one finished task of ``experiment``."""
        self.done[experiment] += 1
        self.overall.update(1)
        if experiment in self.bars:
            self.bars[experiment].update(1)
        elif self.enabled and self.done[experiment] == self.totals[experiment]:
            self.overall.write(f"{experiment}: all {self.totals[experiment]} task(s) done")

    def close(self) -> None:
        """Close every bar."""
        for bar in self.bars.values():
            bar.close()
        self.overall.close()


def reproduce(options: ReproduceOptions) -> tuple[list[Finalized], list[str]]:
    """Run every missing task, store each as it finishes, then ``finalize``.

    Returns:
        The finalized experiments and notes for the user (repairs, counts).
    """
    check_backend(options.backend, options.jobs, options.scheduler)
    jobs = plan_jobs(
        options.only,
        options.quick,
        options.seeds,
        everything=options.everything,
        first_seed=options.first_seed,
    )
    store = _open_run(options, jobs)
    notes = list(store.warnings)
    for note in notes:
        print(f"vicarious: {note}", file=sys.stderr)
    pending = [j for j in jobs if j.ident not in store.done]
    totals = Counter(j.experiment for j in jobs)
    done = Counter(j.experiment for j in jobs if j.ident in store.done)
    if len(pending) < len(jobs):
        notes.append(f"resumed: {len(jobs) - len(pending)} of {len(jobs)} tasks already done")
    progress = _Progress(totals, done, options.progress)
    try:
        if pending:
            for job, record, seconds in run_jobs(
                pending, options.backend, options.jobs, options.scheduler
            ):
                store.append(job.ident, record, seconds)
                progress.update(job.experiment)
    finally:
        progress.close()
    return finalize(options.out), notes


def _write(out: Path, entry: Finalized, document: dict[str, Any], result: Any) -> Path:
    target = out / "results" / entry.experiment / f"seed-{entry.root_seed}"
    earlier = target / "results.json"
    if earlier.exists():
        try:
            json.loads(earlier.read_text(encoding="utf-8"))
        except (OSError, ValueError):
            entry.rebuilt = True
    return write_results(target, document, result)


def finalize(out: Path) -> list[Finalized]:
    """Write ``results/NAME/seed-R/`` for every experiment of ``out`` whose tasks are all done.

    Raises:
        DataError: if ``out`` holds no reproduction.
    """
    manifest = _read_manifest(out)
    if manifest is None:
        raise DataError(f"{out} holds no reproduction ({MANIFEST_NAME} missing)")
    store = TaskStore(out)
    entries: list[Finalized] = []
    for name, by_root in manifest["runs"].items():
        for root_text, config_json in sorted(by_root.items(), key=lambda kv: int(kv[0])):
            if name not in EXPERIMENTS:
                entry = Finalized(name, int(root_text), 0, 0)
                entry.notes.append("no longer registered: not collected")
                entries.append(entry)
                continue
            exp = EXPERIMENTS[name]
            config = config_from_json(exp, config_json)
            keys = task_keys(exp, config)
            idents = [(name, int(root_text), k.condition, k.seed) for k in keys]
            have = [store.done[i] for i in idents if i in store.done]
            entry = Finalized(name, int(root_text), len(have), len(keys))
            entries.append(entry)
            if len(have) < len(keys):
                continue
            result = collect_result(exp, config, [record for record, _ in have])
            entry.runtime_s = sum(seconds for _, seconds in have)
            document: dict[str, Any] = to_json(
                {
                    "experiment": name,
                    "paper": exp.paper,
                    "summary": exp.summary,
                    "config": config_to_json(scaled_config(config)),
                    "root_seed": int(root_text),
                    "metrics": result.metrics,
                    "paper_values": result.paper_values,
                    "tasks": len(keys),
                    "runtime_s": entry.runtime_s,
                    "figures": sorted(result.figures),
                    "vicarious_version": __version__,
                    "schema_version": RESULTS_SCHEMA_VERSION,
                }
            )
            entry.path = _write(out, entry, document, result)
    return entries
