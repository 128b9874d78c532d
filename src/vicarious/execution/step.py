"""One attempt at one operator (CH §3.5, §3.6): its module acts until success or timeout."""

from __future__ import annotations

import math
from collections.abc import Callable
from dataclasses import dataclass

from vicarious.errors import ConfigError
from vicarious.execution.events import EventLog
from vicarious.execution.modules import (
    DECISION_STEPS,
    DRIVE_PRIMITIVES,
    PRIMITIVES,
    ReactiveModule,
    execute_primitive,
)
from vicarious.execution.monitor import CH_TIMING, StepMonitor, Timing
from vicarious.execution.observe import Perceive
from vicarious.execution.reflex import STALL_DISTANCE, back_off
from vicarious.perception import is_gripper_condition
from vicarious.planning import Operator
from vicarious.world import World

__all__ = [
    "CH_RULES",
    "GUARDS",
    "RESUMES",
    "SUCCESS_TESTS",
    "StepContext",
    "StepRules",
    "execute_step",
]

#: The primitive whose stall sets off the reflex.
_FORWARD = PRIMITIVES.index("forward")
_GRASP, _RELEASE = PRIMITIVES.index("grasp"), PRIMITIVES.index("release")
_HOLDING = "Holding-"
#: Named guards for ``StepRules(guard=…)``: nothing (CH), or what the gripper holds
#: (Holding-X, Hand-Empty).
GUARDS: dict[str, Callable[[str], bool] | None] = {
    "off": None,
    "gripper": is_gripper_condition,
}
#: What a step of the sequence imitator waits for (``sequence.success_test``).
SUCCESS_TESTS = ("effects", "changes", "goal")
#: Where the sequence imitator picks up after a failure (``sequence.resume_step``).
RESUMES = ("start", "nearest")


@dataclass(frozen=True)
class StepRules:
    """How an attempt is run around its module's choices; every rule off is CH (§3.5).

    One value serves every step of a run: ``Imitator`` and ``SequenceImitator`` pass
    it on to ``execute_step`` whole.

    Attributes:
        stop_early: Stop a drive primitive on the world step at which the effects come
            true rather than at its end.
        guard: Beyond the paper: which conditions to guard, by name (``GUARDS``). An
            effect that is also a precondition, held when the attempt began and is
            guarded (a condition the step must keep, such as holding the block it
            carries) ends the attempt as a failure the moment it is lost, with reward −1
            to the module, instead of leaving the timeout to find out. ``off`` (CH)
            guards nothing, ``gripper`` what the gripper holds.
        safe_exploration: Beyond the paper: while a guarded condition is kept, the
            module's random exploration draws only drive primitives (no grasp or
            release that would lose it); its greedy choices still range over all.
        reflex: Beyond the paper: a forward primitive that stalls is followed by the
            back-off reflex (``execution.reflex``), logged as a ``reflex`` event.
        greedy_for: Beyond the paper: for this many simulated seconds from the start
            of an attempt the module chooses greedily, without ε-exploration; after
            that it explores as CH's does. A primed module's greedy choices are what
            it was shown, and a random move near a block or a slot is one more move to
            undo; exploring only once the attempt has gone on longer keeps it for
            where the greedy choices are not working. 0 (CH) explores throughout.
        undo_wrong_grasp: Beyond the paper: a grasp that takes hold of an object the
            step's effects do not say it holds (a ``Holding-X`` outside ``op.add``) is
            undone at once by a release, logged as a ``grasp-undone`` event. A pick-up
            module that wanders off green may close on blue; with no operator that
            puts blue down, every later plan would need an empty gripper, and the
            imitator would stop with no plan.
        success: What a step of the sequence imitator waits for (``success_test``):
            ``effects`` (CH), every effect; beyond the paper, ``changes``, the effects it
            brought about, or ``goal``, those that came true last. The planning
            imitator waits for every effect.
        resume: Where the sequence imitator picks up after a failed step when no step
            at or before it has its preconditions (``sequence.resume_step``):
            ``start`` or ``nearest``. The planning imitator plans again instead.
    """

    stop_early: bool = False
    guard: str = "off"
    safe_exploration: bool = False
    reflex: bool = False
    greedy_for: float = 0.0
    undo_wrong_grasp: bool = False
    success: str = "effects"
    resume: str = "start"

    def __post_init__(self) -> None:
        if self.guard not in GUARDS:
            raise ConfigError(f"rules: guard must be one of {tuple(GUARDS)}, got {self.guard!r}")
        if self.success not in SUCCESS_TESTS:
            raise ConfigError(
                f"rules: success must be one of {SUCCESS_TESTS}, got {self.success!r}"
            )
        if self.resume not in RESUMES:
            raise ConfigError(f"rules: resume must be one of {RESUMES}, got {self.resume!r}")
        if not 0.0 <= self.greedy_for < math.inf:
            raise ConfigError(
                f"rules: greedy_for must be a finite number ≥ 0, got {self.greedy_for!r}"
            )

    @property
    def guarded(self) -> Callable[[str], bool] | None:
        """The test of a guarded condition (None: nothing is guarded)."""
        return GUARDS[self.guard]


