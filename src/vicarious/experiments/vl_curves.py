"""``vl-curves``: learning to move to green, unprimed and primed vicariously (CH Figure 3)."""

from __future__ import annotations

import dataclasses
from collections.abc import Callable
from typing import Any

import numpy as np
from matplotlib.figure import Figure

from vicarious.errors import ConfigError
from vicarious.execution.go_to_green import (
    GoToGreenConfig,
    beside_priming,
    check_config,
    greedy_episode,
    imitator_episode,
    make_env,
    make_imitator,
    q_at_signal,
)
from vicarious.fileio import atomic_path
from vicarious.runner.base import Experiment, ExperimentResult, TaskKey, register
from vicarious.runner.judging import Doc, Row, Verdict, level_of, stat_row
from vicarious.runner.stats import summarise
from vicarious.world import constants as WC

__all__ = [
    "CONDITIONS",
    "VLCurvesConfig",
    "collect",
    "run",
    "run_one",
    "run_task",
    "tasks",
]

#: The experiment's settings: the go-to-green task's (``execution.go_to_green``).
VLCurvesConfig = GoToGreenConfig

#: The three curves of CH Figure 3: which vicarious signals prime the imitator.
CONDITIONS: dict[str, tuple[float, ...]] = {
    "baseline": (),
    "positive": (1.0,),
    "positive+negative": (1.0, -1.0),
}


def run_one(
    config: VLCurvesConfig, name: str, k: int, label: str | None = None
) -> list[dict[str, Any]]:
    """Run k of condition ``name``: one record per episode (its condition ``label``).

    Each record has the learning episode's figures, the Q-values at the demonstrator's
    +1 input before and after it, and, with ``greedy_evaluation``, a greedy episode's.
    """
    # The same stream per run in every condition: the scenes match across curves.
    rng = np.random.default_rng([config.seed, k])
    demo_rng = np.random.default_rng([config.seed, k, 1])
    agent_seed = int(rng.integers(2**63 - 1))
    agent = make_imitator(config, CONDITIONS[name], agent_seed, demo_rng)
    env = make_env(config)
    records = []
    for e in range(config.n_episodes):
        episode_seed = int(rng.integers(2**31 - 1))
        before = q_at_signal(agent)
        out = imitator_episode(agent, env, config, episode_seed)
        row = {"condition": label or name, "seed": k, "episode": e + 1, **out}
        row |= {"q_at_signal_before": before, "q_at_signal_after": q_at_signal(agent)}
        if config.greedy_evaluation:
            # A scene of its own (the episode's seed, shifted), drawn the same way.
            row |= greedy_episode(agent, env, config, episode_seed ^ 0x5EED)
        records.append(row)
    return records


def run_condition(config: VLCurvesConfig, name: str) -> list[dict[str, Any]]:
    """Every run of one condition: one record per (run, episode)."""
    return [r for k in range(config.n_runs) for r in run_one(config, name, k)]


#: The conditions a priming changes (the baseline watches nothing).
PRIMED = ("positive", "positive+negative")


def tasks(config: VLCurvesConfig) -> list[TaskKey]:
    """One task per (condition, run); ``CONDITION/PRIMING`` for the primed ones beside."""
    check_config(config)
    names = list(CONDITIONS)
    beside = beside_priming(config.priming, config.beside)
    if beside is not None:
        names += [f"{name}/{beside}" for name in PRIMED]
    return [TaskKey(name, k) for name in names for k in range(config.n_runs)]


def run_task(config: VLCurvesConfig, key: TaskKey) -> dict[str, Any]:
    """One run of one condition; its randomness comes from (seed, run) alone."""
    name, _, priming = key.condition.partition("/")
    if name not in CONDITIONS or (
        priming and (name not in PRIMED or priming != beside_priming(config.priming, config.beside))
    ):
        raise ConfigError(f"vl-curves: unknown condition {key.condition!r}")
    if priming:
        other = dataclasses.replace(config, priming=priming)
        return {"rows": run_one(other, name, key.seed, key.condition)}
    return {"rows": run_one(config, name, key.seed)}


