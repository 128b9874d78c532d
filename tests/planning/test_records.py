"""Frozen value classes: what the planning types kept from frozen dataclasses."""

from __future__ import annotations

import copy
import subprocess
import sys

import pytest

from vicarious.planning import Operator, PlanningError, SearchOutcome, SearchStats, Task


def _op() -> Operator:
    return Operator("go", {"here"}, {"there"}, {"here"})


def test_equal_by_value_and_hashed_alike() -> None:
    a, b = _op(), Operator("go", ["here"], ("there",), frozenset({"here"}))
    assert a == b and hash(a) == hash(b) and len({a, b}) == 1
    assert a != Operator("go", {"here"}, {"there"})
    assert a != ("go", a.pre, a.add, a.delete)  # never equal to a tuple of its values


def test_equal_only_to_the_same_class() -> None:
    stats = SearchStats(1, 2, 0.5, 3)
    assert SearchOutcome(None, stats) == SearchOutcome(None, stats, False)
    assert SearchOutcome(None, stats) != SearchOutcome(None, stats, True)
    assert stats != SearchOutcome(None, stats)


def test_no_field_can_be_set_or_deleted() -> None:
    op = _op()
    with pytest.raises(AttributeError, match="frozen: cannot set 'name'"):
        op.name = "stay"  # type: ignore[misc]
    with pytest.raises(AttributeError, match="frozen: cannot delete 'pre'"):
        del op.pre  # type: ignore[misc]
    with pytest.raises(AttributeError):
        op.other = 1  # type: ignore[attr-defined]


def test_replace_checks_the_new_values_again() -> None:
    op = _op()
    moved = op.replace(add={"there", "here"})
    assert moved.add == {"there", "here"} and moved.delete == frozenset()  # add wins
    assert op.add == {"there"}
    with pytest.raises(TypeError, match="no field colour"):
        op.replace(colour="red")
    with pytest.raises(PlanningError, match="not a non-empty string"):
        op.replace(name="")
    task = Task.of([op], {"here"}, {"there"})
    assert task.replace(init=frozenset({"there"})).init == {"there"}


def test_repr_names_every_field() -> None:
    assert repr(SearchStats(1, 2, 0.5, 3)) == (
        "SearchStats(expansions=1, generated=2, seconds=0.5, bound=3)"
    )


def test_copies_round_trip() -> None:
    # copy uses __reduce__, as a process pool sending a task to a worker does.
    task = Task.of([_op()], {"here"}, {"there"})
    assert copy.deepcopy(task) == task and copy.copy(task) == task
    assert copy.deepcopy(task).operators[0] is not task.operators[0]


def test_plan_command_starts_without_dataclasses() -> None:
    def loaded(imports: str) -> list[str]:
        code = f"import sys, {imports}; print('dataclasses' in sys.modules)"
        command = [sys.executable, "-c", code]
        out = subprocess.run(command, capture_output=True, text=True, check=True)
        return out.stdout.split()

    if loaded("argparse, pathlib, re, typing") != ["False"]:
        pytest.skip("this Python's standard library already imports dataclasses")
    assert loaded("vicarious.cli.plan, vicarious.planning.pddl") == ["False"]
    code = "import sys, vicarious.cli.plan; print('vicarious.planning.lifted' in sys.modules)"
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=True)
    assert out.stdout.split() == ["False"]  # the learners load only when asked for
