"""PDDL in and out through unified-planning: export, import and ground STRIPS, validate."""

from __future__ import annotations

import re
from collections.abc import Iterable, Sequence
from pathlib import Path
from typing import Any

from vicarious.planning.reader import read_strips
from vicarious.planning.records import Frozen
from vicarious.planning.strips import Operator, PDDLError, PlanningError, State, Task

# unified-planning is imported where it is used (export, validation): reading a task
# for the planner does without it (``planning.reader``), and so ``vicarious plan``
# starts without its engines.

__all__ = [
    "PDDLTask",
    "export_pddl",
    "load_pddl",
    "load_pddl_unified_planning",
    "parse_plan_text",
    "plan_text",
    "sanitise",
]

#: Problem features the STRIPS planner handles; any other is named as unsupported.
SUPPORTED_FEATURES = frozenset({"ACTION_BASED", "FLAT_TYPING", "HIERARCHICAL_TYPING"})

_BAD = re.compile(r"[^a-z0-9_-]+")
_EMPTY_PRE = re.compile(r"(:parameters \(\))\n( *):effect")


def sanitise(name: str) -> str:
    """``name`` as a PDDL identifier: lower case, runs of other characters as ``-``.

    ``Near-Green`` becomes ``near-green``; a name not starting with a letter gets ``c-``.
    """
    out = _BAD.sub("-", name.strip().lower()).strip("-")
    if not out or not out[0].isalpha():
        out = "c-" + out
    return out


class PDDLTask(Frozen):
    """A STRIPS task together with the unified-planning problem it came from or went to.

    Attributes:
        task: The grounded task our planners search.
        problem: The (lifted) unified-planning problem, for its validator; None for a
            task read from files until ``validate`` first needs it.
        actions: Each operator's name → (unified-planning action, its object arguments).
        source: The (domain, problem) files a read task came from.
    """

    __slots__ = ("actions", "problem", "source", "task")
    task: Task
    problem: Any
    actions: dict[str, tuple[Any, tuple[Any, ...]]]
    source: tuple[Path, Path] | None

    def __init__(
        self,
        task: Task,
        problem: Any,
        actions: dict[str, tuple[Any, tuple[Any, ...]]],
        source: tuple[Path, Path] | None = None,
    ) -> None:
        self._set(task=task, problem=problem, actions=actions, source=source)

    def _unified_planning(self) -> Any:
        """The lifted unified-planning problem for the validator, read once."""
        if self.problem is None and self.source is not None:
            self._set(problem=_parse(*self.source))
        return self.problem

    def validate(self, plan: Iterable[Operator | str]) -> bool:
        """Whether unified-planning's sequential validator accepts ``plan``.

        Each step is an action of the lifted problem applied to objects, found by name
        (``board p1 slow1_0 n2 n0 n1``): no grounding, which is slow on large problems
        and which unified-planning's grounder fails on for some domains (elevators,
        nomystery). A step whose objects do not fit the action's parameter types makes
        the plan invalid.

        Raises:
            PlanningError: for a step that names no action or object of the task.
        """
        from unified_planning.engines.plan_validator import SequentialPlanValidator
        from unified_planning.engines.results import ValidationResultStatus
        from unified_planning.exceptions import UPTypeError
        from unified_planning.plans import ActionInstance, SequentialPlan

        problem = self._unified_planning()
        lifted = {a.name.lower(): a for a in problem.actions}
        objects = {o.name.lower(): o for o in problem.all_objects}
        steps = []
        for step in plan:
            name = step.name if isinstance(step, Operator) else step
            known = self.actions.get(name)
            if known is not None:
                steps.append(ActionInstance(*known))
                continue
            head, *args = name.lower().split() or [""]
            action = lifted.get(head)
            if action is None or len(args) != len(action.parameters):
                raise PlanningError(f"{self.task.name}: no action called {name!r}")
            missing = [a for a in args if a not in objects]
            if missing:
                raise PlanningError(f"{self.task.name}: step {name!r}: no object {missing[0]!r}")
            try:
                steps.append(ActionInstance(action, tuple(objects[a] for a in args)))
            except UPTypeError:
                return False
        result = SequentialPlanValidator().validate(problem, SequentialPlan(steps))
        return bool(result.status == ValidationResultStatus.VALID)

    def operators_for(self, names: Iterable[str]) -> list[Operator]:
        """The operators called ``names``, e.g. from another planner's plan."""
        by_name = {op.name: op for op in self.task.operators}
        by_pddl = {plan_text([op])[0][1:-1]: op for op in self.task.operators}
        out = []
        for name in names:
            op = by_name.get(name) or by_pddl.get(" ".join(name.lower().split()))
            if op is None:
                raise PlanningError(f"{self.task.name}: no action called {name!r}")
            out.append(op)
        return out


