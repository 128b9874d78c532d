"""CH §4.4's task as data: Figure 7, the goal, segments of a recorded demonstration."""

from __future__ import annotations

import pytest

from vicarious.errors import ConfigError
from vicarious.execution.ch_task import (
    FIGURE7,
    GOAL,
    distinct_plans,
    figure7_operators,
    implied_aside,
    matches_figure7,
    record_demonstration,
    segments_from_trace,
)


def test_figure7_read_as_operators_matches_its_own_rows() -> None:
    ops = figure7_operators()
    assert [op.name for op in ops] == [row[1] for row in FIGURE7]
    assert all(matches_figure7(op, k) for k, op in enumerate(ops))
    assert ops[3].add >= GOAL  # only Drop-Green brings green next to blue


def test_near_is_set_aside_only_where_nextto_holds() -> None:
    conds = frozenset({"Near-Green", "Nextto-Green", "Near-Red"})
    assert implied_aside(conds) == {"Nextto-Green", "Near-Red"}


def test_retries_of_a_plan_fold_together() -> None:
    plans = (("Op0", "Op1"), ("Op0", "Op1"), ("Op4",), ("Op0", "Op1"))
    assert distinct_plans(plans) == [("Op0", "Op1"), ("Op4",), ("Op0", "Op1")]


def test_segments_of_a_demonstration_and_bad_boundaries() -> None:
    trace = record_demonstration("ch-demo1", 0)
    segs = segments_from_trace(trace, trace.boundaries())
    assert len(segs) == len(trace.boundaries()) + 1 == 4
    assert segs[0][0] == trace.conditions_at(0)
    with pytest.raises(ConfigError, match="not increasing frames"):
        segments_from_trace(trace, [30, 10])
    with pytest.raises(ConfigError, match="not increasing frames"):
        segments_from_trace(trace, [len(trace)])
