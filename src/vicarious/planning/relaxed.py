"""The delete relaxation of a task, compiled for progression, and the FF heuristic over it [B].

``Relaxed`` compiles a STRIPS task to bit-mask states and evaluates a state with the
FF heuristic (Hoffmann & Nebel 2001, "The FF planning system: fast plan generation
through heuristic search", JAIR 14): the length of a relaxed plan, a plan that
ignores delete effects. The operators of that relaxed plan that are applicable in the
state are its helpful actions (FF's) or preferred operators (Richter & Helmert 2009).
The forward search (``forward.py``) and the plan shortening (``shortening.py``) both
work on it.
"""

from __future__ import annotations

from collections.abc import Iterable

from vicarious.planning.bitmasks import set_bits as _bits
from vicarious.planning.strips import Operator, Task

__all__ = ["FFValue", "Relaxed", "ff_value"]

#: A cost above any relaxed plan's.
_UNREACHED = 1 << 62

#: Above any h_add cost: the unit of an operator's count of unmet preconditions.
_SHIFT = 1 << 40

#: A state's FF value: (h, preferred operator indices, applicable operator indices).
#: ``h`` is -1 for a dead end (some goal fact is not even relaxed-reachable).
FFValue = tuple[int, list[int], list[int]]


def _mask(indices: Iterable[int]) -> int:
    out = 0
    for i in indices:
        out |= 1 << i
    return out


def _reachable(
    pres: list[list[int]], adds: list[list[int]], init: list[int], n: int
) -> tuple[list[bool], list[bool]]:
    """Relaxed reachability from ``init``: which facts and which operators (counter algorithm)."""
    pre_of: list[list[int]] = [[] for _ in range(n)]
    for k, pre in enumerate(pres):
        for f in pre:
            pre_of[f].append(k)
    unsat = [len(set(pre)) for pre in pres]
    fact_ok = [False] * n
    op_ok = [False] * len(pres)
    queue = []
    for f in init:
        if not fact_ok[f]:
            fact_ok[f] = True
            queue.append(f)
    ready = [k for k, u in enumerate(unsat) if u == 0]
    while queue or ready:
        for k in ready:
            op_ok[k] = True
            for g in adds[k]:
                if not fact_ok[g]:
                    fact_ok[g] = True
                    queue.append(g)
        ready = []
        for f in queue:
            for k in pre_of[f]:
                unsat[k] -= 1
                if unsat[k] == 0:
                    ready.append(k)
        queue = []
    return fact_ok, op_ok


def _relevant(
    pres: list[list[int]],
    adds: list[list[int]],
    ops: list[int],
    goal: list[int],
    always: list[bool],
) -> tuple[list[bool], list[int]]:
    """Backward relevance from ``goal`` over ``ops``: the facts that matter, the operators kept.

    An operator that adds no relevant fact can be left out of every plan: without
    negative preconditions, leaving it out leaves a superset of the facts true. A fact
    that ``always`` holds needs no achiever.
    """
    achievers: list[list[int]] = [[] for _ in always]
    for k in ops:
        for g in adds[k]:
            achievers[g].append(k)
    fact_rel = [False] * len(always)
    op_rel = set()
    stack = []
    for g in goal:
        if not fact_rel[g] and not always[g]:
            fact_rel[g] = True
            stack.append(g)
    while stack:
        for k in achievers[stack.pop()]:
            if k not in op_rel:
                op_rel.add(k)
                for p in pres[k]:
                    if not fact_rel[p] and not always[p]:
                        fact_rel[p] = True
                        stack.append(p)
    return fact_rel, [k for k in ops if k in op_rel]


