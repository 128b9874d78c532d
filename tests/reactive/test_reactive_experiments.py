"""The ``vl-curves`` and ``negative-signal`` experiments in quick mode, and the demonstration."""

from __future__ import annotations

import math
from pathlib import Path

import numpy as np
import pytest

from vicarious.envs import GO_TO_GREEN_ACTIONS
from vicarious.errors import ConfigError
from vicarious.execution.go_to_green import (
    demonstrate,
    judged_role,
    random_point_distance_cm,
    seen_action,
)
from vicarious.experiments import EXPERIMENTS, make_config
from vicarious.runner.base import TaskKey
from vicarious.world import Colour, World, ch_vl_scene
from vicarious.world import constants as WC


def test_demonstration_signals_red_then_green() -> None:
    events = demonstrate(np.random.default_rng(3))
    assert [e.sigma for e in events][-1] == 1.0 and -1.0 in [e.sigma for e in events]
    assert all(e.path and all(x.shape == (6,) for x in e.path) for e in events)
    x_green = events[-1].x
    assert x_green.shape == (6,) and x_green[:3].any()  # green seen when touching it
    # The demonstrator creeps into red and into green: both are seen as forward.
    assert {e.action for e in events} == {GO_TO_GREEN_ACTIONS.index("forward")}


@pytest.mark.parametrize(
    ("turned_deg", "expected"),
    [
        (0.0, "forward"),
        (25.0, "forward"),
        (35.0, "turn-left"),
        (-35.0, "turn-right"),
        (350.0, "forward"),
        (-320.0, "turn-left"),
    ],
)
def test_seen_action_reads_a_turn_from_the_heading_change(turned_deg: float, expected: str) -> None:
    after = (0.1, 0.0, math.radians(10.0 + turned_deg))
    assert GO_TO_GREEN_ACTIONS[seen_action((0.0, 0.0, math.radians(10.0)), after)] == expected


def test_vl_curves_quick_is_deterministic_and_draws(tmp_path: Path) -> None:
    exp = EXPERIMENTS["vl-curves"]
    a = exp.run(make_config(exp, quick=True, seed=1))
    b = exp.run(make_config(exp, quick=True, seed=1))
    assert a.records == b.records
    assert set(a.metrics) == {
        "baseline",
        "positive",
        "positive+negative",
        "goals",
        "beside",
        "priming",
        "scene",
        "scene_beside",
    }
    # judged: CH, completed (point priming); beside it, as written (action priming)
    assert a.metrics["priming"] == "point" and a.metrics["scene"] == "random"
    assert a.metrics["scene_beside"]["scene"] == "red-on-way"
    assert len(a.metrics["positive"]["steps"]) == 3
    beside = a.metrics["beside"]
    assert beside["priming"] == "action" and len(beside["positive"]["steps"]) == 3
    assert set(beside["goals"]) == set(a.metrics["goals"])
    alone = exp.run(make_config(exp, quick=True, seed=1, beside=None))
    assert "beside" not in alone.metrics
    assert alone.metrics["positive"] == a.metrics["positive"]  # CH's curves unchanged
    with pytest.raises(ConfigError, match="unknown condition"):
        exp.run_task(make_config(exp, quick=True), TaskKey("baseline/point", 0))
    path = tmp_path / "vl_curves.png"
    a.figures["vl_curves.png"](str(path))
    assert path.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"


def test_negative_signal_quick(tmp_path: Path) -> None:
    exp = EXPERIMENTS["negative-signal"]
    res = exp.run(make_config(exp, quick=True))
    figure = tmp_path / "negative_signal.png"
    res.figures["negative_signal.png"](str(figure))  # CH Fig. 4 redrawn beside ours
    assert figure.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
    assert set(res.metrics["avg_distance_cm"]) == {"without", "with"}
    assert res.paper_values["avg_distance_cm"] == {"without": 33.83, "with": 84.30}
    assert res.paper_values["touches"] == {"without": 3.2, "with": 1.6}
    ref = res.metrics["random_point_distance_cm"]
    # Scenes in the 4 ft arena: a random point lies some 40-80 cm from red.
    assert ref["n"] == 2 and 40.0 < ref["mean"] < 80.0
    beside = res.metrics["beside"]
    assert res.metrics["priming"] == "point" and beside["priming"] == "action"
    assert set(beside["avg_distance_cm"]) == {"without", "with"}
    goals = {"something_to_avoid", "farther_with", "fewer_touches_with"}
    assert set(beside["goals"]) == set(res.metrics["goals"]) == goals
    conditions = {r["condition"] for r in res.records}
    assert conditions == {"without", "with", "without/action", "with/action"}
    # The paired difference is with − without over the same runs.
    by = {(r["condition"], r["seed"]): r["avg_distance_cm"] for r in res.records}
    diff = [by["with", k] - by["without", k] for k in range(2)]
    assert res.metrics["avg_distance_cm_difference"]["mean"] == pytest.approx(np.mean(diff))
    ci_low = res.metrics["avg_distance_cm_difference"]["ci_low"]
    assert res.metrics["goals"]["farther_with"] == (ci_low > 0.0)
    alone = exp.run(make_config(exp, quick=True, beside=None))
    assert "beside" not in alone.metrics
    # the imitators beside change nothing of CH's own
    assert alone.metrics["avg_distance_cm"] == res.metrics["avg_distance_cm"]


