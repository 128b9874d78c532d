"""Perception (spec §2): CH planning conditions, CH sector input, GMMH state vectors."""

from __future__ import annotations

from vicarious.perception.conditions import (
    NEAR_RADIUS,
    PERCEPTION_RADIUS,
    body_fits,
    collection_name,
    condition_vocabulary,
    conditions,
    is_clear,
)
from vicarious.perception.foraging import (
    D_CLOSE,
    D_NEXT,
    FoodDistance,
    ForagingState,
    PerceivedFood,
    StateVariant,
    foraging_state,
    perceived_food,
)
from vicarious.perception.sectors import SECTOR_NAMES, SECTORS, sector_input

__all__ = [
    "D_CLOSE",
    "D_NEXT",
    "NEAR_RADIUS",
    "PERCEPTION_RADIUS",
    "SECTORS",
    "SECTOR_NAMES",
    "FoodDistance",
    "ForagingState",
    "PerceivedFood",
    "StateVariant",
    "body_fits",
    "collection_name",
    "condition_vocabulary",
    "conditions",
    "foraging_state",
    "is_clear",
    "perceived_food",
    "sector_input",
]
