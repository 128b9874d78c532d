"""The GMMH series runner: paired scenes across n and the gains measured in them."""

from __future__ import annotations

import dataclasses
from collections.abc import Callable
from typing import Any

import numpy as np
import pytest

from vicarious.errors import ConfigError
from vicarious.experiments import EXPERIMENTS, make_config
from vicarious.experiments.foraging_series import (
    PAPER_VALUES,
    Series3Config,
    collect,
    paired_gains,
    run,
    run_task,
    tasks,
)
from vicarious.report import verdict
from vicarious.runner.results import to_json


def _row(seed: int, score: float, steps: int = 100, correct: int = 80) -> dict[str, Any]:
    return {"seed": seed, "score": score, "steps": steps, "correct": correct}


def test_paired_gains_subtract_scene_by_scene_and_count_identical_episodes() -> None:
    rows = {
        1: [_row(0, 80.0), _row(1, 70.0), _row(2, 90.0)],
        # listed in another order: pairing goes by scene, not by position
        3: [_row(2, 90.0), _row(0, 84.0, correct=84), _row(1, 72.0, correct=72)],
    }
    gains = paired_gains(rows, np.random.default_rng(0))
    assert set(gains) == {"3"}
    assert gains["3"]["vs_n"] == 1
    assert gains["3"]["score_gain"]["mean"] == pytest.approx(2.0)
    assert gains["3"]["score_gain"]["n"] == 3
    assert gains["3"]["identical_share"] == pytest.approx(1 / 3)


def test_paired_gains_refuse_episodes_from_other_scenes() -> None:
    rows = {1: [_row(0, 80.0), _row(1, 70.0)], 5: [_row(0, 80.0), _row(7, 70.0)]}
    with pytest.raises(ConfigError, match="n=5 and n=1"):
        paired_gains(rows, np.random.default_rng(0))


def _teacher_steps(config: Series3Config) -> dict[str, list[float]]:
    """Per n, the teacher's steps in each recall scene (the teacher is deterministic)."""
    out: dict[str, list[float]] = {}
    for key in tasks(config):
        if key.condition.startswith("nearest/"):
            steps = run_task(config, key)["teacher_steps"]
            out.setdefault(key.condition, []).extend(steps)
    return out


def test_paired_scenes_are_the_same_at_every_n_and_fresh_without_pairing() -> None:
    base = Series3Config(quick=True, compare_vote=None)
    paired = _teacher_steps(base)
    assert len(paired) == 2
    first, second = paired.values()
    assert first == second
    fresh = _teacher_steps(Series3Config(quick=True, compare_vote=None, paired=False))
    first, second = fresh.values()
    assert first != second


def test_a_paired_run_reports_each_later_n_against_the_first() -> None:
    by_n = run(Series3Config(quick=True, compare_vote=None)).metrics["by_n"]
    first, second = sorted(by_n, key=int)
    assert "paired" not in by_n[first]
    gain = by_n[second]["paired"]
    assert gain["vs_n"] == int(first)
    diff = by_n[second]["score"]["mean"] - by_n[first]["score"]["mean"]
    assert gain["score_gain"]["mean"] == pytest.approx(diff)
    assert 0.0 <= gain["identical_share"] <= 1.0


def test_series3_compares_the_learners_steps_with_the_teachers_scene_by_scene() -> None:
    by_n = run(Series3Config(quick=True, compare_vote=None)).metrics["by_n"]
    for entry in by_n.values():
        gap = entry["steps_minus_teacher"]
        assert gap["n"] == 4  # 2 sets x 2 runs, one teacher run per scene
        assert gap["mean"] == pytest.approx(entry["steps_mean"] - entry["teacher_steps_mean"])


def test_the_spatial_variety_pool_is_recalled_beside_in_the_same_scenes() -> None:
    config = Series3Config(quick=True, compare_vote=None)
    names = {key.condition for key in tasks(config)}
    assert {"setup=R/nearest/n=1", "nearest/n=1"} <= names
    metrics = run(config).metrics
    variety = metrics["spatial_variety"]
    assert variety["setup"] == "R" and variety["vote"] == "nearest"
    assert variety["pool"]["setup"] == "R" and metrics["pool"]["setup"] == "A"
    assert set(variety["by_n"]) == set(metrics["by_n"])
    for n, entry in variety["by_n"].items():
        assert entry["score"]["n"] == metrics["by_n"][n]["score"]["n"]
        # Same scenes, so the same teacher runs: its steps are the primary pool's.
        assert entry["teacher_steps_mean"] == metrics["by_n"][n]["teacher_steps_mean"]
    assert (
        "spatial_variety"
        not in run(Series3Config(quick=True, compare_vote=None, beside_setup=None)).metrics
    )


