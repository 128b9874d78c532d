"""The wall domain's descriptives: wall blocks, the wall's end, At-Wall, Hand-Empty."""

from __future__ import annotations

import math

import numpy as np

from vicarious.perception import (
    AT_WALL,
    AT_WALL_END,
    HAND_EMPTY,
    conditions,
    next_free_slot,
    wall_blocks,
    wall_complete,
    wall_condition_vocabulary,
    wall_conditions,
)
from vicarious.world import Colour, World, ch_wall_scene, wall_slots
from vicarious.world import constants as WC


def _world() -> World:
    return World(ch_wall_scene(np.random.default_rng(3)), seed=3)


def _whites(world: World) -> list[int]:
    return [j for j, o in enumerate(world.objects) if o.colour is Colour.WHITE]


def _face(world: World, x: float, y: float) -> None:
    """Put the robot below (x, y), facing up, its grasp point on (x, y)."""
    me = world.robots[0]
    me.x, me.y, me.theta = x, y - WC.GRASP_DISTANCE, math.pi / 2


def test_an_empty_wall_ends_at_its_first_slot() -> None:
    world = _world()
    slots = wall_slots(world.arena.rooms[0])
    assert wall_blocks(world) == frozenset()
    assert next_free_slot(world) == slots[0]
    assert not wall_complete(world)


def test_at_the_wall_end_with_empty_hands() -> None:
    world = _world()
    _face(world, *wall_slots(world.arena.rooms[0])[0])
    state = wall_conditions(world, 0)
    assert {AT_WALL_END, AT_WALL, HAND_EMPTY} <= state
    assert AT_WALL_END not in conditions(world, 0)  # Figure 6's conditions know no wall


def test_a_block_in_a_slot_is_wall_not_building_material() -> None:
    world = _world()
    slots = wall_slots(world.arena.rooms[0])
    j = _whites(world)[0]
    world.objects[j].x, world.objects[j].y = slots[0]
    assert wall_blocks(world) == frozenset({j})
    assert next_free_slot(world) == slots[1]
    _face(world, *slots[0])
    state = wall_conditions(world, 0)
    assert {"Nextto-Wall", "Near-Wall", "Facing-Wall"} <= state
    assert "Nextto-White" not in state and "Nextto-White" in conditions(world, 0)
    assert AT_WALL_END not in state


def test_five_placed_blocks_complete_the_wall() -> None:
    world = _world()
    for j, (x, y) in zip(_whites(world), wall_slots(world.arena.rooms[0]), strict=False):
        world.objects[j].x, world.objects[j].y = x, y
    assert wall_complete(world)
    assert next_free_slot(world) is None


def test_far_from_the_wall_and_every_name_in_the_vocabulary() -> None:
    world = _world()
    me = world.robots[0]
    me.x, me.y = 0.2, 0.2
    state = wall_conditions(world, 0)
    assert AT_WALL not in state and AT_WALL_END not in state
    assert state <= set(wall_condition_vocabulary())
