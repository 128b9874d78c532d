"""What an experiment is, and the registry of them (one module per reproduced result)."""

from __future__ import annotations

import dataclasses
from collections.abc import Callable
from dataclasses import dataclass, field
from typing import Any

from vicarious.errors import ConfigError, check_seed
from vicarious.runner.judging import Row, Verdict

__all__ = [
    "EXPERIMENTS",
    "Experiment",
    "ExperimentResult",
    "TaskKey",
    "make_config",
    "register",
    "scaled_config",
]


@dataclass
class ExperimentResult:
    """What ``run(config)`` returns.

    Attributes:
        metrics: The measured quantities, JSON-ready.
        paper_values: What the paper reports for the same quantities (spec §9);
            empty when the paper reports nothing comparable.
        records: One JSON-ready record per (condition, seed) run.
        figures: Optional pictures to write beside the results: file name -> writer
            taking the target path.
    """

    metrics: dict[str, Any]
    paper_values: dict[str, Any]
    records: list[dict[str, Any]] = field(default_factory=list)
    figures: dict[str, Callable[[str], None]] = field(default_factory=dict)


@dataclass(frozen=True, order=True)
class TaskKey:
    """One unit of an experiment's work: a condition and a seed within it.

    With the experiment's name and root seed (``config.seed``) it names a task
    uniquely; the task's randomness must derive from ``config.seed`` and this key
    alone (``numpy.random.SeedSequence``), never from which worker ran it or when.

    Attributes:
        condition: What is run, e.g. ``nearest/n=10`` or ``baseline``.
        seed: The run (set, stream …) index within the condition.
    """

    condition: str
    seed: int


@dataclass(frozen=True)
class Experiment:
    """A registered experiment.

    Attributes:
        name: The command-line name, e.g. ``world-crossing``.
        paper: Which paper and figure or table it reproduces.
        summary: One line for ``vicarious list``.
        config_type: The frozen config dataclass; it has ``seed`` and ``quick`` fields.
        run: ``run(config) -> ExperimentResult``.
        tasks: Optional: ``tasks(config) -> list[TaskKey]``, the independent units of
            work. Without it ``vicarious reproduce`` runs the experiment as one task.
        run_task: Optional (with ``tasks``): ``run_task(config, key) -> dict``, one
            task's JSON-ready record.
        collect: Optional (with ``tasks``): ``collect(config, records) -> ExperimentResult``
            from every task's record, in ``tasks(config)`` order; ``run(config)`` must
            equal ``collect(config, [run_task(config, k) for k in tasks(config)])``.
        compare: Optional: ``compare(results) -> list[Row]``, the quantities set beside
            the paper's (``experiments.judging``), from a written ``results.json``.
        judge: Optional: ``judge(results) -> Verdict``, the coded verdict.
        judge_seeds: Optional: ``judge_seeds([results, …]) -> Verdict``, the verdict
            over several root seeds' results, for claims judged on the runs pooled
            (a mean time over every run, a paired interval over every pair). Without
            it the report counts the root seeds whose own verdict is "reproduced".
        by_default: Whether ``vicarious reproduce`` runs it when no experiment is named.
            False for one that needs an extra (``amlgym``): it runs when named, or with
            ``reproduce --all``.
    """

    name: str
    paper: str
    summary: str
    config_type: type[Any]
    run: Callable[[Any], ExperimentResult]
    tasks: Callable[[Any], list[TaskKey]] | None = None
    run_task: Callable[[Any, TaskKey], dict[str, Any]] | None = None
    collect: Callable[[Any, list[dict[str, Any]]], ExperimentResult] | None = None
    compare: Callable[[dict[str, Any]], list[Row]] | None = None
    judge: Callable[[dict[str, Any]], Verdict] | None = None
    judge_seeds: Callable[[list[dict[str, Any]]], Verdict] | None = None
    by_default: bool = True

    @property
    def split(self) -> bool:
        """Whether the experiment splits its work into tasks."""
        return self.tasks is not None


#: Every registered experiment by name, in registration order.
EXPERIMENTS: dict[str, Experiment] = {}


def register(experiment: Experiment) -> Experiment:
    """Add ``experiment`` to ``EXPERIMENTS``.

    Raises:
        ConfigError: if the name is taken or the config lacks ``seed``/``quick``.
    """
    if experiment.name in EXPERIMENTS:
        raise ConfigError(f"experiment {experiment.name!r} is registered twice")
    names = {f.name for f in dataclasses.fields(experiment.config_type)}
    missing = {"seed", "quick"} - names
    if missing:
        raise ConfigError(f"experiment {experiment.name!r}: config lacks {sorted(missing)}")
    parts = (experiment.tasks, experiment.run_task, experiment.collect)
    if any(p is not None for p in parts) and any(p is None for p in parts):
        raise ConfigError(
            f"experiment {experiment.name!r}: give all of tasks, run_task and collect, or none"
        )
    EXPERIMENTS[experiment.name] = experiment
    return experiment


def scaled_config(config: Any) -> Any:
    """``config`` as run: after its quick flag (its ``scaled()``), where it has one.

    ``results.json`` records this, so that the config describes the run that was done
    (``quick: true`` stays, for what no field says, such as a shorter stream).
    """
    scaled = getattr(config, "scaled", None)
    return scaled() if callable(scaled) else config


def make_config(experiment: Experiment, **overrides: Any) -> Any:
    """Build the experiment's config with ``overrides`` (unknown names raise ``ConfigError``)."""
    names = {f.name for f in dataclasses.fields(experiment.config_type)}
    unknown = sorted(set(overrides) - names)
    if unknown:
        raise ConfigError(
            f"experiment {experiment.name!r}: unknown config field(s) {unknown}; "
            f"known: {sorted(names)}"
        )
    # Every experiment's randomness grows from its root seed through numpy's
    # SeedSequence, which takes whole numbers ≥ 0 only.
    check_seed(overrides.get("seed", 0), f"experiment {experiment.name!r}")
    return experiment.config_type(**overrides)
