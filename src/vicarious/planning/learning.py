"""Learning STRIPS operators from observed segments (CH §3.3)."""

from __future__ import annotations

from collections.abc import Iterable, Sequence

from vicarious.planning.strips import Operator, PlanningError, State, as_conditions

__all__ = ["OperatorLearner", "Segment", "operator_table"]

#: One observed segment: the demonstrator's conditions at its first and its last frame.
Segment = tuple[State, State]


class OperatorLearner:
    """One new operator per segment, named ``Op0``, ``Op1``, … in observation order.

    CH §3.3: preconditions are the demonstrator's conditions at the segment's
    start, effects its conditions at the end; no refinement and no merging of
    similar segments. The STRIPS reading (spec §7 [P]): add = end state,
    delete = preconditions − end state.

    Args:
        vocabulary: The condition names the imitator can recognise (CH Fig. 6);
            None accepts any name.
        prefix: Operator names are ``prefix`` followed by the index.

    Attributes:
        operators_: The learned operators in observation order.
        vocabulary_: The vocabulary used (the given one, or every name seen).
    """

    def __init__(self, *, vocabulary: Iterable[str] | None = None, prefix: str = "Op") -> None:
        self.vocabulary = vocabulary
        self.prefix = prefix

    def fit(self, segments: Iterable[Sequence[Iterable[str]]]) -> OperatorLearner:
        """Learn one operator from each (start state, end state) segment.

        Raises:
            PlanningError: for a segment that is not a pair, or a condition outside
                ``vocabulary``, naming the segment.
        """
        if not isinstance(self.prefix, str) or not self.prefix:
            raise PlanningError(
                f"OperatorLearner: prefix {self.prefix!r} is not a non-empty string"
            )
        vocab = None if self.vocabulary is None else as_conditions(self.vocabulary, "vocabulary")
        operators: list[Operator] = []
        seen: set[str] = set()
        for k, segment in enumerate(segments):
            if isinstance(segment, str | bytes) or len(segment) != 2:
                raise PlanningError(f"segment {k}: expected (start state, end state)")
            start = as_conditions(segment[0], f"segment {k} start state")
            end = as_conditions(segment[1], f"segment {k} end state")
            if vocab is not None:
                unknown = (start | end) - vocab
                if unknown:
                    raise PlanningError(
                        f"segment {k}: unknown conditions {', '.join(sorted(unknown))}"
                    )
            seen |= start | end
            operators.append(Operator(f"{self.prefix}{k}", start, end, start - end))
        self.operators_ = tuple(operators)
        self.vocabulary_ = frozenset(seen) if vocab is None else vocab
        return self


def _cell(conditions: State) -> str:
    return " ".join(sorted(conditions)) if conditions else "<none>"


def operator_table(operators: Iterable[Operator], *, labels: Sequence[str] | None = None) -> str:
    """A Markdown table like CH Figure 7: name, preconditions, effects (add, delete).

    Args:
        operators: The operators.
        labels: Optionally the demonstrator's name of each operator (first column).
    """
    ops = list(operators)
    head = ["operator", "preconditions", "effects (add)", "delete"]
    if labels is not None:
        head.insert(0, "demonstrator's step")
    rows = ["| " + " | ".join(head) + " |", "|" + "---|" * len(head)]
    for k, op in enumerate(ops):
        cells = [op.name, _cell(op.pre), _cell(op.add), _cell(op.delete)]
        if labels is not None:
            cells.insert(0, labels[k] if k < len(labels) else "")
        rows.append("| " + " | ".join(cells) + " |")
    return "\n".join(rows) + "\n"
