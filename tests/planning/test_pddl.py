"""PDDL out (pyperplan solves, unified-planning validates), PDDL in (benchmarks), bad input."""

from __future__ import annotations

import subprocess
import sys
from pathlib import Path

import pytest

from vicarious.planning import (
    Operator,
    PDDLError,
    PlanningError,
    Task,
    export_pddl,
    load_pddl,
    parse_plan_text,
    plan_text,
    regression_plan,
    sanitise,
    search,
)

DATA = Path(__file__).resolve().parents[2] / "data" / "pddl"
GOAL = {"Near-GreenBlue-Collection"}
SMALL = [("blocks", 1), ("blocks", 2), ("blocks", 3), ("gripper", 1)]
ALL = [("blocks", k) for k in range(1, 13)] + [("gripper", k) for k in range(1, 5)]


def _paths(domain: str, k: int) -> tuple[Path, Path]:
    return DATA / domain / "domain.pddl", DATA / domain / f"task{k:02d}.pddl"


def test_sanitise() -> None:
    assert sanitise("Near-Green") == "near-green"
    assert sanitise("Near-GreenBlue-Collection") == "near-greenblue-collection"
    assert sanitise("Op0") == "op0"
    assert sanitise("3 things") == "c-3-things"


def test_export_solved_by_pyperplan_is_valid(figure7: list[Operator], tmp_path: Path) -> None:
    domain, problem, exported = export_pddl(figure7, (), GOAL, domain="ch-figure7")
    assert exported is not None
    (tmp_path / "domain.pddl").write_text(domain)
    (tmp_path / "problem.pddl").write_text(problem)
    # The export parses back in unified-planning, into the same operators.
    back = load_pddl(tmp_path / "domain.pddl", tmp_path / "problem.pddl")
    assert set(back.task.operators) == set(exported.task.operators)
    # An independent planner (pyperplan's breadth-first search, its default) solves it.
    subprocess.run(
        [sys.executable, "-m", "pyperplan", "domain.pddl", "problem.pddl"],
        cwd=tmp_path,
        check=True,
        capture_output=True,
        timeout=120,
    )
    names = parse_plan_text((tmp_path / "problem.pddl.soln").read_text())
    assert names == ["op0", "op1", "op2", "op3"]
    # The plan is valid for our operators: by unified-planning's validator, and by ours.
    assert exported.validate(names)
    assert back.task.simulate(back.operators_for(names))
    ours = {sanitise(op.name): op for op in figure7}
    assert Task.of(figure7, (), GOAL).simulate([ours[n] for n in names])
    assert not exported.validate(names[1:])


CASES = [(d, k, n) for d, k in SMALL for n in ("gbfs", "ida")] + [
    # The faithful DFID (D_max = 12) only gets through the 6-step tasks in seconds.
    ("blocks", 1, "dfid"),
    ("blocks", 3, "dfid"),
]


@pytest.mark.parametrize(("domain", "k", "name"), CASES)
def test_our_plans_validate_on_small_benchmarks(domain: str, k: int, name: str) -> None:
    task = load_pddl(*_paths(domain, k))
    out = search(task.task, name, time_limit=20)
    assert out.plan is not None, f"{name} found no plan on {domain} task{k:02d}"
    assert task.validate(out.plan.operators)
    assert task.task.simulate(out.plan.operators)
    assert plan_text(out.plan.operators)[0].startswith("(")


#: IDA* with h_max times out on gripper task04, as docs/planning.md reports; strict, so a
#: faster IDA* shows up as a failure to update the docs.
_IDA_GRIPPER4 = pytest.mark.xfail(strict=True, reason="IDA* times out on gripper task04")
STRONG = [
    pytest.param(d, k, n, marks=_IDA_GRIPPER4) if (n, d, k) == ("ida", "gripper", 4) else (d, k, n)
    for n in ("gbfs", "ida")
    for d, k in ALL
]


@pytest.mark.slow
@pytest.mark.parametrize(("domain", "k", "name"), STRONG)
def test_strong_searches_solve_every_benchmark_within_60s(domain: str, k: int, name: str) -> None:
    task = load_pddl(*_paths(domain, k))
    out = search(task.task, name, time_limit=60)
    assert out.plan is not None and not out.timed_out
    assert task.validate(out.plan.operators)


