"""Goldminer's false plans: which safe rules remove them, and what each costs in precision.

Run from the repository root once the extra is installed (``make amlgym``)::

    .venv/bin/python docs/decisions/probes/goldminer_false_plans.py

The reference ``fire_laser ?x ?y`` deletes ``gold_at ?y``; no trace of AMLGym's
goldminer fires at gold, so the library's learned ``fire_laser`` keeps the gold and a
plan that shoots its way to the gold is false. The probe prints, first, how often the
traces show the robot beside gold with the laser in hand (the states where firing at
gold was possible), then for each rule: the mean syntactic precision and recall over
the 21 domains (AMLGym's metrics) and goldminer's precision, solving and false-plan
ratios (Fast Downward, 10 s a problem). A literal is *unknown* to an action when it
held before none of its applications, so the traces cannot tell what the action does
to it. The variants replace ``_Schema.learned``; none is an option of the library:

- ``library``: the library as it is;
- ``negative-fluents``: the library's path when the signatures declare
  ``:negative-preconditions``: SAM's negative preconditions over the predicates some
  trace changes;
- ``negative-all``: SAM's rule whole: a negative precondition for every unknown
  literal;
- ``delete-seen``: a delete effect for every unknown literal whose pattern of equal
  arguments holds somewhere in the traces (a planner without negative preconditions
  stays safe when a model deletes more than the truth);
- ``delete-local``: as ``delete-seen``, only for literals over the objects of an
  observed effect.
"""

from __future__ import annotations

import dataclasses
import tempfile
import warnings
from collections.abc import Callable
from pathlib import Path
from typing import Any

import numpy as np

from vicarious.planning import LiftedOperatorLearner, read_signatures, read_traces
from vicarious.planning import lifted as module
from vicarious.planning.amlgym import AMLGYM_DOMAINS, benchmark_paths, evaluate, signatures_domain
from vicarious.planning.traces import Atom

LIBRARY = module._Schema.learned
PATTERNS: set[tuple[Any, ...]] = set()


def pattern(atom: Atom) -> tuple[Any, ...]:
    """The predicate and which arguments are equal: ``on ?x ?x`` -> ``(on, 0, 0)``."""
    seen: dict[str, int] = {}
    return (atom[0], *(seen.setdefault(t, len(seen)) for t in atom[1:]))


def unknown(schema: Any, learned: module.LearnedAction) -> list[Atom]:
    ever = {lit for a in schema.applications for lit in a.before}
    return [u for u in schema.universe() if u not in ever and u not in learned.add]


def variant(name: str) -> Callable[..., module.LearnedAction]:
    def learned(schema: Any, negative: bool, *rest: Any) -> module.LearnedAction:
        base = LIBRARY(schema, name == "negative-fluents", *rest)
        if not schema.applications or name in ("library", "negative-fluents"):
            return base
        unsure = unknown(schema, base)
        if name == "negative-all":
            return dataclasses.replace(base, neg_pre=tuple(unsure))
        unsure = [u for u in unsure if pattern(u) in PATTERNS]
        if name == "delete-local":
            touched = [set(lit[1:]) for lit in base.add + base.delete]
            unsure = [u for u in unsure if any(set(u[1:]) <= t for t in touched)]
        return dataclasses.replace(base, delete=tuple(sorted({*base.delete, *unsure})))

    return learned


def beside_gold_with_laser(traces: list[Any]) -> tuple[int, int]:
    """States where the robot holds the laser next to a gold cell, of all states."""
    hits = total = 0
    for trace in traces:
        for state in trace.states:
            total += 1
            at = {a[1] for a in state if a[0] == "robot_at"}
            gold = {a[1] for a in state if a[0] == "gold_at"}
            links = {(a[1], a[2]) for a in state if a[0] == "connected"}
            if ("holds_laser",) in state and any((x, g) in links for x in at for g in gold):
                hits += 1
    return hits, total


def main() -> None:
    warnings.filterwarnings("ignore")
    from amlgym.metrics import syntactic_precision, syntactic_recall

    _, trajectories, _ = benchmark_paths("goldminer")
    hits, total = beside_gold_with_laser(read_traces(trajectories))
    print(f"goldminer states with the laser in hand beside gold: {hits} of {total}")
    names = ["library", "negative-fluents", "negative-all", "delete-seen", "delete-local"]
    print("| rule | mean precision | mean recall | goldminer precision | solving | false |")
    print("|---|---|---|---|---|---|")
    for name in names:
        module._Schema.learned = variant(name)  # type: ignore[method-assign]
        scores = []
        for domain in AMLGYM_DOMAINS:
            reference, trajectories, _ = benchmark_paths(domain)
            with tempfile.TemporaryDirectory() as scratch:
                signatures = Path(scratch) / "signatures.pddl"
                signatures_domain(reference, signatures)
                signed = read_signatures(signatures)
                if name == "negative-fluents":
                    need = (*signed.requirements, ":negative-preconditions")
                    signed = dataclasses.replace(signed, requirements=need)
                traces = read_traces(trajectories)
                PATTERNS.clear()
                PATTERNS.update(pattern(a) for t in traces for s in t.states for a in s)
                text = LiftedOperatorLearner(signed).fit(traces).domain_
                learned = Path(scratch) / "learned.pddl"
                learned.write_text(text)
                p = syntactic_precision(str(learned), str(reference))["mean"]
                r = syntactic_recall(str(learned), str(reference))["mean"]
            scores.append((p, r))
            if domain == "goldminer":
                solving = evaluate(name, lambda _s, _t, text=text: text, domain)["solving"]
                gold = (p, solving["solving_ratio"], solving["false_plans_ratio"])
        mean_p, mean_r = np.mean(scores, axis=0)
        print(
            f"| {name} | {mean_p:.3f} | {mean_r:.3f} | {gold[0]:.2f} | {gold[1]:.1f} "
            f"| {gold[2]:.1f} |"
        )
    module._Schema.learned = LIBRARY  # type: ignore[method-assign]


if __name__ == "__main__":
    main()
