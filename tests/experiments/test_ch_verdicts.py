"""CH's four results judged: each verdict names what it judges, and a failing result is "not".

Made-up results documents, shaped as each experiment writes them, go through the
report's ``verdict`` (the experiment's own ``judge``) and, over several root seeds,
``verdict_over_seeds`` (its ``judge_seeds``).
"""

from __future__ import annotations

from typing import Any

from vicarious.report import compare, verdict
from vicarious.report.criteria import verdict_over_seeds


def _stat(mean: float, low: float | None = None, high: float | None = None, n: int = 10) -> Any:
    return {
        "n": n,
        "mean": mean,
        "std": 1.0,
        "ci_low": mean if low is None else low,
        "ci_high": mean if high is None else high,
    }


# -- vl-curves (CH Figure 3) ----------------------------------------------------------


def _vl(goals: dict[str, Any], there: dict[str, Any] | None = None) -> dict[str, Any]:
    curve = {"steps": [_stat(300.0, 290.0, 310.0)], "seconds_mean": [30.0, 25.0]}
    curves = {"baseline": curve, "positive": curve, "positive+negative": curve}
    metrics: dict[str, Any] = {**curves, "goals": goals, "scene": "random"}
    if there is not None:
        metrics["scene_beside"] = {"scene": "red-on-way", **curves, "goals": there}
    return {"experiment": "vl-curves", "paper_values": {}, "metrics": metrics}


GOOD_VL = {
    "positive_ep1_over_baseline_ep1": 0.1,
    "positive_reached_from_ep2": 1.0,
    "positive_from_ep2_over_final": 1.05,
    "baseline_last_over_first": 0.3,
    "positive+negative_ep1_between": True,
}
BAD_VL = dict.fromkeys(GOOD_VL, 10.0) | {
    "positive_reached_from_ep2": 0.1,
    "positive+negative_ep1_between": False,
}


def test_vl_curves_is_judged_in_both_scenes() -> None:
    assert verdict(_vl(GOOD_VL, GOOD_VL)).level == "reproduced"
    worse_after = verdict(_vl(GOOD_VL | {"positive_from_ep2_over_final": 1.65}, GOOD_VL))
    assert worse_after.level == "partly" and "misses: random scene: their mean is 1.65" in (
        worse_after.reason
    )
    # "Within 20 %" holds both ways: a curve whose later episodes are much faster than
    # its last ones has not converged either.
    assert verdict(_vl(GOOD_VL | {"positive_from_ep2_over_final": 0.7}, GOOD_VL)).level == (
        "partly"
    )
    other_scene = verdict(_vl(GOOD_VL, GOOD_VL | {"baseline_last_over_first": 0.62}))
    assert other_scene.level == "partly" and "misses: red-on-way scene" in other_scene.reason
    assert verdict(_vl(BAD_VL, BAD_VL)).level == "not"
    labels = [r.label for r in compare(_vl(GOOD_VL, GOOD_VL))]
    assert any(label.startswith("red-on-way scene: ") for label in labels)


# -- negative-signal (CH Figure 4) ----------------------------------------------------


def _negative(
    distance: tuple[float, float, float],
    touches: tuple[float, float, float],
    without: float = 3.0,
    pairs: tuple[list[float], list[float]] = ([5.0], [-1.0]),
) -> dict[str, Any]:
    goals = {
        "something_to_avoid": without >= 1.6,
        "farther_with": distance[1] > 0.0,
        "fewer_touches_with": touches[2] < 0.0,
    }
    return {
        "experiment": "negative-signal",
        "paper_values": {
            "avg_distance_cm": {"without": 33.83, "with": 84.3},
            "touches": {"without": 3.2, "with": 1.6},
        },
        "metrics": {
            "avg_distance_cm": {"without": _stat(60.0), "with": _stat(65.0)},
            "avg_distance_cm_difference": _stat(*distance),
            "touches": {"without": _stat(without), "with": _stat(without + touches[0])},
            "touches_difference": _stat(*touches),
            "pairs": {"avg_distance_cm": pairs[0], "touches": pairs[1]},
            "goals": goals,
            "scene": "red-on-way",
        },
    }


