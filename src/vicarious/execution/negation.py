"""Negative preconditions read from demonstrations (beyond CH §3.3): what a step undid."""

from __future__ import annotations

from collections.abc import Sequence

from vicarious.perception import named_colours
from vicarious.planning import Operator, with_negative_preconditions

__all__ = ["negative_preconditions_of"]


#: Clear-X says whether X can be picked up (spec §2.1): where X's neighbours stand, which
#: a robot driving away does not change.
_CLEAR = "Clear-"


def negative_preconditions_of(
    operators: Sequence[Operator], demonstration: Sequence[object]
) -> tuple[tuple[Operator, ...], frozenset[str]]:
    """Operators that need false what the step before them made false [B] (``observe``).

    CH §3.3 reads only what holds at a segment's start. But a demonstrator that makes a
    condition false and then goes on shows that the next step starts from its being
    false: Pull-Away takes red away from green (Near-Green false) before Drop-Red sets
    it down. So operator k's negative preconditions are the delete list of operator
    k − 1 when both come from the same demonstration (``demonstration[k]`` says which).
    They are compiled into ``Not-c`` facts (``planning.with_negative_preconditions``):
    every operator that deletes such a c adds ``Not-c``, so its step is expected to
    make c false as the demonstrator did.

    What a step made false is its delete list, preconditions − effects, with one
    exception: a ``Clear-X`` that ends false when no effect is about X any more, X
    having left the perception radius, was not made false. It is a property of the
    place X stands in and stays what it was; deleting it would have Pull-Away undo the
    Clear-Green that Pickup-Red brought about.

    Returns:
        The compiled operators and the negated conditions (``Observed.negated``).
    """
    ops = []
    for op in operators:
        about = frozenset().union(*(named_colours(c) for c in op.add))
        unseen = {c for c in op.delete if c.startswith(_CLEAR) and not named_colours(c) & about}
        ops.append(Operator(op.name, op.pre, op.add, op.delete - unseen))
    negative = {
        op.name: prev.delete
        for prev, op, a, b in zip(ops, ops[1:], demonstration, demonstration[1:], strict=False)
        if a == b and prev.delete
    }
    return with_negative_preconditions(ops, negative)