def plan_text(plan: Iterable[Operator]) -> list[str]:
    """The plan in the usual PDDL plan form, one ``(pick-up a)`` a line."""
    out = []
    for op in plan:
        head, _, args = op.name.partition(" ")
        out.append("(" + " ".join([sanitise(head), *args.split()]) + ")")
    return out


def parse_plan_text(text: str) -> list[str]:
    """Action names from a PDDL plan (``(pick-up a)`` a line; ``;`` comments skipped)."""
    names = []
    for raw in text.splitlines():
        line = raw.split(";", 1)[0].strip()
        if line:
            names.append(" ".join(line.strip("()").split()))
    return names


# -- export -------------------------------------------------------------------------------


def export_pddl(
    operators: Sequence[Operator],
    init: Iterable[str] = (),
    goal: Iterable[str] = (),
    *,
    domain: str = "learned",
    problem: str = "task",
) -> tuple[str, str, PDDLTask | None]:
    """A learned operator set as a PDDL domain (0-ary predicates) and problem.

    Args:
        operators: The operators.
        init: The start state.
        goal: The goal; may be empty for a domain alone (the problem text then has no goal).
        domain: The domain's name.
        problem: The problem's name.

    Returns:
        (domain text, problem text, the task in sanitised names with its up problem, or
        None when the goal is empty).

    Raises:
        PlanningError: when two names sanitise to the same identifier.
    """
    import unified_planning.model as upm
    from unified_planning.io import PDDLWriter

    init_set, goal_set = frozenset(init), frozenset(goal)
    names: dict[str, str] = {}
    for cond in sorted(init_set | goal_set | frozenset().union(*(o.conditions for o in operators))):
        _claim(names, sanitise(cond), cond, "condition")
    prob = upm.Problem(sanitise(problem))
    fluents = {}
    for pddl_name, cond in sorted(names.items()):
        fluents[cond] = upm.Fluent(pddl_name)
        prob.add_fluent(fluents[cond], default_initial_value=False)
    actions: dict[str, tuple[Any, tuple[Any, ...]]] = {}
    ops: list[Operator] = []
    action_names: dict[str, str] = {}
    for op in operators:
        pddl_name = sanitise(op.name)
        _claim(action_names, pddl_name, op.name, "operator")
        act = upm.InstantaneousAction(pddl_name)
        for c in sorted(op.pre):
            act.add_precondition(fluents[c]())
        for c in sorted(op.add):
            act.add_effect(fluents[c](), True)
        for c in sorted(op.delete):
            act.add_effect(fluents[c](), False)
        prob.add_action(act)
        actions[pddl_name] = (act, ())
        pre, add, delete = (frozenset(map(sanitise, s)) for s in (op.pre, op.add, op.delete))
        ops.append(Operator(pddl_name, pre, add, delete))
    for c in sorted(init_set):
        prob.set_initial_value(fluents[c](), True)
    for c in sorted(goal_set):
        prob.add_goal(fluents[c]())
    writer = PDDLWriter(prob)
    # An empty precondition is written out as (and): PDDL allows leaving it off, but
    # some tools (pyperplan) require the keyword.
    domain_text = _EMPTY_PRE.sub(r"\1\n\2:precondition (and)\n\2:effect", writer.get_domain())
    domain_text = domain_text.replace(
        f"(domain {prob.name}-domain)", f"(domain {sanitise(domain)})"
    )
    problem_text = writer.get_problem().replace(
        f"(:domain {prob.name}-domain)", f"(:domain {sanitise(domain)})"
    )
    if not goal_set:
        return domain_text, problem_text, None
    task = Task(
        frozenset(names),
        frozenset(map(sanitise, init_set)),
        frozenset(map(sanitise, goal_set)),
        tuple(ops),
        sanitise(problem),
    )
    return domain_text, problem_text, PDDLTask(task, prob, actions)


def _claim(taken: dict[str, str], pddl_name: str, name: str, what: str) -> None:
    other = taken.setdefault(pddl_name, name)
    if other != name:
        raise PlanningError(f"{what}s {other!r} and {name!r} both become {pddl_name!r} in PDDL")


# -- import -------------------------------------------------------------------------------


def _read(path: Path) -> str:
    try:
        return path.read_text(encoding="utf-8-sig")
    except OSError as err:
        raise PDDLError(f"{path}: cannot read: {err.strerror or err}") from None
    except UnicodeDecodeError:
        raise PDDLError(f"{path}: not UTF-8 text") from None


def _unknown(path: Path, err: KeyError) -> PDDLError:
    """A KeyError from the parser: a name it did not find declared."""
    name = err.args[0] if err.args else err
    return PDDLError(f"{path}: {name!r} is not declared (an untyped object, or a missing type?)")


