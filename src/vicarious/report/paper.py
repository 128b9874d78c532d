"""What the papers did, what they found, and where our reproduction departs from them."""

from __future__ import annotations

from dataclasses import dataclass

__all__ = ["DEVIATIONS", "DEVIATION_SCOPE", "NOT_RUN", "PAPER_SUMMARIES", "NotRun", "deviations_of"]

#: Every departure from the papers that changes results (spec §1-§8 [P] and the docs).
DEVIATIONS: tuple[tuple[str, str], ...] = (
    (
        "A simulated world, not the real robots",
        "Both papers used real Khepera robots (and GMMH an overhead camera). We simulate "
        "them: a 55 mm differential-drive disc at 0.1 s steps with 5 % wheel noise, a "
        "gripper as a discrete state machine, IR sensors from a lookup table and a camera "
        "that refreshes every 3 steps at 1 mm resolution. Our behaviours fail less often "
        "than the real robot's, so scores start higher.",
    ),
    (
        "Arm and sailboat data are proxies (CH Fig. 2)",
        "CH's Robix arm programs and sailboat race log were never published. We generate "
        "look-alike streams (12 piecewise-constant servo velocities; course and sail "
        "changes every ~30 s). Every number on them measures our generator, not CH's data.",
    ),
    (
        "Khepera streams come from our own wall-building demonstrator (CH Fig. 2)",
        "The Khepera segmentation stream is recorded from our simulated demonstrator, "
        "labelled by its +1 step signals, not from CH's robot.",
    ),
    (
        "Our gripper moves take time and our demonstrator does not stop to signal",
        "The arm takes 1.0 s and the fingers 0.5 s to move (spec §1, our choice after the "
        "Khepera gripper turret), so a pick-up or a drop spans 15 samples of non-zero arm "
        "and finger speeds, as CH §4.1's stream records them. On the frame it sees a plan "
        "step complete the demonstrator signals +1 and already acts for the next step, so "
        "no still frame marks a boundary in the action stream (spec §3).",
    ),
    (
        "Beyond the paper: real recordings (segmentation)",
        "Three data sets are REAL, recorded by others: motion (BasicMotions smart-watch bouts "
        "of standing, walking, running and badminton, joined end to end), and GunPoint and "
        "ElectricDevices, the two segmentation series that ship with aeon. They have no "
        "paper value; they show which segmenters hold up on data nobody here generated. "
        "ClaSP (aeon) runs beside when the segment extra is installed, told the true number "
        "of boundaries, which no other segmenter is.",
    ),
    (
        "Vicarious learning: the module's input, features and control rate (CH Figs. 3-4)",
        "CH gives no control rate, no grading of the sector input and no constant term. "
        "Our imitator holds each chosen action for 0.5 s (a 30° turn, 2 cm forward); each "
        "sector entry is 1 − d/R for the nearest object of its colour there; Q is a linear "
        "function of the input alone (φ = x); episodes are capped at 600 simulated seconds, "
        "and a run is 10 episodes (Fig. 3) or 7 (Fig. 4). With binary sectors and φ = [1, x] "
        "the primed module got worse after its first episode: the constant feature carried "
        "the credit of driving at green to driving forward everywhere "
        "(docs/decisions/vl-learner.md). The old choices stay options.",
    ),
    (
        "Our concrete form of vicarious priming",
        "CH says the eligibility trace is set with the model's input and a reward matching "
        "the signal is fed in, and defines vicarious learning as observing 'both the "
        "actions of and rewards to the other agent' (CH §3.2). We read the demonstrator's "
        "action off its motion (a turn, a forward move, a grasp, a release), set that "
        "action's trace with the demonstrator's input as the imitator senses it, apply one "
        "Q(λ) update toward σ, then clear the trace. One demonstration (bump red, back off, "
        "reach green) is watched first. The form that moves every action alike is run beside "
        "as 'point' priming.",
    ),
    (
        "ε-greedy exploration with ε = 0.1",
        "CH does not give its exploration rate; we use ε = 0.1, constant.",
    ),
    (
        "The teacher's speeds are calibrated (GMMH)",
        "GMMH gives no speeds. We chose fast/slow = 26/10 mm/s so that the teacher needs "
        "about 540 steps to clear the arena of 2 foods, GMMH §7's only time anchor.",
    ),
    (
        "The teacher's decision tree is ours (GMMH Table 1)",
        "GMMH names the 10 states but gives no tree; we write one (docs/behaviours.md; "
        "thresholds 50 and 120 mm to food). The score's 'correct' steps are judged by this tree.",
    ),
    (
        "IR obstacle reflex in the travelling behaviours (GMMH)",
        "Our travelling behaviours keep an IR obstacle reflex, and orienting only creeps "
        "forward with the food in reach, so that the failure modes of GMMH §7 can occur.",
    ),
    (
        "A fixed distance scale in the GMMH state vector",
        "Distances are divided by the 600 × 650 mm arena's diagonal (0.885 m) in corridor "
        "and arena alike, and food type is one-hot, for the Euclidean recall distance; "
        "GMMH does not say how it normalised them.",
    ),
    (
        "Recall scenes and 'collected'",
        "Robot and food are placed at random at least 100 mm from home and from each other; "
        "a food counts as collected when it is released inside the home ellipse "
        "(60 × 40 mm semi-axes, our choice). Every n recalls in the same scenes, so that "
        "the gain from more training is measured scene by scene.",
    ),
    (
        "Training setups, and spatial variety beside them (GMMH §5, §7)",
        "The complete files come from GMMH Figure 1's fixed setup A, and they barely vary "
        "in simulation, so ten hold what one holds and series 1 and 2 stay flat. Beside "
        "each series a second pool is trained with robot and food at random places "
        "(setup R, beyond the paper) and recalled on the same sets and scenes: with it the "
        "score rises with n in series 1-3, the 'spatial variety' GMMH §7-§8 credit.",
    ),
    (
        "Segmentation: TANGO adapted, one-to-one matching",
        "CH's induced segmenter is TANGO with window 4; our thresholds (ε = 0, t = 1.0, "
        "local-maximum rule) and the one-to-one boundary matching within 0 or ±2 samples "
        "are our reading of CH §3.1.",
    ),
    (
        "The imitator's modules and their input (CH §4.4)",
        "CH's operator modules are Q(λ) learners whose input and actions it does not give. Ours "
        "see, for green, red and blue, the object left / front / right / dead ahead, near, in "
        "the claw and held, plus the optical barrier and the arm; they choose among forward "
        "(1 s), turn left or right (0.3 s), grasp and release. Reward +1 when all the "
        "operator's current effects hold.",
    ),
    (
        "Repair only on a telling failure (CH §3.6)",
        "CH deletes the effects that did not come true when 'most but not all' did. Our "
        "imitator deletes them only when more than half came true; a step that got nowhere "
        "is retried with its module still learning. Timeouts: 600 s, halved by each new "
        "effect (docs/execution.md).",
    ),
    (
        "Demonstrator two's blocked scene",
        "CH does not draw it. Green stands against a wall with red on its open side, so none "
        "of Clear-X's 8 approach poses is free, yet Nextto and Facing can be reached at a "
        "shallow angle, as CH's imitator reaches them.",
    ),
    (
        "Beyond the paper: full planning's improved imitators, beside CH's",
        "Two recipes run the same runs beside CH's (docs/execution.md, Recipes), each part "
        "off in the faithful recipe. The improved one guards what the gripper holds and "
        "explores without random grasps or releases while carrying. The one that makes "
        "CH's plans adds "
        "Hand-Empty, the gripper only in the steps that worked it (both ways there), "
        "negative preconditions read from the step before (so that Pull-Away, whose only "
        "effect is its precondition in Figure 7, is planned to take red away before "
        "Drop-Red), wrong grasps undone, the claw's reach as an input and, while carrying, "
        "as a condition Reach-X, replay of the steps that work the gripper, the back-off "
        "reflex after a stall, and a timeout of 2400 s that does not shrink, so that the "
        "steps of plan 3 never practised before can succeed at their first attempt.",
    ),
    (
        "Wall building: our descriptives, sensor and stopping rule (CH §4.3)",
        "CH gives neither the conditions nor the modules' input for the wall. Ours: blocks "
        "standing in a wall slot are perceived as Wall, not White; At-Wall (within 30 cm of "
        "the line between the markers), At-Wall-End (the grasp point within 1.5 cm of the "
        "first free slot) and Hand-Empty. The modules see loose blocks, markers, the wall and "
        "its end; a drive primitive stops on the world step at which the step's effects come "
        "true. The imitator watches a recording of the builder's first cycle rather than "
        "following it in the same arena, and builds from scratch in a fresh scene, capped at "
        "8 simulated hours.",
    ),
    (
        "Beyond the paper: an improved wall builder, beside CH's",
        "CH's imitator (priming only) completes no wall in 8 hours in our world. The improved "
        "one adds vicarious replay of the demonstrator's primitives read off its motion "
        "(each approach step also on the other approach's segment), "
        "similarity shaping toward the primed input, steps that wait only for their goal "
        "(the effects they change that came true last in the watched cycle), a guard that "
        "ends a step the moment it drops its block, and no random grasp or release while "
        "carrying, lets each module read only the objects of its step's goal, backs the "
        "robot off "
        "and turns it away when a forward move stalls against "
        "something it cannot push, ends a step whose gripper change leaves its other effects "
        "untrue (a block released beside the slot), halves CH's step size (0.075 for "
        "0.15), discounts by 0.95 per decision instead of 0.8, and tells its modules on "
        "which side of dead ahead an object in front lies, and chooses greedily for the "
        "first 10 s of each attempt before it explores. Each is a part of the "
        "improved-wall recipe, off in the faithful-wall one. "
        "Beside it, the same imitator reads the nearest loose block alone, watches two "
        "cycles instead of one and keeps, for each step, only the preconditions and effects "
        "both instances share, or both; and the "
        "demonstrator's own policy is run through the imitator's motor primitives, to tell "
        "the time the primitives cost from the time the learning costs.",
    ),
    (
        "More repetitions than the papers",
        "CH had one stream of each kind; we run 5 streams per data set and pool the counts. "
        "The demonstrators are run 20 times each.",
    ),
)

