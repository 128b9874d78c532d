"""STRIPS data: immutable operators over states that are frozensets of condition names."""

from __future__ import annotations

from collections.abc import Iterable

from vicarious.planning.records import Frozen

__all__ = [
    "Operator",
    "PDDLError",
    "PlanningError",
    "State",
    "Task",
    "as_conditions",
]

#: A state (or a goal): the set of condition names that hold.
State = frozenset[str]


class PlanningError(ValueError):
    """Bad input to the planning layer: an empty goal, an unknown condition, a bad bound."""


class PDDLError(PlanningError):
    """A PDDL file is malformed or uses a feature the STRIPS planner does not support."""


def as_conditions(values: Iterable[str], what: str) -> State:
    """``values`` as a frozenset of non-empty condition names.

    Raises:
        PlanningError: naming ``what`` when a value is not a non-empty string.
    """
    if isinstance(values, str):
        raise PlanningError(
            f"{what}: expected a collection of condition names, got the string {values!r}"
        )
    out = frozenset(values)
    for value in out:
        if not isinstance(value, str) or not value:
            raise PlanningError(f"{what}: condition {value!r} is not a non-empty string")
    return out


class Operator(Frozen):
    """A STRIPS operator (CH §3.3).

    ``delete`` is stored without the conditions that ``add`` also names: in STRIPS
    (and PDDL) the add effect wins, so such a condition holds after the operator and
    must not make a goal that contains it inconsistent.

    Attributes:
        name: The operator's name, e.g. ``Op0`` or ``pick-up a``.
        pre: Preconditions.
        add: Add effects.
        delete: Delete effects.
    """

    __slots__ = ("add", "delete", "name", "pre")
    name: str
    pre: State
    add: State
    delete: State

    def __init__(
        self, name: str, pre: Iterable[str], add: Iterable[str], delete: Iterable[str] = ()
    ) -> None:
        if not isinstance(name, str) or not name:
            raise PlanningError(f"operator name {name!r} is not a non-empty string")
        pre_set = as_conditions(pre, f"operator {name} pre")
        add_set = as_conditions(add, f"operator {name} add")
        delete_set = as_conditions(delete, f"operator {name} delete") - add_set
        self._set(name=name, pre=pre_set, add=add_set, delete=delete_set)

    @property
    def conditions(self) -> State:
        """Every condition the operator names."""
        return self.pre | self.add | self.delete

    def applicable(self, state: State) -> bool:
        """Whether every precondition holds in ``state``."""
        return self.pre <= state

    def apply(self, state: State) -> State:
        """The state after applying the operator in ``state``: (state − delete) ∪ add.

        Raises:
            PlanningError: naming the missing preconditions when it is not applicable.
        """
        missing = self.pre - state
        if missing:
            raise PlanningError(
                f"operator {self.name} is not applicable: {', '.join(sorted(missing))} missing"
            )
        return (state - self.delete) | self.add

    def relevant(self, goal: State) -> bool:
        """Relevance and consistency (CH §3.4): it adds part of ``goal`` and deletes none of it."""
        return not self.add.isdisjoint(goal) and self.delete.isdisjoint(goal)

    def regress(self, goal: State) -> State | None:
        """The regressed goal (goal − add) ∪ pre, or None when not relevant or inconsistent."""
        if not self.relevant(goal):
            return None
        return (goal - self.add) | self.pre


class Task(Frozen):
    """A STRIPS planning task.

    Attributes:
        facts: The condition vocabulary: every condition of ``init``, ``goal`` and the
            operators must be one of these.
        init: The start state.
        goal: The goal: a non-empty set of conditions.
        operators: The operators, in index order (the order the planners try them).
        name: A name for messages.
    """

    __slots__ = ("facts", "goal", "init", "name", "operators")
    facts: State
    init: State
    goal: State
    operators: tuple[Operator, ...]
    name: str

    def __init__(
        self,
        facts: Iterable[str],
        init: Iterable[str],
        goal: Iterable[str],
        operators: Iterable[Operator],
        name: str = "task",
    ) -> None:
        self._set(
            facts=as_conditions(facts, f"{name} facts"),
            init=as_conditions(init, f"{name} start state"),
            goal=as_conditions(goal, f"{name} goal"),
            operators=tuple(operators),
            name=name,
        )
        if not self.goal:
            raise PlanningError(f"{self.name}: the goal is empty")
        for what, conds in (("start state", self.init), ("goal", self.goal)):
            unknown = conds - self.facts
            if unknown:
                raise PlanningError(
                    f"{self.name}: {what} names unknown conditions {', '.join(sorted(unknown))}"
                )
        names: set[str] = set()
        for op in self.operators:
            if not isinstance(op, Operator):
                raise PlanningError(f"{self.name}: {op!r} is not an Operator")
            if op.name in names:
                raise PlanningError(f"{self.name}: two operators are called {op.name}")
            names.add(op.name)
            unknown = op.conditions - self.facts
            if unknown:
                raise PlanningError(
                    f"{self.name}: operator {op.name} names unknown conditions "
                    f"{', '.join(sorted(unknown))}"
                )

    @classmethod
    def of(
        cls,
        operators: Iterable[Operator],
        init: Iterable[str],
        goal: Iterable[str],
        *,
        facts: Iterable[str] | None = None,
        name: str = "task",
    ) -> Task:
        """A task whose vocabulary is ``facts``, or every condition named when it is None."""
        ops = tuple(operators)
        init_set = as_conditions(init, f"{name} start state")
        goal_set = as_conditions(goal, f"{name} goal")
        if facts is None:
            vocab = init_set | goal_set
            for op in ops:
                vocab |= op.conditions
        else:
            vocab = as_conditions(facts, f"{name} facts")
        return cls(vocab, init_set, goal_set, ops, name)

    def operator(self, name: str) -> Operator:
        """The operator called ``name``.

        Raises:
            PlanningError: when there is none such.
        """
        for op in self.operators:
            if op.name == name:
                return op
        raise PlanningError(f"{self.name}: no operator called {name!r}")

    def simulate(self, plan: Iterable[Operator]) -> bool:
        """Whether ``plan`` is applicable step by step from ``init`` and reaches ``goal``."""
        state = self.init
        for op in plan:
            if not op.applicable(state):
                return False
            state = op.apply(state)
        return self.goal <= state
