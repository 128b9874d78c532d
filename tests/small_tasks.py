"""Small STRIPS tasks shared by the forward-search, relaxation and shortening tests."""

from __future__ import annotations

from pathlib import Path

from vicarious.planning import Operator, Task, load_pddl

DATA = Path(__file__).resolve().parents[1] / "data" / "pddl"
ALL = [("blocks", k) for k in range(1, 13)] + [("gripper", k) for k in range(1, 5)]
#: The shortest plans' lengths (data/pddl/README.md; IDA* finds the same).
SHORTEST = dict(
    zip(ALL, [6, 10, 6, 12, 10, 16, 12, 10, 20, 20, 22, 20, 11, 17, 23, 29], strict=True)
)


def pddl_task(domain: str, k: int) -> Task:
    """Task ``k`` of ``domain`` in data/pddl."""
    return load_pddl(DATA / domain / "domain.pddl", DATA / domain / f"task{k:02d}.pddl").task


def op(name: str, pre: str = "", add: str = "", delete: str = "") -> Operator:
    """An operator from space-separated fact names."""
    return Operator(name, frozenset(pre.split()), frozenset(add.split()), frozenset(delete.split()))


#: A corridor a-b-c-d with a shortcut a-d that needs a key found at b.
CORRIDOR = [
    op("a-b", "at-a", "at-b", "at-a"),
    op("b-a", "at-b", "at-a", "at-b"),
    op("b-c", "at-b", "at-c", "at-b"),
    op("c-d", "at-c", "at-d", "at-c"),
    op("take-key", "at-b", "key"),
    op("a-d", "at-a key", "at-d", "at-a"),
]
