"""Observation (CH §3, steps 1-3): segment demonstrations, make one operator and module each."""

from __future__ import annotations

import dataclasses
import itertools
import math
from collections.abc import Callable, Sequence
from dataclasses import dataclass, field

import numpy as np
import numpy.typing as npt

from vicarious.demonstration import Trace
from vicarious.errors import ConfigError, DataError, check_seed
from vicarious.execution.inputs import ColourSensor, ModuleSensor
from vicarious.execution.modules import (
    ALL_PRIMITIVES,
    DECISION_STEPS,
    DRIVE_PRIMITIVES,
    PRIMITIVES,
    ReactiveModule,
)
from vicarious.execution.negation import negative_preconditions_of
from vicarious.execution.replay import infer_primitives, replay_segment
from vicarious.planning import Operator, OperatorLearner, complete_state
from vicarious.reactive import ALPHA, EPSILON, GAMMA
from vicarious.world import Colour, World

__all__ = [
    "EFFECTORS",
    "GOAL_FRAMES",
    "INPUTS",
    "PRIMINGS",
    "ConditionsAt",
    "ObserveOptions",
    "Observed",
    "Perceive",
    "Shown",
    "build_module",
    "completing",
    "conditions_reader",
    "goal_conditions",
    "learn_operators",
    "module_sensor",
    "observe",
    "observed_primitives",
    "segment_demonstrations",
    "segments_of",
    "sibling_replay",
    "teach_module",
]

#: A domain's conditions: the names that hold for a robot of a world.
Perceive = Callable[[World, int], frozenset[str]]
#: ``ObserveOptions(effectors=…)``: every module drives all primitives (CH); or, beyond
#: CH, the gripper both ways in a step whose demonstrator worked it and not at all in
#: one that only drove (``gripper-steps``).
EFFECTORS = ("all", "gripper-steps")
#: Which objects a module reads (``ObserveOptions.inputs``): those its operator's
#: conditions name (spec §6 revised), every object, its changed effects', its goal's.
INPUTS = ("named", "every", "changed", "goal")
#: How a signal primes a module (``observe(priming=…)``): every primitive, or the seen one.
PRIMINGS = ("point", "action")
_GRASP, _RELEASE = PRIMITIVES.index("grasp"), PRIMITIVES.index("release")


def observed_primitives(trace: Trace, span: range) -> tuple[int, ...]:
    """The primitives a segment shows: driving always, grasp and release if it used them.

    A grasp (close, raise) is shown by a closing or raising gripper command, a release
    (lower, open) by a lowering or opening one, as ``replay.infer_primitives`` reads them.
    """
    # The last frame's action leads out of the segment (``replay.infer_primitives``).
    command = trace.action[span.start : span.stop - 1, trace.demonstrator_robot, 2:4]
    shown = list(DRIVE_PRIMITIVES)
    if bool((command > 0.0).any()):
        shown.append(_GRASP)
    if bool((command < 0.0).any()):
        shown.append(_RELEASE)
    return tuple(shown)


@dataclass(frozen=True)
class Observed:
    """What the imitator took from its demonstrations.

    Attributes:
        operators: One operator per segment, Op0, Op1, … in observation order.
        modules: The primed reactive module of each operator, by name.
        sources: For each operator, (scenario, the demonstrator's step label).
        goals: For each operator, its step's goal: the changed effects that came true
            last in the demonstrations (``goal_conditions``).
        negated: The conditions whose negation facts (``Not-c``) the operators use
            (``observe(negative_preconditions=True)``); a perceived state must be
            completed with them (``planning.complete_state``). Empty for CH's operators.
    """

    operators: tuple[Operator, ...]
    modules: dict[str, ReactiveModule]
    sources: dict[str, tuple[str, str]]
    goals: dict[str, frozenset[str]] = field(default_factory=dict)
    negated: frozenset[str] = frozenset()


