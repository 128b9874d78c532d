"""Reading STRIPS PDDL with typing into a grounded ``Task``, in plain Python.

The planner needs only what STRIPS with typing says: typed objects, atoms, actions with
conjunctive preconditions and add and delete effects. Reading that directly keeps
``vicarious plan`` free of unified-planning's engines, whose import alone takes longer
than most of the searches. The grounding is unified-planning's ``Grounder(prune_actions=
True)``, step for step: the same operators in the same order, checked on every task in
``data/pddl`` (tests/planning/test_reader.py); unified-planning stays for export and
for validating plans.
"""

from __future__ import annotations

import re
from collections.abc import Iterator, Sequence
from pathlib import Path

from vicarious.planning.strips import Operator, PDDLError, PlanningError, Task

__all__ = ["read_strips"]

_TOKEN = re.compile(r"\(|\)|[^\s()]+")
#: Expressions beyond STRIPS, by the name unified-planning gives the feature they need.
_BEYOND = {
    "not": "NEGATIVE_CONDITIONS",
    "or": "DISJUNCTIVE_CONDITIONS",
    "imply": "DISJUNCTIVE_CONDITIONS",
    "exists": "EXISTENTIAL_CONDITIONS",
    "forall": "UNIVERSAL_CONDITIONS",
    "=": "EQUALITIES",
    "when": "CONDITIONAL_EFFECTS",
    "increase": "INCREASE_EFFECTS",
    "decrease": "DECREASE_EFFECTS",
    "assign": "NUMERIC_FLUENTS",
}


class _List:
    """A parenthesised expression: its items and the line it opens on."""

    __slots__ = ("items", "line")

    def __init__(self, items: list[_List | str], line: int) -> None:
        self.items = items
        self.line = line

    def head(self) -> str:
        first = self.items[0] if self.items else ""
        return first if isinstance(first, str) else ""


def _parse(text: str, path: Path) -> _List:
    """The file's one top-level expression, lower case (PDDL is case-insensitive)."""
    stack: list[_List] = []
    top: _List | None = None
    for number, raw in enumerate(text.splitlines(), start=1):
        for token in _TOKEN.findall(raw.split(";", 1)[0].lower()):
            if token == "(":
                stack.append(_List([], number))
            elif token == ")":
                if not stack:
                    raise PDDLError(f"{path}: line {number}: a ')' closes nothing")
                done = stack.pop()
                if stack:
                    stack[-1].items.append(done)
                elif top is None:
                    top = done
                else:
                    raise PDDLError(f"{path}: line {number}: text after the definition")
            elif not stack:
                raise PDDLError(f"{path}: line {number}: {token!r} outside the definition")
            else:
                stack[-1].items.append(token)
    if stack:
        raise PDDLError(f"{path}: line {stack[-1].line}: this '(' is never closed")
    if top is None or top.head() != "define":
        raise PDDLError(f"{path}: line 1: not a PDDL definition (no '(define')")
    return top


def _typed(items: Sequence[_List | str], path: Path, line: int) -> list[tuple[str, str]]:
    """``a b - t c`` as [(a, t), (b, t), (c, object)]."""
    out: list[tuple[str, str]] = []
    pending: list[str] = []
    words = iter(items)
    for item in words:
        if not isinstance(item, str):
            raise PDDLError(f"{path}: line {item.line}: a list where a name belongs")
        if item == "-":
            kind = next(words, None)
            if not isinstance(kind, str):
                raise PDDLError(f"{path}: line {line}: '-' without a type after it")
            out += [(name, kind) for name in pending]
            pending = []
        else:
            pending.append(item)
    return out + [(name, "object") for name in pending]


def _name_of(expr: _List, keyword: str, path: Path) -> str:
    if len(expr.items) != 2 or expr.head() != keyword or not isinstance(expr.items[1], str):
        raise PDDLError(f"{path}: line {expr.line}: expected ({keyword} NAME)")
    return expr.items[1]


def _sections(top: _List, path: Path) -> Iterator[_List]:
    for item in top.items[2:]:
        if not isinstance(item, _List) or not item.head().startswith(":"):
            line = item.line if isinstance(item, _List) else top.line
            raise PDDLError(f"{path}: line {line}: expected a (:section …)")
        yield item