def _parse(domain: Path, problem: Path) -> Any:
    import pyparsing
    from unified_planning.exceptions import UPException
    from unified_planning.io import PDDLReader

    domain_text, problem_text = _read(domain), _read(problem)
    reader = PDDLReader()
    try:
        reader.parse_problem_string(domain_text)
    except pyparsing.ParseBaseException as err:
        raise PDDLError(f"{domain}: line {err.lineno}, column {err.col}: {err.msg}") from None
    except KeyError as err:
        raise _unknown(domain, err) from None
    except (SyntaxError, UPException, ValueError) as err:
        raise PDDLError(f"{domain}: {err}") from None
    try:
        return PDDLReader().parse_problem_string(domain_text, problem_text)
    except pyparsing.ParseBaseException as err:
        raise PDDLError(f"{problem}: line {err.lineno}, column {err.col}: {err.msg}") from None
    except KeyError as err:
        raise _unknown(problem, err) from None
    except (SyntaxError, UPException, ValueError) as err:
        raise PDDLError(f"{problem}: {err}") from None


def _atom(node: Any, where: str) -> str:
    if not node.is_fluent_exp():
        raise PDDLError(f"{where}: unsupported condition {node} (only positive atoms)")
    fluent = node.fluent()
    return " ".join([fluent.name, *(str(a) for a in node.args)])


def _conjuncts(node: Any, where: str) -> State:
    if node.is_true():
        return frozenset()
    if node.is_and():
        out: frozenset[str] = frozenset()
        for arg in node.args:
            out |= _conjuncts(arg, where)
        return out
    return frozenset({_atom(node, where)})


def load_pddl(domain: str | Path, problem: str | Path) -> PDDLTask:
    """Read a STRIPS domain and problem and ground them into a ``Task``.

    Operators are named ``action arg1 arg2 …`` (PDDL is case-insensitive: lower case)
    and kept in unified-planning's grounding order; facts are ``predicate arg …``. The
    files are read without unified-planning (``planning.reader``); the task's
    ``validate`` reads them with it when first called.

    Raises:
        PDDLError: for an unreadable or malformed file (naming the file and the line),
            an undeclared name, a problem of another domain, or a feature beyond STRIPS
            with typing (naming the feature).
        PlanningError: for an empty goal.
    """
    domain, problem = Path(domain), Path(problem)
    task = read_strips(domain, _read(domain), problem, _read(problem))
    return PDDLTask(task, None, {}, source=(domain, problem))


def load_pddl_unified_planning(domain: str | Path, problem: str | Path) -> PDDLTask:
    """``load_pddl`` through unified-planning's reader and grounder (its validator's form).

    The same task as ``load_pddl`` (tests/planning/test_reader.py), with the lifted
    problem and each operator's action for unified-planning's validator.

    Raises:
        PDDLError: for an unreadable or malformed file (naming the file and, when the
            parser reports it, the line) or a feature beyond STRIPS with typing
            (naming the feature).
        PlanningError: for an empty goal.
    """
    from unified_planning.engines import CompilationKind
    from unified_planning.engines.compilers import Grounder
    from unified_planning.exceptions import UPException
    from unified_planning.plans import ActionInstance

    domain, problem = Path(domain), Path(problem)
    lifted = _parse(domain, problem)
    extra = set(lifted.kind.features) - SUPPORTED_FEATURES
    if extra:
        raise PDDLError(
            f"{domain}, {problem}: unsupported PDDL features {', '.join(sorted(extra))} "
            "(the planner takes STRIPS with typing)"
        )
    try:
        result = Grounder(prune_actions=True).compile(lifted, CompilationKind.GROUNDING)
    except UPException as err:
        raise PDDLError(f"{domain}, {problem}: grounding failed: {err}") from None
    grounded = result.problem
    ops: list[Operator] = []
    actions: dict[str, tuple[Any, tuple[Any, ...]]] = {}
    for act in grounded.actions:
        inst = result.map_back_action_instance(ActionInstance(act))
        name = " ".join([inst.action.name, *(str(p) for p in inst.actual_parameters)])
        where = f"{domain}: action {name}"
        pre: frozenset[str] = frozenset()
        for cond in act.preconditions:
            pre |= _conjuncts(cond, where)
        add: set[str] = set()
        delete: set[str] = set()
        for eff in act.effects:
            if eff.is_conditional() or not (eff.value.is_true() or eff.value.is_false()):
                raise PDDLError(f"{where}: unsupported effect {eff}")
            (add if eff.value.is_true() else delete).add(_atom(eff.fluent, where))
        ops.append(Operator(name, pre, frozenset(add), frozenset(delete)))
        actions[name] = (inst.action, tuple(inst.actual_parameters))
    init = frozenset(
        _atom(k, f"{problem}: init") for k, v in grounded.initial_values.items() if v.is_true()
    )
    goal: frozenset[str] = frozenset()
    for g in grounded.goals:
        goal |= _conjuncts(g, f"{problem}: goal")
    if not goal:
        raise PlanningError(f"{problem}: the goal is empty")
    task = Task.of(ops, init, goal, name=f"{lifted.name}")
    return PDDLTask(task, lifted, actions)
