"""Shared planning fixtures: CH Figure 7's nine operators, copied from the paper."""

from __future__ import annotations

import pytest

from vicarious.planning import Operator

#: CH Figure 7 (imitator's name, preconditions, effects), verbatim from the paper.
FIGURE7_ROWS = (
    ("Op0", "", "Nextto-Green Facing-Green Clear-Green"),
    ("Op1", "Nextto-Green Facing-Green Clear-Green", "Holding-Green"),
    ("Op2", "Holding-Green", "Holding-Green Near-Blue Clear-Blue"),
    (
        "Op3",
        "Holding-Green Near-Blue Clear-Blue",
        "Nextto-Green Facing-Green Clear-Green Clear-Blue Near-GreenBlue-Collection",
    ),
    ("Op4", "", "Near-Green Nextto-Red Facing-Red Clear-Red Near-GreenRed-Collection"),
    (
        "Op5",
        "Near-Green Nextto-Red Facing-Red Clear-Red Near-GreenRed-Collection",
        "Near-Green Holding-Red Clear-Green",
    ),
    ("Op6", "Near-Green Holding-Red Clear-Green", "Holding-Red"),
    ("Op7", "Holding-Red", "Nextto-Red Facing-Red Clear-Red"),
    ("Op8", "Nextto-Red Facing-Red", "Nextto-Green Facing-Green Clear-Green"),
)


@pytest.fixture
def figure7() -> list[Operator]:
    """The nine operators, read as spec §7 says: add = effects, delete = pre − effects."""
    ops = []
    for name, pre, eff in FIGURE7_ROWS:
        p, e = frozenset(pre.split()), frozenset(eff.split())
        ops.append(Operator(name, p, e, p - e))
    return ops
