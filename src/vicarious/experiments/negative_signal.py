"""``negative-signal``: does a demonstrator's −1 keep the imitator away from red? (CH Fig. 4)."""

from __future__ import annotations

import dataclasses
from collections.abc import Callable
from dataclasses import dataclass
from typing import Any, Self

import numpy as np
from matplotlib.figure import Figure

from vicarious.errors import ConfigError
from vicarious.execution.go_to_green import (
    VL_IMITATORS,
    GoToGreenConfig,
    beside_priming,
    check_config,
    imitator_episode,
    judged_role,
    make_env,
    make_imitator,
    priming_role,
)
from vicarious.fileio import atomic_path
from vicarious.runner.base import Experiment, ExperimentResult, TaskKey, register
from vicarious.runner.judging import Doc, Row, Verdict, level_of, stat_row
from vicarious.runner.stats import summarise

__all__ = [
    "CONDITIONS",
    "PAPER_VALUES",
    "NegativeSignalConfig",
    "collect",
    "run",
    "run_task",
    "tasks",
]

#: CH Figure 4's two kinds of imitator: primed with +1 only, or with +1 and −1.
CONDITIONS: dict[str, tuple[float, ...]] = {"without": (1.0,), "with": (1.0, -1.0)}
#: CH Figure 4 (spec §9): average distance from red (cm) and red touches over 7 episodes.
PAPER_VALUES = {
    "avg_distance_cm": {"without": 33.83, "with": 84.30},
    "touches": {"without": 3.2, "with": 1.6},
}


@dataclass(frozen=True)
class NegativeSignalConfig:
    """Settings of ``negative-signal`` (the imitator and demonstration as in ``vl-curves``)."""

    seed: int = 0
    """Root seed; run k draws the demonstration, the learner and the scenes from (seed, k)."""
    quick: bool = False
    """Shrink the experiment for tests: 2 runs of 2 episodes."""
    runs: int = 10
    """Runs per condition (CH: ten)."""
    episodes: int = 7
    """Episodes per run (CH Fig. 4: seven)."""
    max_steps: int = GoToGreenConfig.max_steps
    """Step cap of one episode (0.1 s steps), as ``vl-curves``."""
    decision_steps: int = GoToGreenConfig.decision_steps
    """World steps one chosen action is held for (as ``vl-curves``, our choice)."""
    demonstrations: int = 1
    """Demonstrations watched before the first episode (each bumps red, then reaches green)."""
    epsilon: float = 0.1
    """ε of the imitator's ε-greedy exploration (spec §6)."""
    sector_input: str = GoToGreenConfig.sector_input
    """The sector input, ``graded`` or ``binary`` (``go_to_green.SECTOR_INPUTS``)."""
    bias: bool = GoToGreenConfig.bias
    """Whether φ has the constant feature (as ``vl-curves``)."""
    priming: str = VL_IMITATORS["CH, completed"]
    """How a signal primes (``go_to_green.PRIMING``), the imitator judged
    (``VL_IMITATORS``: CH, completed): ``action`` (spec §6) moves the action the
    demonstrator was seen taking; ``point`` every action alike; the others go beyond."""
    beside: str | None = VL_IMITATORS["as written"]
    """Also run both imitators with this priming on the same runs and scenes, reported
    under ``metrics["beside"]`` (default: the imitator as written); None runs
    ``priming`` alone."""
    scene: str = "red-on-way"
    """The scenes' layout (``world.VL_LAYOUTS``): ``red-on-way``, CH Figure 4's (spec §1
    revised: red on the robot's way to green, so that without the −1 signal it is met);
    ``random``, every object at random, as ``vl-curves``' first scene."""

    def scaled(self) -> Self:
        """The config after the quick flag: the fields hold what the run used."""
        n_runs, n_episodes = _sizes(self)
        return dataclasses.replace(self, runs=n_runs, episodes=n_episodes)

    def as_vl(self, priming: str | None = None) -> GoToGreenConfig:
        """The same settings in ``vl-curves`` form (with ``priming`` instead, if given)."""
        return GoToGreenConfig(
            seed=self.seed,
            quick=self.quick,
            runs=self.runs,
            episodes=self.episodes,
            max_steps=self.max_steps,
            decision_steps=self.decision_steps,
            demonstrations=self.demonstrations,
            bump_red=True,
            epsilon=self.epsilon,
            sector_input=self.sector_input,
            bias=self.bias,
            priming=self.priming if priming is None else priming,
            beside=None,
            scene=self.scene,
            greedy_evaluation=False,
        )


