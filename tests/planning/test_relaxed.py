"""The delete relaxation and the FF heuristic (``Relaxed``, ``ff_value``)."""

from __future__ import annotations

from small_tasks import CORRIDOR, op, pddl_task
from vicarious.planning import Task
from vicarious.planning.relaxed import Relaxed, ff_value


def test_preferred_operators_are_applicable_steps_of_the_relaxed_plan() -> None:
    task = pddl_task("blocks", 1)
    h, preferred = ff_value(task)
    assert h == 6  # the relaxed plan stacks three blocks: three pick-ups, three stacks
    assert preferred and all(op.applicable(task.init) for op in preferred)
    assert {op.name.split()[0] for op in preferred} == {"pick-up"}
    assert ff_value(task, task.goal | task.init) == (0, ())


def test_a_dead_end_has_no_value() -> None:
    ops = [op("burn", "wood", "ash", "wood")]
    assert ff_value(Task.of(ops, {"wood"}, {"wood"}), {"ash"}) == (-1, ())


def test_relevance_drops_operators_that_cannot_help() -> None:
    # take-key only serves the shortcut; with a goal at c neither is relevant.
    kept = {op.name for op in Relaxed(Task.of(CORRIDOR, {"at-a"}, {"at-c"})).operators}
    assert kept == {"a-b", "b-a", "b-c"}