def _figure(
    curves: dict[str, list[dict[str, float | int]]], greedy: dict[str, list[float]]
) -> Callable[[str], None]:
    """Learning curves (left) and, where recorded, the greedy episodes' times (right)."""

    def style(name: str) -> dict[str, Any]:
        # The other priming's curve of a condition: its colour, dashed.
        base, beside = name.split(" (", maxsplit=1)[0], " (" in name
        return {"ls": "--" if beside else "-", "color": f"C{list(CONDITIONS).index(base)}"}

    def write(path: str) -> None:
        # The object-oriented API draws on the Agg canvas without touching pyplot state.
        fig = Figure(figsize=(12.0 if greedy else 8.0, 4.0))
        axes = fig.subplots(1, 2 if greedy else 1, squeeze=False)[0]
        ax = axes[0]
        for name, rows in curves.items():
            x = np.arange(1, len(rows) + 1)
            mean = np.array([r["mean"] for r in rows]) * WC.DT
            low = np.array([r["ci_low"] for r in rows]) * WC.DT
            high = np.array([r["ci_high"] for r in rows]) * WC.DT
            ax.plot(x, mean, marker="o", label=name, **style(name))
            ax.fill_between(
                x, low, high, alpha=0.1 if " (" in name else 0.2, color=style(name)["color"]
            )
        ax.set_xlabel("episode")
        ax.set_ylabel("seconds to reach green (mean, 95 % CI)")
        ax.set_title("Vicarious learning (CH Fig. 3)")
        if greedy:
            right = axes[1]
            for name, means in greedy.items():
                right.plot(np.arange(1, len(means) + 1), means, marker="s", **style(name))
            right.set_xlabel("after learning episode")
            right.set_ylabel("greedy episode: seconds (mean)")
            right.set_title("What the module has learnt (ε = 0, no learning)")
            right.set_ylim(bottom=0.0)
        axes[-1].legend(
            [*ax.get_lines()],
            list(curves),
            fontsize="small",
            loc="upper left",
            bbox_to_anchor=(1.01, 1.0),
        )
        fig.tight_layout()
        with atomic_path(path) as tmp:
            fig.savefig(tmp, format="png", dpi=120)

    return write


#: Episodes at the end of a curve whose mean is its final level (``_goals``).
FINAL_EPISODES = 3


def _goals(metrics: dict[str, Any]) -> dict[str, Any]:
    """The Figure 3 goals on one set of curves (the baseline's and both primed ones).

    - ``positive_ep1_over_baseline_ep1``: "excellent at the task on the first episode";
    - ``positive_reached_from_ep2`` and ``positive_from_ep2_over_final`` (the mean time of
      episodes 2 on over the mean of the last ``FINAL_EPISODES``): "has converged by the
      second";
    - ``baseline_last_over_first``: the baseline "learns the task purely through
      reinforcement learning";
    - ``positive+negative_ep1_between``: "more slowly than one primed with just a
      positive signal, but still much faster than the baseline agent".
    """
    base = metrics["baseline"]["seconds_mean"]
    pos = metrics["positive"]["seconds_mean"]
    posneg1 = metrics["positive+negative"]["seconds_mean"][0]
    final = float(np.mean(pos[-FINAL_EPISODES:]))
    later = pos[1:] or pos
    reached = metrics["positive"]["reached_per_episode"]
    runs = metrics["positive"]["episodes"] / len(pos)
    return {
        "positive_ep1_over_baseline_ep1": pos[0] / base[0],
        "positive_reached_from_ep2": float(np.sum(reached[1:] or reached)) / (runs * len(later)),
        "positive_from_ep2_over_final": float(np.mean(later)) / final,
        "baseline_last_over_first": base[-1] / base[0],
        "positive+negative_ep1_between": bool(pos[0] <= posneg1 <= base[0]),
    }


def collect(config: VLCurvesConfig, task_records: list[dict[str, Any]]) -> ExperimentResult:
    """Per condition and episode the mean steps and seconds with 95 % intervals."""
    keys = tasks(config)
    if len(task_records) != len(keys):
        raise ConfigError(f"vl-curves: {len(task_records)} task records for {len(keys)} tasks")
    by_condition: dict[str, list[dict[str, Any]]] = {key.condition: [] for key in keys}
    for key, rec in zip(keys, task_records, strict=True):
        by_condition[key.condition].extend(rec["rows"])
    stats_rng = np.random.default_rng([config.seed, 2**20])
    records: list[dict[str, Any]] = []
    metrics: dict[str, Any] = {}
    curves: dict[str, list[dict[str, float | int]]] = {}
    for name, rows in by_condition.items():
        records.extend(rows)
        per_episode = [
            [float(r["steps"]) for r in rows if r["episode"] == e]
            for e in range(1, config.n_episodes + 1)
        ]
        curves[name] = [summarise(v, stats_rng) for v in per_episode]
        metrics[name] = {
            "steps": curves[name],
            "seconds_mean": [float(np.mean(v)) * WC.DT for v in per_episode],
            "reached": sum(bool(r["reached"]) for r in rows),
            "reached_per_episode": [
                sum(bool(r["reached"]) for r in rows if r["episode"] == e)
                for e in range(1, config.n_episodes + 1)
            ],
            "episodes": len(rows),
        }
        if config.greedy_evaluation:
            metrics[name]["greedy_seconds_mean"] = [
                float(np.mean([r["greedy_seconds"] for r in rows if r["episode"] == e]))
                for e in range(1, config.n_episodes + 1)
            ]
    metrics["goals"] = _goals(metrics)
    greedy = {
        name: metrics[name]["greedy_seconds_mean"]
        for name in by_condition
        if "greedy_seconds_mean" in metrics[name]
    }
    beside = beside_priming(config.priming, config.beside)
    if beside is not None:
        other = {name: metrics.pop(f"{name}/{beside}") for name in PRIMED}
        other["goals"] = _goals({"baseline": metrics["baseline"], **other})
        metrics["beside"] = {"priming": beside, **other}

        def label(n: str) -> str:
            return f"{n.split('/', maxsplit=1)[0]} ({beside})" if "/" in n else n

        curves = {label(n): c for n, c in curves.items()}
        greedy = {label(n): g for n, g in greedy.items()}
    paper = {
        "summary": "positive-primed: excellent in episode 1, converged by episode 2; "
        "positive+negative: slower, but much faster than the baseline (CH Fig. 3, 10 runs)"
    }
    return ExperimentResult(
        metrics=metrics,
        paper_values=paper,
        records=records,
        figures={"vl_curves.png": _figure(curves, greedy)},
    )