#: Per experiment: what the paper did, and what it found.
PAPER_SUMMARIES: dict[str, tuple[str, str]] = {
    "ch-planning-operators": (
        "CH §4.4 Fig. 7: the imitator turns each step of two demonstrators into an operator "
        "(preconditions from the start state, effects from the end state); its regression "
        "planner then plans, and replans after repairs (Fig. 8).",
        "The nine operators of Fig. 7; plans Op0 Op1 Op2 Op3, then Op4 Op8 Op1 Op2 Op3 after "
        "Clear-Green is deleted from Op0, then a plan with Op5 and Op7 before Op8.",
    ),
    "full-planning": (
        "CH §4.4: after watching both demonstrators the imitator is given the goal green next "
        "to blue in the scene where red blocks green; it plans, learns each step by "
        "reinforcement, detects failures by timeout and repairs; 10 runs.",
        "Op0 times out with Near-, Nextto- and Facing-Green true, Clear-Green is deleted; "
        "plan 2 starts Op4 and uses Op8, which fails again; plan 3 succeeds. Completed in "
        "3496.3 s on average.",
    ),
    "wall-building": (
        "CH §4.3 Fig. 5: the demonstrator builds a wall between two markers with its "
        "hand-coded plan; the imitator follows it through one cycle, then learns the steps "
        "by reinforcement and repeats them until its own wall stands; 10 runs each.",
        "Demonstrator 1015.2 s, imitator 1596.9 s on average (1.57×); both walls complete.",
    ),
    "amlgym": (
        "Neither paper: AMLGym's action-model benchmark scores a learned PDDL domain "
        "against the reference domain by syntactic precision and recall, and by how many "
        "of 10 problems Fast Downward solves with it (10 s each, plans checked in the "
        "reference), on 21 IPC domains.",
        "Nothing of the papers to compare; SAM and OffLAM, the learners AMLGym ships, run "
        "beside ours, and the goals are mean precision ≥ .95, recall ≥ .98, solving > .9 "
        "and no false plan.",
    ),
    "world-crossing": (
        "Neither paper: a check of our simulated world, timing a hand-driven robot "
        "across each arena.",
        "Nothing to compare; the crossing times anchor the time scale of the step limits.",
    ),
    "demonstrators": (
        "CH §4.3 timed the wall-building demonstrator (10 runs); GMMH §7 timed the teacher "
        "clearing the 600 × 650 mm arena of 2 foods.",
        "Wall demonstrator 1015.2 s on average; teacher 540 steps on average.",
    ),
    "segmentation": (
        "CH §4.1 ran its TANGO-style induced segmenter on a Robix arm, a Khepera "
        "construction task and a sailboat log, scoring boundaries exact and within ±2.",
        "Good on the arm (P 96.8 / R 83.6 exact); on Khepera almost every true boundary "
        "found but precision 1 % (over-segmentation); poor on the sailboat.",
    ),
    "vl-curves": (
        "CH §4.2 Fig. 3: a Q(λ) agent learns to move to green, unprimed or primed by "
        "watching a demonstrator's +1 (and −1) signals; 10 runs each.",
        "Primed with +1 the agent is excellent in episode 1 and converged by episode 2; "
        "primed with +1 and −1 it learns more slowly but much faster than the baseline.",
    ),
    "negative-signal": (
        "CH §4.2 Fig. 4: agents primed with +1 only or with +1 and −1 are compared over "
        "7 episodes for how far they keep from red and how often they touch it.",
        "Average distance from red 33.83 cm without / 84.30 cm with the −1 signal; red "
        "touches 3.2 / 1.6.",
    ),
}
for _k, (_arena, _n) in {
    1: ("the 230 × 650 mm corridor, 1 food, 500 steps", "1, 3, 5, 10 (5 sets × 4 runs)"),
    2: ("the 600 × 650 mm arena, 2 foods, 700 steps", "1, 5, 10 (3 sets × 4 runs)"),
    3: ("the arena, 2 foods, 800 steps, filtered files + setup-B", "1-20 (5 sets × 5 runs)"),
    4: ("as series 3 with the discretised state vector", "1, 10, 20 (5 sets × 5 runs)"),
}.items():
    PAPER_SUMMARIES[f"forage-series{_k}"] = (
        f"GMMH §6 series {_k}: a learner trained by imitation recalls behaviours by nearest "
        f"neighbour in {_arena}; n = {_n} training episodes; score = 100·C/T + P.",
        "The score rises with the number of training episodes (Figure "
        f"{_k + 1}); see the table for the paper's values.",
    )

