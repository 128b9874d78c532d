"""One reactive module per operator: Watkins's Q(λ) over motor primitives (CH §2, §3.5)."""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass, field

import numpy as np
import numpy.typing as npt

from vicarious.errors import ConfigError
from vicarious.execution.inputs import ColourSensor, ModuleSensor
from vicarious.reactive import ALPHA, EPSILON, GAMMA, WatkinsQLambda
from vicarious.world import Action, Colour, World
from vicarious.world import constants as WC

__all__ = [
    "ALL_PRIMITIVES",
    "DECISION_STEPS",
    "DRIVE_ACTIONS",
    "DRIVE_PRIMITIVES",
    "PRIMITIVES",
    "ReactiveModule",
    "execute_primitive",
]

#: A chosen forward primitive is held for this many 0.1 s world steps (our choice: 1 s,
#: as in ``vl-curves``: with γ = 0.8 per decision the reward must be few decisions away),
#: a turn for ``TURN_STEPS`` (0.3 s, 18°: fine enough to line up for a grasp).
DECISION_STEPS = 10
TURN_STEPS = 3
_TURN = WC.MAX_TURN_RATE * WC.AXLE_LENGTH / 2.0
#: World steps a gripper command is held at most: a full arm move at speed 1 is
#: ``ARM_TRAVEL_TIME`` / ``DT`` steps, and it ends as soon as the move completes.
_GRIPPER_MOVE_STEPS = round(max(WC.ARM_TRAVEL_TIME, WC.FINGER_TRAVEL_TIME) / WC.DT) + 1
#: Motor primitives of the operator modules (spec §6 [P]: the VL actions plus grasp and
#: release).
PRIMITIVES = ("forward", "turn-left", "turn-right", "grasp", "release")
#: The primitives that drive rather than work the gripper.
DRIVE_PRIMITIVES = (0, 1, 2)
#: Every primitive, the action set of a module by default.
ALL_PRIMITIVES = tuple(range(len(PRIMITIVES)))
#: The wheel commands of the drive primitives, by primitive index.
DRIVE_ACTIONS = {
    0: Action(WC.FAST_SPEED, WC.FAST_SPEED),
    1: Action(-_TURN, _TURN),
    2: Action(_TURN, -_TURN),
}


def execute_primitive(
    world: World, robot: int, primitive: int, until: Callable[[World], bool] | None = None
) -> int:
    """Carry out ``primitive`` for robot ``robot``; every other robot stands still.

    Args:
        until: Checked after each world step of a drive primitive; when it becomes
            true the primitive stops there (the planning layer watching the
            operator's effects at the world's rate; off for the full-planning run).

    Returns:
        The world steps it took.
    """
    idle = [Action()] * len(world.robots)
    if primitive in DRIVE_ACTIONS:
        idle[robot] = DRIVE_ACTIONS[primitive]
        steps = DECISION_STEPS if primitive == 0 else TURN_STEPS
        for k in range(steps):
            world.step(idle)
            if until is not None and until(world):
                return k + 1
        return steps
    # grasp: close, then raise; release: lower, then open. Each command is held until
    # its move completes (spec §1: the gripper moves at a finite speed), or at once
    # when it has nothing to do (the arm already up, say).
    first, second = (
        (Action(fingers=1.0), Action(arm=1.0))
        if primitive == 3
        else (Action(arm=-1.0), Action(fingers=-1.0))
    )
    me = world.robots[robot]
    taken = 0
    for action in (first, second):
        idle[robot] = action
        for _ in range(_GRIPPER_MOVE_STEPS):
            world.step(idle)
            taken += 1
            if not me.gripper_moving:
                break
    return taken


