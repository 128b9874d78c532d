"""The rows and levels an experiment's comparison with the paper is made of."""

from __future__ import annotations

from vicarious.runner.judging import Row, level_of, stat_row


def test_a_summary_becomes_a_row_with_its_spread_scaled() -> None:
    summary = {"mean": 2.0, "std": 0.5, "ci_low": 1.5, "ci_high": 2.5, "n": 10}
    assert stat_row("time, s", 3.0, summary, scale=10.0) == Row(
        "time, s", 3.0, 20.0, 5.0, (15.0, 25.0), 10
    )
    assert stat_row("nothing", None, {"n": 0}) == Row("nothing", None, None, n=0)


def test_the_level_is_reproduced_partly_or_not() -> None:
    assert level_of([True, True]) == "reproduced"
    assert level_of([True, False]) == "partly"
    assert level_of([False, False]) == "not"
