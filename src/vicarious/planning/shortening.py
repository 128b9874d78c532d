"""Taking the detours out of a plan: action elimination, shortcuts, neighbourhood search [B].

Greedy search makes plans with detours; ``shorten`` takes them out afterwards
(Nakhost & Müller 2010, "Action elimination and plan neighborhood graph search: two
algorithms for plan improvement", ICAPS). Every step keeps a valid plan valid and
never makes it longer.
"""

from __future__ import annotations

import time

from vicarious.planning.relaxed import Relaxed

__all__ = [
    "NEIGHBOURHOOD_BUDGET",
    "NEIGHBOURHOOD_RADIUS",
    "eliminate",
    "neighbourhood",
    "shortcut",
    "shorten",
]

#: Successors the plan-shortening neighbourhood searches may generate in all (our choice:
#: a count, so that plans are the same on any machine). Measured on 2026-12-21: with 10,000
#: the 16 data/pddl plans come out shortest (244 steps in all, 278 without the searches)
#: for 0.13 s in all; on 181 AMLGym plans 5301 steps against 5462, for about 9 s in all;
#: 50,000 gave 5276 steps for about 25 s.
NEIGHBOURHOOD_BUDGET = 10_000

#: The widest neighbourhood searched around a plan (our choice, see NEIGHBOURHOOD_BUDGET).
NEIGHBOURHOOD_RADIUS = 3


def eliminate(r: Relaxed, path: list[int]) -> list[int]:
    """The plan with redundant steps taken out by greedy action elimination.

    Each step in turn is dropped together with every later step that is no longer
    applicable without it; when the rest still reaches the goal the shorter plan is
    kept (Fink & Yang's greedy justification, as Nakhost & Müller 2010 use it on the
    plans of greedy search). A valid plan stays valid and never grows.
    """
    pre, goal = r.pre_mask, r.goal
    state = r.init  # the state before step i
    i = 0
    while i < len(path):
        kept = path[:i]
        t = state
        for k in path[i + 1 :]:
            if not pre[k] & ~t:
                kept.append(k)
                t = r.successor(t, k)
        if goal & ~t:
            state = r.successor(state, path[i])
            i += 1
        else:
            path = kept
    return path


def shortcut(r: Relaxed, path: list[int]) -> list[int]:
    """The plan with each stretch that one operator can replace replaced by it.

    From the state before step i, an operator whose successor holds every fact of the
    state after step j (j > i + 1) replaces steps i … j - 1: the rest of the plan stays
    applicable from a superset of its start (there are no negative preconditions) and
    reaches the goal. The latest such j is taken; then the search moves on from i + 1.
    """
    states = [r.init]
    for k in path:
        states.append(r.successor(states[-1], k))
    i = 0
    while i < len(path) - 1:
        s = states[i]
        best_j, best_k = i + 1, -1
        for k in r.applicable(s):
            t = r.successor(s, k)
            for j in range(len(path), best_j, -1):
                if not states[j] & ~t:
                    best_j, best_k = j, k
                    break
        if best_k >= 0:
            path = [*path[:i], best_k, *path[best_j:]]
            del states[i + 1 :]
            for k in path[i:]:
                states.append(r.successor(states[-1], k))
        i += 1
    return path


def _trim(r: Relaxed, path: list[int]) -> list[int]:
    """``eliminate`` and ``shortcut`` in turn until neither shortens the plan."""
    while True:
        before = len(path)
        path = shortcut(r, eliminate(r, path))
        if len(path) == before:
            return path


#: Each state's successors as (operator, state) pairs, kept across neighbourhood searches.
_Edges = dict[int, list[tuple[int, int]]]


def neighbourhood(
    r: Relaxed,
    path: list[int],
    radius: int,
    budget: list[int],
    edges: _Edges,
    deadline: float | None = None,
) -> list[int] | None:
    """A shortest plan among the states within ``radius`` steps of the plan's states.

    Plan neighbourhood graph search (Nakhost & Müller 2010): the states the plan
    passes through, and those a breadth-first search from them reaches in ``radius``
    steps, make a graph; a breadth-first search through it from the start finds the
    shortest plan it holds, never longer than ``path``. ``edges`` caches successors
    from earlier searches; ``budget[0]`` is the number of new successors left to
    generate. None when it runs out first, or the ``deadline`` passes.
    """
    states = [r.init]
    for k in path:
        states.append(r.successor(states[-1], k))
    frontier = list(dict.fromkeys(states))
    graph = set(frontier)
    for _ in range(radius + 1):
        grown = []
        for s in frontier:
            out = edges.get(s)
            if out is None:
                out = [(k, r.successor(s, k)) for k in r.applicable(s)]
                budget[0] -= len(out)
                if budget[0] < 0 or (deadline is not None and time.perf_counter() > deadline):
                    return None
                edges[s] = out
            grown += [t for _, t in out if t not in graph]
        frontier = list(dict.fromkeys(grown))
        graph.update(frontier)
    # The last ring's successors were generated only to find edges back into the graph.
    graph.difference_update(frontier)
    return _shortest(r, edges, graph)


def _shortest(r: Relaxed, edges: _Edges, graph: set[int]) -> list[int]:
    """Breadth-first from the start through ``graph``: the operators to the first goal state."""
    parent: dict[int, tuple[int, int]] = {r.init: (r.init, -1)}
    queue = [r.init]
    for s in queue:
        if not r.goal & ~s:
            out = []
            node = s
            while parent[node][1] >= 0:
                node, k = parent[node]
                out.append(k)
            return out[::-1]
        for k, t in edges.get(s, ()):
            if t in graph and t not in parent:
                parent[t] = (s, k)
                queue.append(t)
    raise AssertionError("the plan's own states lead to the goal")


def shorten(
    r: Relaxed, path: list[int], budget: int = NEIGHBOURHOOD_BUDGET, deadline: float | None = None
) -> list[int]:
    """The plan shortened by elimination, shortcuts and neighbourhood searches of growing radius.

    As Nakhost & Müller 2010 iterate their search: the same radius again after an
    improvement, the next one after none, until ``budget`` successors have been
    generated (a count, not a time, so that the same plan comes out every time), the
    radius passes ``NEIGHBOURHOOD_RADIUS`` or the ``deadline`` passes.
    """
    path = _trim(r, path)
    left = [budget]
    edges: _Edges = {}
    radius = 1
    while radius <= NEIGHBOURHOOD_RADIUS:
        found = neighbourhood(r, path, radius, left, edges, deadline)
        if found is None:
            break
        found = _trim(r, found)
        if len(found) < len(path):
            path = found
        else:
            radius += 1
    return path
