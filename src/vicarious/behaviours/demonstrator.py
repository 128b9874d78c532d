"""What a demonstrator is: per step, actions for the world's robots, a label and a signal.

CH §3.1.1: a demonstrator "signals positively when a step is completed, or
negatively during a step if the demonstrator is in a situation to be avoided".
GMMH §5: the teacher "shouts" the behaviour it executes; the label carries it.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Protocol, runtime_checkable

from vicarious.world import Action, World, WorldConfig

__all__ = ["NEGATIVE", "NO_SIGNAL", "POSITIVE", "Decision", "Demonstrator", "run_demonstration"]

#: CH §3.1.1 signals.
POSITIVE = 1
NEGATIVE = -1
NO_SIGNAL = 0


@dataclass(frozen=True, slots=True)
class Decision:
    """One step of a demonstration, decided from the world as it is now.

    Attributes:
        actions: One action per robot of the world, in robot order.
        label: The current plan step (CH) or the shouted behaviour (GMMH); at a
            positive signal, the step that has just ended.
        signal: ``POSITIVE`` on the frame where a plan step is seen complete (the
            frame's action is already the next step's: signalling does not stop the
            demonstrator), ``NEGATIVE`` on every frame in a state to avoid, else
            ``NO_SIGNAL``.
        done: The demonstration is over: this frame is its last.
    """

    actions: tuple[Action, ...]
    label: str
    signal: int = NO_SIGNAL
    done: bool = False


@runtime_checkable
class Demonstrator(Protocol):
    """Anything that can drive a demonstration in a world.

    Attributes:
        name: The scenario name, e.g. ``ch-demo1``.
        robot: Index of the demonstrating robot (whose conditions are recorded).
        labels: Every label ``decide`` can return, in a fixed order.
    """

    name: str
    robot: int
    labels: tuple[str, ...]

    def reset(self, world: World) -> None:
        """Start over in ``world`` (just built or reset)."""
        ...

    def decide(self, world: World) -> Decision:
        """The decision for the current frame."""
        ...


def run_demonstration(
    config: WorldConfig, demonstrator: Demonstrator, seed: int, max_steps: int
) -> tuple[World, int]:
    """Let ``demonstrator`` act in a fresh world until it is done; return the world and steps."""
    world = World(config, seed=seed)
    demonstrator.reset(world)
    for _ in range(max_steps):
        decision = demonstrator.decide(world)
        if decision.done:
            break
        world.step(decision.actions)
    return world, world.t
