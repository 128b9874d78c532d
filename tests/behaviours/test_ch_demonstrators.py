"""The CH demonstrators carry out their plans in the simulated world and signal each step."""

from __future__ import annotations

import numpy as np
import pytest

from vicarious.behaviours import (
    NEGATIVE,
    POSITIVE,
    PlanDemonstrator,
    demonstrator_one,
    demonstrator_two,
    wall_builder,
    wall_complete,
)
from vicarious.perception import conditions
from vicarious.world import (
    Colour,
    ObjectSpec,
    RobotSpec,
    World,
    WorldConfig,
    ch_arena,
    ch_demo1_scene,
    ch_demo2_scene,
    ch_wall_scene,
)

SCENES = {"ch-demo1": ch_demo1_scene, "ch-demo2": ch_demo2_scene, "ch-wall": ch_wall_scene}
PLANS = {"ch-demo1": demonstrator_one, "ch-demo2": demonstrator_two, "ch-wall": wall_builder}


def _run(name: str, seed: int, max_steps: int = 8000) -> tuple[World, PlanDemonstrator, list]:
    world = World(SCENES[name](np.random.default_rng(seed)), seed=seed)
    dem = PLANS[name]()
    dem.reset(world)
    log = []
    for _ in range(max_steps):
        d = dem.decide(world)
        log.append((d.label, d.signal, conditions(world, 0)))
        if d.done:
            break
        world.step(d.actions)
    return world, dem, log


@pytest.mark.parametrize("seed", [0, 1, 2])
def test_demonstrator_one_puts_green_next_to_blue(seed: int) -> None:
    _world, dem, log = _run("ch-demo1", seed)
    assert dem.step_index == 4 and not dem.failed
    ends = [(label, conds) for label, signal, conds in log if signal == POSITIVE]
    assert [label for label, _ in ends] == ["Go-Green", "Pickup-Green", "Go-Blue", "Drop-Green"]
    # CH Figure 7's effects (ours may add the Near-X that Nextto-X implies).
    assert {"Nextto-Green", "Facing-Green", "Clear-Green"} <= ends[0][1]
    assert ends[1][1] == frozenset({"Holding-Green"})
    assert {"Holding-Green", "Near-Blue", "Clear-Blue"} <= ends[2][1]
    assert "Near-GreenBlue-Collection" in ends[3][1]


@pytest.mark.parametrize("seed", [0, 1, 2])
def test_demonstrator_two_unblocks_green(seed: int) -> None:
    _world, dem, log = _run("ch-demo2", seed)
    assert dem.step_index == 5 and not dem.failed
    ends = [(label, conds) for label, signal, conds in log if signal == POSITIVE]
    labels = [label for label, _ in ends]
    assert labels == ["Go-Red", "Pickup-Red", "Pull-Away", "Drop-Red", "Go-Green"]
    assert "Clear-Green" not in log[0][2]  # blocked at the start
    assert {"Near-Green", "Nextto-Red", "Near-GreenRed-Collection"} <= ends[0][1]
    assert {"Holding-Red", "Clear-Green"} <= ends[1][1]
    assert ends[2][1] == frozenset({"Holding-Red"})
    assert {"Nextto-Red", "Facing-Red", "Clear-Red"} <= ends[3][1]
    assert {"Nextto-Green", "Facing-Green", "Clear-Green"} <= ends[4][1]


def test_wall_builder_builds_a_wall_of_five() -> None:
    world, _dem, log = _run("ch-wall", 0, max_steps=12000)
    assert wall_complete(world)
    ends = [label for label, signal, _ in log if signal == POSITIVE]
    cycle = ["Go-Block", "Pickup-Block", "Go-Wall", "Go-Wall-End", "Drop-Block"]
    assert ends == cycle * 5


def test_negative_signal_while_touching_red() -> None:
    # The robot starts against a red object on its way to green: demonstrator one's
    # Go-Green frames carry the negative signal while the contact lasts.
    red_x = 0.3 + 0.0275 + 0.0125 + 0.0005
    objects = (
        ObjectSpec(Colour.RED, red_x, 0.3),
        ObjectSpec(Colour.GREEN, 0.3, 0.9),
        ObjectSpec(Colour.BLUE, 0.9, 0.9),
    )
    world = World(WorldConfig(ch_arena(), (RobotSpec(0.3, 0.3, 0.0),), objects), seed=0)
    world.step([(0.0, 0.0, 0.0, 0.0)])
    dem = demonstrator_one()
    dem.reset(world)
    first = dem.decide(world)
    assert first.label == "Go-Green" and first.signal == NEGATIVE
    for _ in range(200):
        world.step(dem.decide(world).actions)
    later = dem.decide(world)
    assert later.signal != NEGATIVE  # it has moved off


def test_demonstrator_two_never_signals_negative_in_its_red_steps() -> None:
    _, _, log = _run("ch-demo2", 0)
    negatives = {label for label, signal, _ in log if signal == NEGATIVE}
    assert not {"Go-Red", "Pickup-Red"} & negatives


def test_same_seed_same_demonstration() -> None:
    a = _run("ch-demo1", 4)[2]
    b = _run("ch-demo1", 4)[2]
    assert a == b
