"""CH §4.4's planning task as data: Figure 7's operators, the goal, the two demonstrations.

Shared by the experiments that learn from CH's demonstrators (``ch-planning-operators``,
``full-planning``) and by ``vicarious demo`` and ``vicarious learn``, so that none of them
reads another's module.
"""

from __future__ import annotations

import itertools
from collections.abc import Iterable

from vicarious.behaviours import scenario, scenario_seeds
from vicarious.demonstration import Trace, record
from vicarious.errors import ConfigError
from vicarious.planning import Operator
from vicarious.world import Colour

__all__ = [
    "COLOURS",
    "FIGURE7",
    "GOAL",
    "distinct_plans",
    "figure7_operators",
    "implied_aside",
    "matches_figure7",
    "record_demonstration",
    "segments_from_trace",
]

#: CH Figure 7: (demonstrator's step, imitator's name, preconditions, effects).
FIGURE7: tuple[tuple[str, str, tuple[str, ...], tuple[str, ...]], ...] = (
    ("Go-Green", "Op0", (), ("Nextto-Green", "Facing-Green", "Clear-Green")),
    ("Pickup-Green", "Op1", ("Nextto-Green", "Facing-Green", "Clear-Green"), ("Holding-Green",)),
    ("Go-Blue", "Op2", ("Holding-Green",), ("Holding-Green", "Near-Blue", "Clear-Blue")),
    (
        "Drop-Green",
        "Op3",
        ("Holding-Green", "Near-Blue", "Clear-Blue"),
        ("Nextto-Green", "Facing-Green", "Clear-Green", "Clear-Blue", "Near-GreenBlue-Collection"),
    ),
    (
        "Go-Red",
        "Op4",
        (),
        ("Near-Green", "Nextto-Red", "Facing-Red", "Clear-Red", "Near-GreenRed-Collection"),
    ),
    (
        "Pickup-Red",
        "Op5",
        ("Near-Green", "Nextto-Red", "Facing-Red", "Clear-Red", "Near-GreenRed-Collection"),
        ("Near-Green", "Holding-Red", "Clear-Green"),
    ),
    ("Pull-Away", "Op6", ("Near-Green", "Holding-Red", "Clear-Green"), ("Holding-Red",)),
    ("Drop-Red", "Op7", ("Holding-Red",), ("Nextto-Red", "Facing-Red", "Clear-Red")),
    (
        "Go-Green",
        "Op8",
        ("Nextto-Red", "Facing-Red"),
        ("Nextto-Green", "Facing-Green", "Clear-Green"),
    ),
)

#: The goal of CH §4.4, green next to blue: the condition only Op3 adds.
GOAL = frozenset({"Near-GreenBlue-Collection"})

_COLOURS = ("Green", "Red", "Blue")

#: The colours the full-planning modules sense (CH §4.4's three blocks).
COLOURS = (Colour.GREEN, Colour.RED, Colour.BLUE)


def figure7_operators() -> list[Operator]:
    """Figure 7 read as spec §7 says: add = effects, delete = preconditions − effects."""
    out = []
    for _, name, pre, eff in FIGURE7:
        p, e = frozenset(pre), frozenset(eff)
        out.append(Operator(name, p, e, p - e))
    return out


def segments_from_trace(
    trace: Trace, boundaries: Iterable[int]
) -> list[tuple[frozenset[str], frozenset[str]]]:
    """(start state, end state) of each segment: segment k runs from b_k to b_{k+1} − 1.

    The boundaries may come from any segmenter (frames where a segment starts, as
    ``Trace.boundaries()`` gives them); the first segment starts at frame 0.

    Raises:
        ConfigError: for boundaries outside the trace or not increasing.
    """
    given = [int(b) for b in boundaries]
    starts = [0, *(b for b in given if b != 0)]
    if any(b <= a for a, b in itertools.pairwise(starts)) or starts[-1] >= len(trace):
        raise ConfigError(
            f"segment boundaries {given} are not increasing frames of a {len(trace)}-frame trace"
        )
    ends = [s - 1 for s in starts[1:]] + [len(trace) - 1]
    return [
        (trace.conditions_at(s), trace.conditions_at(e)) for s, e in zip(starts, ends, strict=True)
    ]


def implied_aside(conds: frozenset[str]) -> frozenset[str]:
    return frozenset(
        c for c in conds if not any(c == f"Near-{x}" and f"Nextto-{x}" in conds for x in _COLOURS)
    )


def matches_figure7(op: Operator, row: int) -> bool:
    """Whether ``op`` equals Figure 7's row ``row``, Near-X entries implied by Nextto-X aside."""
    _, _, pre, eff = FIGURE7[row]
    return (implied_aside(op.pre), implied_aside(op.add)) == (frozenset(pre), frozenset(eff))


def record_demonstration(name: str, seed: int) -> Trace:
    sc = scenario(name)
    rng, world_seed = scenario_seeds(seed)
    return record(
        sc.scene(rng), sc.demonstrator(), seed=world_seed, max_steps=sc.max_steps, scenario=name
    )


def distinct_plans(plans: tuple[tuple[str, ...], ...]) -> list[tuple[str, ...]]:
    """The plans with consecutive repeats (retries of the same plan) folded together."""
    out: list[tuple[str, ...]] = []
    for plan in plans:
        if not out or out[-1] != plan:
            out.append(plan)
    return out
