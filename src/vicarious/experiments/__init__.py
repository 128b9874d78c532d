"""Reproduced results, one module each, and the registry of them."""

from __future__ import annotations

from vicarious.experiments import (
    demonstrators,
    foraging_series,
    segmentation_ch,
    world_crossing,
)
from vicarious.experiments.base import (
    EXPERIMENTS,
    Experiment,
    ExperimentResult,
    make_config,
    register,
)
from vicarious.experiments.results import run_experiment

__all__ = [
    "EXPERIMENTS",
    "Experiment",
    "ExperimentResult",
    "demonstrators",
    "foraging_series",
    "make_config",
    "register",
    "run_experiment",
    "segmentation_ch",
    "world_crossing",
]