def test_random_point_distance_reads_the_scene() -> None:
    world = World(ch_vl_scene(np.random.default_rng(0)), seed=0)
    red = next(o for o in world.objects if o.colour is Colour.RED)
    room = world.arena.rooms[0]
    red.x, red.y = room.x0 + room.width / 2, room.y0 + room.height / 2
    centred = random_point_distance_cm(world, np.random.default_rng(1))
    # Points of a square of side s lie 0.3826 s from its centre on average; the points
    # keep a robot's radius from the walls.
    side = room.width - 2 * WC.ROBOT_RADIUS
    assert abs(centred - 100 * (0.3826 * side - red.radius)) < 1.0
    assert random_point_distance_cm(world, np.random.default_rng(1)) == centred


def test_priming_variants_are_options_and_bad_ones_are_refused() -> None:
    exp = EXPERIMENTS["negative-signal"]
    point = exp.run(make_config(exp, quick=True, beside=None))
    for other in ("action",):  # the option changes what is learned
        varied = exp.run(make_config(exp, quick=True, beside=None, priming=other))
        assert point.records != varied.records, other
    with pytest.raises(ConfigError, match="priming"):
        exp.run(make_config(exp, quick=True, priming="telepathy"))
    with pytest.raises(ConfigError, match="priming"):
        exp.run(make_config(exp, quick=True, beside="telepathy"))
    with pytest.raises(ConfigError, match="unknown condition"):
        exp.run_task(make_config(exp, quick=True), TaskKey("with/path", 0))


def test_vl_curves_records_the_greedy_episode_and_the_primed_values() -> None:
    exp = EXPERIMENTS["vl-curves"]
    res = exp.run(make_config(exp, quick=True, seed=2, beside=None, priming="action"))
    rows = [r for r in res.records if r["condition"] == "positive"]
    assert all(0.0 < r["greedy_seconds"] <= 600.0 for r in rows)
    first = next(r for r in rows if r["episode"] == 1)
    # Primed on the demonstrator's action alone: one action valued, the others at 0.
    before = first["q_at_signal_before"]
    assert sorted(v > 0.0 for v in before) == [False, False, True]
    assert first["q_at_signal_after"] != before  # the episode moved them
    baseline = [r for r in res.records if r["condition"] == "baseline"]
    assert all(r["q_at_signal_before"] is None for r in baseline)
    assert len(res.metrics["positive"]["greedy_seconds_mean"]) == 3
    quiet = exp.run(
        make_config(exp, quick=True, seed=2, beside=None, priming="action", greedy_evaluation=False)
    )
    assert all("greedy_seconds" not in r for r in quiet.records)
    # The evaluation learns nothing: the learning episodes are the same without it.
    strip = [{k: v for k, v in r.items() if not k.startswith("greedy")} for r in res.records]
    assert strip == quiet.records


def test_vl_curves_sector_input_and_bias_are_checked_options() -> None:
    exp = EXPERIMENTS["vl-curves"]
    graded = exp.run(make_config(exp, quick=True, beside=None, greedy_evaluation=False))
    binary = exp.run(
        make_config(exp, quick=True, beside=None, greedy_evaluation=False, sector_input="binary")
    )
    assert graded.records != binary.records
    with pytest.raises(ConfigError, match="sector_input"):
        exp.run(make_config(exp, quick=True, sector_input="sonar"))
    with pytest.raises(ConfigError, match="bias"):
        exp.run(make_config(exp, quick=True, bias="yes"))


def test_the_judged_role_is_named_by_the_priming_a_document_judged() -> None:
    assert judged_role({"metrics": {"priming": "point"}}) == "CH, completed (point priming)"
    # An older document without the metric names its priming in its config.
    old = {"metrics": {}, "config": {"priming": "action"}}
    assert judged_role(old) == "as written (action priming)"
    assert judged_role({"metrics": {"priming": "path"}}) == "beside (path priming)"
