"""Negative preconditions compiled into Not-c facts, and planning with them."""

from __future__ import annotations

import pytest

from vicarious.planning import (
    Operator,
    PlanningError,
    Task,
    complete_state,
    dfid,
    negation,
    with_negative_preconditions,
)

#: Pull-Away in miniature: ``pull`` only takes the load away from the wall, which
#: adds nothing a plan could need until ``drop`` needs the robot away.
PICK = Operator("pick", frozenset(), frozenset({"Holding", "Near-Wall"}))
PULL = Operator(
    "pull", frozenset({"Holding", "Near-Wall"}), frozenset({"Holding"}), frozenset({"Near-Wall"})
)
DROP = Operator("drop", frozenset({"Holding"}), frozenset({"Down"}))


def plan_names(ops: tuple[Operator, ...], init: frozenset[str], goal: set[str]) -> list[str]:
    plan = dfid(Task.of(ops, init, frozenset(goal))).plan
    assert plan is not None
    return list(plan.names)


def test_compiling_adds_not_facts_where_operators_delete_and_add() -> None:
    ops, negated = with_negative_preconditions((PICK, PULL, DROP), {"drop": {"Near-Wall"}})
    pick, pull, drop = ops
    assert negated == {"Near-Wall"}
    assert drop.pre == {"Holding", "Not-Near-Wall"}
    assert pull.add == {"Holding", "Not-Near-Wall"}  # it deletes Near-Wall
    assert "Not-Near-Wall" in pick.delete  # it adds Near-Wall
    assert [op.name for op in ops] == ["pick", "pull", "drop"]


def test_the_planner_chooses_the_step_that_makes_the_condition_false() -> None:
    assert plan_names((PICK, PULL, DROP), frozenset(), {"Down"}) == ["pick", "drop"]
    ops, negated = with_negative_preconditions((PICK, PULL, DROP), {"drop": {"Near-Wall"}})
    init = complete_state(frozenset(), negated)
    assert plan_names(ops, init, {"Down"}) == ["pick", "pull", "drop"]


def test_complete_state_adds_the_negation_of_what_is_missing_only() -> None:
    state = complete_state(frozenset({"A"}), {"A", "B"})
    assert state == {"A", negation("B")}
    assert complete_state(frozenset({"A"}), ()) == {"A"}


def test_unknown_operators_and_negated_negations_are_refused() -> None:
    with pytest.raises(PlanningError, match="unknown operators nope"):
        with_negative_preconditions((PICK,), {"nope": {"A"}})
    with pytest.raises(PlanningError, match="Not-A"):
        with_negative_preconditions((PICK,), {"pick": {"Not-A"}})
