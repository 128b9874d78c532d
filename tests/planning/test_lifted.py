"""The lifted learner: AMLGym's samples learned exactly, ambiguity, constants, bad input."""

from __future__ import annotations

import re
from pathlib import Path

import pytest

from vicarious.planning import (
    LiftedOperatorLearner,
    PDDLError,
    load_pddl,
    parse_signatures,
    parse_trace,
    read_signatures,
    read_traces,
    search,
)

DATA = Path(__file__).resolve().parents[2] / "data" / "amlgym"


def _learn(domain: str) -> LiftedOperatorLearner:
    folder = DATA / domain
    return LiftedOperatorLearner(read_signatures(folder / "domain.pddl")).fit(
        read_traces(folder / "traces")
    )


@pytest.mark.parametrize("domain", ["blocksworld", "grippers"])
def test_amlgym_samples_are_learned_exactly(domain: str, tmp_path: Path) -> None:
    """Grounded on a solving problem, every learned operator is the reference's."""
    learned = tmp_path / "learned.pddl"
    learned.write_text(_learn(domain).domain_)
    (problem,) = sorted((DATA / domain / "problems").iterdir())[:1]
    ours = load_pddl(learned, problem).task
    reference = load_pddl(DATA / domain / "domain.pddl", problem).task
    assert {(o.name, o.pre, o.add, o.delete) for o in ours.operators} == {
        (o.name, o.pre, o.add, o.delete) for o in reference.operators
    }


def test_learned_domain_plans_valid_under_the_reference(tmp_path: Path) -> None:
    learned = tmp_path / "learned.pddl"
    learned.write_text(_learn("blocksworld").domain_)
    for problem in sorted((DATA / "blocksworld" / "problems").iterdir()):
        plan = search(load_pddl(learned, problem).task, "ff", time_limit=30.0).plan
        assert plan is not None
        reference = load_pddl(DATA / "blocksworld" / "domain.pddl", problem).task
        assert reference.simulate([reference.operator(op.name) for op in plan.operators])


def test_learning_is_deterministic_and_counts_what_it_saw() -> None:
    first, second = _learn("grippers"), _learn("grippers")
    assert first.domain_ == second.domain_
    assert first.traces_ == 10
    assert first.transitions_ == sum(a.observed for a in first.actions_)
    assert [op.name for op in first.operators_] == [
        "move ?r ?from ?to",
        "pick ?r ?obj ?room ?g",
        "drop ?r ?obj ?room ?g",
    ]


SIGNATURES = """(define (domain d) (:requirements :strips :typing)
  (:types room ball)
  (:constants home - room)
  (:predicates (at ?b - ball ?r - room) (robot ?r - room) (seen ?r - room) (lit ?r - room))
  (:action move :parameters (?from ?to - room))
  (:action fetch :parameters (?b - ball))
  (:action idle :parameters ()))"""


def _fit(*traces: str) -> LiftedOperatorLearner:
    sig = parse_signatures(SIGNATURES)
    return LiftedOperatorLearner(sig).fit(parse_trace(t, f"t{k}") for k, t in enumerate(traces))


def _action(learner: LiftedOperatorLearner, name: str) -> dict[str, set[tuple[str, ...]]]:
    (action,) = [a for a in learner.actions_ if a.name == name]
    return {"pre": set(action.pre), "add": set(action.add), "delete": set(action.delete)}


def test_an_object_in_two_positions_is_told_apart_by_other_applications() -> None:
    # move(r1, r1) adds and deletes nothing visible; move(r1, r2) tells ?from from ?to.
    same = (
        "(:trajectory (:state (robot r1) (seen r1)) (:action (move r1 r1)) "
        "(:state (robot r1) (seen r1)))"
    )
    apart = (
        "(:trajectory (:state (robot r1) (seen r1)) (:action (move r1 r2)) "
        "(:state (robot r2) (seen r1) (seen r2)))"
    )
    move = _action(_fit(same, apart), "move")
    assert move["add"] == {("robot", "?to"), ("seen", "?to")}
    # The delete holds after move(r1, r1) only because the add of the same atom wins.
    assert move["delete"] == {("robot", "?from")}
    # seen ?from is implied by robot ?from in every state (both fluents): dropped.
    assert move["pre"] == {("robot", "?from")}


def test_constants_lift_to_themselves() -> None:
    trace = (
        "(:trajectory (:state (at b1 home) (robot home)) (:action (fetch b1)) "
        "(:state (robot home)))"
    )
    fetch = _action(_fit(trace), "fetch")
    assert fetch["pre"] == {("at", "?b", "home"), ("robot", "home")}
    assert fetch["delete"] == {("at", "?b", "home")}


def test_an_unobserved_action_keeps_every_literal_and_changes_nothing() -> None:
    trace = "(:trajectory (:state (robot home)) (:action (idle)) (:state (robot home)))"
    learner = _fit(trace)
    (move,) = [a for a in learner.actions_ if a.name == "move"]
    assert (move.observed, move.add, move.delete) == (0, (), ())
    # SAM's safe rule: nothing refuted any literal over ?from, ?to and the constant home.
    assert move.pre == tuple(
        (p, t) for p in ("robot", "seen", "lit") for t in ("home", "?from", "?to")
    )
    assert "(:action move\n    :parameters (?from - room ?to - room)\n" in learner.domain_
    # Written with a no-op effect: unified-planning drops an empty :effect, which Fast
    # Downward's translator then rejects.
    assert "    :effect (and (robot home)))" in learner.domain_
    op = move.operator()
    assert op.apply(op.pre) == op.pre


def test_negative_preconditions_only_when_the_signatures_declare_them() -> None:
    trace = "(:trajectory (:state (robot r1)) (:action (move r1 r2)) (:state (robot r2) (lit r2)))"
    assert not any(a.neg_pre for a in _fit(trace).actions_)
    sig = parse_signatures(
        SIGNATURES.replace(":strips :typing", ":strips :typing :negative-preconditions")
    )
    learner = LiftedOperatorLearner(sig).fit([parse_trace(trace, "t")])
    (move,) = [a for a in learner.actions_ if a.name == "move"]
    assert ("lit", "?to") in move.neg_pre and ("robot", "?to") in move.neg_pre
    assert "(not (lit ?to))" in learner.domain_
    assert ":negative-preconditions" in learner.domain_


@pytest.mark.parametrize(
    ("trace", "message"),
    [
        (
            "(:trajectory (:state (flying r1)) (:action (idle)) (:state))",
            "t0: state 0: predicate 'flying' is not in the signatures",
        ),
        (
            "(:trajectory (:state) (:action (idle)) (:state (robot r1 r2)))",
            "t0: state 1: predicate 'robot' takes 1 argument(s), got 2",
        ),
        (
            "(:trajectory (:state) (:action (move r1)) (:state))",
            "t0: step 1: action 'move' takes 2 argument(s), got 1",
        ),
        (
            "(:trajectory (:state) (:action (jump r1)) (:state))",
            "t0: step 1: action 'jump' is not in the signatures",
        ),
    ],
)
def test_bad_traces_name_the_file_and_the_step(trace: str, message: str) -> None:
    with pytest.raises(PDDLError, match="^" + re.escape(message)):
        _fit(trace)
