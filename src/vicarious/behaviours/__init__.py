"""Hand-coded reactive behaviours, demonstrators and the GMMH foraging teacher (spec §3)."""

from __future__ import annotations

from vicarious.behaviours.ch_demonstrators import (
    DEMONSTRATORS,
    demonstrator_one,
    demonstrator_two,
    touching_red,
    wall_builder,
    wall_complete,
)
from vicarious.behaviours.demonstrator import (
    NEGATIVE,
    NO_SIGNAL,
    POSITIVE,
    Decision,
    Demonstrator,
    run_demonstration,
)
from vicarious.behaviours.foraging import (
    CORRECT_BEHAVIOUR,
    FORAGE_FAST,
    FORAGE_SLOW,
    Behaviour,
    ForagingAgent,
    Situation,
    correct_behaviour,
    situation_of,
)
from vicarious.behaviours.navigation import approach_direction, detour, pose_is_free
from vicarious.behaviours.plans import PlanDemonstrator, PlanStep
from vicarious.behaviours.reactive import (
    Approach,
    Avoid,
    Carry,
    Drop,
    FollowRobot,
    Orient,
    PickUp,
    PullAway,
    Push,
    ReactiveBehaviour,
    Search,
    nearest_of_colour,
)
from vicarious.behaviours.scenarios import SCENARIOS, Scenario, scenario, scenario_seeds
from vicarious.behaviours.steering import bearing_to, steer_to, turn_in_place
from vicarious.behaviours.teacher import BEHAVIOUR_LABELS, ForagingTeacher

__all__ = [
    "BEHAVIOUR_LABELS",
    "CORRECT_BEHAVIOUR",
    "DEMONSTRATORS",
    "FORAGE_FAST",
    "FORAGE_SLOW",
    "NEGATIVE",
    "NO_SIGNAL",
    "POSITIVE",
    "SCENARIOS",
    "Approach",
    "Avoid",
    "Behaviour",
    "Carry",
    "Decision",
    "Demonstrator",
    "Drop",
    "FollowRobot",
    "ForagingAgent",
    "ForagingTeacher",
    "Orient",
    "PickUp",
    "PlanDemonstrator",
    "PlanStep",
    "PullAway",
    "Push",
    "ReactiveBehaviour",
    "Scenario",
    "Search",
    "Situation",
    "approach_direction",
    "bearing_to",
    "correct_behaviour",
    "demonstrator_one",
    "demonstrator_two",
    "detour",
    "nearest_of_colour",
    "pose_is_free",
    "run_demonstration",
    "scenario",
    "scenario_seeds",
    "situation_of",
    "steer_to",
    "touching_red",
    "turn_in_place",
    "wall_builder",
    "wall_complete",
]
