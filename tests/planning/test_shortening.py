"""Plan shortening: action elimination, shortcuts and neighbourhood search."""

from __future__ import annotations

from small_tasks import CORRIDOR, SHORTEST, op, pddl_task
from vicarious.planning import Task
from vicarious.planning.forward import ff
from vicarious.planning.relaxed import Relaxed
from vicarious.planning.shortening import eliminate, neighbourhood, shortcut, shorten


def test_elimination_drops_a_detour_and_keeps_the_plan_valid() -> None:
    task = Task.of(CORRIDOR, {"at-a"}, {"at-d"})
    r = Relaxed(task)
    by_name = {op.name: k for k, op in enumerate(r.operators)}
    detour = [by_name[n] for n in ("a-b", "b-a", "a-b", "b-c", "c-d")]
    short = eliminate(r, detour)
    assert [r.operators[k].name for k in short] == ["a-b", "b-c", "c-d"]


def test_shortcut_replaces_a_stretch_with_one_operator() -> None:
    ops = [op("walk-1", "at-a", "at-b", "at-a"), op("walk-2", "at-b", "at-c", "at-b")]
    task = Task.of([*ops, op("jump", "at-a", "at-c tired", "at-a")], {"at-a"}, {"at-c"})
    r = Relaxed(task)
    by_name = {op.name: k for k, op in enumerate(r.operators)}
    walk = [by_name["walk-1"], by_name["walk-2"]]
    assert eliminate(r, walk) == walk  # no step is redundant
    assert [r.operators[k].name for k in shortcut(r, walk)] == ["jump"]


def test_the_neighbourhood_search_finds_a_shorter_way_off_the_plan() -> None:
    # Four balls, two grippers: the plan found carries a ball on its own on some trip;
    # carrying two (states two steps off the plan) saves a return trip.
    task = pddl_task("gripper", 1)
    r = Relaxed(task)
    raw = ff(task, improve=False).plan
    assert raw is not None and len(raw) > SHORTEST["gripper", 1]
    by_name = {op.name: k for k, op in enumerate(r.operators)}
    path = [by_name[op.name] for op in raw.operators]
    assert len(shortcut(r, eliminate(r, path))) == len(path)  # neither helps here
    found = neighbourhood(r, path, 2, [10_000], {})
    assert found is not None and len(found) < len(path)
    assert task.simulate([r.operators[k] for k in found])
    assert neighbourhood(r, path, 2, [10], {}) is None  # out of budget
    assert len(shorten(r, path)) == SHORTEST["gripper", 1]
    assert shorten(r, path, budget=0) == shortcut(r, eliminate(r, path))
