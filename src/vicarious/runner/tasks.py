"""Any registered experiment as a list of tasks keyed by (experiment, root seed, condition, seed).

An experiment that provides ``tasks``/``run_task``/``collect`` is split into its own
tasks; any other runs as ONE task, condition ``all`` and seed ``config.seed``, whose
record is its whole result: metrics, paper values, records and its figures as
base64-encoded PNG bytes (drawn inside the task, so collecting never reruns it).
"""

from __future__ import annotations

import base64
import dataclasses
import importlib
import tempfile
import time
from dataclasses import dataclass
from pathlib import Path
from typing import Any

from vicarious.errors import ConfigError
from vicarious.fileio import atomic_path
from vicarious.runner.base import (
    EXPERIMENTS,
    Experiment,
    ExperimentResult,
    TaskKey,
    make_config,
)
from vicarious.runner.results import to_json

__all__ = [
    "SINGLE_CONDITION",
    "Job",
    "collect_result",
    "config_from_json",
    "config_to_json",
    "execute",
    "experiment_named",
    "task_keys",
]

#: The condition name of an experiment that runs as one task.
SINGLE_CONDITION = "all"


@dataclass(frozen=True)
class Job:
    """One task to run: which experiment, under which config, which key.

    Attributes:
        experiment: The registered name.
        root_seed: ``config.seed``: the replica this task belongs to.
        config: The experiment's config.
        key: The task within the experiment.
    """

    experiment: str
    root_seed: int
    config: Any
    key: TaskKey

    @property
    def ident(self) -> tuple[str, int, str, int]:
        """The store's key of this task."""
        return (self.experiment, self.root_seed, self.key.condition, self.key.seed)


def experiment_named(name: str) -> Experiment:
    """The registered experiment ``name``.

    Raises:
        ConfigError: if no experiment has that name.
    """
    if name not in EXPERIMENTS:
        # The registry fills as the experiment modules are imported; a worker process
        # that has only unpickled a job may not have imported them yet.
        importlib.import_module("vicarious.experiments")
    if name not in EXPERIMENTS:
        raise ConfigError(f"unknown experiment {name!r} (known: {', '.join(EXPERIMENTS)})")
    return EXPERIMENTS[name]


def task_keys(experiment: Experiment, config: Any) -> list[TaskKey]:
    """The experiment's tasks under ``config`` (one task for an experiment that does not split)."""
    if experiment.tasks is None:
        return [TaskKey(SINGLE_CONDITION, int(config.seed))]
    keys = experiment.tasks(config)
    if len(set(keys)) != len(keys):
        raise ConfigError(f"experiment {experiment.name!r}: tasks(config) repeats a key")
    return keys


def config_to_json(config: Any) -> dict[str, Any]:
    """The config as a JSON-ready dict (tuples become lists)."""
    out: dict[str, Any] = to_json(dataclasses.asdict(config))
    return out


def config_from_json(experiment: Experiment, data: dict[str, Any]) -> Any:
    """Rebuild the config that ``config_to_json`` wrote (lists become tuples again)."""
    values = {k: tuple(v) if isinstance(v, list) else v for k, v in data.items()}
    return make_config(experiment, **values)


def _encode_figures(result: ExperimentResult) -> dict[str, str]:
    out: dict[str, str] = {}
    with tempfile.TemporaryDirectory(prefix="vicarious-fig-") as tmp:
        for name, write in result.figures.items():
            path = Path(tmp) / name
            write(str(path))
            out[name] = base64.b64encode(path.read_bytes()).decode("ascii")
    return out


def execute(job: Job) -> tuple[Job, dict[str, Any], float]:
    """Run one task (in whichever process or worker); return it, its record and its seconds.

    The record is JSON-ready. This is the function the backends ship to workers.
    """
    experiment = experiment_named(job.experiment)
    start = time.perf_counter()
    if experiment.run_task is not None:
        record: dict[str, Any] = to_json(experiment.run_task(job.config, job.key))
    else:
        result = experiment.run(job.config)
        record = to_json(
            {
                "metrics": result.metrics,
                "paper_values": result.paper_values,
                "records": result.records,
                "figures_png_base64": _encode_figures(result),
            }
        )
    return job, record, time.perf_counter() - start


def _png_writer(data: bytes) -> Any:
    def write(path: str) -> None:
        with atomic_path(path) as tmp:
            tmp.write_bytes(data)

    return write


def collect_result(
    experiment: Experiment, config: Any, records: list[dict[str, Any]]
) -> ExperimentResult:
    """The experiment's result from its task records, in ``task_keys`` order."""
    if experiment.collect is not None:
        return experiment.collect(config, records)
    (record,) = records
    figures = {
        name: _png_writer(base64.b64decode(text))
        for name, text in record.get("figures_png_base64", {}).items()
    }
    return ExperimentResult(
        metrics=record["metrics"],
        paper_values=record["paper_values"],
        records=record["records"],
        figures=figures,
    )
