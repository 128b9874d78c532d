"""``forage-series1`` … ``forage-series4``: GMMH §6's four experiment series, Figures 2–5.

Each series trains a pool of experience files (GMMH §5), draws random sets of n of
them, lets the learner forage alone with each set at random positions (§6), and
scores it: 100·C/T + P. Parameters are spec §8's table.
"""

from __future__ import annotations

from dataclasses import dataclass, replace
from typing import Any

import numpy as np

from vicarious.errors import ConfigError
from vicarious.experiments.base import Experiment, ExperimentResult, register
from vicarious.experiments.stats import summarise
from vicarious.foraging import (
    PENALTIES,
    VOTES,
    ExperienceFile,
    RecallLearner,
    recall_episode,
    score,
    teacher_episode,
    training_pool,
)
from vicarious.perception import StateVariant
from vicarious.report.figures import plot_series
from vicarious.world import gmmh_recall_scene

__all__ = [
    "Series1Config",
    "Series2Config",
    "Series3Config",
    "Series4Config",
    "SeriesConfig",
    "run",
]


@dataclass(frozen=True)
class SeriesConfig:
    """Settings of one GMMH experiment series (spec §8's table)."""

    seed: int = 0
    """Root seed: the training pool, the sets and every recall episode draw from it."""
    quick: bool = False
    """Shrink for tests: n in the first two values, 2 sets x 2 runs, a small pool."""
    series: int = 1
    """Which series (1-4): selects the penalty of GMMH §6."""
    ns: tuple[int, ...] = (1, 3, 5, 10)
    """Numbers of training episodes (experience files) in a set."""
    sets: int = 5
    """Random sets drawn for each n."""
    runs: int = 4
    """Recall episodes per set."""
    corridor: bool = True
    """Recall in the 230 x 650 mm training corridor (series 1) instead of the arena."""
    n_food: int = 1
    """Food items in the recall arena."""
    max_steps: int = 500
    """Step limit of a recall episode."""
    complete_pool: int = 10
    """Complete training episodes in setup A (GMMH §5: ten)."""
    incomplete_pool: int = 0
    """Incomplete episodes in setup B, stopped after PICK_UP_FOOD (series 3-4: ten)."""
    filtered: bool = False
    """Keep only unique experience vectors in each file (series 3-4)."""
    variant: str = "euclidean"
    """State vector: ``euclidean`` (series 1-3) or ``discretised`` (series 4)."""
    vote: str = "nearest"
    """Recall rule: ``nearest`` is GMMH §6; ``knn`` is ours (beyond the paper)."""
    compare_vote: str | None = None
    """Also run this recall rule on the same sets and scenes, reported beside."""
    teacher_steps: bool = False
    """Also run the teacher in every recall scene, for its mean steps (GMMH §7)."""

    def scaled(self) -> SeriesConfig:
        """The config after the quick flag."""
        if not self.quick:
            return self
        complete, incomplete = min(3, self.complete_pool), min(2, self.incomplete_pool)
        ns = tuple(n for n in self.ns if n <= complete + incomplete)[:2] or (1,)
        return replace(
            self, ns=ns, sets=2, runs=2, complete_pool=complete, incomplete_pool=incomplete
        )


@dataclass(frozen=True)
class Series1Config(SeriesConfig):
    """GMMH §6 series 1: the training corridor, 1 food, 500 steps, −20 if not collected."""


@dataclass(frozen=True)
class Series2Config(SeriesConfig):
    """GMMH §6 series 2: the 600 x 650 arena, 2 foods, 700 steps, −20 none / −5 only one."""

    series: int = 2
    ns: tuple[int, ...] = (1, 5, 10)
    sets: int = 3
    corridor: bool = False
    n_food: int = 2
    max_steps: int = 700


@dataclass(frozen=True)
class Series3Config(SeriesConfig):
    """GMMH §6 series 3: filtered files plus setup-B episodes, 800 steps, −10 per food."""

    series: int = 3
    ns: tuple[int, ...] = (1, 3, 5, 10, 15, 20)
    runs: int = 5
    corridor: bool = False
    n_food: int = 2
    max_steps: int = 800
    incomplete_pool: int = 10
    filtered: bool = True
    compare_vote: str | None = "knn"
    teacher_steps: bool = True


@dataclass(frozen=True)
class Series4Config(Series3Config):
    """GMMH §6 series 4: as series 3 with the discretised state vector."""

    series: int = 4
    ns: tuple[int, ...] = (1, 10, 20)
    variant: str = "discretised"
    compare_vote: str | None = None
    teacher_steps: bool = False


#: GMMH §6 / spec §9: mean score and collected food (of possible) for each n.
PAPER_VALUES: dict[int, dict[str, Any]] = {
    1: {
        "1": {"score": 53, "collected": "8/20"},
        "3": {"score": 68},
        "10": {"score": 74, "collected": "14/20"},
    },
    2: {
        "1": {"score": 45, "collected": "7/24"},
        "5": {"score": 61, "collected": "14/24"},
        "10": {"score": 68, "collected": "13/24"},
    },
    3: {
        "1": {"score": 69, "collected": "25/50"},
        "10": {"score": 85, "collected": "39/50"},
        "15": {"score": 87, "collected": "44/50"},
        "20": {"score": 88, "collected": "46/50", "learner_steps": 504, "teacher_steps": 540},
    },
    4: {
        "1": {"score": 68, "collected": "19/50"},
        "10": {"score": 73, "collected": "34/50"},
        "20": {"score": 73, "collected": "39/50"},
    },
}