def _sizes(config: NegativeSignalConfig) -> tuple[int, int]:
    """Runs per condition and episodes per run after the quick flag."""
    check_config(config.as_vl(), "negative-signal")
    if config.beside is not None:
        check_config(config.as_vl(config.beside), "negative-signal (beside)")
    n_runs = min(config.runs, 2) if config.quick else config.runs
    n_episodes = min(config.episodes, 2) if config.quick else config.episodes
    return n_runs, n_episodes


def tasks(config: NegativeSignalConfig) -> list[TaskKey]:
    """One task per (condition, run); ``CONDITION/PRIMING`` for the imitators beside."""
    n_runs, _ = _sizes(config)
    names = list(CONDITIONS)
    beside = beside_priming(config.priming, config.beside)
    if beside is not None:
        names += [f"{name}/{beside}" for name in CONDITIONS]
    return [TaskKey(name, k) for name in names for k in range(n_runs)]


def run_task(config: NegativeSignalConfig, key: TaskKey) -> dict[str, Any]:
    """Run ``key.seed`` of one condition: the step-weighted distance from red and touches.

    Both primings of a run watch the same demonstration and meet the same scenes.
    """
    condition, _, priming = key.condition.partition("/")
    if condition not in CONDITIONS or (
        priming and priming != beside_priming(config.priming, config.beside)
    ):
        raise ConfigError(f"negative-signal: unknown condition {key.condition!r}")
    vl = config.as_vl(priming or None)
    _, n_episodes = _sizes(config)
    k = key.seed
    rng = np.random.default_rng([config.seed, k])
    demo_rng = np.random.default_rng([config.seed, k, 1])
    agent = make_imitator(vl, CONDITIONS[condition], int(rng.integers(2**63 - 1)), demo_rng)
    env = make_env(vl)
    eps = [
        imitator_episode(agent, env, vl, int(rng.integers(2**31 - 1))) for _ in range(n_episodes)
    ]
    steps = sum(e["steps"] for e in eps)
    # Step-weighted: the average distance kept over all the time spent in the arena.
    d = sum(e["mean_distance_to_red_cm"] * e["steps"] for e in eps) / steps
    return {
        "condition": key.condition,
        "seed": k,
        "avg_distance_cm": d,
        "random_distance_cm": float(np.mean([e["random_distance_to_red_cm"] for e in eps])),
        "touches": sum(e["red_touches"] for e in eps),
        "steps": steps,
        "reached": sum(e["reached"] for e in eps),
    }


def _measured(
    records: list[dict[str, Any]], stats_rng: np.random.Generator, suffix: str = ""
) -> dict[str, Any]:
    """Distances, touches, their paired differences and the goals of ``CONDITION + suffix``.

    Run k of both conditions meets the same scenes, so the comparison is paired: per run,
    with − without (``pairs``). The imitator keeps farther from red when the distance's
    difference has its 95 % interval above 0, and touches red less when the touches'
    difference has its interval below 0.
    """

    def by_run(key: str, name: str) -> dict[int, float]:
        return {int(r["seed"]): float(r[key]) for r in records if r["condition"] == name + suffix}

    out: dict[str, Any] = {"pairs": {}}
    for key in ("avg_distance_cm", "touches"):
        values = {n: by_run(key, n) for n in CONDITIONS}
        out[key] = {n: summarise(list(v.values()), stats_rng) for n, v in values.items()}
        paired = sorted(set(values["with"]) & set(values["without"]))
        diff = [values["with"][k] - values["without"][k] for k in paired]
        out[f"{key}_difference"] = summarise(diff, stats_rng)
        out["pairs"][key] = diff
    out["goals"] = _goals(
        out["avg_distance_cm_difference"],
        out["touches_difference"],
        out["touches"]["without"]["mean"],
    )
    return out


#: Without the signal red must be touched at least this often in a run (half CH's 3.2),
#: or there is nothing for the signal to keep the imitator from.
SOMETHING_TO_AVOID = 1.6


def _goals(distance: dict[str, Any], touches: dict[str, Any], without: float) -> dict[str, bool]:
    """CH Figure 4's claims on paired differences (with − without): farther from red, fewer
    touches, and touches enough without the signal for that to mean anything."""
    return {
        "something_to_avoid": bool(without >= SOMETHING_TO_AVOID),
        "farther_with": bool(distance["ci_low"] > 0.0),
        "fewer_touches_with": bool(touches["ci_high"] < 0.0),
    }


