"""``vl-curves``: learning to move to green, unprimed and primed vicariously (CH Figure 3)."""

from __future__ import annotations

import dataclasses
from collections.abc import Callable
from dataclasses import dataclass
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
    judged_role,
    make_env,
    make_imitator,
    priming_role,
    q_at_signal,
)
from vicarious.fileio import atomic_path
from vicarious.runner.base import Experiment, ExperimentResult, TaskKey, register
from vicarious.runner.judging import Doc, Row, Verdict, level_of, stat_row
from vicarious.runner.stats import summarise
from vicarious.world import VL_LAYOUTS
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


@dataclass(frozen=True)
class VLCurvesConfig(GoToGreenConfig):
    """Settings of ``vl-curves``: the go-to-green task's (``execution.go_to_green``), with
    every curve also run in CH Figure 4's scene (spec §1 revised: Figure 3 runs in both
    scenes and reports both)."""

    scene_beside: str | None = "red-on-way"
    """Also run every curve in this layout (``world.VL_LAYOUTS``), reported under
    ``metrics["scene_beside"]``; None runs ``scene`` alone."""


#: The three curves of CH Figure 3: which vicarious signals prime the imitator.
CONDITIONS: dict[str, tuple[float, ...]] = {
    "baseline": (),
    "positive": (1.0,),
    "positive+negative": (1.0, -1.0),
}


def run_one(
    config: GoToGreenConfig, name: str, k: int, label: str | None = None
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


def run_condition(config: GoToGreenConfig, name: str) -> list[dict[str, Any]]:
    """Every run of one condition: one record per (run, episode)."""
    return [r for k in range(config.n_runs) for r in run_one(config, name, k)]


#: The conditions a priming changes (the baseline watches nothing).
PRIMED = ("positive", "positive+negative")


def _scene_beside(config: GoToGreenConfig) -> str | None:
    """The layout every curve is also run in, unless it is ``scene`` itself."""
    return None if config.scene_beside in (None, config.scene) else config.scene_beside


def tasks(config: GoToGreenConfig) -> list[TaskKey]:
    """One task per (condition, run); ``CONDITION/PRIMING`` for the primed ones beside,
    ``CONDITION@LAYOUT`` for every curve in the scene beside."""
    check_config(config)
    names = list(CONDITIONS)
    beside = beside_priming(config.priming, config.beside)
    if beside is not None:
        names += [f"{name}/{beside}" for name in PRIMED]
    layout = _scene_beside(config)
    if layout is not None:
        names += [f"{name}@{layout}" for name in CONDITIONS]
    return [TaskKey(name, k) for name in names for k in range(config.n_runs)]


def run_task(config: GoToGreenConfig, key: TaskKey) -> dict[str, Any]:
    """One run of one condition; its randomness comes from (seed, run) alone."""
    rest, _, layout = key.condition.partition("@")
    name, _, priming = rest.partition("/")
    if (
        name not in CONDITIONS
        or (
            priming
            and (name not in PRIMED or priming != beside_priming(config.priming, config.beside))
        )
        or (layout and (priming or layout != _scene_beside(config)))
    ):
        raise ConfigError(f"vl-curves: unknown condition {key.condition!r}")
    if priming:
        other = dataclasses.replace(config, priming=priming)
        return {"rows": run_one(other, name, key.seed, key.condition)}
    if layout:
        other = dataclasses.replace(config, scene=layout)
        return {"rows": run_one(other, name, key.seed, key.condition)}
    return {"rows": run_one(config, name, key.seed)}


def _figure(
    curves: dict[str, list[dict[str, float | int]]], greedy: dict[str, list[float]]
) -> Callable[[str], None]:
    """Learning curves (left) and, where recorded, the greedy episodes' times (right)."""

    def style(name: str) -> dict[str, Any]:
        # The other priming's curve of a condition: its colour, dashed; the other
        # scene's: dotted.
        base, _, beside = name.partition(" (")
        ls = ":" if beside.rstrip(")") in VL_LAYOUTS else "--" if beside else "-"
        return {"ls": ls, "color": f"C{list(CONDITIONS).index(base)}"}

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
    layout = _scene_beside(config)
    if layout is not None:
        there = {name: metrics.pop(f"{name}@{layout}") for name in CONDITIONS}
        there["goals"] = _goals(there)
        metrics["scene_beside"] = {"scene": layout, **there}
    metrics["scene"] = config.scene
    metrics["priming"] = config.priming

    def label(n: str) -> str:
        if "/" in n:
            return f"{n.split('/', maxsplit=1)[0]} ({beside})"
        return f"{n.split('@', maxsplit=1)[0]} ({layout})" if "@" in n else n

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
            f"{how}+1 primed: mean of episodes 2 on / final level (0.8-1.2)",
            "converged by episode 2",
            goals["positive_from_ep2_over_final"],
        ),
        Row(
            f"{how}baseline: last episode / first (< 0.5)",
            "learns purely through reinforcement",
            goals["baseline_last_over_first"],
        ),
    ]