class _Action:
    __slots__ = ("add", "delete", "name", "params", "pre")

    def __init__(
        self,
        name: str,
        params: list[tuple[str, str]],
        pre: list[tuple[str, ...]],
        add: list[tuple[str, ...]],
        delete: list[tuple[str, ...]],
    ) -> None:
        self.name = name
        self.params = params
        self.pre = pre
        self.add = add
        self.delete = delete


class _Domain:
    __slots__ = ("actions", "constants", "name", "predicates", "types")

    def __init__(self, name: str) -> None:
        self.name = name
        self.types: dict[str, str] = {}  # type -> parent
        self.constants: list[tuple[str, str]] = []
        self.predicates: dict[str, int] = {}  # name -> arity
        self.actions: list[_Action] = []


def _atoms(expr: _List | str, path: Path, beyond: set[str], effect: bool) -> Iterator[_List]:
    """The atoms of a conjunction; ``not`` in an effect yields its (not …) list."""
    if isinstance(expr, str):
        raise PDDLError(f"{path}: a name {expr!r} where a condition belongs")
    head = expr.head()
    if head == "and":
        for item in expr.items[1:]:
            yield from _atoms(item, path, beyond, effect)
    elif head == "not" and effect:
        yield expr
    elif head in _BEYOND:
        beyond.add(_BEYOND[head])
    else:
        yield expr


def _atom(expr: _List, domain: _Domain, path: Path) -> tuple[str, ...]:
    words = tuple(w for w in expr.items if isinstance(w, str))
    if len(words) != len(expr.items) or not words:
        raise PDDLError(f"{path}: line {expr.line}: an atom holds names only")
    name = words[0]
    if name not in domain.predicates:
        raise PDDLError(f"{path}: line {expr.line}: predicate {name!r} is not declared")
    if len(words) - 1 != domain.predicates[name]:
        raise PDDLError(
            f"{path}: line {expr.line}: {name!r} takes {domain.predicates[name]} argument(s), "
            f"got {len(words) - 1}"
        )
    return words


def _action(expr: _List, domain: _Domain, path: Path, beyond: set[str]) -> _Action:
    name = expr.items[1] if len(expr.items) > 1 and isinstance(expr.items[1], str) else None
    if name is None:
        raise PDDLError(f"{path}: line {expr.line}: an action without a name")
    parts: dict[str, _List | str] = {}
    rest = expr.items[2:]
    for key, value in zip(rest[::2], rest[1::2], strict=False):
        if not isinstance(key, str) or not key.startswith(":"):
            raise PDDLError(f"{path}: line {expr.line}: action {name}: expected :keyword")
        parts[key] = value
    params_expr = parts.get(":parameters", _List([], expr.line))
    if not isinstance(params_expr, _List):
        raise PDDLError(f"{path}: line {expr.line}: action {name}: :parameters is not a list")
    params = _typed(params_expr.items, path, params_expr.line)
    pre: list[tuple[str, ...]] = []
    if ":precondition" in parts:
        for atom in _atoms(parts[":precondition"], path, beyond, effect=False):
            pre.append(_atom(atom, domain, path))
    add: list[tuple[str, ...]] = []
    delete: list[tuple[str, ...]] = []
    if ":effect" in parts:
        for atom in _atoms(parts[":effect"], path, beyond, effect=True):
            if atom.head() == "not":
                inner = atom.items[1] if len(atom.items) == 2 else None
                if not isinstance(inner, _List):
                    raise PDDLError(f"{path}: line {atom.line}: (not …) takes one atom")
                delete.append(_atom(inner, domain, path))
            else:
                add.append(_atom(atom, domain, path))
    return _Action(name, params, pre, add, delete)


def _domain(path: Path, text: str) -> tuple[_Domain, set[str]]:
    top = _parse(text, path)
    if len(top.items) < 2 or not isinstance(top.items[1], _List):
        raise PDDLError(f"{path}: line {top.line}: expected (define (domain NAME) …)")
    domain = _Domain(_name_of(top.items[1], "domain", path))
    beyond: set[str] = set()
    for section in _sections(top, path):
        head = section.head()
        if head == ":types":
            for name, parent in _typed(section.items[1:], path, section.line):
                domain.types[name] = parent
        elif head == ":constants":
            domain.constants = _typed(section.items[1:], path, section.line)
        elif head == ":predicates":
            for item in section.items[1:]:
                if not isinstance(item, _List) or not item.head():
                    raise PDDLError(f"{path}: line {section.line}: a predicate is a (name …)")
                domain.predicates[item.head()] = len(_typed(item.items[1:], path, item.line))
        elif head == ":action":
            domain.actions.append(_action(section, domain, path, beyond))
        elif head == ":functions":
            beyond.add("NUMERIC_FLUENTS")
        elif head not in (":requirements",):
            beyond.add(head[1:].upper().replace("-", "_"))
    return domain, beyond


