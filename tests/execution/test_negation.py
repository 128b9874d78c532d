"""Negative preconditions read from demonstrations: what the step before made false."""

from __future__ import annotations

from vicarious.execution import negative_preconditions_of
from vicarious.planning import Operator

# Figure 7's Pickup-Red, Pull-Away and Drop-Red, with STRIPS delete lists.
PICKUP_RED = Operator(
    "Op0",
    frozenset({"Near-Green", "Nextto-Red"}),
    frozenset({"Near-Green", "Holding-Red", "Clear-Green"}),
    frozenset({"Nextto-Red"}),
)
PULL_AWAY = Operator(
    "Op1",
    frozenset({"Near-Green", "Holding-Red", "Clear-Green"}),
    frozenset({"Holding-Red"}),
    frozenset({"Near-Green", "Clear-Green"}),
)
DROP_RED = Operator(
    "Op2", frozenset({"Holding-Red"}), frozenset({"Nextto-Red"}), frozenset({"Holding-Red"})
)


def test_an_operator_needs_false_what_the_step_before_it_made_false() -> None:
    ops, negated = negative_preconditions_of([PICKUP_RED, PULL_AWAY, DROP_RED], [1, 1, 1])
    pickup, pull, drop = ops
    assert "Not-Near-Green" in pickup.delete  # it adds Near-Green
    assert drop.pre == {"Holding-Red", "Not-Near-Green"}
    assert pull.pre == PULL_AWAY.pre | {"Not-Nextto-Red"}
    # Pull-Away is expected to take red away from green ...
    assert "Not-Near-Green" in pull.add
    # ... but not to undo Clear-Green: green is out of sight at its end, not made unclear.
    assert "Clear-Green" not in pull.delete
    assert "Near-Green" in pull.delete
    assert negated == {"Near-Green", "Nextto-Red"}
    # Steps of different demonstrations are not read against each other.
    ops, negated = negative_preconditions_of([PICKUP_RED, PULL_AWAY, DROP_RED], [1, 2, 2])
    assert ops[1].pre == PULL_AWAY.pre and ops[2].pre == {"Holding-Red", "Not-Near-Green"}
