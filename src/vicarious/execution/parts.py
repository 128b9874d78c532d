"""What each part of a recipe is to the paper: a [P] choice the paper leaves open, or [B].

Spec §10: *CH, completed* is the imitator as written plus the fewest further ``[P]``
choices — a value the paper does not give, or one reading of a sentence it leaves
ambiguous — that reach the paper's result; a mechanism the paper does not describe
(``[B]``: guards, reflexes, replay, safe exploration) never enters it. ``kind_of`` tells
the two apart for any ``part.field`` and value, and names the sentence each one reads,
so that a recipe can be checked (``departures``) rather than trusted.
"""

from __future__ import annotations

from dataclasses import dataclass

from vicarious.errors import ConfigError

__all__ = ["PART_KINDS", "PartKind", "kind_of"]


@dataclass(frozen=True)
class PartKind:
    """A part's standing: ``"P"`` (open in the paper) or ``"B"`` (beyond it), and why.

    Attributes:
        kind: ``"P"`` or ``"B"``.
        reads: The paper's sentence the part reads (or, for ``[B]``, the one it goes
            beyond), with its section.
        why: What the part chooses, in a few words.
    """

    kind: str
    reads: str
    why: str


_P, _B = "P", "B"
_MODULES = (
    "CH §2: 'Individual modules are neural networks or parameterized linear or bilinear "
    "functions' (their inputs and outputs for §4.3-4.4 are not given)"
)
_VL = (
    "CH §3.2: 'VL is defined as learning by an agent from another agent by observing both "
    "the actions of and rewards to the other agent'"
)
_PRIME = (
    "CH §3.2: 'the eligibility trace of the active vicarious Q-learning subsystem is set "
    "with the input state of the model agent, and a reinforcement signal matching the "
    "vicarious signal is fed to the system'"
)
_CONSTANTS = (
    "CH §4.2: 'The Q-learning constants were set at: α = 0.15, λ = 0.2, and γ = 0.8', "
    "given for the experiments testing the learning of the individual operators; §4.3 and "
    "§4.4 give none"
)
_TIMEOUT = (
    "CH §3.6: 'we detect the failure with a timeout, similar to [3], except that the "
    "timeout value is decreased whenever an expected effect of the operator becomes true'"
)
_END = "CH §3.6: 'Steps in a plan typically end once the desired effects become true'"
_FIGURE6 = (
    "CH §4.4: 'The initial set of conditions are described in figure 6. The imitator was "
    "given the ability to recognize all of the conditions at the start of the experiment'"
)
_GOAL = (
    "CH §3.2: 'by concentrating on the final goal of the step, the imitator can learn well "
    "from an inefficient demonstrator' (the goal read off the demonstration, "
    "``observe.goal_conditions``, is a mechanism of ours)"
)