def _claim(curves: Doc, baseline: Doc) -> str:
    """One imitator's answer to Figure 3: the +1-primed episodes 1 and 2, the baseline's
    first and last."""
    pos, base = curves["positive"]["seconds_mean"], baseline["seconds_mean"]
    second = f", {pos[1]:.0f} s" if len(pos) > 1 else ""
    return f"{pos[0]:.0f} s{second}; baseline {base[0]:.0f} → {base[-1]:.0f} s"


def _vl_rows(doc: Doc) -> list[Row]:
    m = doc["metrics"]
    paper = "excellent in episode 1, converged by episode 2; baseline learns"
    what = "+1 primed, episodes 1 and 2; baseline, first and last episode"
    judged = judged_role(doc)
    scene = m.get("scene", "random")
    rows: list[Row] = [
        Row(f"{judged}, {scene} scene: {what}", paper, _claim(m, m["baseline"]), headline=True)
    ]
    if m.get("scene_beside"):
        there = m["scene_beside"]
        rows.append(
            Row(
                f"{judged}, {there['scene']} scene: {what}",
                paper,
                _claim(there, there["baseline"]),
                headline=True,
            )
        )
    if m.get("beside"):
        rows.append(
            Row(
                f"{priming_role(m['beside']['priming'])}, {scene} scene: {what}",
                paper,
                _claim(m["beside"], m["baseline"]),
                headline=True,
            )
        )
    blocks = [(m.get("scene", "random"), m)]
    if m.get("scene_beside"):
        blocks.append((m["scene_beside"]["scene"], m["scene_beside"]))
    for scene, curves in blocks:
        how = f"{scene} scene: "
        rows += [
            stat_row(
                f"{how}baseline, episode 1: seconds to green",
                None,
                curves["baseline"]["steps"][0],
                0.1,
            ),
            stat_row(
                f"{how}+1 primed, episode 1: seconds",
                "excellent in episode 1",
                curves["positive"]["steps"][0],
                0.1,
            ),
            stat_row(
                f"{how}+1 and −1 primed, episode 1: seconds",
                "slower than +1, much faster than baseline",
                curves["positive+negative"]["steps"][0],
                0.1,
            ),
            *_vl_goal_rows(curves["goals"], how),
        ]
    beside = m.get("beside")
    if beside:
        how = f"{priming_role(beside['priming'])}: "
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


#: Figure 3's claims as bars (``_goals``): the +1-primed episode 1 at most this share of
#: the baseline's ("excellent … on the first episode"); from episode 2, green reached in
#: at least this share of episodes, and their mean within this share of the final level
#: ("converged by the second"); the baseline's last episode below this share of its first.
EXCELLENT, REACHED, CONVERGED, LEARNS = 1 / 3, 0.95, 0.2, 0.5


def _vl_checks(g: Doc, how: str = "") -> list[tuple[bool, str]]:
    """Figure 3's claims on one set of curves, each with what was measured."""
    return [
        (
            g["positive_ep1_over_baseline_ep1"] <= EXCELLENT,
            f"{how}+1 primed episode 1 takes {g['positive_ep1_over_baseline_ep1']:.2f} of the "
            f"baseline's (≤ {EXCELLENT:.2f})",
        ),
        (
            g["positive_reached_from_ep2"] >= REACHED,
            f"{how}reaches green in {100 * g['positive_reached_from_ep2']:.0f} % of episodes 2 "
            f"on (≥ {REACHED:.0%})",
        ),
        (
            abs(g["positive_from_ep2_over_final"] - 1.0) <= CONVERGED,
            f"{how}their mean is {g['positive_from_ep2_over_final']:.2f} of its final level "
            f"(within {CONVERGED:.0%})",
        ),
        (
            g["baseline_last_over_first"] < LEARNS,
            f"{how}the baseline's last episode takes {g['baseline_last_over_first']:.2f} of its "
            f"first (< {LEARNS})",
        ),
        (
            bool(g["positive+negative_ep1_between"]),
            f"{how}+1/−1 primed episode 1 lies between the two",
        ),
    ]


def _vl_verdict(doc: Doc) -> Verdict:
    """Figure 3's claims (``_vl_checks``) in the main scene and in the scene beside."""
    m = doc["metrics"]
    checks = _vl_checks(m["goals"], f"{m.get('scene', 'random')} scene: ")
    there = m.get("scene_beside")
    if there:
        checks += _vl_checks(there["goals"], f"{there['scene']} scene: ")
    reason = "; ".join(("meets: " if ok else "misses: ") + text for ok, text in checks)
    judged = judged_role(doc)
    beside = m.get("beside")
    also = ""
    if beside:
        other = _vl_checks(beside["goals"])
        also = (
            f" (beside it, {priming_role(beside['priming'])}, {m.get('scene', 'random')} "
            f"scene: {sum(ok for ok, _ in other)}/{len(other)} met)"
        )
    return Verdict(level_of([ok for ok, _ in checks]), f"judged: {judged}: {reason}{also}")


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