#: The experiments each deviation concerns, by its title; a deviation not named here
#: concerns them all, and the report lists it at its end.
_FORAGE = tuple(f"forage-series{k}" for k in range(1, 5))
DEVIATION_SCOPE: dict[str, tuple[str, ...]] = {
    "Arm and sailboat data are proxies (CH Fig. 2)": ("segmentation",),
    "Khepera streams come from our own wall-building demonstrator (CH Fig. 2)": ("segmentation",),
    "Our gripper moves take time and our demonstrator does not stop to signal": (
        "segmentation",
        "demonstrators",
    ),
    "Beyond the paper: real recordings (segmentation)": ("segmentation",),
    "Vicarious learning: the module's input, features and control rate (CH Figs. 3-4)": (
        "vl-curves",
        "negative-signal",
    ),
    "Our concrete form of vicarious priming": (
        "vl-curves",
        "negative-signal",
        "full-planning",
        "wall-building",
    ),
    "ε-greedy exploration with ε = 0.1": (
        "vl-curves",
        "negative-signal",
        "full-planning",
        "wall-building",
    ),
    "The teacher's speeds are calibrated (GMMH)": (*_FORAGE, "demonstrators"),
    "The teacher's decision tree is ours (GMMH Table 1)": _FORAGE,
    "IR obstacle reflex in the travelling behaviours (GMMH)": _FORAGE,
    "A fixed distance scale in the GMMH state vector": _FORAGE,
    "Recall scenes and 'collected'": _FORAGE,
    "Training setups, and spatial variety beside them (GMMH §5, §7)": _FORAGE,
    "Segmentation: TANGO adapted, one-to-one matching": ("segmentation",),
    "The imitator's modules and their input (CH §4.4)": ("full-planning",),
    "Repair only on a telling failure (CH §3.6)": ("full-planning",),
    "Demonstrator two's blocked scene": ("full-planning", "ch-planning-operators"),
    "Beyond the paper: full planning's improved imitators, beside CH's": ("full-planning",),
    "Wall building: our descriptives, sensor and stopping rule (CH §4.3)": ("wall-building",),
    "Beyond the paper: an improved wall builder, beside CH's": ("wall-building",),
}


