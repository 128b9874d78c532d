"""``forage-series1`` … ``forage-series4``: GMMH §6's four experiment series, Figures 2–5.

Each series trains a pool of experience files (GMMH §5), draws random sets of n of
them, lets the learner forage alone with each set at random positions (§6), and
scores it: 100·C/T + P. Parameters are spec §8's table.
"""

from __future__ import annotations

from dataclasses import dataclass, replace
from functools import lru_cache
from typing import Any

import numpy as np
from matplotlib.figure import Figure

from vicarious.behaviours import Behaviour
from vicarious.errors import ConfigError
from vicarious.fileio import atomic_path
from vicarious.foraging import (
    COMPLETE_SETUPS,
    PENALTIES,
    VOTES,
    ExperienceFile,
    RecallLearner,
    TrainingEpisode,
    noise,
    recall_episode,
    score,
    teacher_episode,
    training_pool,
)
from vicarious.perception import StateVariant
from vicarious.runner.base import Experiment, ExperimentResult, TaskKey, register
from vicarious.runner.judging import Doc, Row, Verdict, level_of, stat_row
from vicarious.runner.stats import summarise
from vicarious.world import gmmh_recall_scene

__all__ = [
    "Series1Config",
    "Series2Config",
    "Series3Config",
    "Series4Config",
    "SeriesConfig",
    "collect",
    "paired_gains",
    "run",
    "run_task",
    "tasks",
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
    """Complete training episodes in ``training_setup`` (GMMH §5: ten, setup A)."""
    training_setup: str = "A"
    """Where the complete episodes start: ``A``, GMMH Figure 1's setup (robot
    mid-corridor, food at the far end), or ``R``, beyond the paper, robot and food at
    random places drawn per episode, for the "spatial variety" of GMMH §7-§8."""
    beside_setup: str | None = "R"
    """Also recall, with ``vote``, from a pool whose complete episodes start in this
    setup, on the same set indices and scenes; reported under
    ``metrics["spatial_variety"]`` and drawn dashed (None, or ``training_setup``: off)."""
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
    paired: bool = True
    """Recall every n in the same scenes (episode r of set s draws from (seed, s, r)), so
    that score(n) − score(first n) is measured scene by scene; False draws each n's
    scenes afresh from (seed, n, s, r)."""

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
    for field, value in (
        ("training_setup", config.training_setup),
        ("beside_setup", config.beside_setup),
    ):
        if value not in COMPLETE_SETUPS and not (field == "beside_setup" and value is None):
            raise ConfigError(
                f"forage series: {field} must be one of {COMPLETE_SETUPS}, got {value!r}"
            )
    StateVariant(config.variant)


def _draw_set(pool: list[ExperienceFile], n: int, rng: np.random.Generator) -> list[int]:
    """The indices of ``n`` files of ``pool`` drawn at random, at least one complete."""
    # GMMH §5: incomplete files "must be used in conjunction with the complete" ones.
    while True:
        chosen = [int(i) for i in rng.choice(len(pool), size=n, replace=False)]
        if any(pool[i].complete for i in chosen):
            return chosen


@lru_cache(maxsize=8)
def _episodes(seed: int, complete: int, incomplete: int, setup: str) -> tuple[TrainingEpisode, ...]:
    """The training episodes of a pool (cached per process): its files, and its noise."""
    return training_pool(seed, complete, incomplete, setup)


@lru_cache(maxsize=8)
def _pool(
    seed: int, complete: int, incomplete: int, variant: str, filtered: bool, setup: str = "A"
) -> tuple[tuple[ExperienceFile, ...], dict[str, Any]]:
    """The experience files of the training pool and its summary (cached per process)."""
    episodes = _episodes(seed, complete, incomplete, setup)
    files = [e.experience(StateVariant(variant)) for e in episodes]
    if filtered:
        files = [f.unique() for f in files]
    summary = {
        "setup": setup,
        "complete": complete,
        "incomplete": incomplete,
        "vectors_per_file_mean": float(np.mean([len(f) for f in files])),
        "training_steps_mean": float(np.mean([e.steps for e in episodes])),
        # GMMH §7's approach-for-orient confusion needs orientation in the files at all.
        "orient_share": noise.behaviour_share(episodes, Behaviour.ORIENT_WITH_FOOD),
    }
    return tuple(files), summary


def _votes(cfg: SeriesConfig) -> list[str]:
    if cfg.compare_vote is not None and cfg.compare_vote != cfg.vote:
        return [cfg.vote, cfg.compare_vote]
    return [cfg.vote]


def _beside_setup(cfg: SeriesConfig) -> str | None:
    """The training setup recalled beside, if any (``beside_setup``)."""
    return None if cfg.beside_setup in (None, cfg.training_setup) else cfg.beside_setup


#: A condition recalled from the ``beside_setup`` pool: ``SETUP_PREFIX + setup + "/" + rule``.
SETUP_PREFIX = "setup="


def _setup_condition(cfg: SeriesConfig, setup: str) -> str:
    """The name, before ``/n=``, of ``cfg.vote`` recalling from ``setup``'s pool."""
    return f"{SETUP_PREFIX}{setup}/{cfg.vote}"


def tasks(config: SeriesConfig) -> list[TaskKey]:
    """One task per (recall rule, n, set): the set's ``runs`` recall episodes.

    With ``beside_setup``, also one per (n, set) for ``vote`` on that setup's pool,
    named ``setup=R/nearest/n=…``.
    """
    _check(config)
    cfg = config.scaled()
    _check(cfg)
    keys = [
        TaskKey(f"{vote}/n={n}", s) for vote in _votes(cfg) for n in cfg.ns for s in range(cfg.sets)
    ]
    setup = _beside_setup(cfg)
    if setup is not None:
        prefix = _setup_condition(cfg, setup)
        keys += [TaskKey(f"{prefix}/n={n}", s) for n in cfg.ns for s in range(cfg.sets)]
    return keys


def run_task(config: SeriesConfig, key: TaskKey) -> dict[str, Any]:
    """Recall with set ``key.seed`` of size n; the record holds one row per episode.

    The pool is trained from ``config.seed`` and the sets are drawn in (n, set) order from
    the stream (seed, 3), so every task sees the same sets wherever it runs; episode r of
    set s draws from the stream (seed, s, r) — the same scene at every n and for both
    recall rules (``paired``; (seed, n, s, r) without it).
    """
    cfg = config.scaled()
    condition = key.condition
    if condition.startswith(SETUP_PREFIX):
        setup, _, condition = condition.removeprefix(SETUP_PREFIX).partition("/")
        if setup != _beside_setup(cfg):
            raise ConfigError(f"forage series: unknown condition {key.condition!r}")
        cfg = replace(cfg, training_setup=setup)
    vote, _, n_text = condition.partition("/n=")
    n, s = int(n_text), key.seed
    files, pool_summary = _pool(
        cfg.seed,
        cfg.complete_pool,
        cfg.incomplete_pool,
        cfg.variant,
        cfg.filtered,
        cfg.training_setup,
    )
    pool = list(files)
    set_rng = np.random.default_rng(np.random.SeedSequence([cfg.seed, 3]))
    chosen: list[int] = []
    for n_draw in cfg.ns:
        for s_draw in range(cfg.sets):
            drawn = _draw_set(pool, n_draw, set_rng)
            if (n_draw, s_draw) == (n, s):
                chosen = drawn
        if n_draw == n:
            break
    penalty = PENALTIES[cfg.series]
    learner = RecallLearner(vote=vote).fit([pool[i] for i in chosen])
    episodes = _episodes(cfg.seed, cfg.complete_pool, cfg.incomplete_pool, cfg.training_setup)
    shown = [episodes[i] for i in chosen]
    rows: list[dict[str, Any]] = []
    teacher: list[float] = []
    for r in range(cfg.runs):
        stream = [cfg.seed, s, r] if cfg.paired else [cfg.seed, n, s, r]
        rng = np.random.default_rng(np.random.SeedSequence(stream))
        scene = gmmh_recall_scene(rng, corridor=cfg.corridor, n_food=cfg.n_food)
        world_seed = int(rng.integers(2**63 - 1))
        out = recall_episode(learner, scene, world_seed, rng, cfg.max_steps)
        value = score(out.correct, out.steps, penalty(out.total - out.collected, out.total))
        # The teacher is deterministic in the scene: run it once, for the primary rule
        # on the primary pool (the scenes do not depend on the pool).
        if cfg.teacher_steps and key.condition == f"{config.vote}/n={n}":
            teacher.append(float(teacher_episode(scene, world_seed, cfg.max_steps).steps))
        rows.append(
            {
                "condition": key.condition,
                "seed": s * cfg.runs + r,
                "set": s,
                "score": value,
                "collected": out.collected,
                "possible": out.total,
                "steps": out.steps,
                "correct": out.correct,
                "orienting_failures": out.orienting_failures,
            }
        )
    return {
        "rows": rows,
        "teacher_steps": teacher,
        "pool": pool_summary,
        "noise": _noise(shown, StateVariant(cfg.variant)),
    }


def _mean_pairs(noises: list[dict[str, Any]], top: int = 4) -> dict[str, float]:
    """Each (heard, true) pair's share of the unfiltered files, averaged over the sets:
    GMMH §7's approach-against-orient first, then the ``top`` - 1 largest others."""
    names = list(dict.fromkeys(k for n in noises for k in n["pairs_unfiltered"]))
    means = {k: float(np.mean([n["pairs_unfiltered"].get(k, 0.0) for n in noises])) for k in names}
    first, *rest = names
    others = sorted(rest, key=lambda k: -means[k])[: top - 1]
    return {k: means[k] for k in (first, *others)}


def _noise(episodes: list[TrainingEpisode], variant: StateVariant) -> dict[str, Any]:
    """GMMH §7's noisy vectors in a drawn set's files, unfiltered and filtered."""
    return {
        "unfiltered": noise.noisy_share(episodes, False, variant),
        "filtered": noise.noisy_share(episodes, True, variant),
        "pairs_unfiltered": noise.noisy_pairs(episodes, False, variant),
    }


def paired_gains(
    rows: dict[int, list[dict[str, Any]]], stats_rng: np.random.Generator
) -> dict[str, dict[str, Any]]:
    """Each n's score against the smallest n's in the same recall scenes (``paired``).

    Args:
        rows: Per n, its episodes' rows; row ``seed`` names the scene (set s, run r).

    Returns:
        Per n after the first: the per-scene score difference (mean, sd, 95 % bootstrap
        interval) and the share of scenes in which the episode was identical (the same
        steps and the same number of correct ones, so the same behaviour at every step).

    Raises:
        ConfigError: when the two n were not recalled in the same scenes.
    """
    first, *rest = sorted(rows)
    base = {int(r["seed"]): r for r in rows[first]}
    out: dict[str, dict[str, Any]] = {}
    for n in rest:
        mine = {int(r["seed"]): r for r in rows[n]}
        if mine.keys() != base.keys():
            raise ConfigError(f"forage series: n={n} and n={first} were recalled in other scenes")
        keys = sorted(base)
        diff = [float(mine[k]["score"]) - float(base[k]["score"]) for k in keys]
        same = [
            (mine[k]["steps"], mine[k]["correct"]) == (base[k]["steps"], base[k]["correct"])
            for k in keys
        ]
        out[str(n)] = {
            "vs_n": first,
            "score_gain": summarise(diff, stats_rng),
            "identical_share": float(np.mean(same)),
        }
    return out


def _summary(
    cfg: SeriesConfig, vote: str, by_key: dict[tuple[str, int], dict[str, Any]]
) -> dict[str, Any]:
    """Per n: score, food, steps (and the teacher's, the paired gains) of condition ``vote``.

    ``vote`` is the condition's name before ``/n=``: a recall rule, or
    ``setup=R/nearest`` for the ``beside_setup`` pool.
    """
    stats_rng = np.random.default_rng(np.random.SeedSequence([cfg.seed, 77]))
    steps_rng = np.random.default_rng(np.random.SeedSequence([cfg.seed, 78]))
    metrics: dict[str, Any] = {}
    by_n: dict[int, list[dict[str, Any]]] = {}
    for n in cfg.ns:
        parts = [by_key[(f"{vote}/n={n}", s)] for s in range(cfg.sets)]
        rows = [row for part in parts for row in part["rows"]]
        by_n[n] = rows
        teacher = [t for part in parts for t in part["teacher_steps"]]
        if not teacher and cfg.teacher_steps:
            teacher = [
                t
                for s in range(cfg.sets)
                for t in by_key[(f"{cfg.vote}/n={n}", s)]["teacher_steps"]
            ]
        entry: dict[str, Any] = {
            "score": summarise([float(r["score"]) for r in rows], stats_rng),
            "collected": sum(int(r["collected"]) for r in rows),
            "possible": sum(int(r["possible"]) for r in rows),
            "steps_mean": float(np.mean([float(r["steps"]) for r in rows])),
            "orienting_failures_per_episode": float(
                np.mean([float(r.get("orienting_failures", 0)) for r in rows])
            ),
            "noisy_share": {
                kind: float(np.mean([part["noise"][kind] for part in parts]))
                for kind in ("unfiltered", "filtered")
            },
            "noisy_pairs_unfiltered": _mean_pairs([part["noise"] for part in parts]),
        }
        if teacher:
            entry["teacher_steps_mean"] = float(np.mean(teacher))
            # The teacher ran in each of the learner's scenes, in the same order.
            gaps = [float(r["steps"]) - t for r, t in zip(rows, teacher, strict=True)]
            entry["steps_minus_teacher"] = summarise(gaps, steps_rng)
        metrics[str(n)] = entry
    if cfg.paired and len(by_n) > 1:
        for n_text, gain in paired_gains(by_n, stats_rng).items():
            metrics[n_text]["paired"] = gain
    return metrics


def plot_series(path: str, series: int, metrics: dict[str, Any], paper: dict[str, Any]) -> None:
    """GMMH Figures 2–5: score against training episodes, error bars = 1 sd.

    The food collected (of possible) at each n is written along the bottom, one row per
    curve in its colour.
    """
    fig = Figure(figsize=(10.0, 4.0), dpi=110)
    ax, noise_ax = fig.subplots(1, 2, width_ratios=(3, 2))
    _plot_noise(noise_ax, metrics["by_n"])
    blocks = [("ours (GMMH recall)", metrics["by_n"], "tab:blue", "-")]
    if "beyond" in metrics:
        blocks.append(
            (
                f"ours, {metrics['beyond']['vote']} (beyond)",
                metrics["beyond"]["by_n"],
                "tab:green",
                "-",
            )
        )
    if "spatial_variety" in metrics:
        variety = metrics["spatial_variety"]
        label = f"ours, training setup {variety['setup']} (beyond)"
        blocks.append((label, variety["by_n"], "tab:purple", "--"))
    top = max(int(n) for _, by_n, _, _ in blocks for n in by_n)
    for i, (label, by_n, colour, style) in enumerate(blocks):
        # Curves side by side at each n, so that the error bars do not cover each other;
        # each curve's collected food is a row of its colour along the bottom.
        dodge = (i - (len(blocks) - 1) / 2) * 0.012 * top
        ns = [int(n) for n in by_n]
        means = [by_n[n]["score"]["mean"] for n in by_n]
        sds = [by_n[n]["score"]["std"] for n in by_n]
        xs = [n + dodge for n in ns]
        ax.errorbar(xs, means, yerr=sds, marker="o", capsize=4, label=label, color=colour, ls=style)
        for n, key in zip(ns, by_n, strict=True):
            food = f"{by_n[key]['collected']}/{by_n[key]['possible']}"
            ax.text(n, 3 + 6 * (len(blocks) - 1 - i), food, ha="center", fontsize=7, color=colour)
    pn = [int(n) for n in paper]
    ax.plot(pn, [paper[n]["score"] for n in paper], "s--", color="tab:red", label="paper")
    ax.set_xlabel("training episodes (experience files); food collected along the bottom")
    ax.set_ylabel("score = 100·C/T + P")
    ax.set_title(f"GMMH series {series}")
    ax.set_ylim(0, 105)
    ax.grid(alpha=0.3)
    ax.legend(fontsize=8, loc="lower right", bbox_to_anchor=(1.0, 0.2))  # above the food rows
    fig.tight_layout()
    with atomic_path(path) as tmp:
        fig.savefig(tmp, format="png")


def _plot_noise(ax: Any, by_n: dict[str, Any]) -> None:
    """GMMH §7's mechanism beside the scores: noisy share of the files against n, with
    the unfiltered and filtered pools, and the orienting failures per recall episode."""
    ns = [int(n) for n in by_n]
    for kind, style in (("unfiltered", "o-"), ("filtered", "s--")):
        shares = [100.0 * by_n[n]["noisy_share"][kind] for n in by_n]
        ax.plot(ns, shares, style, color="tab:orange", label=f"noisy vectors, {kind} files")
    ax.set_xlabel("training episodes (experience files)")
    ax.set_ylabel("noisy experience vectors, %")
    ax.set_ylim(bottom=0)
    ax.grid(alpha=0.3)
    twin = ax.twinx()
    failures = [by_n[n]["orienting_failures_per_episode"] for n in by_n]
    twin.plot(ns, failures, "^:", color="tab:gray", label="orienting failures / episode")
    twin.set_ylabel("orienting failures per recall episode")
    twin.set_ylim(bottom=0)
    lines = ax.get_legend_handles_labels()
    more = twin.get_legend_handles_labels()
    ax.legend(lines[0] + more[0], lines[1] + more[1], fontsize=7, loc="upper right")
    ax.set_title("GMMH §7's mechanism", fontsize=9)


def collect(config: SeriesConfig, records: list[dict[str, Any]]) -> ExperimentResult:
    """The series' results from every task's record (in ``tasks(config)`` order)."""
    cfg = config.scaled()
    keys = tasks(config)
    if len(records) != len(keys):
        raise ConfigError(f"forage series: {len(records)} task records for {len(keys)} tasks")
    by_key = {(k.condition, k.seed): rec for k, rec in zip(keys, records, strict=True)}
    result_metrics: dict[str, Any] = {
        "by_n": _summary(cfg, cfg.vote, by_key),
        "pool": dict(records[0]["pool"]),
    }
    votes = _votes(cfg)
    if len(votes) > 1:
        result_metrics["beyond"] = {"vote": votes[1], "by_n": _summary(cfg, votes[1], by_key)}
    setup = _beside_setup(cfg)
    if setup is not None:
        prefix = _setup_condition(cfg, setup)
        pool = next(
            rec["pool"]
            for k, rec in zip(keys, records, strict=True)
            if k.condition.startswith(prefix)
        )
        result_metrics["spatial_variety"] = {
            "setup": setup,
            "vote": cfg.vote,
            "pool": dict(pool),
            "by_n": _summary(cfg, prefix, by_key),
        }
    rows = [
        {k: v for k, v in row.items() if k != "possible"} for rec in records for row in rec["rows"]
    ]
    figures = {
        f"forage_series{cfg.series}.png": lambda path: plot_series(
            path, cfg.series, result_metrics, PAPER_VALUES[cfg.series]
        )
    }
    return ExperimentResult(
        metrics=result_metrics,
        paper_values=PAPER_VALUES[cfg.series],
        records=rows,
        figures=figures,
    )


def run(config: SeriesConfig) -> ExperimentResult:
    """Train the pool, draw the sets, recall and score (GMMH §5-§6): every task in turn."""
    return collect(config, [run_task(config, key) for key in tasks(config)])


# -- the comparison with the paper (report) ----------------------------------------


_FORAGE_EXTRA = (
    ("collected", "food collected"),
    ("learner_steps", "learner steps (mean)"),
    ("teacher_steps", "teacher steps (mean)"),
)


def _forage_rows(doc: Doc) -> list[Row]:
    by_n = doc["metrics"]["by_n"]
    paper = doc["paper_values"]
    rows: list[Row] = []
    for n in sorted({*by_n, *paper}, key=int):
        ours, theirs = by_n.get(n), paper.get(n, {})
        p_score = theirs.get("score", "rising" if theirs == {} and n == "3" else None)
        if ours is None:
            missing = "not run (quick)"
            rows.append(Row(f"n={n}: score", p_score, missing))
            rows += [
                Row(f"n={n}: {label}", theirs[key], missing)
                for key, label in _FORAGE_EXTRA
                if key in theirs
            ]
            continue
        rows.append(stat_row(f"n={n}: score", p_score, ours["score"]))
        collected = f"{ours['collected']}/{ours['possible']}"
        found = {"collected": collected, "learner_steps": ours["steps_mean"]}
        found["teacher_steps"] = ours.get("teacher_steps_mean")
        rows += [
            Row(f"n={n}: {label}", theirs.get(key), found[key])
            for key, label in _FORAGE_EXTRA
            if key in theirs or key == "collected"
        ]
        if "noisy_share" in ours:
            # GMMH §7's mechanism, beside the score (no paper number: GMMH gives none).
            share = ours["noisy_share"]
            rows.append(
                Row(
                    f"n={n}: noisy vectors in the files, unfiltered / filtered",
                    None,
                    f"{100 * share['unfiltered']:.1f} % / {100 * share['filtered']:.1f} %",
                )
            )
            rows.append(
                Row(
                    f"n={n}: orienting failures per recall episode",
                    None,
                    ours["orienting_failures_per_episode"],
                )
            )
        if "steps_minus_teacher" in ours:
            label = f"n={n}: learner's steps minus the teacher's, same scenes"
            rows.append(stat_row(label, None, ours["steps_minus_teacher"]))
        paired = ours.get("paired")
        if paired:
            label = f"n={n}: score gain over n={paired['vs_n']} in the same scenes"
            rows.append(stat_row(label, None, paired["score_gain"]))
            rows.append(
                Row(
                    f"n={n}: episodes identical to n={paired['vs_n']}'s",
                    None,
                    f"{100 * paired['identical_share']:.0f} %",
                )
            )
    orient = doc["metrics"].get("pool", {}).get("orient_share")
    if orient is not None:
        # GMMH §7 confuses approaching with orienting: it needs orientation in the files.
        rows.append(
            Row(
                "training steps at which the teacher orients, heard / true",
                None,
                f"{100 * orient['heard']:.1f} % / {100 * orient['true']:.1f} %",
            )
        )
    beyond = doc["metrics"].get("beyond")
    if beyond:
        for n, ours in beyond["by_n"].items():
            rows.append(
                stat_row(f"beyond, {beyond['vote']} recall, n={n}: score", None, ours["score"])
            )
    variety = doc["metrics"].get("spatial_variety")
    if variety:
        where = f"beyond, training setup {variety['setup']}"
        for n, ours in variety["by_n"].items():
            food = f"{ours['collected']}/{ours['possible']}"
            rows.append(stat_row(f"{where}, n={n}: score ({food} food)", None, ours["score"]))
            paired = ours.get("paired")
            if paired:
                label = f"{where}, n={n}: score gain over n={paired['vs_n']}, same scenes"
                rows.append(stat_row(label, None, paired["score_gain"]))
    return rows


def _forage_verdict(doc: Doc) -> Verdict:
    by_n = doc["metrics"]["by_n"]
    paper = doc["paper_values"]
    ns = sorted(by_n, key=int)
    first, last = by_n[ns[0]]["score"]["mean"], by_n[ns[-1]]["score"]["mean"]
    gain = by_n[ns[-1]].get("paired", {}).get("score_gain")
    if gain:
        # Same scenes at every n: the rise is real only if its interval clears zero.
        rises = gain["ci_low"] > 0
        why = [
            f"score {'rises' if rises else 'does not rise'} with n ({first:.1f} → {last:.1f}; "
            f"gain in the same scenes {gain['mean']:+.1f}, 95 % CI "
            f"[{gain['ci_low']:+.1f}, {gain['ci_high']:+.1f}])"
        ]
    else:
        rises = len(ns) > 1 and last > first
        why = [f"score {'rises' if rises else 'does not rise'} with n ({first:.1f} → {last:.1f})"]
    variety = doc["metrics"].get("spatial_variety", {}).get("by_n", {})
    beside = variety.get(ns[-1], {}).get("paired", {}).get("score_gain")
    if beside:
        # Shown, not judged: the reproduction keeps GMMH's setups.
        why.append(
            f"trained at random places (beside) the gain is {beside['mean']:+.1f}, 95 % CI "
            f"[{beside['ci_low']:+.1f}, {beside['ci_high']:+.1f}]"
        )
    gaps = [abs(by_n[n]["score"]["mean"] - paper[n]["score"]) for n in paper if n in by_n]
    close = bool(gaps) and max(gaps) <= 10
    why.append(
        f"largest gap to the paper's scores {max(gaps):.1f} points "
        f"({'within' if close else 'beyond'} 10)"
        if gaps
        else "no n in common with the paper"
    )
    return Verdict(level_of([rises, close]), "; ".join(why))


def _register(name: str, config_type: type[SeriesConfig], what: str, figure: str) -> Experiment:
    return register(
        Experiment(
            compare=_forage_rows,
            judge=_forage_verdict,
            name=name,
            paper=f"GMMH §6 {figure}",
            summary=what,
            config_type=config_type,
            run=run,
            tasks=tasks,
            run_task=run_task,
            collect=collect,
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