def _figure(metrics: dict[str, Any]) -> Callable[[str], None]:
    """CH Figure 4 redrawn: distance from red and touches, without and with the −1 signal,
    ours (mean, 95 % interval) beside the paper's, on the same axes."""

    def write(path: str) -> None:
        fig = Figure(figsize=(8.0, 3.4))
        axes = fig.subplots(1, 2)
        for ax, (key, label) in zip(
            axes,
            (("avg_distance_cm", "distance from red, cm"), ("touches", "red touches")),
            strict=True,
        ):
            xs = np.arange(len(CONDITIONS))
            ours = [metrics[key][c] for c in CONDITIONS]
            means = [o["mean"] for o in ours]
            err = [
                [m - o["ci_low"] for m, o in zip(means, ours, strict=True)],
                [o["ci_high"] - m for m, o in zip(means, ours, strict=True)],
            ]
            ax.bar(
                xs - 0.18,
                means,
                0.36,
                yerr=err,
                capsize=4,
                label="ours (95 % CI)",
                color="tab:blue",
            )
            ax.bar(
                xs + 0.18,
                [PAPER_VALUES[key][c] for c in CONDITIONS],
                0.36,
                label="CH Figure 4",
                color="tab:red",
            )
            ax.set_xticks(xs, [f"{c} −1 signal" for c in CONDITIONS])
            ax.set_ylabel(label)
        axes[0].legend(fontsize="small", loc="upper left")
        fig.suptitle("The negative signal (CH Figure 4), over 7 episodes", fontsize=10)
        fig.tight_layout()
        with atomic_path(path) as tmp:
            fig.savefig(tmp, format="png", dpi=110)

    return write


def collect(config: NegativeSignalConfig, records: list[dict[str, Any]]) -> ExperimentResult:
    """Both conditions' distances and touches with 95 % intervals, from every run's record."""
    keys = tasks(config)
    if len(records) != len(keys):
        raise ConfigError(f"negative-signal: {len(records)} task records for {len(keys)} tasks")
    stats_rng = np.random.default_rng([config.seed, 2**20])
    main = _measured(records, stats_rng)
    # The scenes are the same in both conditions (run k's episodes draw the same seeds),
    # so one reference serves both: where a robot that ignored red would keep from it.
    reference = [float(r["random_distance_cm"]) for r in records if r["condition"] == "without"]
    metrics: dict[str, Any] = {
        **{k: v for k, v in main.items() if k != "goals"},
        "random_point_distance_cm": summarise(reference, stats_rng),
        "goals": main["goals"],
        "scene": config.scene,
        "priming": config.priming,
    }
    beside = beside_priming(config.priming, config.beside)
    if beside is not None:
        metrics["beside"] = {"priming": beside, **_measured(records, stats_rng, f"/{beside}")}
    return ExperimentResult(
        metrics=metrics,
        paper_values=PAPER_VALUES,
        records=list(records),
        figures={"negative_signal.png": _figure(metrics)},
    )


def run(config: NegativeSignalConfig) -> ExperimentResult:
    """Per run: the mean distance from red over every step of 7 episodes, and red touches."""
    return collect(config, [run_task(config, key) for key in tasks(config)])


# -- the comparison with the paper (report) ----------------------------------------


_NEG_MEASURES = (("avg_distance_cm", "average distance from red, cm"), ("touches", "red touches"))


def _claim(m: Doc) -> str:
    """One imitator's answer to Figure 4: distance and touches, without → with the signal."""
    d, t = m["avg_distance_cm"], m["touches"]
    return (
        f"{d['without']['mean']:.1f} → {d['with']['mean']:.1f} cm; "
        f"{t['without']['mean']:.1f} → {t['with']['mean']:.1f}"
    )


def _neg_rows(doc: Doc) -> list[Row]:
    m, p = doc["metrics"], doc["paper_values"]
    d, t = p["avg_distance_cm"], p["touches"]
    paper = f"{d['without']} → {d['with']} cm; {t['without']} → {t['with']}"
    what = "distance from red; red touches, without → with the −1 signal"
    judged = judged_role(doc)
    rows = [Row(f"{judged}: {what}", paper, _claim(m), headline=True)]
    if m.get("beside"):
        rows.append(
            Row(
                f"{priming_role(m['beside']['priming'])}: {what}",
                paper,
                _claim(m["beside"]),
                headline=True,
            )
        )
    rows += [
        stat_row(f"{what} ({c} −1 signal)", p[key][c], m[key][c])
        for key, what in _NEG_MEASURES
        for c in ("without", "with")
    ]
    rows += [
        stat_row(
            f"{what}: paired difference, with − without",
            round(p[key]["with"] - p[key]["without"], 2),
            m[f"{key}_difference"],
        )
        for key, what in _NEG_MEASURES
        if f"{key}_difference" in m
    ]
    if "random_point_distance_cm" in m:
        rows.append(
            stat_row(
                "reference: random points of the same scenes, distance from red, cm",
                None,
                m["random_point_distance_cm"],
            )
        )
    beside = m.get("beside")
    if beside:
        rows += [
            stat_row(
                f"{priming_role(beside['priming'])}: {what} ({c} −1 signal)", None, beside[key][c]
            )
            for key, what in _NEG_MEASURES
            for c in ("without", "with")
        ]
    return rows


