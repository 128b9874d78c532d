"""The CH imitator (Figure 1, §3 steps 4-6): plan, run each operator's module, monitor, repair."""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass

from vicarious.errors import ConfigError
from vicarious.execution.events import EventLog
from vicarious.execution.modules import ReactiveModule
from vicarious.execution.monitor import CH_TIMING, StepMonitor, Timing
from vicarious.execution.observe import Observed, Perceive, completing
from vicarious.execution.step import CH_RULES, StepContext, StepRules, execute_step
from vicarious.perception import conditions
from vicarious.planning import D_MAX, Operator, Plan, Task, backtrack, dfid
from vicarious.world import World

__all__ = ["Imitator", "ImitatorOutcome"]

#: The imitator gives up after this many simulated seconds (our choice: 8 hours; CH gives
#: no limit, and its runs took about an hour on average).
MAX_TIME = 8 * 3600.0
#: Deprecated copies are planned with under their name with this mark appended.
DEPRECATED_MARK = "*"


@dataclass(frozen=True)
class ImitatorOutcome:
    """How a run ended.

    Attributes:
        success: The goal held at the end.
        time: Simulated seconds taken.
        plans: Every plan made, as operator names.
        operators: The operator set at the end (repaired copies included).
        deprecated: The originals of the repaired operators.
        log: Every event.
    """

    success: bool
    time: float
    plans: tuple[tuple[str, ...], ...]
    operators: tuple[Operator, ...]
    deprecated: tuple[Operator, ...]
    log: EventLog


def _telling(monitor: StepMonitor) -> bool:
    """Whether a failed attempt says which effects are wrong: most but not all of them came
    true (CH §3.6). An attempt that saw every effect, though never all at once, names no
    effect to remove."""
    effects = monitor.operator.add
    seen = len(monitor.seen & effects)
    return len(effects) > seen > len(effects) / 2