def run(config: VLCurvesConfig) -> ExperimentResult:
    """Every condition's runs; per episode the mean steps and seconds with 95 % intervals."""
    return collect(config, [run_task(config, key) for key in tasks(config)])


# -- the comparison with the paper (report) ----------------------------------------


def _vl_goal_rows(goals: Doc, how: str = "") -> list[Row]:
    """The Figure 3 goals (``vl_curves._goals``) as rows: the claim each reads, and its bar."""
    return [
        Row(
            f"{how}+1 primed ep. 1 / baseline ep. 1 (≤ 1/3)",
            "excellent in episode 1",
            goals["positive_ep1_over_baseline_ep1"],
        ),
        Row(
            f"{how}+1 primed: share of episodes 2 on that reach green (≥ 0.95)",
            "converged by episode 2",
            goals["positive_reached_from_ep2"],
        ),
        Row(
            f"{how}+1 primed: mean of episodes 2 on / final level (≤ 1.2)",
            "converged by episode 2",
            goals["positive_from_ep2_over_final"],
        ),
        Row(
            f"{how}baseline: last episode / first (< 0.5)",
            "learns purely through reinforcement",
            goals["baseline_last_over_first"],
        ),
    ]


def _vl_rows(doc: Doc) -> list[Row]:
    m = doc["metrics"]
    rows = [
        stat_row("baseline, episode 1: seconds to green", None, m["baseline"]["steps"][0], 0.1),
        stat_row(
            "+1 primed, episode 1: seconds",
            "excellent in episode 1",
            m["positive"]["steps"][0],
            0.1,
        ),
        stat_row(
            "+1 and −1 primed, episode 1: seconds",
            "slower than +1, much faster than baseline",
            m["positive+negative"]["steps"][0],
            0.1,
        ),
        *_vl_goal_rows(m["goals"]),
    ]
    beside = m.get("beside")
    if beside:
        how = f"beside, {beside['priming']} priming: "
        rows += [
            stat_row(
                f"{how}+1 primed, episode 1: seconds", None, beside["positive"]["steps"][0], 0.1
            ),
            stat_row(
                f"{how}+1 and −1 primed, episode 1: seconds",
                None,
                beside["positive+negative"]["steps"][0],
                0.1,
            ),
            *[Row(r.label, None, r.ours) for r in _vl_goal_rows(beside["goals"], how)],
        ]
    return rows


def _vl_verdict(doc: Doc) -> Verdict:
    g = doc["metrics"]["goals"]
    checks = [
        (
            g["positive_ep1_over_baseline_ep1"] <= 1 / 3,
            f"+1 primed episode 1 takes {g['positive_ep1_over_baseline_ep1']:.2f} of the baseline's"
            " (≤ 1/3)",
        ),
        (
            g["positive_reached_from_ep2"] >= 0.95,
            f"reaches green in {100 * g['positive_reached_from_ep2']:.0f} % of episodes 2 on"
            " (≥ 95 %)",
        ),
        (
            g["positive_from_ep2_over_final"] <= 1.2,
            f"their mean is {g['positive_from_ep2_over_final']:.2f} of its final level (≤ 1.2)",
        ),
        (
            g["baseline_last_over_first"] < 0.5,
            f"the baseline's last episode takes {g['baseline_last_over_first']:.2f} of its first"
            " (< 0.5)",
        ),
        (bool(g["positive+negative_ep1_between"]), "+1/−1 primed episode 1 lies between the two"),
    ]
    reason = "; ".join(("meets: " if ok else "misses: ") + text for ok, text in checks)
    return Verdict(level_of([ok for ok, _ in checks]), reason)


#: negative-signal's two measures, each reported without and with the −1 signal.


EXPERIMENT = register(
    Experiment(
        compare=_vl_rows,
        judge=_vl_verdict,
        name="vl-curves",
        paper="CH Figure 3: learning curves of vicarious learning (move to green)",
        summary="Q(λ) imitator, unprimed or primed with +1 (and −1): steps to green per episode",
        config_type=VLCurvesConfig,
        run=run,
        tasks=tasks,
        run_task=run_task,
        collect=collect,
    )
)
