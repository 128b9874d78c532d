"""Operator learning from segments, and Figure 7 from the recorded CH demonstrators."""

from __future__ import annotations

import pytest

from vicarious.behaviours import scenario, scenario_seeds
from vicarious.demonstration import Trace, record
from vicarious.execution.ch_task import implied_aside, segments_from_trace
from vicarious.planning import Operator, OperatorLearner, PlanningError

from .conftest import FIGURE7_ROWS


def test_one_operator_per_segment_in_order() -> None:
    segs = [(set(), {"a", "b"}), ({"a", "b"}, {"c"}), ({"c"}, {"c", "d"})]
    ops = OperatorLearner().fit(segs).operators_
    assert [o.name for o in ops] == ["Op0", "Op1", "Op2"]
    assert ops[1] == Operator("Op1", frozenset({"a", "b"}), frozenset({"c"}), frozenset({"a", "b"}))
    assert ops[2].delete == frozenset()


def _segments(trace: Trace) -> list[tuple[frozenset[str], frozenset[str]]]:
    return segments_from_trace(trace, trace.boundaries())


def test_vocabulary_and_bad_segments() -> None:
    with pytest.raises(PlanningError, match="segment 1: unknown conditions Nearr-Green"):
        OperatorLearner(vocabulary={"Near-Green"}).fit([((), ()), ((), {"Nearr-Green"})])
    with pytest.raises(PlanningError, match="segment 0"):
        OperatorLearner().fit([({"a"},)])


def _trace(name: str, seed: int) -> Trace:
    sc = scenario(name)
    rng, world_seed = scenario_seeds(seed)
    return record(
        sc.scene(rng), sc.demonstrator(), seed=world_seed, max_steps=sc.max_steps, scenario=name
    )


def test_learner_on_ch_demonstrators_reproduces_figure7() -> None:
    segs = _segments(_trace("ch-demo1", 0)) + _segments(_trace("ch-demo2", 0))
    ops = OperatorLearner().fit(segs).operators_
    assert len(ops) == 9
    exact = []
    for op, (name, pre, eff) in zip(ops, FIGURE7_ROWS, strict=True):
        assert op.name == name
        if (implied_aside(op.pre), implied_aside(op.add)) == (
            frozenset(pre.split()),
            frozenset(eff.split()),
        ):
            exact.append(name)
    # Rows that match Figure 7 exactly (Near-X implied by Nextto-X aside). The others
    # differ by conditions our perception sees and CH's did not:
    #   Op2 effects and Op3 preconditions: + Facing-Blue (the robot ends facing the blue);
    #   Op3 effects: + Near-Blue, Facing-Blue (the dropped green stays by the blue);
    #   Op8 preconditions: + Clear-Red (the dropped red is free to pick up again).
    assert exact == ["Op0", "Op1", "Op4", "Op5", "Op6", "Op7"]
    assert ops[2].add - frozenset(FIGURE7_ROWS[2][2].split()) == {"Facing-Blue"}
    assert implied_aside(ops[8].pre) - {"Nextto-Red", "Facing-Red"} == {"Clear-Red"}