def test_negative_signal_is_judged_on_both_paired_intervals() -> None:
    assert verdict(_negative((5.0, 1.0, 9.0), (-1.0, -1.8, -0.2))).level == "reproduced"
    farther_by_chance = verdict(_negative((5.0, -0.8, 10.9), (-1.0, -1.8, -0.2)))
    assert farther_by_chance.level == "partly"
    assert "[-0.8, +10.9] (above 0" in farther_by_chance.reason
    # Fewer touches on average is not enough: the paired interval must lie below 0.
    fewer_by_chance = verdict(_negative((5.0, 1.0, 9.0), (-0.4, -1.2, 0.3)))
    assert fewer_by_chance.level == "partly" and "misses: and touches it" in fewer_by_chance.reason
    nothing_to_avoid = verdict(_negative((5.0, 1.0, 9.0), (-0.4, -0.6, -0.2), without=0.4))
    assert "misses: without the signal red is touched 0.4 times" in nothing_to_avoid.reason
    failed = verdict(_negative((-7.0, -20.0, 6.0), (0.5, -0.1, 1.2), without=0.5))
    assert failed.level == "not"
    labels = [r.label for r in compare(_negative((5.0, 1.0, 9.0), (-1.0, -1.8, -0.2)))]
    assert "red touches: paired difference, with − without" in labels


def test_negative_signal_pools_the_pairs_of_every_seed() -> None:
    # Each seed's interval straddles 0; their pairs pooled do not, and every seed has
    # fewer touches with the signal.
    docs = [
        _negative((3.0, -1.0, 8.0), (-1.0, -2.0, 0.1), pairs=([2.0, 3.0, 4.0], [-1.0, -2.0, 0.0]))
        for _ in range(5)
    ]
    pooled = verdict_over_seeds(docs)
    assert pooled is not None and pooled.level == "reproduced", pooled
    assert "5 root seeds pooled" in pooled.reason and "on 5 of 5 seeds" in pooled.reason
    worse = [*docs[:3], *(_negative((3.0, -1.0, 8.0), (0.5, -1.0, 2.0)) for _ in range(2))]
    pooled = verdict_over_seeds(worse)
    assert pooled is not None and "misses: touches fewer with the signal on 3 of 5" in (
        pooled.reason
    )


# -- wall-building (CH §4.3) -------------------------------------------------------------


def _wall(walls: dict[str, tuple[int, float | None]], demo_s: float = 200.0) -> dict[str, Any]:
    roles = {
        "ch-completed-wall": "CH, completed",
        "faithful-wall": "as written",
        "improved-wall": "ours",
    }
    metrics: dict[str, Any] = {
        "demonstrator": {"succeeded": 10, "runs": 10, "time_s": _stat(demo_s), "kind": "main"},
        "judged": "ch-completed-wall",
        "max_time_s": 28800.0,
        "changes": [],
    }
    for name, (done, ratio) in walls.items():
        metrics[name] = {
            "succeeded": done,
            "runs": 10,
            "time_s": _stat(demo_s * ratio, n=done) if ratio is not None else _stat(float("nan")),
            "ratio_to_demonstrator": ratio,
            "cycles_mean": 5.0 if done else 0.4,
            "kind": "main",
            "role": roles[name],
            "median_s_failures_at_cap": 300.0,
        }
    return {
        "experiment": "wall-building",
        "paper_values": {
            "demonstrator": {"time_s_mean": 1015.2},
            "imitator": {"time_s_mean": 1596.9},
            "ratio": 1596.9 / 1015.2,
            "runs": 10,
        },
        "metrics": metrics,
    }


def test_wall_building_judges_ch_completed_and_no_wall_is_not() -> None:
    good = _wall(
        {"ch-completed-wall": (10, 1.6), "faithful-wall": (0, None), "improved-wall": (10, 1.1)}
    )
    judged = verdict(good)
    assert judged.level == "reproduced"
    assert judged.reason.startswith("judged: CH, completed (ch-completed-wall)")
    assert "as written (faithful-wall): 0/10; —" in judged.reason
    # 0 walls of 10 is "not", whatever the demonstrator and the others did.
    none = verdict(
        _wall(
            {"ch-completed-wall": (0, None), "faithful-wall": (0, None), "improved-wall": (10, 1.1)}
        )
    )
    assert none.level == "not"
    too_slow = verdict(
        _wall(
            {"ch-completed-wall": (10, 3.0), "faithful-wall": (0, None), "improved-wall": (10, 1.1)}
        )
    )
    assert too_slow.level == "partly" and "misses: at 3.00×" in too_slow.reason
    heads = [r for r in compare(good) if r.headline]
    assert [r.label.split(" (")[0] for r in heads] == ["CH, completed", "as written", "ours"]
    assert heads[0].ours == "10/10; 1.60×" and heads[1].ours == "0/10; —"


