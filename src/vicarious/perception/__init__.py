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
    object_conditions,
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
from vicarious.perception.wall import (
    AT_WALL,
    AT_WALL_DISTANCE,
    AT_WALL_END,
    HAND_EMPTY,
    SLOT_TOLERANCE,
    WALL,
    is_gripper_condition,
    next_free_slot,
    wall_blocks,
    wall_complete,
    wall_condition_vocabulary,
    wall_conditions,
)

__all__ = [
    "AT_WALL",
    "AT_WALL_DISTANCE",
    "AT_WALL_END",
    "D_CLOSE",
    "D_NEXT",
    "HAND_EMPTY",
    "NEAR_RADIUS",
    "PERCEPTION_RADIUS",
    "SECTORS",
    "SECTOR_NAMES",
    "SLOT_TOLERANCE",
    "WALL",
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
    "is_gripper_condition",
    "next_free_slot",
    "object_conditions",
    "perceived_food",
    "sector_input",
    "wall_blocks",
    "wall_complete",
    "wall_condition_vocabulary",
    "wall_conditions",
]
