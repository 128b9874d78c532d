"""The sufficient test that a learned action keeps an implication between two literals."""

from __future__ import annotations

from vicarious.planning.invariants import ActionModel, Invariants
from vicarious.planning.signatures import parse_signatures
from vicarious.planning.traces import Atom

SIGNATURES = parse_signatures(
    """(define (domain d) (:requirements :strips :typing)
  (:types car place)
  (:constants home - place)
  (:predicates (at ?c - car ?p - place) (behind ?c ?d - car) (clear ?c - car)
               (robot ?p - place) (seen ?p - place))
  (:action go :parameters (?from ?to - place))
  (:action stack :parameters (?c ?d - car))
  (:action park :parameters (?c - car)))"""
)


def _atoms(*texts: str) -> frozenset[Atom]:
    return frozenset(tuple(t.split()) for t in texts)


def _model(
    params: str, pre: tuple[str, ...], add: tuple[str, ...], delete: tuple[str, ...]
) -> ActionModel:
    typed = tuple(tuple(p.split(":")) for p in params.split())
    return (typed, _atoms(*pre), _atoms(*add), _atoms(*delete))  # type: ignore[return-value]


GO = _model(
    "?from:place ?to:place",
    ("robot ?from", "seen ?from"),
    ("robot ?to", "seen ?to"),
    ("robot ?from",),
)
#: Puts ?c behind ?d, which is then no longer clear; ?c and ?d may be one car.
STACK = _model("?c:car ?d:car", ("clear ?c", "clear ?d"), ("behind ?c ?d",), ("clear ?d",))


def test_an_add_that_brings_its_conclusion_keeps_the_implication() -> None:
    # Wherever the robot is, it has been: go adds both.
    invariants = Invariants(SIGNATURES, {"go": GO})
    assert invariants.preserved(("robot", "?p"), ("seen", "?p"), {"?p": "place"})


def test_a_delete_that_may_hit_the_conclusion_breaks_it() -> None:
    # behind ?c ?d → clear ?c holds in states where no car is stacked twice, but
    # stack ?c ?c (one car in both places) makes behind c c true and clear c false.
    invariants = Invariants(SIGNATURES, {"stack": STACK})
    kinds = {"?x": "car", "?y": "car"}
    assert not invariants.preserved(("behind", "?x", "?y"), ("clear", "?x"), kinds)


def test_an_action_that_touches_neither_literal_keeps_it() -> None:
    invariants = Invariants(SIGNATURES, {"go": GO})
    kinds = {"?x": "car", "?y": "car"}
    assert invariants.preserved(("behind", "?x", "?y"), ("clear", "?x"), kinds)


def test_a_conclusion_deleted_with_its_premise_keeps_it() -> None:
    reset = _model("?p:place", ("robot ?p", "seen ?p"), (), ("robot ?p", "seen ?p"))
    invariants = Invariants(SIGNATURES, {"reset": reset})
    assert invariants.preserved(("robot", "?p"), ("seen", "?p"), {"?p": "place"})


def test_a_premise_that_an_add_may_restore_is_unsure() -> None:
    # leave ?from ?to deletes robot and seen at ?from, but adds robot ?to, which is
    # robot ?from when the two are one place.
    leave = _model(
        "?from:place ?to:place",
        ("robot ?from", "seen ?from"),
        ("robot ?to", "seen ?to"),
        ("robot ?from", "seen ?from"),
    )
    invariants = Invariants(SIGNATURES, {"leave": leave})
    assert not invariants.preserved(("robot", "?p"), ("seen", "?p"), {"?p": "place"})


def test_a_parameter_that_may_be_a_constant_is_unsure() -> None:
    # go ?from ?to adds robot ?to, which is robot home when ?to is home: the test
    # cannot tell whether seen home follows, so it says no.
    only_robot = _model("?from:place ?to:place", ("robot ?from",), ("robot ?to",), ("robot ?from",))
    invariants = Invariants(SIGNATURES, {"go": only_robot})
    assert not invariants.preserved(("robot", "home"), ("seen", "home"), {})
