"""What an experiment is, and the registry of them (one module per reproduced result)."""

from __future__ import annotations

import dataclasses
from collections.abc import Callable
from dataclasses import dataclass, field
from typing import Any

from vicarious.errors import ConfigError

__all__ = ["EXPERIMENTS", "Experiment", "ExperimentResult", "make_config", "register"]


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


@dataclass(frozen=True)
class Experiment:
    """A registered experiment.

    Attributes:
        name: The command-line name, e.g. ``world-crossing``.
        paper: Which paper and figure or table it reproduces.
        summary: One line for ``vicarious list``.
        config_type: The frozen config dataclass; it has ``seed`` and ``quick`` fields.
        run: ``run(config) -> ExperimentResult``.
    """

    name: str
    paper: str
    summary: str
    config_type: type[Any]
    run: Callable[[Any], ExperimentResult]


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
    EXPERIMENTS[experiment.name] = experiment
    return experiment


def make_config(experiment: Experiment, **overrides: Any) -> Any:
    """Build the experiment's config with ``overrides`` (unknown names raise ``ConfigError``)."""
    names = {f.name for f in dataclasses.fields(experiment.config_type)}
    unknown = sorted(set(overrides) - names)
    if unknown:
        raise ConfigError(
            f"experiment {experiment.name!r}: unknown config field(s) {unknown}; "
            f"known: {sorted(names)}"
        )
    return experiment.config_type(**overrides)