def test_wall_building_pools_the_time_ratio_over_seeds() -> None:
    # 1.2× and 2.0× on alternate seeds: each within the band or not, pooled 1.6×.
    docs = [
        _wall(
            {"ch-completed-wall": (10, r), "faithful-wall": (0, None), "improved-wall": (10, 1.0)}
        )
        for r in (1.2, 2.0, 1.2, 2.0)
    ]
    pooled = verdict_over_seeds(docs)
    assert pooled is not None and pooled.level == "reproduced", pooled
    assert "at 1.60×" in pooled.reason
    docs.append(
        _wall(
            {"ch-completed-wall": (8, 1.5), "faithful-wall": (0, None), "improved-wall": (10, 1.0)}
        )
    )
    pooled = verdict_over_seeds(docs)
    assert pooled is not None and pooled.level == "partly" and "every seed" in pooled.reason


# -- full-planning (CH §4.4) -----------------------------------------------------------


TARGETS = (
    "plan1_is_op0_op1_op2_op3",
    "first_repair_deletes_clear_green_from_op0",
    "plan2_begins_op4_uses_op8",
    "plan3_has_op5_op7_before_op8",
    "final_has_op5_op7_before_op8",
)


def _outcome(role: str, done: int, mean: float | None, met: int) -> dict[str, Any]:
    return {
        "role": role,
        "succeeded": done,
        "runs": 10,
        "time_s": _stat(mean, n=done) if mean is not None else _stat(float("nan"), n=0),
        "plan_targets_met": dict.fromkeys(TARGETS, met),
        "routes": {"green carried": done, "blue brought to green": 0, "not reached": 10 - done},
        "first_run_plans": [],
    }


def _planning(judged: tuple[int, float | None, int]) -> dict[str, Any]:
    return {
        "experiment": "full-planning",
        "paper_values": {"succeeded": "10/10", "time_s_mean": 3496.3},
        "metrics": {
            "figure7_rows_matching": 6,
            "judged": "ch-completed",
            "changes": [],
            "imitators": {
                "faithful": _outcome("as written", 10, 8000.0, 2),
                "ch-completed": _outcome("CH, completed", *judged),
                "ch-plans": _outcome("ours", 10, 5000.0, 10),
                "improved": _outcome("beside", 10, 4000.0, 0),
            },
        },
    }


def test_full_planning_judges_ch_completed_alone() -> None:
    good = verdict(_planning((10, 4000.0, 9)))
    assert good.level == "reproduced"
    assert good.reason.startswith("judged: CH, completed (ch-completed)")
    assert "ours (ch-plans): 10/10; 5,000 s; 5/5 targets" in good.reason
    assert "improved" not in good.reason  # beside: shown in the rows, not in the verdict
    slow = verdict(_planning((10, 4500.0, 9)))
    assert slow.level == "partly" and "misses: in 4,500 s on average (≤ 4,370 s)" in slow.reason
    # Nothing reached: "not", though the imitators beside it did well.
    assert verdict(_planning((0, None, 0))).level == "not"
    rows = compare(_planning((10, 4000.0, 9)))
    heads = [r for r in rows if r.headline]
    assert [r.label.split(" (")[0] for r in heads] == ["CH, completed", "as written", "ours"]
    assert heads[0].ours == "10/10; 4,000 s; 5/5 targets"
    labels = [r.label for r in rows]
    assert "beside (improved): runs that reached the goal" in labels


def test_full_planning_pools_the_time_and_holds_targets_on_every_seed() -> None:
    docs = [_planning((10, t, 9)) for t in (3000.0, 5000.0, 4000.0)]
    pooled = verdict_over_seeds(docs)
    assert pooled is not None and pooled.level == "reproduced", pooled
    assert "pooled mean 4,000 s" in pooled.reason
    docs.append(_planning((10, 4000.0, 7)))
    pooled = verdict_over_seeds(docs)
    assert pooled is not None and pooled.level == "partly"
