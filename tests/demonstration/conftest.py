"""Fixtures for the demonstration tests: a small two-robot scene and a scripted demonstrator."""

from __future__ import annotations

import math
from collections.abc import Callable
from pathlib import Path

import pytest

from vicarious.behaviours.demonstrator import NEGATIVE, NO_SIGNAL, POSITIVE, Decision
from vicarious.demonstration import Trace, record, save_trace
from vicarious.world import (
    Action,
    Arena,
    Colour,
    ObjectSpec,
    RobotSpec,
    Room,
    World,
    WorldConfig,
    constants,
)

#: The scripted demonstrator says done on this frame (so a full episode has 60 frames).
LAST_FRAME = 59
#: It signals +1 on every 15th frame and -1 on these frames.
NEGATIVE_FRAMES = frozenset({20, 21, 22, 50})


class Scripted:
    """Robot 1 grasps the green block in front of it, drives and turns, raises and lowers
    its arm, puts the block down; robot 0 spins on the spot.

    Labels alternate "a"/"b" per 15-frame segment; +1 at the end of each segment.
    """

    name = "test-scripted"
    robot = 1
    labels = ("a", "b")

    def __init__(self, last_frame: int = LAST_FRAME) -> None:
        self.last_frame = last_frame
        self.frame = 0

    def reset(self, world: World) -> None:
        self.frame = 0

    def decide(self, world: World) -> Decision:
        t = self.frame
        self.frame += 1
        # Each gripper command is held until its move completes (spec §1): close over
        # frames 0-4 standing still, raise over 20-29, lower over 35-44, open over 45-49.
        arm = 1.0 if 20 <= t < 30 else -1.0 if 35 <= t < 45 else 0.0
        fingers = 1.0 if t < 5 else -1.0 if 45 <= t < 50 else 0.0
        turn = 0.02 * math.sin(t / 6.0)
        mine = Action(0.04 - turn, 0.04 + turn, arm, fingers) if t >= 5 else Action(0, 0, 0, 1)
        signal = POSITIVE if (t + 1) % 15 == 0 else NEGATIVE if t in NEGATIVE_FRAMES else NO_SIGNAL
        return Decision(
            actions=(Action(-0.02, 0.02), mine),
            label="a" if (t // 15) % 2 == 0 else "b",
            signal=signal,
            done=t == self.last_frame,
        )


def scene(motor_noise: float = 0.05) -> WorldConfig:
    """A 1 m room: robot 1 with a green block at its grasp point, two more blocks, robot 0."""
    g = constants.GRASP_DISTANCE
    return WorldConfig(
        Arena("test", (Room(0.0, 0.0, 1.0, 1.0),)),
        (RobotSpec(0.2, 0.8, 0.0, name="spinner"), RobotSpec(0.4, 0.4, 0.3, name="demo")),
        (
            ObjectSpec(Colour.GREEN, 0.4 + g * math.cos(0.3), 0.4 + g * math.sin(0.3)),
            ObjectSpec(Colour.RED, 0.62, 0.55),
            ObjectSpec(Colour.BLUE, 0.8, 0.2),
        ),
        motor_noise=motor_noise,
        ir=False,
    )


@pytest.fixture
def config() -> WorldConfig:
    return scene()


@pytest.fixture
def make_trace() -> Callable[..., Trace]:
    def make(seed: int = 3, max_steps: int = 100, **kwargs: object) -> Trace:
        return record(scene(), Scripted(), seed=seed, max_steps=max_steps, **kwargs)  # type: ignore[arg-type]

    return make


@pytest.fixture
def trace(make_trace: Callable[..., Trace]) -> Trace:
    return make_trace()


@pytest.fixture
def saved(trace: Trace, tmp_path: Path) -> Path:
    """A directory holding ``trace`` saved with ``save_trace``."""
    save_trace(trace, tmp_path / "episode")
    return tmp_path / "episode"
