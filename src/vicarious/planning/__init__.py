"""STRIPS operators learned from segments, regression planners and PDDL in and out (CH §3.3–3.6)."""

from __future__ import annotations

from vicarious.planning.forward import ff
from vicarious.planning.relaxed import ff_value
from vicarious.planning.learning import OperatorLearner, Segment, operator_table
from vicarious.planning.lifted import LearnedAction, LiftedOperatorLearner, domain_text
from vicarious.planning.negation import (
    NOT_PREFIX,
    complete_state,
    negation,
    with_negative_preconditions,
)
from vicarious.planning.pddl import (
    PDDLTask,
    export_pddl,
    load_pddl,
    parse_plan_text,
    plan_text,
    sanitise,
)
from vicarious.planning.regression import (
    D_MAX,
    ChoicePoint,
    Plan,
    SearchOutcome,
    SearchStats,
    backtrack,
    dfid,
    regression_plan,
)
from vicarious.planning.search import SEARCHES, STRONGEST, gbfs, ida, search
from vicarious.planning.signatures import Signatures, parse_signatures, read_signatures
from vicarious.planning.strips import Operator, PDDLError, PlanningError, State, Task
from vicarious.planning.traces import Atom, Trace, Transition, parse_trace, read_traces

__all__ = [
    "D_MAX",
    "NOT_PREFIX",
    "SEARCHES",
    "STRONGEST",
    "Atom",
    "ChoicePoint",
    "LearnedAction",
    "LiftedOperatorLearner",
    "Operator",
    "OperatorLearner",
    "PDDLError",
    "PDDLTask",
    "Plan",
    "PlanningError",
    "SearchOutcome",
    "SearchStats",
    "Segment",
    "Signatures",
    "State",
    "Task",
    "Trace",
    "Transition",
    "backtrack",
    "complete_state",
    "dfid",
    "domain_text",
    "export_pddl",
    "ff",
    "ff_value",
    "gbfs",
    "ida",
    "load_pddl",
    "negation",
    "operator_table",
    "parse_plan_text",
    "parse_signatures",
    "parse_trace",
    "plan_text",
    "read_signatures",
    "read_traces",
    "regression_plan",
    "sanitise",
    "search",
    "with_negative_preconditions",
]