def test_a_spatial_variety_pool_learns_from_other_files() -> None:
    config = Series3Config(quick=True, compare_vote=None, teacher_steps=False)
    a = run_task(config, tasks(config)[0])
    r = run_task(config, next(k for k in tasks(config) if k.condition.startswith("setup=R/")))
    assert a["pool"]["setup"] == "A" and r["pool"]["setup"] == "R"
    assert a["pool"]["training_steps_mean"] != r["pool"]["training_steps_mean"]


def test_unknown_training_setups_are_config_errors() -> None:
    with pytest.raises(ConfigError, match="training_setup"):
        tasks(Series3Config(quick=True, training_setup="B"))
    with pytest.raises(ConfigError, match="beside_setup"):
        tasks(Series3Config(quick=True, beside_setup="B"))
    key = tasks(Series3Config(quick=True))[0]
    bad = type(key)("setup=Q/nearest/n=1", 0)
    with pytest.raises(ConfigError, match="unknown condition"):
        run_task(Series3Config(quick=True), bad)


def _doc(name: str, score: Callable[[str, int, int], float], **overrides: Any) -> Any:
    """The results document ``collect`` makes of made-up task records for series ``name``
    (its registered config with ``overrides``): episode r of set s at n scores
    ``score(condition, n, s * runs + r)``; everything else is held constant."""
    exp = EXPERIMENTS[name]
    config = make_config(exp, **overrides)
    cfg = config.scaled()
    pool = {
        "setup": "A",
        "complete": cfg.complete_pool,
        "incomplete": cfg.incomplete_pool,
        "vectors_per_file_mean": 300.0,
        "training_steps_mean": 300.0,
        "orient_share": {"heard": 0.0, "true": 0.0},
    }
    noise = {"unfiltered": 0.05, "filtered": 0.02, "pairs_unfiltered": {"approach/orient": 0.0}}
    records = []
    for key in tasks(config):
        condition, _, n_text = key.condition.rpartition("/n=")
        n, s = int(n_text), key.seed
        teacher = cfg.teacher_steps and condition == cfg.vote
        rows = [
            {
                "condition": key.condition,
                "seed": s * cfg.runs + r,
                "set": s,
                "score": score(condition, n, s * cfg.runs + r),
                "collected": cfg.n_food,
                "possible": cfg.n_food,
                "steps": 400,
                "correct": 300,
                "orienting_failures": 0,
            }
            for r in range(cfg.runs)
        ]
        records.append(
            {
                "rows": rows,
                "teacher_steps": [540.0] * cfg.runs if teacher else [],
                "pool": pool,
                "noise": noise,
            }
        )
    result = collect(config, records)
    return to_json(
        {
            "experiment": name,
            "paper": exp.paper,
            "config": dataclasses.asdict(cfg),
            "metrics": result.metrics,
            "paper_values": result.paper_values,
            "runtime_s": 0.0,
        }
    )


_SERIES = [f"forage-series{k}" for k in range(1, 5)]


@pytest.mark.parametrize("paired", [True, False])
@pytest.mark.parametrize("name", _SERIES)
def test_a_flat_series_far_from_the_papers_scores_is_not_reproduced(
    name: str, paired: bool
) -> None:
    # The same score at every n (20-28, scene by scene), more than 10 points below each
    # of the paper's scores.
    doc = _doc(name, lambda _c, _n, scene: 20.0 + 2 * (scene % 5), paired=paired)
    assert ("paired" in doc["metrics"]["by_n"][str(max(doc["config"]["ns"]))]) is paired
    judged = verdict(doc)
    assert judged.level == "not"
    assert "does not rise" in judged.reason and "(beyond 10)" in judged.reason


@pytest.mark.parametrize("name", _SERIES)
def test_a_series_on_the_papers_curve_is_reproduced(name: str) -> None:
    paper = PAPER_VALUES[int(name[-1])]
    ns = sorted(int(n) for n in paper)

    def on_curve(_c: str, n: int, scene: int) -> float:
        # The paper's score at n (interpolated between its n), ±3 from scene to scene.
        return float(np.interp(n, ns, [paper[str(k)]["score"] for k in ns])) + (
            3.0 if scene % 2 else -3.0
        )

    judged = verdict(_doc(name, on_curve))
    assert judged.level == "reproduced", judged.reason
