"""The imitator's event log and the one phrase every command prints of it."""

from __future__ import annotations

from vicarious.execution.events import EventLog


def test_the_summary_counts_plans_attempts_and_failures() -> None:
    log = EventLog()
    log.add(0.0, 0, "plan", plan=["Op0", "Op1"])
    for t, kind in enumerate(("step-started", "step-failed", "step-started", "step-succeeded")):
        log.add(float(t), t, kind, operator="Op0")
    log.add(5.0, 5, "plan", plan=["Op1"])
    assert log.summary() == "2 plans, 2 steps attempted, 1 failed"
    assert EventLog().summary() == "0 plans, 0 steps attempted, 0 failed"
