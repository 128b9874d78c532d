"""wall-building (CH §4.3): the demonstrator's wall, the imitators' walls, Figure 5."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest

from vicarious.behaviours import wall_builder
from vicarious.errors import ConfigError
from vicarious.execution.recipes import RECIPES
from vicarious.experiments import EXPERIMENTS, run_experiment
from vicarious.experiments.wall_building import (
    ABLATIONS,
    BESIDE,
    CONDITIONS,
    WallBuildingConfig,
    WallCondition,
    collect,
    learn_from,
    run_task,
    tasks,
    watch_cycles,
)
from vicarious.runner.base import TaskKey

IMPROVED = RECIPES["improved-wall"]
FAITHFUL = RECIPES["faithful-wall"]
MAIN = [c.name for c in CONDITIONS]
PRIMITIVES = "demonstrator-primitives"


@pytest.fixture(scope="module")
def doc(tmp_path_factory: pytest.TempPathFactory) -> tuple[dict[str, object], Path]:
    out = tmp_path_factory.mktemp("wall")
    config = WallBuildingConfig(quick=True, max_time=900.0)
    return run_experiment(EXPERIMENTS["wall-building"], config, out), out


def test_quick_run_times_every_builder_and_draws_figure_5(
    doc: tuple[dict[str, object], Path],
) -> None:
    result, out = doc
    metrics = result["metrics"]
    assert isinstance(metrics, dict)
    assert set(MAIN) <= set(metrics)
    assert {metrics[name]["kind"] for name in MAIN} == {"main"}
    demo = metrics["demonstrator"]
    assert demo["succeeded"] == demo["runs"] == 1
    assert 100.0 < demo["time_s"]["mean"] < 1200.0
    for name in ("faithful-wall", "improved-wall"):
        assert metrics[name]["runs"] == 1
    assert [op["name"] for op in metrics["operators"]] == [f"Op{k}" for k in range(5)]
    assert result["paper_values"]["imitator"]["time_s_mean"] == 1596.9  # type: ignore[index]
    png = out / "wall-building" / "walls.png"
    assert png.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
    rows = EXPERIMENTS["wall-building"].compare(result)
    assert any("1015" in str(r.paper) or r.paper == 1015.2 for r in rows)
    held = metrics[PRIMITIVES]
    assert held["runs"] == 1 and "cycles_mean" not in held and held["kind"] == "beside"
    assert any(r.label.startswith(f"beside {PRIMITIVES}") for r in rows)


def test_a_task_is_the_same_each_time() -> None:
    config = WallBuildingConfig(quick=True, max_time=300.0)
    key = TaskKey("improved-wall", 0)
    assert run_task(config, key) == run_task(config, key)
    names = [*MAIN, "improved-wall-watched-2", PRIMITIVES]
    assert tasks(config) == [TaskKey(name, 0) for name in names]
    alone = WallBuildingConfig(quick=True, beside=("improved-wall-watched-2",))
    assert [key.condition for key in tasks(alone)] == [*MAIN, "improved-wall-watched-2"]
    assert [key.condition for key in tasks(WallBuildingConfig(quick=True, beside=()))] == MAIN
    twice = BESIDE["improved-wall-watched-2"]
    assert twice.watched == 2 and twice.recipe is not None and twice.recipe.sensors.nearest


def test_bad_settings_are_clear_errors() -> None:
    with pytest.raises(ConfigError, match="runs"):
        tasks(WallBuildingConfig(runs=0))
    with pytest.raises(ConfigError, match="rho"):
        tasks(WallBuildingConfig(changes=("timing.rho=0",)))
    with pytest.raises(ConfigError, match="condition"):
        run_task(WallBuildingConfig(quick=True), TaskKey("teleport", 0))
    with pytest.raises(ConfigError, match="cycles"):
        wall_builder(cycles=0)
    for change, message in (
        ("observe.effectors=wheels", "effectors"),
        ("observe.priming=telepathy", "priming must be one of"),
        ("observe.gamma=0", "gamma must be in"),
        ("observe.alpha=0", "alpha must be a positive number"),
        ("observe.alpha=-0.1", "alpha must be a positive number"),
        ("observe.inputs=all", "inputs must be one of"),
        ("rules.resume=anywhere", "resume must be one of"),
        ("sensors.reach=true", "sensors.reach is for full-planning"),
    ):
        with pytest.raises(ConfigError, match=message):
            tasks(WallBuildingConfig(changes=(change,)))
    with pytest.raises(ConfigError, match="watches 1-"):
        WallCondition("x", IMPROVED, watched=0)
    with pytest.raises(ConfigError, match="beside names"):
        tasks(WallBuildingConfig(beside=("improved-wall-watched-9",)))
    with pytest.raises(ConfigError, match="made for full-planning"):
        tasks(WallBuildingConfig(beside=("ch-plans",)))
    # Any wall recipe may run beside, by name.
    assert "improved-wall" in WallBuildingConfig(beside=("improved-wall",)).conditions


def test_two_watched_cycles_make_one_operator_per_step_of_what_both_share() -> None:
    config = WallBuildingConfig(quick=True)
    trace = watch_cycles(config, 0, cycles=2)
    single = learn_from(trace, IMPROVED, 0)
    assert len(single.operators) == 10  # CH: one operator per segment
    merged = learn_from(trace, IMPROVED, 0, watched=2)
    assert [op.name for op in merged.operators] == [f"Op{k}" for k in range(5)]
    assert set(merged.modules) == {f"Op{k}" for k in range(5)}
    for k, op in enumerate(merged.operators):
        first, second = single.operators[k], single.operators[k + 5]
        assert op.pre == first.pre & second.pre
        assert op.add == first.add & second.add
        assert op.delete == op.pre - op.add
    with pytest.raises(ConfigError, match="whole cycles"):
        learn_from(watch_cycles(config, 0), IMPROVED, 0, watched=2)


def test_a_goal_focus_reads_the_walls_end_alone_to_move_there() -> None:
    # "Move to the end of the wall" also comes near a marker on its way: read by its
    # changes its module reads the markers, by its goal not; as written (spec §6) it
    # reads every object its operator's conditions name, the held block too.
    trace = watch_cycles(WallBuildingConfig(quick=True), 0)
    assert IMPROVED.observe.inputs == "goal"
    changes = learn_from(trace, IMPROVED.changed({"observe.inputs": "changed"}), 0)
    named = learn_from(trace, IMPROVED.changed({"observe.inputs": "named"}), 0)
    goal = learn_from(trace, IMPROVED, 0)
    assert goal.operators == changes.operators == named.operators
    move = next(op.name for op in changes.operators if "At-Wall-End" in op.add - op.pre)
    assert {"Near-Yellow", "At-Wall-End"} <= changes.operators[int(move[2:])].add
    assert changes.modules[move].sensor.groups == (1, 3)  # markers and the wall's end
    assert goal.modules[move].sensor.groups == (3,)
    assert named.modules[move].sensor.groups == (0, 1, 2, 3)  # Holding-White: blocks too
    for name, module in goal.modules.items():
        if name != move:
            assert module.sensor == changes.modules[name].sensor, name


def test_sibling_replay_teaches_each_approach_the_others_approach() -> None:
    # "Go to a block" and "move to the end of the wall" drive alone and read one
    # target each; with cross_replay each module also learns from the other's segment.
    # The pick-up and the drop work the gripper, "bring it to the wall" reads two
    # groups: their modules learn only from their own segments.
    trace = watch_cycles(WallBuildingConfig(quick=True), 0)
    assert IMPROVED.observe.cross_replay == 5
    alone = learn_from(trace, IMPROVED.changed({"observe.cross_replay": 0}), 0)
    crossed = learn_from(trace, IMPROVED, 0)
    assert crossed.operators == alone.operators
    changed = {
        name
        for name, module in crossed.modules.items()
        if not np.array_equal(module.learner.weights_, alone.modules[name].learner.weights_)
    }
    approaches = {
        op.name
        for op in crossed.operators
        if (op.add - op.pre) & {"Nextto-White", "At-Wall-End"}
        and crossed.modules[op.name].sensor.groups in ((0,), (3,))
    }
    assert len(approaches) == 2 and changed == approaches
    for name, module in crossed.modules.items():
        assert module.sensor == alone.modules[name].sensor, name
    with pytest.raises(ConfigError, match="cross_replay must be ≥ 0"):
        IMPROVED.changed({"observe.cross_replay": -1})
    with pytest.raises(ConfigError, match="cross_replay reads each step's target"):
        FAITHFUL.changed({"observe.cross_replay": 5, "observe.inputs": "every"})


def test_the_ablation_takes_out_one_part_at_a_time() -> None:
    config = WallBuildingConfig(quick=True, max_time=200.0, ablation=True)
    names = [key.condition for key in tasks(config)]
    assert names == [*MAIN, *BESIDE, *(c.name for c in ABLATIONS)]
    ours = IMPROVED.beyond_paper()
    for condition in ABLATIONS:
        assert condition.recipe is not None
        theirs = condition.recipe.beyond_paper()
        changed = {k for k in ours.keys() | theirs.keys() if ours.get(k) != theirs.get(k)}
        pairs = (
            {"rules.guard", "rules.safe_exploration"},
            {"observe.replay", "observe.cross_replay"},
        )
        assert changed and (len(changed) == 1 or changed in pairs), condition.name
    records = [run_task(config, key) for key in tasks(config)]
    result = collect(config, records)
    assert {c.name for c in ABLATIONS} <= set(result.metrics)
    rows = EXPERIMENTS["wall-building"].compare({"metrics": result.metrics})
    assert sum(r.label.startswith("ablation") for r in rows) == len(ABLATIONS)


def test_a_change_reaches_every_imitator_of_the_run() -> None:
    config = WallBuildingConfig(changes=("rules.greedy_for=5", "timing.t0=300"))
    recipes = [c.recipe for c in config.conditions.values() if c.recipe is not None]
    assert recipes and all(r.rules.greedy_for == 5.0 and r.timing.t0 == 300.0 for r in recipes)
    assert IMPROVED.rules.greedy_for == 10.0 and FAITHFUL.rules.greedy_for == 0.0
    with pytest.raises(ConfigError, match="greedy_for"):
        tasks(WallBuildingConfig(changes=("rules.greedy_for=-1",)))