def _ancestors(kind: str, types: dict[str, str]) -> list[str]:
    out = [kind]
    while out[-1] in types and types[out[-1]] not in out:
        out.append(types[out[-1]])
    return out


#: An atom's arguments resolved against the action's parameters: (parameter index, name)
#: each, the index -1 for a name that is no parameter (a constant).
_Slots = list[tuple[int, str]]


def _slots(atom: tuple[str, ...], where: dict[str, int]) -> _Slots:
    return [(where.get(a, -1), a) for a in atom[1:]]


def _template(atom: tuple[str, ...], where: dict[str, int]) -> str:
    """The atom as a ``str.format`` template over the parameters' values (one C call a fact)."""
    # A brace in a name (PDDL does not forbid it) is doubled so as not to read as a field.
    args = [f"{{{where[a]}}}" if a in where else _escape(a) for a in atom[1:]]
    return " ".join([_escape(atom[0]), *args])


def _escape(word: str) -> str:
    return word.replace("{", "{{").replace("}", "}}")


class _Check:
    """A static precondition, tested as soon as a parameter it names is bound.

    ``keys`` holds, for the bound positions (``slots``), the argument tuples of the atoms
    of the start state with its predicate: a binding whose tuple is not among them makes
    the atom false whatever the later parameters are, so the whole subtree is pruned.
    """

    __slots__ = ("keys", "slots")

    def __init__(self, slots: _Slots, keys: set[tuple[str, ...]]) -> None:
        self.slots = slots
        self.keys = keys


def _checks(
    action: _Action, where: dict[str, int], changed: set[str], init: list[tuple[str, ...]]
) -> list[list[_Check]] | None:
    """Per parameter depth, the static preconditions to test once it is bound.

    None when a static precondition without parameters is false at the start.
    """
    out: list[list[_Check]] = [[] for _ in action.params]
    for atom in action.pre:
        if atom[0] in changed:
            continue
        slots = _slots(atom, where)
        depths = sorted({i for i, _ in slots if i >= 0})
        facts = [fact[1:] for fact in init if fact[0] == atom[0]]
        if not depths:
            if tuple(a for _, a in slots) not in facts:
                return None
            continue
        for depth in depths:
            positions = [j for j, (i, _) in enumerate(slots) if i <= depth]
            keys = {tuple(fact[j] for j in positions) for fact in facts}
            out[depth].append(_Check([slots[j] for j in positions], keys))
    return out


def _bindings(pools: list[list[str]], checks: list[list[_Check]]) -> Iterator[list[str]]:
    """The argument tuples in ``itertools.product`` order that pass every static check.

    Depth first over the parameters in order, so the order is the product's; a failed
    check prunes every completion of the partial binding, which the product would have
    enumerated and dropped one by one.
    """
    values = [""] * len(pools)

    def extend(depth: int) -> Iterator[list[str]]:
        if depth == len(pools):
            yield values
            return
        for value in pools[depth]:
            values[depth] = value
            if all(
                tuple(values[i] if i >= 0 else a for i, a in check.slots) in check.keys
                for check in checks[depth]
            ):
                yield from extend(depth + 1)

    return extend(0)


def _ground(
    action: _Action,
    by_type: dict[str, list[str]],
    changed: set[str],
    init: list[tuple[str, ...]],
) -> list[Operator]:
    """The action's operators, as ``Grounder(prune_actions=True)`` makes them."""
    # As a dict from the names would: a repeated parameter name means its last position.
    where = {name: i for i, (name, _) in enumerate(action.params)}
    checks = _checks(action, where, changed, init)
    if checks is None:
        return []
    pools = [by_type.get(kind, []) for _, kind in action.params]
    pre = [_template(a, where) for a in action.pre if a[0] in changed]
    add = [_template(a, where) for a in action.add]
    delete = [_template(a, where) for a in action.delete]
    out = []
    for values in _bindings(pools, checks):
        adds = frozenset([t.format(*values) for t in add])
        out.append(
            Operator(
                " ".join([action.name, *values]),
                frozenset([t.format(*values) for t in pre]),
                adds,
                frozenset([t.format(*values) for t in delete]) - adds,
            )
        )
    return out


