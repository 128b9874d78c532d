"""The imitator's event log: plans, steps, failures and repairs, for reports and animations."""

from __future__ import annotations

from dataclasses import asdict, dataclass, field
from typing import Any

__all__ = ["Event", "EventLog"]


@dataclass(frozen=True)
class Event:
    """One thing that happened.

    Attributes:
        time: Simulated seconds since the imitator started.
        frame: World step at which it happened.
        kind: ``plan``, ``no-plan``, ``step-started``, ``step-succeeded``, ``step-failed``,
            ``backtrack``, ``effect-deleted``, ``operator-deprecated``, ``retry``,
            ``goal-reached``, ``gave-up``, ``reflex`` (the back-off reflex, ``execution.reflex``).
        detail: What it concerned (operator names, effects, the plan).
    """

    time: float
    frame: int
    kind: str
    detail: dict[str, Any] = field(default_factory=dict)


class EventLog:
    """An append-only list of events."""

    def __init__(self) -> None:
        self.events: list[Event] = []

    def add(self, time: float, frame: int, kind: str, **detail: Any) -> Event:
        """Record an event."""
        event = Event(time, frame, kind, detail)
        self.events.append(event)
        return event

    def of(self, kind: str) -> list[Event]:
        """Every event of one kind."""
        return [e for e in self.events if e.kind == kind]

    def plans(self) -> list[tuple[str, ...]]:
        """The plans made, as operator names, in order."""
        return [tuple(e.detail["plan"]) for e in self.of("plan")]

    def summary(self) -> str:
        """The run in one phrase, as every command prints it: plans, steps, failures."""
        plans, started = len(self.of("plan")), len(self.of("step-started"))
        failed = len(self.of("step-failed"))
        return f"{plans} plans, {started} steps attempted, {failed} failed"

    def to_json(self) -> list[dict[str, Any]]:
        """JSON-ready events."""
        return [asdict(e) for e in self.events]

    def at(self, frame: int) -> list[Event]:
        """Every event up to ``frame``."""
        return [e for e in self.events if e.frame <= frame]
