"""An imitator's run on disk: every frame as a Trace, its event log beside it (CH §3.6).

A run directory is a demonstration directory (``vicarious show`` draws it) with one
more file, ``meta/events.json``: the imitator's plans, steps, failures and repairs.
Frames are labelled with the operator being executed; the last frame of each step
that succeeded carries a +1 signal, so a run reads like a demonstration of its own.
"""

from __future__ import annotations

import json
from collections.abc import Callable, Sequence
from pathlib import Path
from typing import Any, Protocol

from vicarious.demonstration import RecordingWorld, Trace, save_trace
from vicarious.errors import DataError
from vicarious.execution.events import Event, EventLog
from vicarious.execution.imitator import ImitatorOutcome
from vicarious.fileio import atomic_write_text
from vicarious.world import World

__all__ = [
    "EVENTS_PATH",
    "IDLE_LABEL",
    "RunsInWorld",
    "event_panel",
    "frame_labels",
    "load_events",
    "record_run",
    "save_run",
]

#: Where a run directory keeps its event log.
EVENTS_PATH = "meta/events.json"
#: The label of frames outside any step.
IDLE_LABEL = "(no step)"
_EVENT_KEYS = {"time", "frame", "kind", "detail"}


def frame_labels(log: EventLog, n_frames: int) -> tuple[list[str], list[int], tuple[str, ...]]:
    """Per-frame labels and signals of a run, and the label vocabulary, from its log.

    A step started at frame f and ended (succeeded or failed) at frame g covers the
    frames f .. g-1; a success puts +1 on frame g-1, the step's last.
    """
    labels = [IDLE_LABEL] * n_frames
    signals = [0] * n_frames
    vocabulary = [IDLE_LABEL]
    started: Event | None = None
    for event in log.events:
        if event.kind == "step-started":
            started = event
        elif event.kind in ("step-succeeded", "step-failed") and started is not None:
            name = str(started.detail["operator"])
            if name not in vocabulary:
                vocabulary.append(name)
            first, end = max(0, started.frame), min(n_frames, event.frame)
            labels[first:end] = [name] * max(0, end - first)
            if event.kind == "step-succeeded" and 0 < end <= n_frames:
                signals[end - 1] = 1
            started = None
    return labels, signals, tuple(vocabulary)


class RunsInWorld(Protocol):
    """An imitator: ``Imitator`` or ``SequenceImitator``."""

    def run(self, world: World) -> ImitatorOutcome:
        """Act in ``world`` until done or out of time."""
        ...


def record_run(
    imitator: RunsInWorld, world: RecordingWorld, scenario: str
) -> tuple[ImitatorOutcome, Trace]:
    """Run ``imitator`` in ``world`` and return its outcome and every frame as a Trace."""
    outcome = imitator.run(world)
    labels, signals, vocabulary = frame_labels(outcome.log, world.n_frames)
    trace = world.trace(
        labels, signals, vocabulary=vocabulary, scenario=scenario, completed=outcome.success
    )
    return outcome, trace


def save_run(trace: Trace, log: EventLog, directory: str | Path) -> Path:
    """Write a run directory: the trace as ``save_trace`` does, and ``meta/events.json``."""
    root = Path(directory)
    path = save_trace(trace, root)
    text = json.dumps({"events": log.to_json()}, indent=1, allow_nan=False) + "\n"
    try:
        atomic_write_text(root / EVENTS_PATH, text)
    except OSError as exc:
        raise DataError(f"{root / EVENTS_PATH}: cannot write the event log ({exc})") from exc
    return path


def _event(item: Any, where: str) -> Event:
    if not isinstance(item, dict) or set(item) != _EVENT_KEYS:
        raise DataError(f"{where}: an event must have exactly the keys {sorted(_EVENT_KEYS)}")
    time, frame, kind, detail = item["time"], item["frame"], item["kind"], item["detail"]
    if isinstance(frame, bool) or not isinstance(frame, int) or frame < 0:
        raise DataError(f"{where}: frame must be an integer ≥ 0, got {frame!r}")
    if isinstance(time, bool) or not isinstance(time, int | float):
        raise DataError(f"{where}: time must be a number, got {time!r}")
    if not isinstance(kind, str) or not isinstance(detail, dict):
        raise DataError(f"{where}: kind must be a string and detail an object")
    return Event(float(time), frame, kind, detail)


def load_events(directory: str | Path) -> EventLog | None:
    """The event log of a run directory, or None for a plain demonstration.

    Raises:
        DataError: naming the file and the event for a log that cannot be read.
    """
    path = Path(directory) / EVENTS_PATH
    if not path.exists():
        return None
    try:
        data = json.loads(path.read_text(encoding="utf-8"))
    except (OSError, UnicodeDecodeError, json.JSONDecodeError) as exc:
        raise DataError(f"{path}: cannot read the event log ({exc})") from exc
    if not isinstance(data, dict) or not isinstance(data.get("events"), list):
        raise DataError(f"{path}: expected an object with a list 'events'")
    log = EventLog()
    log.events = [_event(item, f"{path}: event {k}") for k, item in enumerate(data["events"])]
    return log


def _short(name: object) -> str:
    """An operator's name with its repair marks counted: ``Op3*******`` is ``Op3*7``."""
    text = str(name)
    base = text.rstrip("*")
    marks = len(text) - len(base)
    return base if marks == 0 else f"{base}*" if marks == 1 else f"{base}*{marks}"


#: The panel's key to the repair marks (CH §3.6: a repaired operator is a new copy).
REPAIR_LEGEND = "*N: the N-th repaired copy of an operator"


def _describe(event: Event) -> str:
    detail = event.detail
    if "plan" in detail:
        what = " ".join(_short(n) for n in detail["plan"])
    elif "effects" in detail:
        effects = ",".join(str(e) for e in detail["effects"])
        what = f"{_short(detail.get('operator', ''))} -{effects}"
    else:
        what = _short(detail.get("operator", ""))
    return f"{event.time:6.0f} {event.kind} {what}".rstrip()


def event_panel(
    log: EventLog, base: Callable[[Trace, int], list[str]], recent: int = 8
) -> Callable[[Trace, int], list[str]]:
    """An annotation for ``animate``: ``base``'s lines, the current plan and recent events."""

    def lines(trace: Trace, t: int) -> list[str]:
        frame = int(trace.frame_index[t])
        seen: Sequence[Event] = log.at(frame)
        plans = [e for e in seen if e.kind == "plan"]
        plan = [str(n) for n in plans[-1].detail["plan"]] if plans else []
        step = trace.label_at(t)
        shown = " ".join(f"[{_short(n)}]" if n == step else _short(n) for n in plan)
        out = [*base(trace, t), "", f"plan: {shown or '(none)'}", "events:"]
        out += [f" {_describe(e)}" for e in seen[-recent:]] or [" (none yet)"]
        if any("*" in line for line in out):
            out += ["", REPAIR_LEGEND]
        return out

    return lines
