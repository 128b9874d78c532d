"""The simulated Khepera world (spec §1): arenas, robots with grippers, objects, sensors."""

from __future__ import annotations

from vicarious.world import constants
from vicarious.world.arena import (
    Arena,
    Home,
    Room,
    ch_arena,
    gmmh_arena,
    gmmh_corridor,
    gmmh_twin_corridors,
)
from vicarious.world.bodies import IDLE, Action, Robot, WorldObject
from vicarious.world.config import (
    ObjectSpec,
    RobotSpec,
    WorldConfig,
    config_from_dict,
    config_to_dict,
)
from vicarious.world.physics import wrap_angle
from vicarious.world.render import (
    COLOUR_RGB,
    compose_panels,
    render_world,
    with_side_panel,
    write_gif,
)
from vicarious.world.scenes import (
    TRAINING_SETUPS,
    VL_COLOURS,
    VL_LAYOUTS,
    WALL_LENGTH,
    ch_demo1_scene,
    ch_demo2_scene,
    ch_vl_scene,
    ch_wall_scene,
    gmmh_recall_scene,
    gmmh_training_scene,
    random_free_point,
    training_places_rng,
    wall_markers,
    wall_slots,
)
from vicarious.world.types import Arm, Colour, Fingers, FoodType, Kind
from vicarious.world.world import CameraView, World, WorldState

__all__ = [
    "COLOUR_RGB",
    "IDLE",
    "TRAINING_SETUPS",
    "VL_COLOURS",
    "VL_LAYOUTS",
    "WALL_LENGTH",
    "Action",
    "Arena",
    "Arm",
    "CameraView",
    "Colour",
    "Fingers",
    "FoodType",
    "Home",
    "Kind",
    "ObjectSpec",
    "Robot",
    "RobotSpec",
    "Room",
    "World",
    "WorldConfig",
    "WorldObject",
    "WorldState",
    "ch_arena",
    "ch_demo1_scene",
    "ch_demo2_scene",
    "ch_vl_scene",
    "ch_wall_scene",
    "compose_panels",
    "config_from_dict",
    "config_to_dict",
    "constants",
    "gmmh_arena",
    "gmmh_corridor",
    "gmmh_recall_scene",
    "gmmh_training_scene",
    "gmmh_twin_corridors",
    "random_free_point",
    "render_world",
    "training_places_rng",
    "wall_markers",
    "wall_slots",
    "with_side_panel",
    "wrap_angle",
    "write_gif",
]
