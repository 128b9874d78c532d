"""Writing an experiment's results: ``results.json`` and ``records.jsonl``, atomically."""

from __future__ import annotations

import dataclasses
import json
import math
import sys
import time
from pathlib import Path
from typing import Any

from tqdm import tqdm

from vicarious import __version__
from vicarious.errors import VicariousError
from vicarious.fileio import atomic_path, atomic_write_text
from vicarious.runner.base import Experiment, ExperimentResult, scaled_config

__all__ = ["RESULTS_SCHEMA_VERSION", "run_experiment", "to_json", "write_results"]

#: Version of the results.json layout.
RESULTS_SCHEMA_VERSION = 1


def to_json(value: Any) -> Any:
    """Make ``value`` JSON-ready: NaN and infinity become ``None``, numpy scalars plain."""
    if isinstance(value, dict):
        return {str(k): to_json(v) for k, v in value.items()}
    if isinstance(value, list | tuple):
        return [to_json(v) for v in value]
    if hasattr(value, "item") and callable(value.item):
        value = value.item()
    if isinstance(value, float) and not math.isfinite(value):
        return None
    return value


def _run_with_progress(experiment: Experiment, config: Any) -> ExperimentResult:
    """``experiment.run(config)`` task by task, with a progress bar over the tasks on stderr.

    The registry's contract makes this the same result: ``run(config)`` equals
    ``collect(config, [run_task(config, k) for k in tasks(config)])``.
    """
    assert experiment.tasks and experiment.run_task and experiment.collect  # split
    keys = experiment.tasks(config)
    records = [
        experiment.run_task(config, key)
        for key in tqdm(keys, desc=experiment.name, unit="run", file=sys.stderr, leave=False)
    ]
    return experiment.collect(config, records)


def run_experiment(
    experiment: Experiment, config: Any, out: Path | None, progress: bool = False
) -> dict[str, Any]:
    """Run ``experiment`` with ``config``; write ``out/NAME/`` when ``out`` is given.

    Args:
        experiment: What to run.
        config: Its settings.
        out: The folder to write ``NAME/results.json`` (and the rest) into, or None.
        progress: A progress bar over the experiment's tasks on stderr (experiments
            that split their work into tasks; the others run as one).

    Returns:
        The results document (what ``results.json`` holds).
    """
    start = time.perf_counter()
    result: ExperimentResult = (
        _run_with_progress(experiment, config)
        if progress and experiment.split
        else experiment.run(config)
    )
    runtime = time.perf_counter() - start
    document: dict[str, Any] = to_json(
        {
            "experiment": experiment.name,
            "paper": experiment.paper,
            "config": dataclasses.asdict(scaled_config(config)),
            "metrics": result.metrics,
            "paper_values": result.paper_values,
            "runtime_s": runtime,
            "vicarious_version": __version__,
            "schema_version": RESULTS_SCHEMA_VERSION,
        }
    )
    if out is not None:
        write_results(out / experiment.name, document, result)
    return document


def write_results(target: Path, document: dict[str, Any], result: ExperimentResult) -> Path:
    """Write ``results.json``, ``records.jsonl`` and the figures into ``target``; each file
    replaces its old version in one rename, so a failed write leaves the old one whole.

    Raises:
        VicariousError: naming ``target`` when it cannot be written.
    """
    try:
        atomic_write_text(target / "results.json", json.dumps(document, indent=2) + "\n")
        lines = "".join(json.dumps(to_json(r), sort_keys=True) + "\n" for r in result.records)
        atomic_write_text(target / "records.jsonl", lines)
        for name, write in result.figures.items():
            with atomic_path(target / name) as tmp:
                write(str(tmp))
    except OSError as exc:
        raise VicariousError(f"cannot write results to {target}: {exc.strerror}") from exc
    return target / "results.json"