def segments_of(trace: Trace, boundaries: npt.NDArray[np.int64] | None = None) -> list[range]:
    """The frame ranges of a trace's segments (default: the demonstrator's signals).

    Raises:
        DataError: if there are no segments.
    """
    if boundaries is None and not np.any(trace.signal == 1):
        raise DataError(
            f"demonstration {trace.scenario!r}: the demonstrator never signalled the end of a "
            "step, so there are no segments to learn from"
        )
    cuts = trace.boundaries() if boundaries is None else np.asarray(boundaries, dtype=np.int64)
    edges = [0, *(int(b) for b in cuts), len(trace)]
    spans = [range(a, b) for a, b in itertools.pairwise(edges) if b > a]
    if not spans:
        raise DataError(f"demonstration {trace.scenario!r}: no segments to learn from")
    return spans


def _seen_action(module: ReactiveModule, seen: list[tuple[int, int]], t: int) -> int | None:
    """The module's action for the primitive the demonstrator last began by frame ``t``."""
    last = [primitive for frame, primitive in seen if frame <= t]
    return module.action_of(last[-1]) if last else None


@dataclass(frozen=True)
class ObserveOptions:
    """How the imitator learns from what it watched (``observe``); each default is CH's.

    Every option beyond the paper is off by default. The options check themselves when
    made (``ConfigError`` naming the one at fault).

    Attributes:
        replay: Beyond the paper: after priming, feed each segment to its module this
            many times with the demonstrator's primitives inferred from its motion
            (``replay_segment``); 0, the default, is CH's priming alone.
        cross_replay: Beyond the paper, with focused ``inputs``: after every module is primed
            and replayed, each step whose segments show the wheels alone (an approach)
            is also replayed this many passes on every other such step's segments whose
            module reads an input of the same length, read with that step's own
            sensor (``sibling_replay``). A focused module reads one target through one
            egocentric layout (left, front, right, ahead, near, claw, …), so "move to
            the end of the wall" shows "go to a block" another approach to a target
            under the claw, and the reverse. After one watched cycle each step has a
            single approach to learn from. 0, the default, replays nothing across.
        shaping: Beyond the paper: the modules' similarity shaping toward the
            demonstrator's input at its +1 signal (``WatkinsQLambda``); 0 is off.
        effectors: ``"all"`` (CH): every module chooses among all five primitives;
            ``"gripper-steps"``, beyond the paper: a step shown with the wheels alone
            (``observed_primitives``) drives only, so that it cannot pick up or drop
            what it meets, and a step whose demonstrator worked the gripper may both
            grasp and release: a pick-up shown only closing the claw otherwise has no
            way to open it again after a grasp that missed.
        priming: ``"action"`` (spec §6, CH §3.2: VL observes "both the actions of and
            rewards to the other agent") primes only the primitive the demonstrator was
            seen taking last before the signal (``replay.infer_primitives``), as
            ``WatkinsQLambda.prime(action=…)`` does; a signal with no primitive seen
            before it, or one the module does not drive, primes every primitive.
            ``"point"``, spec §6's first form, primes every primitive alike.
        merge_every: Beyond the paper (CH §5 leaves "merging multiple operators into
            one" to future work): segments k, k + merge_every, k + 2·merge_every, … show
            the same step, repeated; they make one operator ``Op{k}`` whose
            preconditions and effects are those all its instances share (Wang's
            refinement "through resolving multiple instances", CH §3.3), and one module
            primed (and replayed) on every instance. 0, the default, is CH's one
            operator per segment.
        inputs: Which objects each module reads (``INPUTS``, ``ModuleSensor.focused``).
            ``named`` (spec §6 revised [P]): the objects its operator's conditions
            (preconditions and effects) name, and the gripper; CH §4.2's module reads
            green and red, the two colours of its task. ``every``: every object of the
            sensor (spec §6's first form, kept as a variation: the wall's "move to the
            end of the wall" then reads 30 inputs). ``changed``: only the objects of
            the changed effects (``op.add - op.pre``): "go to a block" sees blocks,
            "move to the end of the wall" the wall's end and the markers. ``goal``: only
            the objects of the step's goal, the changed effects that came true last
            (``goal_conditions``); CH §3.2: "by concentrating on the final goal of the
            step, the imitator can learn well from an inefficient demonstrator". When
            the goal names none of the sensor's objects, the changed effects are read.
        gamma: The modules' discount per decision (CH §4.2: 0.8, the default).
        epsilon: The modules' exploration rate (spec §6: 0.1, the default).
        bias: Whether the modules' φ has the constant feature (spec §6: φ = [1, x], the
            default); False is CH §3.5's "weighted linear function" of the input
            alone, as the vicarious-learning module has it (docs/decisions/vl-learner.md).
        alpha: The modules' step size, in priming, replay and execution alike (CH §4.2:
            0.15, the default).
        negative_preconditions: Beyond the paper: each operator also requires the
            conditions that the step before it in the same demonstration made false to
            be false (``negative_preconditions_of``). CH's Pull-Away (Figure 7: effect
            Holding-Red, already a precondition) adds nothing a plan could need, so a
            planner never chooses it and Drop-Red sets red down where it stood; with
            this, Drop-Red needs Near-Green false, and Pull-Away is the step that makes
            it so. False, the default, is CH's positive preconditions.
        gripper_replay: Beyond the paper: a segment whose demonstrator worked the
            gripper is replayed this many passes more than ``replay``. A pick-up is
            primed at its signal, when the demonstrator already holds the block, so
            priming alone leaves the module nothing to choose by in front of one; the
            approach steps are better left to priming (replaying every step made the
            full-planning imitator worse). 0, the default, replays nothing more.
    """

    replay: int = 0
    cross_replay: int = 0
    shaping: float = 0.0
    effectors: str = "all"
    priming: str = "action"
    merge_every: int = 0
    inputs: str = "named"
    gamma: float = GAMMA
    alpha: float = ALPHA
    epsilon: float = EPSILON
    bias: bool = True
    negative_preconditions: bool = False
    gripper_replay: int = 0

    def __post_init__(self) -> None:
        if self.priming not in PRIMINGS:
            raise ConfigError(f"observe: priming must be one of {PRIMINGS}, got {self.priming!r}")
        if self.effectors not in EFFECTORS:
            raise ConfigError(
                f"observe: effectors must be one of {EFFECTORS}, got {self.effectors!r}"
            )
        for name in ("replay", "gripper_replay", "cross_replay"):
            if getattr(self, name) < 0:
                raise ConfigError(f"observe: {name} must be ≥ 0 passes, got {getattr(self, name)}")
        if self.merge_every < 0:
            raise ConfigError(f"observe: merge_every must be ≥ 0, got {self.merge_every}")
        if not 0.0 < self.gamma <= 1.0:
            raise ConfigError(f"observe: gamma must be in (0, 1], got {self.gamma}")
        if not 0.0 <= self.epsilon <= 1.0:
            raise ConfigError(f"observe: epsilon must be in [0, 1], got {self.epsilon}")
        if not (self.alpha > 0.0 and math.isfinite(self.alpha)):
            raise ConfigError(f"observe: alpha must be a positive number, got {self.alpha}")
        if not (self.shaping >= 0.0 and math.isfinite(self.shaping)):
            raise ConfigError(f"observe: shaping must be a number ≥ 0, got {self.shaping}")
        if self.inputs not in INPUTS:
            raise ConfigError(f"observe: inputs must be one of {INPUTS}, got {self.inputs!r}")
        if self.cross_replay and self.inputs == "every":
            raise ConfigError(
                "observe: cross_replay reads each step's target with its own focused sensor; "
                "it needs inputs other than 'every'"
            )
        if self.negative_preconditions and self.merge_every:
            raise ConfigError(
                "observe: negative_preconditions reads each step against the one before it in "
                "its demonstration; it does not combine with merge_every"
            )