#: Every recipe part (``part.field``) by its standing; ``kind_of`` adds the values whose
#: standing differs from their field's.
PART_KINDS: dict[str, PartKind] = {
    "observe.replay": PartKind(_B, _VL, "each segment replayed as an off-policy episode"),
    "observe.cross_replay": PartKind(_B, _VL, "approach steps replayed on their siblings"),
    "observe.shaping": PartKind(
        _B,
        "CH §3.5: 'the similarity in states generates another positive reinforcement to the "
        "imitator' (spec §6 lists an explicit similarity reward among the [B] variants)",
        "potential-based shaping toward the primed input",
    ),
    "observe.effectors": PartKind(
        _P, _MODULES, "which primitives a module drives: those its segment shows"
    ),
    "observe.priming": PartKind(_P, _PRIME, "which actions a signal's trace is set for"),
    "observe.merge_every": PartKind(
        _B,
        "CH §5: 'develop mechanisms for merging multiple operators into one' (future work)",
        "repeated steps merged into one operator",
    ),
    "observe.inputs": PartKind(_P, _MODULES, "which objects a module reads"),
    "observe.gamma": PartKind(_P, _CONSTANTS, "the modules' discount"),
    "observe.alpha": PartKind(_P, _CONSTANTS, "the modules' step size"),
    "observe.epsilon": PartKind(
        _P,
        "CH §4.2: 'Watkins Q-learning with replacing traces was used' (no exploration rate "
        "is given; spec §6's ε = 0.1 is ours)",
        "the modules' exploration rate",
    ),
    "observe.bias": PartKind(
        _P,
        "CH §3.5: 'If the imitator uses a generalization function (such as a neural network "
        "or weighted linear function)'",
        "whether φ has a constant feature",
    ),
    "observe.negative_preconditions": PartKind(
        _B,
        "CH §3.3: 'preconditions are hypothesized based on the world state at the start of "
        "the segment'",
        "conditions the step before made false are required false",
    ),
    "observe.gripper_replay": PartKind(_B, _VL, "gripper steps replayed as episodes"),
    "rules.stop_early": PartKind(_P, _END, "effects checked at every world step"),
    "rules.guard": PartKind(_B, _END, "a step that loses its load ends at once"),
    "rules.safe_exploration": PartKind(_B, _END, "no random grasp or release while carrying"),
    "rules.reflex": PartKind(_B, _END, "a back-off reflex after a stalled forward move"),
    "rules.greedy_for": PartKind(_B, _END, "no exploration in an attempt's first seconds"),
    "rules.undo_wrong_grasp": PartKind(_B, _END, "a grasp of the wrong object undone"),
    "rules.success": PartKind(
        _P, _END, "which effects a memorised step waits for: the ones it brings about"
    ),
    "rules.resume": PartKind(
        _P,
        "CH §2: 'When the robot is executing a plan, the planning layer uses the conditions "
        "to determine where it is in the plan and what operator should be applied'",
        "after a failure with no step's preconditions holding, the nearest step",
    ),
    "sensors.sides": PartKind(
        _P,
        "CH §4.2: 'the values of each dimension indicated the presence of a particular "
        "colored object in a particular direction' (the directions are not given; spec §6 "
        "leaves the sector input's grading open)",
        "the front sector split at dead ahead",
    ),
    "sensors.graded": PartKind(
        _P,
        "CH §4.2: 'the values of each dimension indicated the presence of a particular "
        "colored object in a particular direction' (spec §6 leaves the sector input's range "
        "and grading open; the vicarious-learning module reads graded sectors)",
        "the directions read 1 − d/R for the nearest object",
    ),
    "sensors.nearest": PartKind(
        _P,
        "CH §4: 'input to the system was from a virtual sensor that read from a map built by "
        "the robots' (what it reports of several objects of one colour is not given)",
        "the loose blocks' inputs read the nearest one",
    ),
    "sensors.reach": PartKind(_B, _FIGURE6, "a condition Reach-X beyond Figure 6"),
    "sensors.hand_empty": PartKind(_B, _FIGURE6, "a condition Hand-Empty beyond Figure 6"),
    "timing.t0": PartKind(_P, _TIMEOUT, "the timeout's length"),
    "timing.rho": PartKind(_P, _TIMEOUT, "how much each effect shortens the timeout"),
}

#: Values whose standing differs from their field's.
_VALUE_KINDS: dict[tuple[str, object], PartKind] = {
    ("observe.inputs", "goal"): PartKind(_B, _GOAL, "a module reads its step's goal's objects"),
    ("rules.success", "goal"): PartKind(_B, _GOAL, "a memorised step waits for its goal"),
    ("timing.rho", 1.0): PartKind(
        _B, _TIMEOUT, "the timeout is not decreased as effects come true"
    ),
}


def kind_of(field: str, value: object) -> PartKind:
    """The standing of ``field`` (``part.field``) set to ``value``.

    Raises:
        ConfigError: for a field no recipe has.
    """
    if field not in PART_KINDS:
        raise ConfigError(f"recipe: no part {field!r}; known: {sorted(PART_KINDS)}")
    return _VALUE_KINDS.get((field, value), PART_KINDS[field])