def test_import_names_and_plan_form() -> None:
    task = load_pddl(*_paths("blocks", 1))
    assert "pick-up a" in {op.name for op in task.task.operators}
    assert "handempty" in task.task.init
    plan = regression_plan(task.task)
    assert plan is not None and len(plan) == 6
    assert all(line.startswith("(") and line.endswith(")") for line in plan_text(plan.operators))


def test_malformed_pddl_names_file_and_line(tmp_path: Path) -> None:
    domain, problem = _paths("blocks", 1)
    bad = tmp_path / "domain.pddl"
    bad.write_text(domain.read_text()[:-40])
    with pytest.raises(PDDLError, match=r"domain\.pddl: line \d+"):
        load_pddl(bad, problem)
    badp = tmp_path / "task.pddl"
    badp.write_text(problem.read_text().replace("(:goal", "(:goal (", 1))
    with pytest.raises(PDDLError, match=r"task\.pddl: line \d+"):
        load_pddl(domain, badp)
    typo = tmp_path / "typo.pddl"
    typo.write_text(
        domain.read_text().replace(
            "(holding ?x)))\n\n  (:action put-down", "(holdin ?x)))\n\n  (:action put-down"
        )
    )
    with pytest.raises(
        PDDLError, match=r"typo\.pddl: line 2\d: predicate 'holdin' is not declared"
    ):
        load_pddl(typo, problem)
    with pytest.raises(PDDLError, match="cannot read"):
        load_pddl(tmp_path / "missing.pddl", problem)


def test_a_problem_of_another_domain_and_an_untyped_object_are_named(tmp_path: Path) -> None:
    domain, problem = _paths("blocks", 1)
    other = tmp_path / "other.pddl"
    other.write_text(problem.read_text().replace("(:domain BLOCKS)", "(:domain gripper)"))
    with pytest.raises(PDDLError, match=r"other\.pddl: its :domain is 'gripper', but .* 'blocks'"):
        load_pddl(domain, other)
    untyped = tmp_path / "untyped.pddl"
    untyped.write_text(problem.read_text().replace("D B A C - block", "D B A C"))
    with pytest.raises(PDDLError, match=r"untyped\.pddl: 'object' is not declared"):
        load_pddl(domain, untyped)


def test_a_domain_name_written_with_underscores_is_the_same_name(tmp_path: Path) -> None:
    # unified-planning writes grid-visit-all as grid_visit_all (AMLGym's problems).
    domain, problem = _paths("gripper", 1)
    hyphens = tmp_path / "domain.pddl"
    hyphens.write_text(domain.read_text().replace("(domain gripper-strips)", "(domain grip-x)"))
    renamed = tmp_path / "problem.pddl"
    renamed.write_text(problem.read_text().replace("(:domain gripper-strips)", "(:domain GRIP_X)"))
    assert load_pddl(hyphens, renamed).task.operators


def test_unsupported_features_are_named(tmp_path: Path) -> None:
    domain, problem = _paths("blocks", 1)
    neg = tmp_path / "neg.pddl"
    neg.write_text(
        domain.read_text()
        .replace(":strips :typing", ":strips :typing :negative-preconditions")
        .replace(
            "(and (clear ?x) (ontable ?x) (handempty))",
            "(and (clear ?x) (not (ontable ?x)) (handempty))",
        )
    )
    with pytest.raises(PDDLError, match="unsupported PDDL features NEGATIVE_CONDITIONS"):
        load_pddl(neg, problem)


def test_empty_goal_and_name_clash(tmp_path: Path) -> None:
    domain, problem = _paths("blocks", 1)
    empty = tmp_path / "empty.pddl"
    text = problem.read_text()
    empty.write_text(text[: text.index("(:goal")] + "(:goal (and)))")
    with pytest.raises(PlanningError, match="goal is empty"):
        load_pddl(domain, empty)
    clash = [Operator("Op0", frozenset(), frozenset({"Near Green", "near-green"}))]
    with pytest.raises(PlanningError, match="both become 'near-green'"):
        export_pddl(clash, (), {"near-green"})
