"""STRIPS operators and tasks: apply, regress, and bad input."""

from __future__ import annotations

import pytest

from vicarious.planning import Operator, PlanningError, Task

PICK = Operator(
    "pick", frozenset({"hand-empty", "at"}), frozenset({"holding"}), frozenset({"hand-empty"})
)


def test_operator_is_hashable_and_immutable() -> None:
    same = Operator(
        "pick", frozenset({"at", "hand-empty"}), frozenset({"holding"}), frozenset({"hand-empty"})
    )
    assert same == PICK and hash(PICK) == hash(same)
    with pytest.raises(AttributeError):
        PICK.name = "x"  # type: ignore[misc]


def test_apply_and_regress() -> None:
    state = frozenset({"hand-empty", "at"})
    assert PICK.applicable(state)
    assert PICK.apply(state) == frozenset({"at", "holding"})
    assert PICK.regress(frozenset({"holding", "at"})) == frozenset({"hand-empty", "at"})
    assert PICK.regress(frozenset({"at"})) is None  # not relevant
    assert PICK.regress(frozenset({"holding", "hand-empty"})) is None  # inconsistent
    with pytest.raises(PlanningError, match="hand-empty missing"):
        PICK.apply(frozenset({"at"}))


def test_add_wins_over_delete() -> None:
    op = Operator("stay", frozenset({"p"}), frozenset({"p"}), frozenset({"p"}))
    assert op.delete == frozenset()
    assert op.apply(frozenset({"p"})) == frozenset({"p"})


def test_empty_goal_and_unknown_conditions() -> None:
    with pytest.raises(PlanningError, match="goal is empty"):
        Task.of([PICK], (), ())
    with pytest.raises(PlanningError, match="unknown conditions Nearr-Green"):
        Task.of([PICK], (), {"Nearr-Green"}, facts={"hand-empty", "at", "holding"})
    with pytest.raises(PlanningError, match="operator pick names unknown conditions at"):
        Task.of([PICK], (), {"holding"}, facts={"hand-empty", "holding"})
    with pytest.raises(PlanningError, match="not a non-empty string"):
        Operator("x", frozenset({""}), frozenset())
    with pytest.raises(PlanningError, match="two operators"):
        Task.of([PICK, PICK], (), {"holding"})


def test_simulate() -> None:
    task = Task.of([PICK], {"hand-empty", "at"}, {"holding"})
    assert task.simulate([PICK]) and not task.simulate([])
    assert task.operator("pick") is PICK