def read_strips(domain_path: Path, domain_text: str, problem_path: Path, problem_text: str) -> Task:
    """The grounded task of a STRIPS domain and problem with typing.

    Grounding as unified-planning's ``Grounder(prune_actions=True)``: each action in the
    domain's order, each typed argument tuple in the objects' order (constants first);
    a static atom (no action changes its predicate) false at the start prunes the
    operator, one true is left out of its preconditions; an atom both added and deleted
    is added.

    Raises:
        PDDLError: for a malformed file (naming it and the line), an undeclared name, a
            problem of another domain, or a feature beyond STRIPS with typing.
        PlanningError: for an empty goal.
    """
    domain, beyond = _domain(domain_path, domain_text)
    top = _parse(problem_text, problem_path)
    if len(top.items) < 2 or not isinstance(top.items[1], _List):
        raise PDDLError(f"{problem_path}: line {top.line}: expected (define (problem NAME) …)")
    name = _name_of(top.items[1], "problem", problem_path)
    objects: list[tuple[str, str]] = list(domain.constants)
    init: list[tuple[str, ...]] = []
    goal: list[tuple[str, ...]] = []
    for section in _sections(top, problem_path):
        head = section.head()
        if head == ":domain":
            wanted = _name_of(section, ":domain", problem_path)
            # unified-planning writes a hyphen in a name as an underscore, so AMLGym's
            # problems name domain grid-visit-all as grid_visit_all: the same name.
            if wanted.replace("_", "-") != domain.name.replace("_", "-"):
                raise PDDLError(
                    f"{problem_path}: its :domain is {wanted!r}, but {domain_path} defines "
                    f"{domain.name!r}"
                )
        elif head == ":objects":
            objects += _typed(section.items[1:], problem_path, section.line)
        elif head == ":init":
            for item in section.items[1:]:
                if not isinstance(item, _List):
                    raise PDDLError(f"{problem_path}: line {section.line}: :init holds atoms")
                if item.head() in _BEYOND:
                    beyond.add(_BEYOND[item.head()])
                    continue
                init.append(_atom(item, domain, problem_path))
        elif head == ":goal":
            if len(section.items) != 2:
                raise PDDLError(
                    f"{problem_path}: line {section.line}: (:goal …) takes one condition"
                )
            for atom in _atoms(section.items[1], problem_path, beyond, effect=False):
                goal.append(_atom(atom, domain, problem_path))
    if beyond:
        raise PDDLError(
            f"{domain_path}, {problem_path}: unsupported PDDL features "
            f"{', '.join(sorted(beyond))} (the planner takes STRIPS with typing)"
        )
    declared = {"object", *domain.types, *domain.types.values()}
    for obj, kind in objects:
        if kind not in declared:
            raise PDDLError(f"{problem_path}: object {obj!r} has the undeclared type {kind!r}")
    if domain.types and any(kind == "object" for _, kind in objects):
        untyped = ", ".join(obj for obj, kind in objects if kind == "object")
        raise PDDLError(
            f"{problem_path}: 'object' is not declared: untyped objects {untyped} in a typed "
            "domain (write `NAME - TYPE`)"
        )
    by_type: dict[str, list[str]] = {}
    for obj, kind in objects:
        for ancestor in _ancestors(kind, domain.types):
            by_type.setdefault(ancestor, []).append(obj)
    changed = {atom[0] for action in domain.actions for atom in (*action.add, *action.delete)}
    start = {" ".join(atom) for atom in init}
    operators: list[Operator] = []
    for action in domain.actions:
        operators += _ground(action, by_type, changed, init)
    goal_facts = frozenset(" ".join(atom) for atom in goal)
    if not goal_facts:
        raise PlanningError(f"{problem_path}: the goal is empty")
    return Task.of(operators, start, goal_facts, name=name)
