"""A demonstrator held to the imitator's motor primitives: how fast they can build (beyond CH).

The imitator's modules drive in primitives (``execution.modules``: a 1 s forward move of
4 cm, an 18° turn on the spot in 0.3 s, grasp, release), the demonstrator steers
continuously. Whether the imitator's extra time is the primitives' or its learning's is
measured by running the demonstrator's own policy through the same primitives:
``PrimitiveDemonstrator`` wraps any demonstrator and, at each primitive boundary, turns
its wheel command into the primitive nearest to it, then holds that primitive to its end
as a module's choice is held.
"""

from __future__ import annotations

import math

from vicarious.behaviours import Decision, Demonstrator
from vicarious.behaviours.steering import TURN_GAIN
from vicarious.execution.modules import DECISION_STEPS, DRIVE_ACTIONS, PRIMITIVES, TURN_STEPS
from vicarious.world import Action, World
from vicarious.world import constants as WC

__all__ = ["TURN_THRESHOLD", "PrimitiveDemonstrator", "primitive_for"]

#: A heading error beyond this asks for a turn primitive rather than a forward one: half
#: a turn primitive's 18°, so that the turn brings the heading closer than it was.
TURN_THRESHOLD = math.radians(9.0)
_FORWARD, _LEFT, _RIGHT = (PRIMITIVES.index(p) for p in ("forward", "turn-left", "turn-right"))


def primitive_for(action: Action) -> int:
    """The drive primitive nearest to a steering command (``behaviours.steering``).

    The demonstrator's turn rate is ``TURN_GAIN`` × its heading error; beyond
    ``TURN_THRESHOLD`` of error the primitive is a turn toward it, else a forward move.
    """
    rate = (action.right - action.left) / WC.AXLE_LENGTH
    if abs(rate) > TURN_GAIN * TURN_THRESHOLD:
        return _LEFT if rate > 0.0 else _RIGHT
    return _FORWARD


class PrimitiveDemonstrator:
    """``inner`` with its robot's wheels held to the imitator's drive primitives.

    Every frame ``inner`` decides as usual (its plan, labels and signals are its own).
    A frame that works the gripper, or stands still, passes through unchanged, as does
    reversing (the imitator's back-off reflex reverses too); any other frame continues
    the drive primitive under way, or, when none is, starts the one ``primitive_for``
    picks and holds it for its 1 s (forward) or 0.3 s (turn). A signal ends the
    primitive under way, as the imitator stops a primitive once its step's effects
    hold.
    """

    def __init__(self, inner: Demonstrator) -> None:
        self.inner = inner
        self.name = inner.name
        self.robot = inner.robot
        self.labels = inner.labels
        self._action = Action()
        self._left = 0
        #: Frames driven by a primitive, and frames passed through, since ``reset``.
        self.held_frames = 0
        self.passed_frames = 0

    def reset(self, world: World) -> None:
        """Start ``inner`` over, with no primitive under way."""
        self.inner.reset(world)
        self._left = 0
        self.held_frames = self.passed_frames = 0

    def decide(self, world: World) -> Decision:
        """``inner``'s decision, its robot's wheels replaced by the primitive under way."""
        decision = self.inner.decide(world)
        own = decision.actions[self.robot]
        passes = (
            own.arm != 0.0
            or own.fingers != 0.0
            or own.left + own.right < 0.0
            or (own.left == 0.0 and own.right == 0.0)
        )
        if passes or decision.done:
            self._left = 0
            self.passed_frames += 1
            return decision
        if self._left <= 0:
            primitive = primitive_for(own)
            self._action = DRIVE_ACTIONS[primitive]
            self._left = DECISION_STEPS if primitive == _FORWARD else TURN_STEPS
        self._left -= 1
        if decision.signal != 0:
            self._left = 0
        self.held_frames += 1
        actions = list(decision.actions)
        actions[self.robot] = self._action
        return Decision(tuple(actions), decision.label, decision.signal, decision.done)
