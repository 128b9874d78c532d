"""The CH imitator: the one package that joins planning, reactive modules, perception and world."""

from __future__ import annotations

from vicarious.execution.events import Event, EventLog
from vicarious.execution.imitator import MAX_TIME, Imitator, ImitatorOutcome
from vicarious.execution.inputs import input_names, module_input
from vicarious.execution.modules import DECISION_STEPS, PRIMITIVES, ReactiveModule
from vicarious.execution.monitor import RHO, T0, StepMonitor
from vicarious.execution.observe import Observed, observe, segments_of

__all__ = [
    "DECISION_STEPS",
    "MAX_TIME",
    "PRIMITIVES",
    "RHO",
    "T0",
    "Event",
    "EventLog",
    "Imitator",
    "ImitatorOutcome",
    "Observed",
    "ReactiveModule",
    "StepMonitor",
    "input_names",
    "module_input",
    "observe",
    "segments_of",
]
