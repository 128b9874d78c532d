"""Hand-coded reactive behaviours, demonstrators and the GMMH foraging teacher (spec §3)."""

from __future__ import annotations

from vicarious.behaviours.demonstrator import (
    NEGATIVE,
    NO_SIGNAL,
    POSITIVE,
    Decision,
    Demonstrator,
)
from vicarious.behaviours.foraging import (
    CORRECT_BEHAVIOUR,
    Behaviour,
    ForagingAgent,
    Situation,
    correct_behaviour,
    situation_of,
)
from vicarious.behaviours.steering import bearing_to, steer_to, turn_in_place

__all__ = [
    "CORRECT_BEHAVIOUR",
    "NEGATIVE",
    "NO_SIGNAL",
    "POSITIVE",
    "Behaviour",
    "Decision",
    "Demonstrator",
    "ForagingAgent",
    "Situation",
    "bearing_to",
    "correct_behaviour",
    "situation_of",
    "steer_to",
    "turn_in_place",
]