def _neg_checks(
    goals: dict[str, bool],
    distance: dict[str, Any],
    touches: dict[str, Any],
    without: float,
    ref: float | None,
) -> list[tuple[bool, str]]:
    """CH Figure 4's claims (``_goals``), each with what was measured."""
    where = f"; a random point of the same scenes: {ref:.1f} cm" if ref is not None else ""
    return [
        (
            goals["something_to_avoid"],
            f"without the signal red is touched {without:.1f} times a run "
            f"(≥ {SOMETHING_TO_AVOID}, CH 3.2)",
        ),
        (
            goals["farther_with"],
            f"with it the imitator keeps {distance['mean']:+.1f} cm farther from red, paired 95 % "
            f"interval [{distance['ci_low']:+.1f}, {distance['ci_high']:+.1f}] (above 0; CH "
            f"+50.5{where})",
        ),
        (
            goals["fewer_touches_with"],
            f"and touches it {touches['mean']:+.1f} times as often, paired 95 % interval "
            f"[{touches['ci_low']:+.1f}, {touches['ci_high']:+.1f}] (below 0; CH −1.6)",
        ),
    ]


def _block_checks(block: Doc, ref: float | None) -> list[tuple[bool, str]]:
    """``_neg_checks`` on one priming's metrics (the judged one's or ``beside``'s)."""
    return _neg_checks(
        block["goals"],
        block["avg_distance_cm_difference"],
        block["touches_difference"],
        block["touches"]["without"]["mean"],
        ref,
    )


def _neg_verdict(doc: Doc) -> Verdict:
    """Figure 4's claims (``_neg_checks``) on CH's priming, judged by paired intervals."""
    m = doc["metrics"]
    ref = m.get("random_point_distance_cm", {}).get("mean")
    checks = _block_checks(m, ref)
    said = "; ".join(("meets: " if ok else "misses: ") + text for ok, text in checks)
    judged = judged_role(doc)
    beside = m.get("beside")
    also = ""
    if beside:
        other = _block_checks(beside, None)
        met = sum(ok for ok, _ in other)
        also = f" (beside it, {priming_role(beside['priming'])}: {met}/{len(other)} met)"
    return Verdict(
        level_of([ok for ok, _ in checks]),
        f"judged: {judged}, {m.get('scene', 'random')} scene: {said}{also}",
    )


#: Seeds on which the touches must be fewer with the signal, as a share (4 of 5).
FEWER_ON_SEEDS = 0.8


def _pooled_verdict(docs: list[Doc]) -> Verdict:
    """Figure 4's claims over several root seeds, on every pair of runs pooled, and the
    touches fewer on ≥ ``FEWER_ON_SEEDS`` of the seeds."""
    rng = np.random.default_rng([len(docs), 2**22])
    ms = [d["metrics"] for d in docs]
    distance = summarise([v for m in ms for v in m["pairs"]["avg_distance_cm"]], rng)
    touches = summarise([v for m in ms for v in m["pairs"]["touches"]], rng)
    without = float(np.mean([v for m in ms for v in [m["touches"]["without"]["mean"]]]))
    refs = [m["random_point_distance_cm"]["mean"] for m in ms if "random_point_distance_cm" in m]
    checks = _neg_checks(
        _goals(distance, touches, without),
        distance,
        touches,
        without,
        float(np.mean(refs)) if refs else None,
    )
    fewer = sum(m["touches_difference"]["mean"] < 0.0 for m in ms)
    checks.append(
        (
            fewer >= FEWER_ON_SEEDS * len(ms),
            f"touches fewer with the signal on {fewer} of {len(ms)} seeds (≥ {FEWER_ON_SEEDS:.0%})",
        )
    )
    said = "; ".join(("meets: " if ok else "misses: ") + text for ok, text in checks)
    judged = judged_role(docs[0])
    return Verdict(
        level_of([ok for ok, _ in checks]),
        f"judged: {judged}, {ms[0].get('scene', 'random')} scene, {len(docs)} root seeds "
        f"pooled: {said}",
    )


EXPERIMENT = register(
    Experiment(
        compare=_neg_rows,
        judge=_neg_verdict,
        judge_seeds=_pooled_verdict,
        name="negative-signal",
        paper="CH Figure 4: distance from red and red touches, with and without the −1 signal",
        summary="Primed imitators over 7 episodes: average distance from red (cm) and touches",
        config_type=NegativeSignalConfig,
        run=run,
        tasks=tasks,
        run_task=run_task,
        collect=collect,
    )
)