#: Where a demonstration's conditions come from: the trace's, or ``perceive``'s.
ConditionsAt = Callable[[Trace, int], frozenset[str]]
#: A segment as it was shown: its demonstration and its frames.
Shown = tuple[Trace, range]


def conditions_reader(perceive: Perceive | None) -> ConditionsAt:
    """The conditions of a trace's demonstrator at a frame: recorded, or ``perceive``'s.

    With ``perceive``, one world per trace is put into each frame in turn
    (``goal_conditions`` reads every frame of a segment).
    """
    if perceive is None:
        return lambda trace, t: trace.conditions_at(t)
    worlds: dict[int, World] = {}

    def conditions_at(trace: Trace, t: int) -> frozenset[str]:
        world = trace.world_at(t, worlds.get(id(trace)))
        worlds[id(trace)] = world
        return perceive(world, trace.demonstrator_robot)

    return conditions_at


def segment_demonstrations(
    traces: Sequence[Trace],
    boundaries: Sequence[npt.NDArray[np.int64] | None] | None,
    conditions_at: ConditionsAt,
) -> tuple[list[tuple[frozenset[str], frozenset[str]]], list[Shown]]:
    """Step 1 (CH §3.1): each demonstration's segments, as (start, end) conditions and spans."""
    segs: list[tuple[frozenset[str], frozenset[str]]] = []
    spans: list[Shown] = []
    for i, trace in enumerate(traces):
        cuts = None if boundaries is None else boundaries[i]
        for span in segments_of(trace, cuts):
            segs.append((conditions_at(trace, span[0]), conditions_at(trace, span[-1])))
            spans.append((trace, span))
    return segs, spans