class Imitator:
    """The two-layer imitator: the planning layer picks operators, their modules act.

    Args:
        observed: Operators and primed modules from watching demonstrators.
        goal: The conditions to achieve.
        robot: The imitator's robot in the world.
        timing: When a step is given up (spec §7).
        max_depth: The planner's depth bound.
        max_time: Give up after this many simulated seconds.
        perceive: The conditions of a robot in a world (default: Figure 6's,
            ``perception.conditions``); completed with the negation facts of
            ``observed.negated``, if any (``completing``).
        rules: What runs around each step's module (``StepRules``: the guard, safe
            exploration, the reflex, a final gripper change, all beyond the paper);
            the default is CH's modules alone.

    Raises:
        ConfigError: for an empty goal or one naming conditions no operator mentions.
    """

    def __init__(
        self,
        observed: Observed,
        goal: frozenset[str],
        robot: int = 0,
        *,
        timing: Timing = CH_TIMING,
        max_depth: int = D_MAX,
        max_time: float = MAX_TIME,
        perceive: Perceive = conditions,
        rules: StepRules = CH_RULES,
    ) -> None:
        if not goal:
            raise ConfigError("imitator: the goal is empty")
        known: set[str] = set()
        for op in observed.operators:
            known |= op.conditions
        unknown = set(goal) - known
        if unknown:
            raise ConfigError(f"imitator: goal names unknown conditions {sorted(unknown)}")
        self.goal = frozenset(goal)
        self.robot = robot
        if rules.success != "effects":
            raise ConfigError(
                f"imitator: a planned step waits for all its effects (CH §3.6); "
                f"rules.success={rules.success!r} is for the sequence imitator"
            )
        self.timing, self.max_depth, self.max_time = timing, max_depth, max_time
        self.operators: list[Operator] = list(observed.operators)
        self.deprecated: list[Operator] = []
        self.modules: dict[str, ReactiveModule] = observed.modules
        self.log = EventLog()
        #: Called after every motor primitive with the world and the imitator, if set (to
        #: draw an animation; ``current`` and ``plan`` say where it is).
        self.watch: Callable[[World, Imitator], None] | None = None
        self.perceive = completing(perceive, observed.negated)
        self.rules = rules
        self.plan: Plan | None = None
        self.current: str = ""
        # Answers of the planner by (operators, state): a retry in the same perceived
        # state with the same operators asks the same question, and the search is
        # deterministic, so its answer is reused rather than searched for again.
        self._searched: dict[tuple[tuple[Operator, ...], frozenset[str]], Plan | None] = {}

    # -- planning layer ------------------------------------------------------
    def _plan(self, state: frozenset[str], world: World) -> Plan | None:
        # CH §3.6: the deprecated originals are "a last resort when no other plan can be found".
        spare = [
            o.replace(name=o.name + DEPRECATED_MARK * (k + 1))
            for k, o in enumerate(self.deprecated)
        ]
        for ops, which in ((self.operators, "current"), (self.operators + spare, "all")):
            if which == "all" and not spare:
                break
            key = (tuple(ops), state)
            if key not in self._searched:
                task = Task.of(ops, state, self.goal)
                self._searched[key] = dfid(task, max_depth=self.max_depth).plan
            plan = self._searched[key]
            if plan is not None:
                self.log.add(world.time, world.t, "plan", plan=list(plan.names), operators=which)
                return plan
        self.log.add(
            world.time,
            world.t,
            "no-plan",
            state=sorted(state),
            operators=[o.name for o in self.operators],
        )
        return None

    # -- reactive layer ------------------------------------------------------
    def _execute(self, op: Operator, world: World, start: float) -> StepMonitor:
        """Run ``op``'s module until its effects hold or its timeout runs out."""
        self.current = op.name
        watch = self.watch
        return execute_step(
            op,
            self.modules[op.name.rstrip(DEPRECATED_MARK)],
            world,
            StepContext(
                self.robot,
                self.perceive,
                self.log,
                start + self.max_time,
                None if watch is None else (lambda w: watch(w, self)),
            ),
            timing=self.timing,
            rules=self.rules,
        )

    def _repair_operator(self, op: Operator, suspects: frozenset[str], world: World) -> None:
        """CH §3.6: keep a copy of the original as deprecated, delete the effects never seen."""
        self.deprecated.append(op)
        fixed = op.replace(add=op.add - suspects)
        self.operators[self.operators.index(op)] = fixed
        self.log.add(world.time, world.t, "operator-deprecated", operator=op.name)
        self.log.add(
            world.time, world.t, "effect-deleted", operator=op.name, effects=sorted(suspects)
        )

    # -- the loop ------------------------------------------------------------
    def run(self, world: World) -> ImitatorOutcome:
        """Plan, execute, monitor and repair until the goal holds or time runs out."""
        start = world.time
        plan = self._plan(self.perceive(world, self.robot), world)
        step = 0
        while plan is not None and world.time - start < self.max_time:
            state = self.perceive(world, self.robot)
            self.plan = plan
            if self.goal <= state:
                self.log.add(world.time, world.t, "goal-reached")
                break
            if step >= len(plan.operators):
                plan, step = self._plan(state, world), 0
                continue
            op = plan.operators[step]
            monitor = self._execute(op, world, start)
            state = self.perceive(world, self.robot)
            if op.add <= state:
                step += 1
                continue
            if world.time - start >= self.max_time:
                break
            repaired = backtrack(plan, step, state, self.operators, max_depth=self.max_depth)
            if repaired is not None:
                self.log.add(
                    world.time, world.t, "backtrack", failed=op.name, plan=list(repaired.names)
                )
                self.log.add(
                    world.time, world.t, "plan", plan=list(repaired.names), operators="backtrack"
                )
                plan, step = repaired, 0
                continue
            if op.name.endswith(DEPRECATED_MARK) or not _telling(monitor):
                # CH §3.6: only "most but not all" effects coming true hints that the rest
                # are wrong; a step that got nowhere (or a last resort) is tried again,
                # its module still learning (CH §3 step 6: repeat until the plan succeeds).
                self.log.add(world.time, world.t, "retry", operator=op.name)
                plan, step = self._plan(state, world), 0
                continue
            current = next(o for o in self.operators if o.name == op.name)
            self._repair_operator(current, monitor.suspects, world)
            plan, step = self._plan(state, world), 0
        success = self.goal <= self.perceive(world, self.robot)
        if not success:
            self.log.add(world.time, world.t, "gave-up")
        return ImitatorOutcome(
            success,
            world.time - start,
            tuple(self.log.plans()),
            tuple(self.operators),
            tuple(self.deprecated),
            self.log,
        )
