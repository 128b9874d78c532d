"""The demonstrator held to the imitator's motor primitives (wall-building's bound)."""

from __future__ import annotations

import math

from vicarious.behaviours import POSITIVE, Decision, run_demonstration, wall_builder
from vicarious.behaviours.steering import steer_to
from vicarious.execution.modules import DECISION_STEPS, DRIVE_ACTIONS, PRIMITIVES, TURN_STEPS
from vicarious.execution.primitive_bound import (
    TURN_THRESHOLD,
    PrimitiveDemonstrator,
    primitive_for,
)
from vicarious.experiments.wall_building import DEMO_MAX_STEPS, WallBuildingConfig, build_scene
from vicarious.perception import wall_complete
from vicarious.world import Action, World

FORWARD, LEFT, RIGHT = (PRIMITIVES.index(p) for p in ("forward", "turn-left", "turn-right"))


def test_a_steering_command_maps_to_the_nearest_drive_primitive() -> None:
    pose = (0.0, 0.0, 0.0)

    def toward(bearing: float) -> Action:
        return steer_to(pose, math.cos(bearing), math.sin(bearing), 0.04)

    assert primitive_for(toward(0.0)) == FORWARD
    assert primitive_for(toward(0.5 * TURN_THRESHOLD)) == FORWARD
    assert primitive_for(toward(2.0 * TURN_THRESHOLD)) == LEFT
    assert primitive_for(toward(-2.0 * TURN_THRESHOLD)) == RIGHT


class _Script:
    """A demonstrator that plays a fixed list of actions for robot 0."""

    name = "script"
    robot = 0
    labels = ("a",)

    def __init__(self, actions: list[Action], signal_at: int = -1) -> None:
        self.actions = actions
        self.signal_at = signal_at
        self.t = 0

    def reset(self, world: World) -> None:
        self.t = 0

    def decide(self, world: World) -> Decision:
        t, self.t = self.t, self.t + 1
        done = t >= len(self.actions)
        action = Action() if done else self.actions[t]
        signal = POSITIVE if t == self.signal_at else 0
        return Decision((action,), "a", signal, done)


def _played(script: _Script) -> list[Action]:
    """Robot 0's actions as held to the primitives (the script does not look at the world)."""
    scene, seed = build_scene(WallBuildingConfig(), 0)
    world = World(scene, seed=seed)
    held = PrimitiveDemonstrator(script)
    out = []
    while not (d := held.decide(world)).done:
        out.append(d.actions[0])
    return out


def test_a_primitive_is_held_to_its_end_and_gripper_frames_pass_through() -> None:
    ahead = Action(0.03, 0.03)
    sharp_left = Action(-0.02, 0.02)
    grip = Action(fingers=1.0)
    played = _played(_Script([ahead, *[sharp_left] * 12, grip, sharp_left]))
    # the first frame starts a forward move, held although the demonstrator turns
    assert played[:DECISION_STEPS] == [DRIVE_ACTIONS[FORWARD]] * DECISION_STEPS
    assert played[DECISION_STEPS : DECISION_STEPS + TURN_STEPS] == [DRIVE_ACTIONS[LEFT]] * 3
    assert played[13] == grip
    assert played[14] == DRIVE_ACTIONS[LEFT]


def test_a_signal_ends_the_primitive_under_way() -> None:
    ahead = Action(0.03, 0.03)
    sharp_left = Action(-0.02, 0.02)
    played = _played(_Script([ahead, ahead, ahead, sharp_left, sharp_left], signal_at=2))
    assert played[:3] == [DRIVE_ACTIONS[FORWARD]] * 3
    assert played[3:] == [DRIVE_ACTIONS[LEFT]] * 2


def test_the_held_wall_builder_finishes_a_wall_in_the_demonstrators_time() -> None:
    scene, seed = build_scene(WallBuildingConfig(), 0)
    _, demo_steps = run_demonstration(scene, wall_builder(), seed, DEMO_MAX_STEPS)
    held = PrimitiveDemonstrator(wall_builder())
    world, steps = run_demonstration(scene, held, seed, DEMO_MAX_STEPS)
    assert wall_complete(world)
    assert held.held_frames > 10 * held.passed_frames
    assert 0.5 * demo_steps < steps < 1.5 * demo_steps