def learn_operators(
    segs: list[tuple[frozenset[str], frozenset[str]]], merge_every: int = 0
) -> tuple[list[Operator], list[list[int]]]:
    """Step 2 (CH §3.3): one operator per segment, or per repeated step with ``merge_every``.

    Returns:
        The operators and, for each, the segments it was learnt from.

    Raises:
        ConfigError: for a ``merge_every`` that does not divide the segments into whole
            repeats.
    """
    operators = list(OperatorLearner().fit(segs).operators_)
    if not merge_every:
        return operators, [[k] for k in range(len(operators))]
    if len(operators) % merge_every:
        raise ConfigError(
            f"observe: merge_every={merge_every} does not divide the {len(operators)} "
            "segments into whole repeats"
        )
    groups = [list(range(k, len(operators), merge_every)) for k in range(merge_every)]
    merged = [_merged(f"Op{k}", [operators[i] for i in g]) for k, g in enumerate(groups)]
    return merged, groups


def build_module(
    op: Operator,
    shown: Sequence[Shown],
    sensor: ModuleSensor,
    seed: int,
    options: ObserveOptions,
    conditions_at: ConditionsAt,
) -> tuple[ReactiveModule, frozenset[str]]:
    """Step 3 (CH §3.2): the operator's module, reading what ``options`` focus it on.

    Returns:
        The module, not yet primed, and the step's goal (``goal_conditions``).
    """
    goal = goal_conditions(op.add - op.pre, shown, conditions_at)
    read = module_sensor(sensor, op, goal, options.inputs)
    module = ReactiveModule.create(
        op.name,
        read,
        seed,
        shaping=options.shaping,
        primitives=_primitives(options.effectors, shown),
        gamma=options.gamma,
        alpha=options.alpha,
        epsilon=options.epsilon,
        bias=options.bias,
    )
    return module, goal


def module_sensor(
    sensor: ModuleSensor, op: Operator, goal: frozenset[str], inputs: str
) -> ModuleSensor:
    """What ``op``'s module reads of ``sensor`` under ``ObserveOptions.inputs``.

    Raises:
        ConfigError: for an unknown ``inputs``.
    """
    if inputs == "named":
        return sensor.focused(op.pre | op.add)
    if inputs == "every":
        return sensor
    if inputs == "goal":
        narrowed = sensor.focused(goal)
        if narrowed is not sensor:
            return narrowed
    elif inputs != "changed":
        raise ConfigError(f"observe: inputs must be one of {INPUTS}, got {inputs!r}")
    return sensor.focused(op.add - op.pre)


