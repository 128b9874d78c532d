"""The forward greedy best-first search with h_FF and preferred operators (``ff``)."""

from __future__ import annotations

import os
import subprocess
import sys

import pytest

from small_tasks import ALL, CORRIDOR, DATA, SHORTEST, op, pddl_task
from vicarious.planning import Operator, PlanningError, Task
from vicarious.planning.forward import ff
from vicarious.planning.search import SEARCHES, ida, search

VARIANTS = [pytest.param(True, id="lazy"), pytest.param(False, id="eager")]


@pytest.mark.parametrize("lazy", VARIANTS)
@pytest.mark.parametrize(("domain", "k"), ALL)
def test_plans_are_valid_on_every_task(domain: str, k: int, lazy: bool) -> None:
    task = pddl_task(domain, k)
    out = ff(task, lazy=lazy)
    assert out.plan is not None and not out.timed_out
    assert task.simulate(out.plan.operators)
    assert out.plan.search == "ff" and out.stats.bound == len(out.plan)
    assert out.stats.expansions > 0 and out.stats.generated >= out.stats.expansions
    # Shortened within the neighbourhood budget, every one of these plans is shortest.
    assert len(out.plan) == SHORTEST[domain, k]


def test_shortest_plans_on_tiny_tasks(figure7: list[Operator]) -> None:
    plan = ff(Task.of(figure7, (), {"Near-GreenBlue-Collection"})).plan
    assert plan is not None and plan.names == ("Op0", "Op1", "Op2", "Op3")
    corridor = ff(Task.of(CORRIDOR, {"at-a"}, {"at-d"})).plan
    assert corridor is not None and len(corridor) == 3
    blocks = pddl_task("blocks", 1)
    shortest = ida(blocks).plan
    found = ff(blocks).plan
    assert shortest is not None and found is not None and len(found) == len(shortest) == 6


def test_a_goal_that_holds_at_the_start_needs_no_step() -> None:
    out = ff(Task.of(CORRIDOR, {"at-d"}, {"at-d"}))
    assert out.plan is not None and len(out.plan) == 0 and out.stats.expansions == 0


@pytest.mark.parametrize("lazy", VARIANTS)
def test_the_time_limit_stops_the_search(lazy: bool) -> None:
    out = ff(pddl_task("gripper", 4), time_limit=0.0, lazy=lazy)
    assert out.plan is None and out.timed_out


@pytest.mark.parametrize("lazy", VARIANTS)
def test_max_depth_bounds_the_plan_length(lazy: bool) -> None:
    task = pddl_task("blocks", 1)  # shortest plan: 6 steps
    for bound in (0, 5):
        out = ff(task, max_depth=bound, lazy=lazy)
        assert out.plan is None and not out.timed_out
    out = ff(task, max_depth=6, lazy=lazy)
    assert out.plan is not None and len(out.plan) <= 6 and task.simulate(out.plan.operators)
    with pytest.raises(PlanningError, match="below zero"):
        ff(task, max_depth=-1)


def test_the_same_plan_twice_and_under_another_hash_seed() -> None:
    task = pddl_task("blocks", 9)
    first, second = ff(task).plan, ff(task).plan
    assert first is not None and second is not None and first.names == second.names
    probe = (
        "from vicarious.planning import load_pddl, search\n"
        f"t = load_pddl({str(DATA / 'blocks' / 'domain.pddl')!r}, "
        f"{str(DATA / 'blocks' / 'task09.pddl')!r}).task\n"
        "print(search(t, 'ff').plan.names)\n"
    )
    runs = {
        subprocess.run(
            [sys.executable, "-c", probe],
            capture_output=True,
            text=True,
            check=True,
            timeout=60,
            env={**os.environ, "PYTHONHASHSEED": seed},
        ).stdout
        for seed in ("1", "2")
    }
    assert runs == {f"{first.names}\n"}


def test_a_goal_beyond_reach_is_reported_without_search() -> None:
    out = ff(Task.of(CORRIDOR, {"at-a"}, {"treasure"}))
    assert out.plan is None and not out.timed_out and out.stats.expansions == 0


@pytest.mark.parametrize("lazy", VARIANTS)
def test_an_unsolvable_task_is_searched_through(lazy: bool) -> None:
    # Relaxed, one step gives each goal fact; really, either step rules out the other.
    ops = [op("left", "here", "left-done", "here"), op("right", "here", "right-done", "here")]
    out = ff(Task.of(ops, {"here"}, {"left-done", "right-done"}), lazy=lazy)
    assert out.plan is None and not out.timed_out and out.stats.expansions >= 1


def test_registered_as_ff() -> None:
    task = pddl_task("gripper", 1)
    assert SEARCHES["ff"] is ff
    out = search(task, "ff", max_depth=40)
    assert out.plan is not None and task.simulate(out.plan.operators)
