"""Negative preconditions compiled into plain STRIPS facts.

A precondition "c must be false" has no place in the STRIPS operators of CH §3.3,
whose preconditions are all positive. The usual compilation (Gazen & Knoblock, 1997)
keeps every planner unchanged: each negated condition c gets a fact ``Not-c`` that
holds exactly when c does not; an operator that deletes c adds ``Not-c``, one that
adds c deletes it, and a state is completed with the ``Not-c`` of every negated c it
lacks. The regression planner, the monitor (success when every add effect holds) and
the repair (delete the effects never seen) then treat ``Not-c`` like any condition.
"""

from __future__ import annotations

from collections.abc import Iterable, Mapping

from vicarious.planning.strips import Operator, PlanningError, State, as_conditions

__all__ = ["NOT_PREFIX", "complete_state", "negation", "with_negative_preconditions"]

#: The prefix of a negation fact: ``Not-Near-Green`` holds when ``Near-Green`` does not.
NOT_PREFIX = "Not-"


def negation(condition: str) -> str:
    """The fact that holds exactly when ``condition`` does not."""
    return NOT_PREFIX + condition


def complete_state(state: State, negated: Iterable[str]) -> State:
    """``state`` with ``Not-c`` for every condition c of ``negated`` that it lacks."""
    return state | frozenset(negation(c) for c in negated if c not in state)


def with_negative_preconditions(
    operators: Iterable[Operator], negative: Mapping[str, Iterable[str]]
) -> tuple[tuple[Operator, ...], State]:
    """The operators with the negative preconditions ``negative`` compiled in.

    Args:
        operators: STRIPS operators (their delete lists say what they make false).
        negative: For an operator's name, the conditions that must be false before it.

    Returns:
        The compiled operators, in the same order, and the negated conditions (the
        ones ``complete_state`` must complete a state with).

    Raises:
        PlanningError: if ``negative`` names an operator that is not among
            ``operators``, or a condition that is already a negation fact.
    """
    ops = tuple(operators)
    names = {op.name for op in ops}
    unknown = set(negative) - names
    if unknown:
        raise PlanningError(
            f"negative preconditions for unknown operators {', '.join(sorted(unknown))}"
        )
    wanted = {
        name: as_conditions(conds, f"negative preconditions of {name}")
        for name, conds in negative.items()
    }
    negated = frozenset().union(*wanted.values())
    nested = sorted(c for c in negated if c.startswith(NOT_PREFIX))
    if nested:
        raise PlanningError(f"cannot negate a negation fact: {', '.join(nested)}")
    compiled = []
    for op in ops:
        pre = op.pre | {negation(c) for c in wanted.get(op.name, frozenset())}
        add = op.add | {negation(c) for c in negated & op.delete}
        delete = op.delete | {negation(c) for c in negated & op.add}
        compiled.append(Operator(op.name, pre, add, delete))
    return tuple(compiled), negated
