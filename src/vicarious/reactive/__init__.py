"""Reactive modules: Watkins's Q(λ) with replacing traces, primed by vicarious learning."""

from __future__ import annotations

from vicarious.reactive.episodes import EpisodeResult, StepEnv, run_episode
from vicarious.reactive.errors import ReactiveError
from vicarious.reactive.features import FEATURES, FeatureMap, make_features
from vicarious.reactive.priming import SIGNALS, primed_update, trajectory_trace
from vicarious.reactive.qlambda import ALPHA, EPSILON, GAMMA, LAMBDA, WatkinsQLambda

__all__ = [
    "ALPHA",
    "EPSILON",
    "FEATURES",
    "GAMMA",
    "LAMBDA",
    "SIGNALS",
    "EpisodeResult",
    "FeatureMap",
    "ReactiveError",
    "StepEnv",
    "WatkinsQLambda",
    "make_features",
    "primed_update",
    "run_episode",
    "trajectory_trace",
]