def teach_module(module: ReactiveModule, shown: Sequence[Shown], options: ObserveOptions) -> None:
    """Prime ``module`` at each shown segment's signals, then replay it as ``options`` say."""
    for trace, span in shown:
        gripping = not set(observed_primitives(trace, span)) <= set(DRIVE_PRIMITIVES)
        passes = options.replay + (options.gripper_replay if gripping else 0)
        _learn_from_segment(module, trace, span, options.priming, passes)


def observe(
    traces: Sequence[Trace],
    colours: tuple[Colour, ...] | ModuleSensor,
    seed: int,
    boundaries: Sequence[npt.NDArray[np.int64] | None] | None = None,
    *,
    perceive: Perceive | None = None,
    options: ObserveOptions | None = None,
) -> Observed:
    """Watch each demonstration; learn an operator and prime a module per segment.

    CH §3.3: preconditions from the demonstrator's conditions at a segment's start,
    effects from those at its end. CH §3.2: the module is primed with the
    demonstrator's input (the imitator's sensor model at the demonstrator's pose) at
    its positive signal, the segment's end, and at every negative signal within it
    (with another segmenter, the segment's end counts as the positive signal). The
    steps: ``segment_demonstrations``, ``learn_operators``, then per operator
    ``build_module`` and ``teach_module``; beyond the paper, ``sibling_replay`` and
    ``negative_preconditions_of``.

    Args:
        colours: The colours the modules see, or the modules' sensor.
        boundaries: Per trace, where its segments start (default: its signals).
        perceive: The domain's conditions of a robot in a world (default: the
            conditions recorded in the trace, Figure 6's).
        options: How to learn (``ObserveOptions``; default: CH's).

    Raises:
        DataError: for a demonstration with no segments.
        ConfigError: for a ``merge_every`` that does not divide the segments into whole
            repeats (the other options check themselves when made).
    """
    opts = ObserveOptions() if options is None else options
    sensor = ColourSensor(colours) if isinstance(colours, tuple) else colours
    conditions_at = conditions_reader(perceive)
    segs, spans = segment_demonstrations(traces, boundaries, conditions_at)
    operators, groups = learn_operators(segs, opts.merge_every)
    modules: dict[str, ReactiveModule] = {}
    sources: dict[str, tuple[str, str]] = {}
    goals: dict[str, frozenset[str]] = {}
    segments: dict[str, list[Shown]] = {}
    seeds = np.random.SeedSequence([check_seed(seed, "observe"), 11]).generate_state(len(operators))
    for op, group, s in zip(operators, groups, seeds, strict=True):
        shown = [spans[i] for i in group]
        module, goals[op.name] = build_module(op, shown, sensor, int(s), opts, conditions_at)
        teach_module(module, shown, opts)
        trace, span = shown[0]
        sources[op.name] = (trace.scenario, trace.label_at(span[-1]))
        modules[op.name] = module
        segments[op.name] = shown
    if opts.cross_replay:
        sibling_replay(modules, segments, opts.cross_replay)
    negated: frozenset[str] = frozenset()
    if opts.negative_preconditions:
        compiled, negated = negative_preconditions_of(operators, [id(t) for t, _ in spans])
        operators = list(compiled)
    return Observed(tuple(operators), modules, sources, goals, negated)


def completing(perceive: Perceive, negated: frozenset[str]) -> Perceive:
    """``perceive`` whose states also hold ``Not-c`` for each c of ``negated`` they lack.

    An imitator whose operators have negative preconditions (``Observed.negated``)
    plans and monitors on these states; with nothing negated it is ``perceive`` itself.
    """
    if not negated:
        return perceive

    def complete(world: World, robot: int) -> frozenset[str]:
        return complete_state(perceive(world, robot), negated)

    return complete