class Relaxed:
    """A task compiled for progression: bit-mask states, and the FF heuristic over them.

    Compilation keeps the operators that are relaxed-reachable from the start and
    relevant to the goal, and the facts that can change and matter: a fact true at
    the start that no kept operator deletes always holds and is dropped from
    preconditions and states. States are ints over the kept facts' bits.

    Attributes:
        operators: The kept operators, in the task's order.
        init: The start state's mask.
        goal: The goal's mask (0 when it always holds).
        solvable: False when some goal fact is not even relaxed-reachable.
    """

    def __init__(self, task: Task) -> None:
        facts = sorted(task.facts)
        index = {f: i for i, f in enumerate(facts)}
        n = len(facts)
        pres = [[index[f] for f in op.pre] for op in task.operators]
        adds = [[index[f] for f in op.add] for op in task.operators]
        dels = [[index[f] for f in op.delete] for op in task.operators]
        init = [index[f] for f in task.init]
        goal = [index[f] for f in task.goal]
        fact_ok, op_ok = _reachable(pres, adds, init, n)
        self.solvable = all(fact_ok[g] for g in goal)
        reach = [k for k in range(len(pres)) if op_ok[k]]
        deleted = [False] * n
        for k in reach:
            for f in dels[k]:
                deleted[f] = True
        in_init = [False] * n
        for f in init:
            in_init[f] = True
        always = [in_init[f] and not deleted[f] for f in range(n)]
        fact_rel, kept = _relevant(pres, adds, reach, goal if self.solvable else [], always)
        # The state's facts: relevant ones that can change, renumbered densely.
        live = [f for f in range(n) if fact_rel[f]]
        new = {f: i for i, f in enumerate(live)}
        self.bit = {facts[f]: 1 << i for i, f in enumerate(live)}
        self.operators = tuple(task.operators[k] for k in kept)
        self.pre = [sorted({new[f] for f in pres[k] if f in new}) for k in kept]
        self.add = [sorted({new[f] for f in adds[k] if f in new}) for k in kept]
        self.pre_mask = [_mask(p) for p in self.pre]
        self.add_mask = [_mask(a) for a in self.add]
        self.del_mask = [
            _mask(new[f] for f in dels[k] if f in new) & ~a
            for k, a in zip(kept, self.add_mask, strict=True)
        ]
        self.init = _mask(new[f] for f in init if f in new)
        self.goal = _mask(new[g] for g in goal if g in new)
        self._compile_relaxed(len(live))

    def _compile_relaxed(self, n: int) -> None:
        self.n = n
        self.pre_of: list[list[int]] = [[] for _ in range(n)]
        for k, pre in enumerate(self.pre):
            for f in pre:
                self.pre_of[f].append(k)
        self.count = [len(p) * _SHIFT for p in self.pre]
        self.free = [k for k, p in enumerate(self.pre) if not p]
        # Each operator under its precondition that fewest operators share, to find the
        # applicable ones from a state's facts.
        self.by_key: list[list[int]] = [[] for _ in range(n)]
        for k, pre in enumerate(self.pre):
            if pre:
                self.by_key[min(pre, key=lambda f: len(self.pre_of[f]))].append(k)
        self.goal_facts = _bits(self.goal)
        self.is_goal = [False] * n
        for g in self.goal_facts:
            self.is_goal[g] = True

    def applicable(self, state: int) -> list[int]:
        """The operators applicable in ``state``, in index order."""
        pre_mask, by_key = self.pre_mask, self.by_key
        missing = ~state
        found = [k for f in _bits(state) for k in by_key[f] if not pre_mask[k] & missing]
        return sorted(self.free + found) if self.free else sorted(found)

    def successor(self, state: int, k: int) -> int:
        """The state after operator ``k``."""
        return (state & ~self.del_mask[k]) | self.add_mask[k]

    def evaluate(self, state: int) -> FFValue:
        """The FF value of ``state``, its preferred operators and its applicable operators.

        h_add costs by a Dijkstra over integer cost buckets, each operator's unmet
        preconditions counted down as their facts are reached (the unary-operator
        counter algorithm); each fact keeps its cheapest achiever as best supporter.
        The relaxed plan is collected from the goal facts back through best supporters
        (Hoffmann & Nebel 2001 §4.3, with h_add supporters as Keyder & Geffner 2008);
        its length is h_FF. Operators whose preconditions all hold in ``state`` are
        those counted down to zero in bucket 0: the applicable ones, found on the way.
        """
        if not self.goal & ~state:
            return 0, [], []
        pre_of, adds, is_goal = self.pre_of, self.add, self.is_goal
        # One int per operator: (unmet preconditions) * _SHIFT + (their cost so far), so
        # that reaching a precondition at cost c is one subtraction of _SHIFT - c.
        count = self.count[:]
        cost = [_UNREACHED] * self.n
        supporter = [-1] * self.n
        start = _bits(state)
        for f in start:
            cost[f] = 0
        applicable = list(self.free)
        first: list[int] = []
        for k in self.free:
            for g in adds[k]:
                if cost[g] > 1:
                    cost[g] = 1
                    supporter[g] = k
                    first.append(g)
        # Bucket 0, the state's facts: an operator counted down to 0 is applicable.
        for f in start:
            for k in pre_of[f]:
                v = count[k] - _SHIFT
                count[k] = v
                if not v:
                    applicable.append(k)
                    for g in adds[k]:
                        if cost[g] > 1:
                            cost[g] = 1
                            supporter[g] = k
                            first.append(g)
        buckets: list[list[int]] = [[], first]
        left = len(self.goal_facts) - (self.goal & state).bit_count()
        c = 1
        while c < len(buckets):
            step = _SHIFT - c
            for f in buckets[c]:
                if cost[f] != c:
                    continue  # reached more cheaply since it was queued here
                if is_goal[f]:
                    left -= 1
                    if not left:
                        break
                for k in pre_of[f]:
                    v = count[k] - step
                    count[k] = v
                    if v >= _SHIFT:
                        continue
                    v += 1
                    for g in adds[k]:
                        if v < cost[g]:
                            cost[g] = v
                            supporter[g] = k
                            while len(buckets) <= v:
                                buckets.append([])
                            buckets[v].append(g)
            if not left:
                break
            c += 1
        if left:
            return -1, [], sorted(applicable)
        plan = self._relaxed_plan(cost, supporter)
        pre_mask = self.pre_mask
        preferred = [k for k in plan if not pre_mask[k] & ~state]
        return len(plan), preferred, sorted(applicable)

    def _relaxed_plan(self, cost: list[int], supporter: list[int]) -> set[int]:
        """The best supporters needed for the goal, back from the goal facts."""
        pres = self.pre
        stack = [g for g in self.goal_facts if cost[g]]
        seen = set(stack)
        plan: set[int] = set()
        while stack:
            k = supporter[stack.pop()]
            if k in plan:
                continue
            plan.add(k)
            for p in pres[k]:
                if cost[p] and p not in seen:
                    seen.add(p)
                    stack.append(p)
        return plan

    def mask(self, state: Iterable[str]) -> int:
        """``state`` (condition names) as a mask over the kept facts; other names are ignored."""
        bit = self.bit
        out = 0
        for f in state:
            out |= bit.get(f, 0)
        return out


def ff_value(task: Task, state: Iterable[str] | None = None) -> tuple[int, tuple[Operator, ...]]:
    """h_FF of ``state`` (the start when None) and its preferred operators, in task order.

    h is -1 when the goal is not relaxed-reachable from ``state``.
    """
    if state is not None:
        task = task.replace(init=frozenset(state))
    r = Relaxed(task)
    h, preferred, _ = r.evaluate(r.init) if r.solvable else (-1, [], [])
    return h, tuple(r.operators[k] for k in sorted(preferred))
