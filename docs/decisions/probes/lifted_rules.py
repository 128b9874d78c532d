"""The lifted learner's rules, probed on AMLGym's 21 domains with AMLGym's own metrics.

Run from the repository root once the extra is installed (``make amlgym``)::

    .venv/bin/python docs/decisions/probes/lifted_rules.py

For each variant it prints the mean syntactic precision and recall over the 21
domains (AMLGym's ``syntactic_precision`` / ``syntactic_recall``, the mean over
actions of each domain), and the domains below 0.95 in each. The variants replace
parts of ``vicarious.planning.lifted``; nothing here is an option of the library:

- ``sam``: SAM's rules alone: every reading of a change kept, a delete effect refuted
  by any application after which it holds, no precondition dropped;
- ``readings``: changes read by their fewest explaining literals, the add winning
  over a delete of the same atom; no precondition dropped;
- ``implied-any``: as the library, but any precondition another implies is dropped;
- ``implied-fluent-premise``: dropped when the implying one is a fluent;
- ``library-unchecked``: the library's rule (both fluents, or equivalent) without its
  test that no learned action can break the implication (``planning.invariants``);
- ``library``: the library's rule, with that test.

Every variant learns an action never applied by SAM's safe rule (every literal kept).
"""

from __future__ import annotations

import tempfile
import warnings
from collections.abc import Iterable
from pathlib import Path
from typing import Any

import numpy as np

from vicarious.planning.amlgym import AMLGYM_DOMAINS, benchmark_paths
from vicarious.planning import LiftedOperatorLearner, read_signatures, read_traces
from vicarious.planning import lifted as module
from vicarious.planning.traces import Atom

LIBRARY_IMPLIED = module._States.without_implied
LIBRARY_EFFECTS = module._Schema.effects
LIBRARY_EXPLAINED = module._explained


def _every_reading(groups: Iterable[frozenset[Atom]], allowed: set[Atom]) -> set[Atom]:
    return {lit for g in groups for lit in g & allowed}


def _sam_effects(self: Any) -> tuple[set[Atom], set[Atom]]:
    apps = self.applications
    true_after = set.intersection(*(set(a.after) for a in apps))
    add = {lit for a in apps for g in a.added for lit in g} & true_after
    ever_after = {lit for a in apps for lit in a.after}
    delete = {lit for a in apps for g in a.deleted for lit in g} - ever_after
    return add, delete


def _implied_rule(premise_fluent_only: bool) -> Any:
    def without_implied(
        self: Any, literals: tuple[Atom, ...], fluents: set[str], action: str, *_: Any
    ) -> tuple[Atom, ...]:
        kept = list(literals)
        for literal in reversed(literals):
            for other in kept:
                if other == literal or not self.implies(other, literal):
                    continue
                if self.implies(literal, other) or not premise_fluent_only or other[0] in fluents:
                    kept.remove(literal)
                    break
        return tuple(kept)

    return without_implied


def _identity(self: Any, literals: tuple[Atom, ...], *_: Any) -> tuple[Atom, ...]:
    return literals


def _unchecked(
    self: Any, literals: tuple[Atom, ...], fluents: set[str], action: str, *_: Any
) -> tuple[Atom, ...]:
    """The library's rule without its invariant test (every implication trusted)."""
    return LIBRARY_IMPLIED(self, literals, fluents, action)


VARIANTS = {
    "sam": (_identity, _sam_effects, _every_reading),
    "readings": (_identity, LIBRARY_EFFECTS, LIBRARY_EXPLAINED),
    "implied-any": (_implied_rule(False), LIBRARY_EFFECTS, LIBRARY_EXPLAINED),
    "implied-fluent-premise": (_implied_rule(True), LIBRARY_EFFECTS, LIBRARY_EXPLAINED),
    "library-unchecked": (_unchecked, LIBRARY_EFFECTS, LIBRARY_EXPLAINED),
    "library": (LIBRARY_IMPLIED, LIBRARY_EFFECTS, LIBRARY_EXPLAINED),
}


def main() -> None:
    from amlgym.metrics import syntactic_precision, syntactic_recall

    warnings.filterwarnings("ignore")
    for name, (implied, effects, explained) in VARIANTS.items():
        module._States.without_implied = implied  # type: ignore[method-assign]
        module._Schema.effects = effects  # type: ignore[method-assign]
        module._explained = explained
        scores = {}
        for domain in AMLGYM_DOMAINS:
            reference, trajectories, _ = benchmark_paths(domain)
            learner = LiftedOperatorLearner(read_signatures(reference))
            learner.fit(read_traces([Path(p) for p in trajectories]))
            with tempfile.TemporaryDirectory() as tmp:
                learned, ref = Path(tmp, "learned.pddl"), Path(tmp, "reference.pddl")
                learned.write_text(learner.domain_)
                ref.write_text(Path(reference).read_text())
                p = syntactic_precision(str(learned), str(ref))["mean"]
                r = syntactic_recall(str(learned), str(ref))["mean"]
            scores[domain] = (float(p), float(r))
        mean_p, mean_r = np.mean(list(scores.values()), axis=0)
        low_p = [d for d, (p, _) in scores.items() if p < 0.95]
        low_r = [d for d, (_, r) in scores.items() if r < 0.95]
        print(f"{name}: precision {mean_p:.3f}, recall {mean_r:.3f}")
        print(f"  precision < .95: {', '.join(low_p) or '-'}; recall < .95: {', '.join(low_r) or '-'}")


if __name__ == "__main__":
    main()
