"""An imitator run kept frame by frame: labels from the log, the run directory, the panel."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest

from vicarious.demonstration import Trace, annotation, load_trace
from vicarious.errors import DataError
from vicarious.execution import (
    EVENTS_PATH,
    IDLE_LABEL,
    EventLog,
    ImitatorOutcome,
    event_panel,
    frame_labels,
    load_events,
    save_run,
)
from vicarious.execution.recording import REPAIR_LEGEND
from vicarious.experiments.full_planning import FullPlanningConfig, record_imitator_run


@pytest.fixture(scope="module")
def short_run() -> tuple[ImitatorOutcome, Trace]:
    # Fifteen simulated minutes: past the first timeout (T0 = 600 s), so a failure too.
    return record_imitator_run(FullPlanningConfig(max_time=900.0), 0)


def test_frame_labels_follow_the_steps_and_mark_successes() -> None:
    log = EventLog()
    log.add(0.0, 0, "plan", plan=["A", "B"])
    log.add(0.0, 0, "step-started", operator="A")
    log.add(0.4, 4, "step-succeeded", operator="A")
    log.add(0.4, 4, "step-started", operator="B")
    log.add(0.7, 7, "step-failed", operator="B", suspects=["X"])
    labels, signals, vocabulary = frame_labels(log, 9)
    assert labels == ["A"] * 4 + ["B"] * 3 + [IDLE_LABEL] * 2
    assert signals == [0, 0, 0, 1, 0, 0, 0, 0, 0]
    assert vocabulary == (IDLE_LABEL, "A", "B")


def test_a_recorded_run_matches_the_experiments_run_and_its_log(
    short_run: tuple[ImitatorOutcome, Trace],
) -> None:
    outcome, trace = short_run
    # Every world step is a frame, plus the final state.
    assert len(trace) == round(outcome.time * 10) + 1
    started = outcome.log.of("step-started")
    assert started and trace.label_at(started[0].frame) == started[0].detail["operator"]
    assert outcome.log.of("step-failed")
    successes = outcome.log.of("step-succeeded")
    assert int((trace.signal == 1).sum()) == len(successes)
    # Recording twice gives the same run, bit for bit.
    again, trace2 = record_imitator_run(FullPlanningConfig(max_time=900.0), 0)
    assert again.plans == outcome.plans
    assert np.array_equal(trace.robot_pose, trace2.robot_pose)


def test_a_run_directory_round_trips_and_draws_its_events(
    short_run: tuple[ImitatorOutcome, Trace], tmp_path: Path
) -> None:
    outcome, trace = short_run
    save_run(trace, outcome.log, tmp_path / "run")
    assert load_trace(tmp_path / "run") == trace
    log = load_events(tmp_path / "run")
    assert log is not None and log.to_json() == outcome.log.to_json()
    last = len(trace) - 1
    lines = event_panel(log, annotation)(trace, last)
    assert lines[: len(annotation(trace, last))] == annotation(trace, last)
    assert any(line.startswith("plan: ") for line in lines)
    assert any("step-started" in line for line in lines)
    assert load_events(tmp_path) is None


def test_repair_marks_are_counted_and_explained() -> None:
    log = EventLog()
    log.add(0.0, 0, "plan", plan=["Op0", "Op3*******", "Op1*"])
    log.add(1.0, 0, "step-failed", operator="Op3*******", effects=["Clear-Green"])
    panel = event_panel(log, lambda trace, t: [])
    lines = [line for line in panel(_OneFrame(), 0) if line]  # type: ignore[arg-type]
    assert lines[0] == "plan: [Op0] Op3*7 Op1*"  # the step under way in brackets
    assert "step-failed Op3*7 -Clear-Green" in lines[-2] and lines[-1] == REPAIR_LEGEND
    plain = EventLog()
    plain.add(0.0, 0, "plan", plan=["Op0"])
    assert REPAIR_LEGEND not in event_panel(plain, lambda trace, t: [])(_OneFrame(), 0)  # type: ignore[arg-type]


class _OneFrame:
    """The two things ``event_panel`` reads of a trace, for one frame."""

    frame_index = (0,)

    def label_at(self, t: int) -> str:
        return "Op0"


@pytest.mark.parametrize(
    ("text", "what"),
    [
        ("not json", "cannot read"),
        ('{"events": 3}', "list 'events'"),
        ('{"events": [{"time": 0, "frame": -1, "kind": "plan", "detail": {}}]}', "frame"),
        ('{"events": [{"time": 0, "kind": "plan", "detail": {}}]}', "keys"),
    ],
)
def test_a_bad_event_log_names_its_file(tmp_path: Path, text: str, what: str) -> None:
    path = tmp_path / EVENTS_PATH
    path.parent.mkdir(parents=True)
    path.write_text(text)
    with pytest.raises(DataError, match=what) as info:
        load_events(tmp_path)
    assert "events.json" in str(info.value)
