"""The CH §4.3 imitator: a memorised sequence, where it resumes, what a step waits for."""

from __future__ import annotations

import pytest

from vicarious.demonstration import Trace
from vicarious.errors import ConfigError
from vicarious.execution import (
    SequenceImitator,
    resume_step,
    success_test,
)
from vicarious.execution.recipes import RECIPES
from vicarious.execution.step import StepRules
from vicarious.experiments.wall_building import (
    WallBuildingConfig,
    build_scene,
    imitator_for,
    learn_from,
    watch_cycles,
)
from vicarious.perception import is_gripper_condition, wall_complete, wall_conditions
from vicarious.planning import Operator
from vicarious.world import World

CONFIG = WallBuildingConfig(max_time=1500.0)
FAITHFUL = RECIPES["faithful-wall"]


@pytest.fixture(scope="module")
def cycle() -> Trace:
    return watch_cycles(CONFIG, 0)


def test_one_cycle_gives_the_five_steps_of_section_4_3(cycle: Trace) -> None:
    observed = learn_from(cycle, FAITHFUL, seed=0)
    labels = [observed.sources[op.name][1] for op in observed.operators]
    assert labels == ["Go-Block", "Pickup-Block", "Go-Wall", "Go-Wall-End", "Drop-Block"]
    ops = {observed.sources[op.name][1]: op for op in observed.operators}
    assert "At-Wall" in ops["Go-Wall"].add
    assert "At-Wall-End" in ops["Go-Wall-End"].add
    assert {"Hand-Empty", "Nextto-Wall"} <= ops["Drop-Block"].add


def test_resume_picks_the_latest_step_whose_preconditions_hold() -> None:
    ops = [
        Operator("Op0", frozenset({"A"}), frozenset({"B"})),
        Operator("Op1", frozenset({"B"}), frozenset({"C"})),
        Operator("Op2", frozenset({"C", "H"}), frozenset({"D", "H"})),
    ]
    assert resume_step(ops, 2, frozenset({"C", "H"})) == 2  # ran out of time: again
    assert resume_step(ops, 2, frozenset({"B"})) == 1  # lost H: one step back
    assert resume_step(ops, 2, frozenset()) == 0


def test_bad_sequences_are_clear_errors(cycle: Trace) -> None:
    observed = learn_from(cycle, FAITHFUL, seed=0)
    with pytest.raises(ConfigError, match="empty"):
        SequenceImitator(observed, wall_complete, cycle=[], perceive=wall_conditions)
    with pytest.raises(ConfigError, match="Op9"):
        SequenceImitator(observed, wall_complete, cycle=["Op0", "Op9"], perceive=wall_conditions)


def test_the_imitator_repeats_its_steps_and_is_deterministic() -> None:
    outcomes = []
    for _ in range(2):
        imitator = imitator_for(CONFIG, 0, CONFIG.conditions["improved-wall"])
        scene, world_seed = build_scene(CONFIG, 0)
        outcomes.append((imitator.run(World(scene, seed=world_seed)), imitator))
    (a, _), (b, _) = outcomes
    assert a.time == b.time and a.success == b.success
    assert [e.kind for e in a.log.events] == [e.kind for e in b.log.events]
    assert a.plans == (("Op0", "Op1", "Op2", "Op3", "Op4"),)
    assert a.log.events[0].kind == "plan"
    assert a.log.events[-1].kind in ("goal-reached", "gave-up")
    assert a.time <= CONFIG.max_time + 60.0
    assert a.log.of("step-succeeded")
    assert [e.detail["operator"] for e in a.log.of("step-started")][:1] == ["Op0"]
    # guarded steps: an attempt that dropped its block says so
    lost = [e for e in a.log.of("step-failed") if "lost" in e.detail]
    assert all(e.detail["lost"] for e in lost)


def test_the_changes_test_waits_for_what_the_step_brought_about() -> None:
    pickup = Operator(
        "Op1", frozenset({"Near-White", "Hand-Empty"}), frozenset({"Near-White", "Holding-White"})
    )
    carry = Operator(
        "Op3", frozenset({"Holding-White"}), frozenset({"Holding-White", "At-Wall-End"})
    )
    still = Operator("Op2", frozenset({"Holding-White"}), frozenset({"Holding-White"}))
    assert success_test(pickup, "effects") == pickup
    assert success_test(pickup, "changes").add == {"Holding-White"}
    assert success_test(carry, "changes").add == {"At-Wall-End"}
    assert success_test(carry, "changes", is_gripper_condition).add == carry.add
    assert success_test(still, "changes") == still
    with pytest.raises(ConfigError, match="success test"):
        success_test(pickup, "vibes")
    with pytest.raises(ConfigError, match="guard"):
        StepRules(guard="sometimes")


def test_the_goal_test_waits_for_what_came_true_last() -> None:
    bring = Operator(
        "Op2",
        frozenset({"Holding-White"}),
        frozenset({"Holding-White", "At-Wall", "Near-White", "Clear-White"}),
    )
    goal = frozenset({"At-Wall"})
    assert success_test(bring, "goal", goal=goal).add == {"At-Wall"}
    assert success_test(bring, "goal", is_gripper_condition, goal).add == {
        "At-Wall",
        "Holding-White",
    }
    for bad in (None, frozenset({"Holding-White"}), frozenset({"Near-Yellow"})):
        with pytest.raises(ConfigError, match="Op2's goal"):
            success_test(bring, "goal", goal=bad)


def test_the_goal_test_reads_each_steps_goal_from_the_demonstration(cycle: Trace) -> None:
    observed = learn_from(cycle, FAITHFUL, seed=0)
    assert set(observed.goals) == {op.name for op in observed.operators}
    imitator = SequenceImitator(
        observed, wall_complete, perceive=wall_conditions, rules=StepRules(success="goal")
    )
    for op, target in zip(imitator.cycle, imitator.targets, strict=True):
        assert target.add - op.pre == observed.goals[op.name] or op.add == op.pre
    move = next(t for t in imitator.targets if "At-Wall-End" in t.add)
    assert move.add == {"At-Wall-End"}  # the marker it passed on the way is not waited for
