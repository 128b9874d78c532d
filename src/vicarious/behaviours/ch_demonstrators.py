"""The CH demonstrators (Figure 7, §4.3): two plans for green-next-to-blue and the wall builder."""

from __future__ import annotations

import math
from collections.abc import Callable

from vicarious.behaviours.plans import PlanDemonstrator, PlanStep
from vicarious.behaviours.reactive import (
    Approach,
    Carry,
    Drop,
    PickUp,
    PullAway,
    nearest_of_colour,
)
from vicarious.errors import ConfigError
from vicarious.perception.wall import wall_blocks, wall_complete
from vicarious.world import WALL_LENGTH, Colour, World, wall_slots

__all__ = [
    "DEMONSTRATORS",
    "demonstrator_one",
    "demonstrator_two",
    "touching_red",
    "wall_builder",
    "wall_complete",
]

#: Gap left between a carried object and the one it is brought to, metres (our choice):
#: dropped there it makes a Near-XY-Collection (edge gap ≤ 2 cm).
DROP_GAP = 0.006
#: The builder waits this far in front of the wall before placing (our choice).
WALL_APPROACH = 0.20


def touching_red(world: World, robot: int = 0) -> bool:
    """CH §4.2's state to avoid: the robot touches a red object."""
    return any(world.objects[j].colour is Colour.RED for j in world.touching[robot])


def _colour(world: World, colour: Colour) -> int:
    j = nearest_of_colour(world, 0, colour)
    if j is None:
        raise ConfigError(f"the scene has no {colour.name.lower()} object on the floor")
    return j


def _go(colour: Colour) -> PlanStep:
    return PlanStep(f"Go-{colour.title}", lambda w: Approach(0, _colour(w, colour)))


def _pickup(colour: Colour) -> PlanStep:
    return PlanStep(f"Pickup-{colour.title}", lambda w: PickUp(0))


def _carry_to(target: Colour) -> PlanStep:
    standoff = 0.0125 * 2 + DROP_GAP

    def make(world: World) -> Carry:
        return Carry(0, _colour(world, target), standoff=standoff)

    return PlanStep(f"Go-{target.title}", make)


def _drop(colour: Colour) -> PlanStep:
    return PlanStep(f"Drop-{colour.title}", lambda w: Drop(0))


def demonstrator_one() -> PlanDemonstrator:
    """CH Figure 7, demonstrator one: Go-Green, Pickup-Green, Go-Blue, Drop-Green.

    The negative signal marks frames touching red.
    """
    steps = [
        _go(Colour.GREEN),
        _pickup(Colour.GREEN),
        _carry_to(Colour.BLUE),
        _drop(Colour.GREEN),
    ]
    return PlanDemonstrator("ch-demo1", steps, avoid=lambda w, label: touching_red(w))


def demonstrator_two() -> PlanDemonstrator:
    """CH Figure 7, demonstrator two: Go-Red, Pickup-Red, Pull-Away, Drop-Red, Go-Green.

    Red blocks green (``ch_demo2_scene``); moving it unblocks green. Touching red is
    the plan in the red steps, so only the other steps signal it negatively.
    """

    def pull_away(world: World) -> PullAway:
        return PullAway(0, _colour(world, Colour.GREEN))

    steps = [
        _go(Colour.RED),
        _pickup(Colour.RED),
        PlanStep("Pull-Away", pull_away),
        _drop(Colour.RED),
        _go(Colour.GREEN),
    ]
    red_steps = {"Go-Red", "Pickup-Red"}
    return PlanDemonstrator(
        "ch-demo2", steps, avoid=lambda w, label: label not in red_steps and touching_red(w)
    )


def wall_builder(cycles: int = WALL_LENGTH) -> PlanDemonstrator:
    """CH §4.3: go to a block, pick it up, bring it to the wall, move to the end, drop — ×5.

    The wall grows from the left marker; each block is put down from the arena side,
    facing the wall. ``cycles`` < 5 places only that many blocks (the imitator of CH
    §4.3 watches one cycle).

    Raises:
        ConfigError: unless 1 ≤ ``cycles`` ≤ ``WALL_LENGTH``.
    """
    if not 1 <= cycles <= WALL_LENGTH:
        raise ConfigError(f"wall building: cycles must be in 1..{WALL_LENGTH}, got {cycles}")

    def go_block(world: World) -> Approach:
        target = nearest_of_colour(world, 0, Colour.WHITE, exclude=tuple(wall_blocks(world)))
        if target is None:
            raise ConfigError("wall building: no loose white block left")
        return Approach(0, target)

    def to_wall(world: World) -> Carry:
        slots = wall_slots(world.arena.rooms[0])
        mx = sum(x for x, _ in slots) / len(slots)
        return Carry(0, (mx, slots[0][1] - WALL_APPROACH), standoff=0.0)

    def to_end(k: int) -> Callable[[World], Carry]:
        def make(world: World) -> Carry:
            slot = wall_slots(world.arena.rooms[0])[k]
            return Carry(0, slot, standoff=0.0, direction=-math.pi / 2)

        return make

    steps: list[PlanStep] = []
    for k in range(cycles):
        steps += [
            PlanStep("Go-Block", go_block),
            PlanStep("Pickup-Block", lambda w: PickUp(0)),
            PlanStep("Go-Wall", to_wall),
            PlanStep("Go-Wall-End", to_end(k)),
            PlanStep("Drop-Block", lambda w: Drop(0)),
        ]
    return PlanDemonstrator("ch-wall", steps, avoid=lambda w, label: touching_red(w))


#: The CH demonstrators by scenario name.
DEMONSTRATORS = {
    "ch-demo1": demonstrator_one,
    "ch-demo2": demonstrator_two,
    "ch-wall": wall_builder,
}
