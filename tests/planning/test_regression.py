"""The faithful DFID regression planner on CH Figure 7's operators (spec §7 targets)."""

from __future__ import annotations

import pytest

from vicarious.planning import (
    D_MAX,
    Operator,
    PlanningError,
    Task,
    backtrack,
    dfid,
    regression_plan,
)

# The goal of CH §4.4, "move the green object next to a blue object": the one condition
# that says so is Near-GreenBlue-Collection, which only Op3 adds. (Op3's whole effect
# list as the goal gives the same plan 1; checked below.)
GOAL = frozenset({"Near-GreenBlue-Collection"})
# After Op0 runs in plan 1, three of its four effects hold (CH §4.4).
AFTER_OP0 = frozenset({"Near-Green", "Nextto-Green", "Facing-Green"})


def _without_clear_green(ops: list[Operator]) -> list[Operator]:
    ops = list(ops)
    ops[0] = ops[0].replace(add=ops[0].add - {"Clear-Green"})
    return ops


def test_plan1_is_demonstrator_ones_plan(figure7: list[Operator]) -> None:
    plan = regression_plan(Task.of(figure7, (), GOAL))
    assert plan is not None
    assert plan.names == ("Op0", "Op1", "Op2", "Op3")
    assert plan.stats.bound == 4 and plan.stats.expansions > 0
    full = regression_plan(Task.of(figure7, (), figure7[3].add))
    assert full is not None and full.names == plan.names


def test_plan2_after_clear_green_deleted_from_op0(figure7: list[Operator]) -> None:
    ops = _without_clear_green(figure7)
    plan = regression_plan(Task.of(ops, (), GOAL))
    assert plan is not None
    assert plan.names == ("Op4", "Op8", "Op1", "Op2", "Op3")


def test_plan2_from_the_state_after_op0_uses_op5_instead(figure7: list[Operator]) -> None:
    # Found while checking spec §7 by machine: planned from the state the imitator is
    # in after Op0 (Near-, Nextto-, Facing-Green true), the exact pseudocode tries Op5
    # before Op8 at the goal {Nextto-Green, Facing-Green, Clear-Green}; Op4 Op5 then
    # leaves Nextto-Green and Facing-Green standing (the STRIPS frame assumption), so the
    # plan is Op4 Op5 Op1 Op2 Op3. Spec §7's Op4 Op8 … holds when planning from ∅.
    ops = _without_clear_green(figure7)
    plan = regression_plan(Task.of(ops, AFTER_OP0, GOAL))
    assert plan is not None
    assert plan.names == ("Op4", "Op5", "Op1", "Op2", "Op3")


def test_choice_points_and_backtracking_give_plan3(figure7: list[Operator]) -> None:
    ops = _without_clear_green(figure7)
    plan2 = regression_plan(Task.of(ops, (), GOAL))
    assert plan2 is not None
    points = plan2.choice_points
    assert [p.chosen.name for p in points] == list(plan2.names)
    assert [p.depth for p in points] == [4, 3, 2, 1, 0]
    assert points[-1].goal == GOAL
    assert points[0].goal == frozenset({"Nextto-Red", "Facing-Red"})
    assert [a.name for a in points[0].alternatives] == ["Op7"]
    # Op4 ran (its effects hold), Op8 (step 1) fails: backtrack into Op4's choice point.
    state = ops[4].add
    plan3 = backtrack(plan2, 1, state, ops)
    assert plan3 is not None
    assert plan3.names == ("Op5", "Op7", "Op8", "Op1", "Op2", "Op3")
    assert ("Op4", *plan3.names) == ("Op4", "Op5", "Op7", "Op8", "Op1", "Op2", "Op3")
    assert Task.of(ops, state, GOAL).simulate(plan3.operators)
    # No choice point below the first step: CH repairs the operator instead.
    assert backtrack(plan2, 0, state, ops) is None


def test_dfid_finds_shortest_and_respects_bound(figure7: list[Operator]) -> None:
    task = Task.of(figure7, (), GOAL)
    assert dfid(task, max_depth=3).plan is None
    assert regression_plan(task, max_depth=0) is None
    assert D_MAX == 12


def test_goal_already_true_gives_empty_plan(figure7: list[Operator]) -> None:
    plan = regression_plan(Task.of(figure7, GOAL, GOAL))
    assert plan is not None and plan.names == ()


def test_unsolvable_goal_is_none_not_error() -> None:
    op = Operator("a", frozenset({"p"}), frozenset({"q"}))
    assert regression_plan(Task.of([op], (), {"q"})) is None


@pytest.mark.parametrize("bound", [-1, 1.5, True])
def test_bad_depth_bound(figure7: list[Operator], bound: object) -> None:
    with pytest.raises(PlanningError, match="depth bound"):
        dfid(Task.of(figure7, (), GOAL), max_depth=bound)  # type: ignore[arg-type]


def test_time_limit_reports_timeout() -> None:
    # A chain that needs 12 steps through 40 useless relevant operators blows up DFID.
    ops = [Operator(f"s{i}", frozenset({f"p{i}"}), frozenset({f"p{i + 1}"})) for i in range(12)]
    ops += [
        Operator(f"x{j}", frozenset({f"y{j}"}), frozenset({f"p{k}" for k in range(13)}))
        for j in range(40)
    ]
    out = dfid(Task.of(ops, {"p0"}, {"p12"}), time_limit=0.0)
    assert out.plan is None and out.timed_out


def test_a_bound_that_cuts_nothing_ends_the_deepening() -> None:
    # q needs p, and nothing adds p: bound 2 expands {p} and finds no successor, so every
    # deeper bound would search the same two nodes again.
    op = Operator("a", frozenset({"p"}), frozenset({"q"}))
    out = dfid(Task.of([op], (), {"q"}))
    assert out.plan is None and not out.timed_out
    assert out.stats.bound == 2 and out.stats.expansions == 3
