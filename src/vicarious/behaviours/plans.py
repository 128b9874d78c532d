"""Plan demonstrators: run reactive behaviours one after another and signal each step's end.

CH §3.1.1: the demonstrator "signals positively when a step is completed, or
negatively during a step if the demonstrator is in a situation to be avoided".
"""

from __future__ import annotations

from collections.abc import Callable, Sequence
from dataclasses import dataclass

from vicarious.behaviours.demonstrator import NEGATIVE, NO_SIGNAL, POSITIVE, Decision
from vicarious.behaviours.reactive import ReactiveBehaviour
from vicarious.world import IDLE, Action, World

__all__ = ["PlanDemonstrator", "PlanStep"]

#: A plan step gives up after this many frames (our choice: 300 simulated seconds).
STEP_TIMEOUT = 3000


@dataclass(frozen=True)
class PlanStep:
    """One step of a hand-coded plan: its name and how to build its behaviour.

    ``make`` is called when the step starts, so it sees the world as it is then
    (e.g. which block is nearest).
    """

    label: str
    make: Callable[[World], ReactiveBehaviour]


class PlanDemonstrator:
    """A demonstrator that carries out a fixed sequence of plan steps (CH Figure 7).

    Args:
        name: The scenario name.
        steps: The plan, in order.
        robot: The demonstrating robot.
        avoid: Whether the robot is in a state to avoid, given the world and the
            current step's label; such frames carry the negative signal.
        labels: The label vocabulary (default: the steps' labels, in order).
    """

    def __init__(
        self,
        name: str,
        steps: Sequence[PlanStep],
        robot: int = 0,
        avoid: Callable[[World, str], bool] | None = None,
        labels: tuple[str, ...] | None = None,
    ) -> None:
        self.name = name
        self.steps = tuple(steps)
        self.robot = robot
        self.avoid = avoid
        self.labels = labels or tuple(dict.fromkeys(s.label for s in self.steps))
        self._index = 0
        self._behaviour: ReactiveBehaviour | None = None
        self._frames = 0
        self.failed = False

    @property
    def step_index(self) -> int:
        """Index of the step under way (``len(steps)`` once the plan is done)."""
        return self._index

    def reset(self, world: World) -> None:
        """Start the plan from its first step."""
        self._index = 0
        self._behaviour = None
        self._frames = 0
        self.failed = False

    def _actions(self, world: World, own: Action) -> tuple[Action, ...]:
        return tuple(own if i == self.robot else IDLE for i in range(len(world.robots)))

    def _start_next(self, world: World) -> Action:
        """The first action of the next step, started now; IDLE if it is already finished."""
        self._behaviour = self.steps[self._index].make(world)
        self._frames = 1
        if self._behaviour.finished(world):
            return IDLE
        return self._behaviour.act(world)

    def decide(self, world: World) -> Decision:
        """Run the current step; signal +1 on the frame its end condition is seen."""
        if self._index >= len(self.steps) or self.failed:
            last = self.steps[-1].label if self.steps else ""
            return Decision(self._actions(world, IDLE), last, NO_SIGNAL, done=True)
        step = self.steps[self._index]
        if self._behaviour is None:
            self._behaviour = step.make(world)
            self._frames = 0
        if self._behaviour.finished(world):
            self._index += 1
            self._behaviour = None
            done = self._index >= len(self.steps)
            # Signalling does not stop the demonstrator (spec §3, revised): the next
            # step acts on the signal's frame, so no still frame marks the boundary in
            # the action stream. A next step already finished waits for its own frame.
            action = IDLE if done else self._start_next(world)
            return Decision(self._actions(world, action), step.label, POSITIVE, done=done)
        self._frames += 1
        if self._frames > STEP_TIMEOUT:
            self.failed = True
            return Decision(self._actions(world, IDLE), step.label, NO_SIGNAL, done=True)
        action = self._behaviour.act(world)
        signal = NEGATIVE if self.avoid is not None and self.avoid(world, step.label) else NO_SIGNAL
        return Decision(self._actions(world, action), step.label, signal)