#: CH's attempt: the module alone until success or timeout.
CH_RULES = StepRules()


@dataclass(frozen=True)
class StepContext:
    """What an attempt shares with the run around it.

    Attributes:
        robot: The imitator's robot in the world.
        perceive: The conditions the monitor checks effects against.
        log: Where the attempt's events go.
        deadline: Simulated time at which the whole run gives up.
        watch: Called after every motor primitive (None: nothing is).
    """

    robot: int
    perceive: Perceive
    log: EventLog
    deadline: float
    watch: Callable[[World], None] | None = None


def execute_step(
    op: Operator,
    module: ReactiveModule,
    world: World,
    context: StepContext,
    *,
    timing: Timing = CH_TIMING,
    rules: StepRules = CH_RULES,
) -> StepMonitor:
    """Run ``op``'s module until its effects hold, its timeout runs out, or ``deadline``.

    The module learns from every primitive: reward +1 (terminal) when all of the
    operator's effects hold, 0 otherwise (spec §6); a timeout abandons the attempt.

    Args:
        context: The robot, perception, log, deadline and watcher of the run.
        timing: When the attempt is given up (spec §7).
        rules: What runs around the module (``StepRules``; default: CH's, none).
    """
    robot, perceive, log, deadline, watch = (
        context.robot,
        context.perceive,
        context.log,
        context.deadline,
        context.watch,
    )
    monitor = StepMonitor(op, world.time, timing.t0, timing.rho, perceive(world, robot))
    log.add(world.time, world.t, "step-started", operator=op.name)

    def effects_hold(w: World) -> bool:
        return op.add <= perceive(w, robot)

    until = effects_hold if rules.stop_early else None
    guard = rules.guarded
    kept = frozenset(
        c for c in op.pre & op.add & perceive(world, robot) if guard is not None and guard(c)
    )
    explore: tuple[int, ...] | None = None
    if kept and rules.safe_exploration:
        drive = tuple(a for p in DRIVE_PRIMITIVES if (a := module.action_of(p)) is not None)
        explore = drive or None
    greedy_until = world.time + rules.greedy_for
    greedy = rules.greedy_for > 0.0
    primitive = module.begin(world, robot, explore=explore, greedy=greedy)
    while True:
        me = world.robots[robot]
        x, y = me.x, me.y
        steps = execute_primitive(world, robot, primitive, until)
        if (
            rules.reflex
            and primitive == _FORWARD
            and steps == DECISION_STEPS
            and math.hypot(me.x - x, me.y - y) < STALL_DISTANCE
            and not effects_hold(world)
        ):
            log.add(world.time, world.t, "reflex", operator=op.name)
            back_off(world, robot, until)
        if rules.undo_wrong_grasp and primitive == _GRASP:
            taken = {c for c in perceive(world, robot) if c.startswith(_HOLDING)} - op.add
            if taken:
                execute_primitive(world, robot, _RELEASE, until)
                log.add(world.time, world.t, "grasp-undone", operator=op.name, held=sorted(taken))
        if watch is not None:
            watch(world)
        state = perceive(world, robot)
        status = monitor.update(state, world.time)
        done = status == "succeeded"
        if not done and not kept <= state:
            module.learn(world, robot, -1.0, True)
            log.add(world.time, world.t, "step-failed", operator=op.name, lost=sorted(kept - state))
            return monitor
        if status == "failed" or world.time >= deadline:
            module.stop()
            log.add(
                world.time,
                world.t,
                "step-failed",
                operator=op.name,
                suspects=sorted(monitor.suspects),
            )
            return monitor
        if world.time >= greedy_until:
            greedy = False
        nxt = module.learn(world, robot, 1.0 if done else 0.0, done, explore=explore, greedy=greedy)
        if done or nxt is None:
            log.add(world.time, world.t, "step-succeeded", operator=op.name)
            return monitor
        primitive = nxt