def _check(config: SeriesConfig) -> None:
    if config.series not in PENALTIES:
        raise ConfigError(f"forage series: series must be 1-4, got {config.series}")
    if config.vote not in VOTES or (config.compare_vote not in (None, *VOTES)):
        raise ConfigError(f"forage series: vote must be one of {VOTES}")
    pool = config.complete_pool + config.incomplete_pool
    if config.complete_pool < 1 or not config.ns or max(config.ns) > pool or min(config.ns) < 1:
        raise ConfigError(f"forage series: every n must lie in 1..{pool} (the training pool)")
    if config.sets < 1 or config.runs < 1 or config.max_steps < 1 or config.n_food < 1:
        raise ConfigError("forage series: sets, runs, max_steps and n_food must be ≥ 1")
    StateVariant(config.variant)


def _draw_set(pool: list[ExperienceFile], n: int, rng: np.random.Generator) -> list[ExperienceFile]:
    # GMMH §5: incomplete files "must be used in conjunction with the complete" ones.
    while True:
        chosen = [pool[int(i)] for i in rng.choice(len(pool), size=n, replace=False)]
        if any(f.complete for f in chosen):
            return chosen


def _recall_all(
    config: SeriesConfig, sets: dict[int, list[list[ExperienceFile]]], vote: str
) -> tuple[dict[str, Any], list[dict[str, Any]]]:
    penalty = PENALTIES[config.series]
    stats_rng = np.random.default_rng(np.random.SeedSequence([config.seed, 77]))
    metrics: dict[str, Any] = {}
    records: list[dict[str, Any]] = []
    for n in config.ns:
        scores: list[float] = []
        steps: list[float] = []
        teacher: list[float] = []
        collected = possible = 0
        for s, files in enumerate(sets[n]):
            learner = RecallLearner(vote=vote).fit(files)
            for r in range(config.runs):
                rng = np.random.default_rng(np.random.SeedSequence([config.seed, n, s, r]))
                scene = gmmh_recall_scene(rng, corridor=config.corridor, n_food=config.n_food)
                world_seed = int(rng.integers(2**63 - 1))
                out = recall_episode(learner, scene, world_seed, rng, config.max_steps)
                value = score(out.correct, out.steps, penalty(out.total - out.collected, out.total))
                scores.append(value)
                steps.append(float(out.steps))
                collected += out.collected
                possible += out.total
                if config.teacher_steps:
                    teacher.append(
                        float(teacher_episode(scene, world_seed, config.max_steps).steps)
                    )
                records.append(
                    {
                        "condition": f"{vote}/n={n}",
                        "seed": s * config.runs + r,
                        "set": s,
                        "score": value,
                        "collected": out.collected,
                        "steps": out.steps,
                        "correct": out.correct,
                    }
                )
        entry: dict[str, Any] = {
            "score": summarise(scores, stats_rng),
            "collected": collected,
            "possible": possible,
            "steps_mean": float(np.mean(steps)),
        }
        if teacher:
            entry["teacher_steps_mean"] = float(np.mean(teacher))
        metrics[str(n)] = entry
    return metrics, records


def run(config: SeriesConfig) -> ExperimentResult:
    """Train the pool, draw the sets, recall and score (GMMH §5-§6)."""
    _check(config)
    cfg = config.scaled()
    _check(cfg)
    variant = StateVariant(cfg.variant)
    pool_episodes = training_pool(cfg.seed, cfg.complete_pool, cfg.incomplete_pool)
    pool = [e.experience(variant) for e in pool_episodes]
    if cfg.filtered:
        pool = [f.unique() for f in pool]
    set_rng = np.random.default_rng(np.random.SeedSequence([cfg.seed, 3]))
    sets = {n: [_draw_set(pool, n, set_rng) for _ in range(cfg.sets)] for n in cfg.ns}
    metrics, records = _recall_all(cfg, sets, cfg.vote)
    result_metrics: dict[str, Any] = {
        "by_n": metrics,
        "pool": {
            "complete": cfg.complete_pool,
            "incomplete": cfg.incomplete_pool,
            "vectors_per_file_mean": float(np.mean([len(f) for f in pool])),
            "training_steps_mean": float(np.mean([e.steps for e in pool_episodes])),
        },
    }
    if cfg.compare_vote is not None and cfg.compare_vote != cfg.vote:
        beyond, more = _recall_all(cfg, sets, cfg.compare_vote)
        result_metrics["beyond"] = {"vote": cfg.compare_vote, "by_n": beyond}
        records += more
    figures = {
        f"forage_series{cfg.series}.png": lambda path: plot_series(
            path, cfg.series, result_metrics, PAPER_VALUES[cfg.series]
        )
    }
    return ExperimentResult(
        metrics=result_metrics,
        paper_values=PAPER_VALUES[cfg.series],
        records=records,
        figures=figures,
    )


def _register(name: str, config_type: type[SeriesConfig], what: str, figure: str) -> Experiment:
    return register(
        Experiment(
            name=name,
            paper=f"GMMH §6 {figure}",
            summary=what,
            config_type=config_type,
            run=run,
        )
    )


SERIES1 = _register(
    "forage-series1", Series1Config, "Score vs training episodes in the corridor.", "Figure 2"
)
SERIES2 = _register(
    "forage-series2", Series2Config, "Score vs training episodes in the arena, 2 foods.", "Figure 3"
)
SERIES3 = _register(
    "forage-series3",
    Series3Config,
    "Filtered files plus setup-B episodes; our knn recall beside.",
    "Figure 4",
)
SERIES4 = _register(
    "forage-series4", Series4Config, "As series 3 with the discretised state vector.", "Figure 5"
)