def deviations_of(experiment: str | None) -> list[tuple[str, str]]:
    """The deviations that concern ``experiment``; None: those that concern every one."""
    if experiment is None:
        return [(t, x) for t, x in DEVIATIONS if t not in DEVIATION_SCOPE]
    return [(t, x) for t, x in DEVIATIONS if experiment in DEVIATION_SCOPE.get(t, ())]


@dataclass(frozen=True)
class NotRun:
    """A number of spec §9 that no registered experiment reproduces (yet).

    Attributes:
        group: The paper result it belongs to.
        label: What is measured.
        paper: The paper's value.
        hint: Substrings of the experiment names that would reproduce it.
    """

    group: str
    label: str
    paper: str
    hint: tuple[str, ...]


#: Spec §9 numbers outside every experiment above.
NOT_RUN: tuple[NotRun, ...] = (
    NotRun(
        "CH wall building (§4.3, 10 runs)",
        "imitator time after one cycle",
        "1596.9 s",
        ("wall", "imitat"),
    ),
    NotRun(
        "CH full planning (§4.4, 10 runs)",
        "time to complete the task",
        "3496.3 s",
        ("planning", "plan"),
    ),
    NotRun(
        "CH full planning (Fig. 7)",
        "learned operator table",
        "Op0-Op8 of Fig. 7",
        ("planning", "operator"),
    ),
    NotRun(
        "CH full planning (§4.4)",
        "plan sequence with repairs",
        "Op0 Op1 Op2 Op3 → Op4 Op8 Op1 Op2 Op3 → plan 3 with Op5, Op7",
        ("planning", "plan"),
    ),
)
