"""The plain-Python PDDL reader against unified-planning's reader and grounder."""

from __future__ import annotations

import subprocess
import sys
from pathlib import Path

import pytest

from vicarious.planning import PDDLError, PlanningError, load_pddl
from vicarious.planning.pddl import load_pddl_unified_planning

DATA = Path(__file__).resolve().parents[2] / "data" / "pddl"
ALL = [("blocks", k) for k in range(1, 13)] + [("gripper", k) for k in range(1, 5)]


@pytest.mark.parametrize(("domain", "k"), ALL)
def test_the_same_task_as_unified_planning_grounds(domain: str, k: int) -> None:
    paths = DATA / domain / "domain.pddl", DATA / domain / f"task{k:02d}.pddl"
    ours, theirs = load_pddl(*paths).task, load_pddl_unified_planning(*paths).task
    assert ours.operators == theirs.operators  # the same operators, in the same order
    assert (ours.init, ours.goal, ours.name) == (theirs.init, theirs.goal, theirs.name)


def test_a_read_task_validates_through_unified_planning_when_asked() -> None:
    task = load_pddl(DATA / "blocks" / "domain.pddl", DATA / "blocks" / "task01.pddl")
    assert task.problem is None  # not read with unified-planning yet
    plan = ["pick-up b", "stack b a", "pick-up c", "stack c b", "pick-up d", "stack d c"]
    assert task.validate(plan) and not task.validate(plan[1:])


def test_validation_finds_lifted_actions_by_name_without_grounding() -> None:
    task = load_pddl(DATA / "gripper" / "domain.pddl", DATA / "gripper" / "task01.pddl")
    assert task.validate(["PICK ball1 rooma right"]) is False  # applicable, goal not reached
    assert task.validate(["pick rooma ball1 right"]) is False  # objects of the wrong types
    assert task.actions == {}  # nothing was grounded
    with pytest.raises(PlanningError, match="no object 'roomz'"):
        task.validate(["pick ball1 roomz right"])
    with pytest.raises(PlanningError, match="no action called 'fly ball1'"):
        task.validate(["fly ball1"])
    with pytest.raises(PlanningError, match="no action called 'move rooma'"):
        task.validate(["move rooma"])  # one argument short


def test_reading_a_task_loads_no_unified_planning() -> None:
    probe = (
        "import sys\n"
        "from vicarious.planning import load_pddl, search\n"
        f"t = load_pddl({str(DATA / 'gripper' / 'domain.pddl')!r}, "
        f"{str(DATA / 'gripper' / 'task01.pddl')!r})\n"
        "assert search(t.task, 'gbfs').plan is not None\n"
        "print(sorted(m for m in ('unified_planning', 'numpy') if m in sys.modules))\n"
    )
    done = subprocess.run(
        [sys.executable, "-c", probe], capture_output=True, text=True, check=True, timeout=60
    )
    assert done.stdout.strip() == "[]"


def test_a_goal_without_a_condition_is_named(tmp_path: Path) -> None:
    problem = tmp_path / "p.pddl"
    problem.write_text("(define (problem p) (:domain blocks) (:objects a - block)\n(:goal))")
    with pytest.raises(PDDLError, match=r"p\.pddl: line 2: \(:goal …\) takes one condition"):
        load_pddl(DATA / "blocks" / "domain.pddl", problem)


@pytest.mark.parametrize(
    ("text", "says"),
    [
        ("(define (domain d) (:predicates (p))", r"line 1: this '\(' is never closed"),
        ("(define (domain d)) (p)", "line 1: text after the definition"),
        ("(define (domain d) (:predicates (p)) (:action a :effect (q)))", "'q' is not declared"),
        ("(define (domain d) (:predicates (p ?x)) (:action a :effect (p)))", "takes 1 argument"),
        ("(p)", "not a PDDL definition"),
    ],
)
def test_malformed_domains_are_named_with_the_line(tmp_path: Path, text: str, says: str) -> None:
    domain = tmp_path / "d.pddl"
    domain.write_text(text)
    problem = tmp_path / "p.pddl"
    problem.write_text("(define (problem p) (:domain d) (:init) (:goal (p)))")
    with pytest.raises(PDDLError, match=says):
        load_pddl(domain, problem)
