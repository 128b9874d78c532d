"""One attempt at one operator: the reflex in it, a final gripper change, greedy seconds."""

from __future__ import annotations

from collections.abc import Callable

import pytest

from vicarious.errors import ConfigError
from vicarious.execution import EventLog, Perceive, ReactiveModule, StepRules, execute_step
from vicarious.execution.monitor import Timing
from vicarious.execution.step import StepContext
from vicarious.perception import conditions
from vicarious.planning import Operator
from vicarious.world import Arena, Colour, ObjectSpec, RobotSpec, Room, World, WorldConfig
from vicarious.world import constants as WC


def attempt(
    op: Operator,
    module: ReactiveModule,
    world: World,
    perceive: Perceive,
    rules: StepRules,
    watch: Callable[[World], None] | None = None,
) -> EventLog:
    """One attempt at ``op`` under ``rules`` with a 30 s initial timeout; its event log."""
    log = EventLog()
    execute_step(
        op,
        module,
        world,
        StepContext(0, perceive, log, 1e9, watch),
        timing=Timing(t0=30.0, rho=0.5),
        rules=rules,
    )
    return log


def stuck_step(reflex: bool) -> tuple[World, EventLog]:
    """A forward-only module facing the arena wall, with an effect that never comes."""
    arena = Arena("test", (Room(0.0, 0.0, 0.5, 0.5),))
    robot = RobotSpec(0.5 - WC.ROBOT_RADIUS - 0.001, 0.25, 0.0)
    world = World(WorldConfig(arena, (robot,), motor_noise=0.0, ir=False), 0)
    op = Operator("Op0", frozenset(), frozenset({"Near-Green"}))
    module = ReactiveModule.create("Op0", (Colour.GREEN,), seed=0, primitives=(0,))
    return world, attempt(op, module, world, conditions, StepRules(reflex=reflex))


def test_a_stalled_forward_primitive_triggers_the_reflex_only_when_asked() -> None:
    world, log = stuck_step(reflex=False)
    assert not log.of("reflex")
    assert world.robots[0].x == pytest.approx(0.5 - WC.ROBOT_RADIUS)  # pressed into the wall
    world, log = stuck_step(reflex=True)
    reflexes = log.of("reflex")
    assert reflexes and reflexes[0].detail == {"operator": "Op0"}
    assert world.robots[0].x < 0.5 - WC.ROBOT_RADIUS - 0.01  # it got away from the wall


def wander(greedy_for: float) -> list[tuple[float, float, float]]:
    """A module that would always explore, whose greedy choice is to turn on the spot.

    Returns (time, x, y) after every primitive of one 30 s attempt.
    """
    arena = Arena("test", (Room(0.0, 0.0, 0.5, 0.5),))
    world = World(WorldConfig(arena, (RobotSpec(0.25, 0.25, 0.0),), motor_noise=0.0, ir=False), 0)
    op = Operator("Op0", frozenset(), frozenset({"Near-Green"}))
    module = ReactiveModule.create("Op0", (Colour.GREEN,), seed=0, primitives=(0, 1))
    module.learner.epsilon = 1.0
    module.learner.initialize()
    module.learner.weights_[1, 0] = 1.0  # turn-left is the greedy choice
    seen: list[tuple[float, float, float]] = []

    def watch(w: World) -> None:
        seen.append((w.time, w.robots[0].x, w.robots[0].y))

    attempt(op, module, world, conditions, StepRules(greedy_for=greedy_for), watch)
    return seen


def test_greedy_for_keeps_exploration_out_of_an_attempts_first_seconds() -> None:
    greedy = wander(greedy_for=10.0)
    assert all((x, y) == (0.25, 0.25) for t, x, y in greedy if t <= 10.0)
    assert any((x, y) != (0.25, 0.25) for _, x, y in greedy)  # then it explores
    exploring = wander(greedy_for=0.0)
    assert any((x, y) != (0.25, 0.25) for t, x, y in exploring if t <= 10.0)
    with pytest.raises(ConfigError, match="greedy_for"):
        StepRules(greedy_for=-1.0)
    with pytest.raises(ConfigError, match="greedy_for"):
        StepRules(greedy_for=float("nan"))


def wrong_grasp(undo: bool) -> tuple[World, EventLog]:
    """A pick-up of green that can only grasp, with a blue block in the claw."""
    block = ObjectSpec(Colour.BLUE, 0.2 + WC.GRASP_DISTANCE, 0.25)
    arena = Arena("test", (Room(0.0, 0.0, 0.5, 0.5),))
    world = World(WorldConfig(arena, (RobotSpec(0.2, 0.25, 0.0),), (block,), motor_noise=0.0), 0)
    pickup = Operator("Op0", frozenset(), frozenset({"Holding-Green"}))
    module = ReactiveModule.create("Op0", (Colour.GREEN, Colour.BLUE), seed=0, primitives=(3,))
    log = attempt(pickup, module, world, conditions, StepRules(undo_wrong_grasp=undo))
    return world, log


def test_a_grasp_of_what_the_step_is_not_meant_to_hold_is_undone_only_when_asked() -> None:
    world, log = wrong_grasp(undo=False)
    assert world.robots[0].held == 0 and not log.of("grasp-undone")
    world, log = wrong_grasp(undo=True)
    undone = log.of("grasp-undone")
    assert undone and undone[0].detail == {"operator": "Op0", "held": ["Holding-Blue"]}
    assert world.robots[0].held == -1
    assert world.objects[0].held_by == -1
