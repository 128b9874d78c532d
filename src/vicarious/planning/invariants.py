"""Whether an implication between two literals stays true under every learned action [B].

The lifted learner drops a precondition that another one implies in every observed
state (``lifted._States``). Observed states are not every state a planner reaches with
the learned model: an action applied to the same object twice, which no trace shows,
can make the premise true and the conclusion false. AMLGym's parking is the measured
case: ``move_curb_to_car car_0 curb_2 car_0`` puts a car behind itself, and the learned
``move_car_to_curb``, its ``car_clear ?car`` dropped as implied by ``behind_car ?car
?carsrc``, then moves a car that another stands behind.

``Invariants.preserved(premise, conclusion, kinds)`` is a sufficient test, in the
manner of invariant synthesis for planning (Rintanen 2000, "An iterative algorithm for
synthesizing invariants", AAAI; Helmert 2009, "Concise finite-domain representations
for PDDL planning tasks", AIJ 173 §5): the implication ∀x premise(x) → conclusion(x)
is kept by an action when

- each add effect that may make a premise instance true also makes its conclusion
  true, or finds it among its preconditions and deletes nothing that may be it; and
- each delete effect that may make a conclusion instance false re-adds it, or, when
  the premise names no other variable, deletes the premise instance too.

"May" counts two parameters of compatible types as possibly one object, and a
parameter as possibly a constant of its type; where that leaves a match uncertain
the test answers no, so a kept implication is one no action can break.
"""

from __future__ import annotations

from collections.abc import Mapping, Sequence

from vicarious.planning.signatures import Signatures
from vicarious.planning.traces import Atom

__all__ = ["ActionModel", "Invariants"]

#: An action as the test needs it: typed parameters, preconditions, adds, deletes.
ActionModel = tuple[Sequence[tuple[str, str]], frozenset[Atom], frozenset[Atom], frozenset[Atom]]

#: A match that holds only if two terms name one object: the test cannot tell.
_UNSURE = "unsure"


class Invariants:
    """The sufficient test above over ``actions`` (name → ``ActionModel``)."""

    def __init__(self, signatures: Signatures, actions: Mapping[str, ActionModel]) -> None:
        self.signatures = signatures
        self.actions = actions
        self._constants = dict(signatures.constants)
        self._cache: dict[tuple[Atom, Atom, tuple[tuple[str, str], ...]], bool] = {}

    def preserved(self, premise: Atom, conclusion: Atom, kinds: Mapping[str, str]) -> bool:
        """Whether every action keeps premise → conclusion, ``kinds`` typing their variables."""
        key = (premise, conclusion, tuple(sorted(kinds.items())))
        if key not in self._cache:
            self._cache[key] = all(
                self._kept_by(premise, conclusion, kinds, action)
                for action in self.actions.values()
            )
        return self._cache[key]

    def _kind(self, term: str, kinds: Mapping[str, str]) -> str:
        return kinds.get(term) or self._constants.get(term, "object")

    def _compatible(self, a: str, b: str) -> bool:
        return self.signatures.is_a(a, b) or self.signatures.is_a(b, a)

    def _match(
        self,
        pattern: Atom,
        pattern_kinds: Mapping[str, str],
        literal: Atom,
        kinds: Mapping[str, str],
    ) -> dict[str, str] | str | None:
        """The binding of ``pattern``'s variables that makes it ``literal``; None when no
        binding can, ``_UNSURE`` when one can only if two of ``literal``'s terms are one."""
        if pattern[0] != literal[0]:
            return None
        bind: dict[str, str] = {}
        unsure = False
        for p, t in zip(pattern[1:], literal[1:], strict=True):
            if not self._compatible(self._kind(p, pattern_kinds), self._kind(t, kinds)):
                return None
            if p.startswith("?"):
                if bind.setdefault(p, t) != t:
                    unsure = True  # one variable over two terms: equal only if aliased
            elif p != t:
                if not t.startswith("?"):
                    return None  # two different constants
                unsure = True  # a parameter that may be bound to the constant
        return _UNSURE if unsure else bind

    def _may_equal(self, a: Atom, b: Atom, kinds: Mapping[str, str]) -> bool:
        if a[0] != b[0]:
            return False
        for s, t in zip(a[1:], b[1:], strict=True):
            if s == t:
                continue
            if not (s.startswith("?") or t.startswith("?")):
                return False
            if not self._compatible(self._kind(s, kinds), self._kind(t, kinds)):
                return False
        return True

    def _kept_by(
        self,
        premise: Atom,
        conclusion: Atom,
        pattern_kinds: Mapping[str, str],
        action: ActionModel,
    ) -> bool:
        params, pre, add, delete = action
        kinds = dict(params)
        made = self._bindings(premise, pattern_kinds, add, kinds)
        unmade = self._bindings(conclusion, pattern_kinds, delete, kinds)
        if made is None or unmade is None:
            return False
        for bind in made:  # a premise instance made true: its conclusion must hold after
            then = _bound(conclusion, bind)
            if then in add:
                continue
            if then not in pre or any(self._may_equal(d, then, kinds) for d in delete):
                return False
        premise_vars = {t for t in premise[1:] if t.startswith("?")}
        only_shared = premise_vars <= {t for t in conclusion[1:] if t.startswith("?")}
        for bind in unmade:  # a conclusion instance made false: its premise must be too
            if _bound(conclusion, bind) in add:
                continue  # deleted and added: the add wins
            gone = _bound(premise, bind)
            if not only_shared or gone not in delete:
                return False
            if any(self._may_equal(a, gone, kinds) for a in add):
                return False
        return True

    def _bindings(
        self,
        pattern: Atom,
        pattern_kinds: Mapping[str, str],
        literals: frozenset[Atom],
        kinds: Mapping[str, str],
    ) -> list[dict[str, str]] | None:
        """The bindings that make ``pattern`` one of ``literals``; None if a match is unsure."""
        out = []
        for literal in literals:
            bind = self._match(pattern, pattern_kinds, literal, kinds)
            if isinstance(bind, str):
                return None
            if bind is not None:
                out.append(bind)
        return out


def _bound(literal: Atom, bind: Mapping[str, str]) -> Atom:
    return (literal[0], *(bind.get(t, t) for t in literal[1:]))