@dataclass
class ReactiveModule:
    """The reactive module of one operator: a primed Q(λ) learner and its episode state.

    Attributes:
        name: The operator it belongs to.
        sensor: What its input reads (``ColourSensor`` for the full-planning modules).
        learner: The Q(λ) learner (CH §4.2's constants); its action k is
            ``primitives[k]``.
        primed: How many vicarious signals primed it, by sign.
        primitives: The motor primitives it drives, as indices into ``PRIMITIVES``
            (default: all five).
    """

    name: str
    sensor: ModuleSensor
    learner: WatkinsQLambda
    primed: dict[int, int] = field(default_factory=lambda: {1: 0, -1: 0})
    primitives: tuple[int, ...] = ALL_PRIMITIVES
    _action: int | None = None

    @classmethod
    def create(  # noqa: PLR0913 - the learner's constants, each with CH's default
        cls,
        name: str,
        sensor: ModuleSensor | tuple[Colour, ...],
        seed: int,
        *,
        shaping: float = 0.0,
        primitives: tuple[int, ...] = ALL_PRIMITIVES,
        gamma: float = GAMMA,
        alpha: float = ALPHA,
        epsilon: float = EPSILON,
        bias: bool = True,
    ) -> ReactiveModule:
        """A fresh module for operator ``name`` reading ``sensor`` (or those colours).

        ``shaping`` is the learner's similarity shaping (``WatkinsQLambda``), off by default;
        ``primitives`` the motor primitives it may choose among (indices into ``PRIMITIVES``);
        ``gamma`` the learner's discount per decision (CH §4.2: 0.8), ``alpha`` its
        step size (CH §4.2: 0.15), ``epsilon`` its exploration rate (spec §6: 0.1) and
        ``bias`` whether φ has the constant feature (spec §6: φ = [1, x]).

        Raises:
            ConfigError: for an empty, repeated or unknown primitive.
        """
        if (
            not primitives
            or len(set(primitives)) != len(primitives)
            or not set(primitives) <= set(ALL_PRIMITIVES)
        ):
            raise ConfigError(
                f"module {name!r}: primitives must be distinct indices into {PRIMITIVES}, "
                f"got {primitives!r}"
            )
        if isinstance(sensor, tuple):
            sensor = ColourSensor(sensor)
        learner = WatkinsQLambda(
            sensor.n_inputs,
            len(primitives),
            alpha=alpha,
            gamma=gamma,
            epsilon=epsilon,
            bias=bias,
            shaping=shaping,
            seed=seed,
        )
        return cls(name, sensor, learner, primitives=tuple(primitives))

    def action_of(self, primitive: int) -> int | None:
        """The learner's action for ``primitive``, or None if the module does not drive it."""
        return self.primitives.index(primitive) if primitive in self.primitives else None

    def sense(self, world: World, robot: int) -> npt.NDArray[np.float64]:
        """The module's input for robot ``robot``."""
        return self.sensor(world, robot)

    def prime(self, x_m: npt.NDArray[np.float64], signal: int, action: int | None = None) -> None:
        """Vicarious priming on a demonstrator's signal at its input (CH §3.2).

        ``action``: beyond the paper, the learner's action the demonstrator was seen
        taking (``WatkinsQLambda.prime``); None primes every action alike (spec §6).
        """
        self.learner.prime(x_m, signal, action=action)
        self.primed[signal] += 1

    def begin(
        self,
        world: World,
        robot: int,
        *,
        explore: tuple[int, ...] | None = None,
        greedy: bool = False,
    ) -> int:
        """Start an attempt: the first primitive to execute.

        ``explore`` and ``greedy`` are the learner's (``WatkinsQLambda.start``): the
        actions exploration may draw, and whether to choose greedily.
        """
        obs = self.sense(world, robot)
        self._action = self.learner.start(obs, explore=explore, greedy=greedy)
        return self.primitives[self._action]

    def learn(
        self,
        world: World,
        robot: int,
        reward: float,
        done: bool,
        *,
        explore: tuple[int, ...] | None = None,
        greedy: bool = False,
    ) -> int | None:
        """Learn from the last primitive's outcome; the next primitive, or None when done."""
        obs = self.sense(world, robot)
        self._action = self.learner.step(
            reward, obs, terminated=done, explore=explore, greedy=greedy
        )
        return None if self._action is None else self.primitives[self._action]

    def stop(self) -> None:
        """Abandon the attempt (a timeout): the trace is cleared."""
        self.learner.end_episode()
        self._action = None