def _primitives(effectors: str, shown: Sequence[tuple[Trace, range]]) -> tuple[int, ...]:
    """The primitives of a module whose step ``shown`` shows, under ``effectors``."""
    if effectors == "all":
        return ALL_PRIMITIVES
    seen = {p for t, sp in shown for p in observed_primitives(t, sp)}
    if seen <= set(DRIVE_PRIMITIVES):
        return tuple(sorted(seen))
    return (*DRIVE_PRIMITIVES, _GRASP, _RELEASE)


def sibling_replay(
    modules: dict[str, ReactiveModule],
    segments: dict[str, list[tuple[Trace, range]]],
    passes: int,
) -> None:
    """Replay each approach step's module on its siblings' segments [B] (``observe``).

    An approach is a step whose every segment shows the wheels alone
    (``observed_primitives``); its siblings are the other approaches whose modules read
    an input of the same length. Each sibling segment is read with the sibling's own
    sensor and fed to the module's learner ``passes`` times (``replay_segment``), in
    the operators' order, after every module has been primed and replayed.
    """
    drive = frozenset(DRIVE_PRIMITIVES)
    approaches = [
        name
        for name, shown in segments.items()
        if all(frozenset(observed_primitives(t, sp)) <= drive for t, sp in shown)
    ]
    for name in approaches:
        target = modules[name]
        for other in approaches:
            source = modules[other]
            if other == name or source.sensor.n_inputs != target.sensor.n_inputs:
                continue
            # The target's learner and primitives, the sibling's view of its own target.
            borrowed = dataclasses.replace(target, sensor=source.sensor)
            for trace, span in segments[other]:
                replay_segment(borrowed, trace, span, trace.world_at(span[0]), passes)


#: How close to the last effect's coming true another must come true to share the
#: goal (``goal_conditions``), in frames: one drive primitive.
GOAL_FRAMES = DECISION_STEPS


def goal_conditions(
    changed: frozenset[str],
    shown: Sequence[tuple[Trace, range]],
    conditions_at: Callable[[Trace, int], frozenset[str]],
) -> frozenset[str]:
    """The goal of a step: which of its changed effects came true last [B].

    CH §3.1: the demonstrator signals when it has completed a step, so what came true
    as it finished is what the step was for; an effect that came true earlier on the
    way (coming near a marker on the way to the wall's end) came along with it. In
    each instance ``(trace, span)`` an effect comes true at the frame after the last
    one at which it did not hold; the goal is every effect that came true within
    ``GOAL_FRAMES`` of the latest, over all the instances.
    """
    goal: set[str] = set()
    for trace, span in shown:
        onset = dict.fromkeys(changed, span[0])
        for t in span:
            for name in changed - conditions_at(trace, t):
                onset[name] = t + 1
        if onset:
            latest = max(onset.values())
            goal |= {name for name, t in onset.items() if t >= latest - GOAL_FRAMES}
    return frozenset(goal)


def _merged(name: str, instances: list[Operator]) -> Operator:
    """One operator from instances of the same step: what they all require and achieve."""
    pre = frozenset.intersection(*(op.pre for op in instances))
    add = frozenset.intersection(*(op.add for op in instances))
    return Operator(name, pre, add, pre - add)


def _learn_from_segment(
    module: ReactiveModule, trace: Trace, span: range, priming: str, replay: int
) -> None:
    """Prime ``module`` at the segment's signals (CH §3.2) and replay it ``replay`` times."""
    world = trace.world_at(span[0])
    robot = trace.demonstrator_robot
    seen = infer_primitives(trace, span) if priming == "action" else []
    for t in span:
        if trace.signal[t] < 0:
            trace.world_at(t, world)
            module.prime(module.sense(world, robot), -1, _seen_action(module, seen, t))
    trace.world_at(span[-1], world)
    module.prime(module.sense(world, robot), +1, _seen_action(module, seen, span[-1]))
    if replay:
        replay_segment(module, trace, span, world, replay)
