"""GMMH §5 training: teacher and learner in twin corridors; the learner hears, stores, follows."""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from vicarious.behaviours import Behaviour, ForagingAgent, correct_behaviour
from vicarious.errors import ConfigError, check_seed
from vicarious.foraging.experience import ExperienceFile, encode
from vicarious.perception import ForagingState, StateVariant, foraging_state
from vicarious.world import World, gmmh_training_scene, training_places_rng

__all__ = [
    "COMPLETE_SETUPS",
    "CORRECTION_ANGLE",
    "CORRECTION_STEP",
    "TrainingEpisode",
    "train_episode",
    "training_pool",
]

#: The learner's correction toward the teacher's pose per step (spec §8: ≤ 2 mm, 2°):
#: "so small that are not even visually observed" (GMMH §5).
CORRECTION_STEP = 0.002
CORRECTION_ANGLE = math.radians(2.0)
#: Setups whose episodes run to the end: GMMH's A and, beyond the paper, R.
COMPLETE_SETUPS = ("A", "R")
#: A training episode is cut off after this many steps (our choice).
TRAINING_MAX_STEPS = 3000
TEACHER, LEARNER = 0, 1


@dataclass(frozen=True)
class TrainingEpisode:
    """What the learner lived through in one training episode, in both encodings.

    Attributes:
        states: The learner's state at each step.
        heard: The behaviour the teacher shouted at each step.
        truth: The behaviour the teacher's tree gives for the learner's true state (its
            real position, not the camera's) at each step: where it differs from
            ``heard``, the step's experience vector is noisy (GMMH §7).
        setup: ``"A"`` or ``"B"``.
        complete: The teacher finished the episode (setup A: cleared its corridor).
        seed: The world seed.
        steps: Steps taken.
    """

    states: tuple[ForagingState, ...]
    heard: tuple[Behaviour, ...]
    setup: str
    complete: bool
    seed: int
    steps: int
    truth: tuple[Behaviour, ...] = ()

    def experience(self, variant: StateVariant = StateVariant.EUCLIDEAN) -> ExperienceFile:
        """The experience file of this episode in ``variant``'s encoding."""
        vectors = np.array([encode(s, variant) for s in self.states], dtype=np.float64)
        behaviours = np.array([int(b) for b in self.heard], dtype=np.int8)
        return ExperienceFile(
            vectors.reshape(-1, 8), behaviours, variant, self.setup, self.complete, self.seed
        )


def _correct(world: World) -> None:
    """Nudge the learner a little toward the teacher's pose, mapped into its own corridor."""
    teacher, learner = world.robots[TEACHER], world.robots[LEARNER]
    offset_x = world.arena.rooms[learner.room].x0 - world.arena.rooms[teacher.room].x0
    offset_y = world.arena.rooms[learner.room].y0 - world.arena.rooms[teacher.room].y0
    dx = teacher.x + offset_x - learner.x
    dy = teacher.y + offset_y - learner.y
    dist = math.hypot(dx, dy)
    if dist > CORRECTION_STEP:
        dx, dy = dx / dist * CORRECTION_STEP, dy / dist * CORRECTION_STEP
    dth = math.remainder(teacher.theta - learner.theta, 2.0 * math.pi)
    dth = max(-CORRECTION_ANGLE, min(CORRECTION_ANGLE, dth))
    world.nudge(LEARNER, dx, dy, dth)


def train_episode(
    setup: str = "A", seed: int = 0, *, max_steps: int = TRAINING_MAX_STEPS, correct: bool = True
) -> TrainingEpisode:
    """Run one GMMH training episode (§5) and return the learner's experience.

    Each step the teacher senses, classifies its state with the decision tree and
    shouts the behaviour; the learner senses its own state vector, hears the shout,
    stores the pair and executes the behaviour; both move (the teacher's step is
    decided first); then the learner corrects a little toward the teacher's pose.
    Setup A runs until the teacher has brought its food home; setup B stops once
    PICK_UP_FOOD is over (the incomplete episodes of §5). Setup R (beyond the paper)
    places the robot and the food at random, drawn from ``seed``, and runs to the end
    as A does: complete episodes with the "spatial variety" GMMH §7-§8 credit.

    Args:
        setup: ``"A"``, ``"B"`` or ``"R"``.
        seed: The world seed (and, for setup R, the places).
        max_steps: Steps before the episode is cut off.
        correct: The learner's small correction toward the teacher's pose after each
            step (GMMH §5, spec §8); False leaves it to its own execution of what it
            hears.

    Raises:
        ConfigError: for an unknown setup or a step cap below 1.
    """
    if max_steps < 1:
        raise ConfigError(f"train_episode: max_steps must be ≥ 1, got {max_steps}")
    places = training_places_rng(seed) if setup == "R" else None
    world = World(gmmh_training_scene(setup, rng=places), seed=seed)
    teacher, learner = ForagingAgent(TEACHER), ForagingAgent(LEARNER)
    states: list[ForagingState] = []
    heard: list[Behaviour] = []
    truth: list[Behaviour] = []
    picked = False
    complete = False
    teacher_food = world.objects_in_room(world.robots[TEACHER].room)
    while world.t < max_steps:
        shout = correct_behaviour(teacher.state(world))
        if setup == "B":
            if shout is Behaviour.PICK_UP_FOOD:
                picked = True
            elif picked:
                complete = True
                break
        if all(world.objects[j].collected for j in teacher_food):
            complete = True
            break
        states.append(learner.state(world))
        heard.append(shout)
        truth.append(
            correct_behaviour(foraging_state(world, LEARNER, learner.identified, use_camera=False))
        )
        world.step([teacher.act(world, shout), learner.act(world, shout)])
        if correct:
            _correct(world)
    # Setup B's episodes are incomplete by design: they stop after PICK_UP_FOOD.
    return TrainingEpisode(
        tuple(states),
        tuple(heard),
        setup,
        complete and setup in COMPLETE_SETUPS,
        seed,
        world.t,
        tuple(truth),
    )


def training_pool(
    seed: int, n_complete: int = 10, n_incomplete: int = 0, complete_setup: str = "A"
) -> tuple[TrainingEpisode, ...]:
    """The pool of training episodes: ``n_complete`` in ``complete_setup``, ``n_incomplete`` in B.

    ``complete_setup`` is ``"A"`` (GMMH) or, beyond the paper, ``"R"`` (random places).
    """
    seed = check_seed(seed, "training_pool")
    if complete_setup not in COMPLETE_SETUPS:
        raise ConfigError(
            f"training_pool: complete_setup must be one of {COMPLETE_SETUPS}, "
            f"got {complete_setup!r}"
        )
    seeds = np.random.SeedSequence([seed, 5]).generate_state(n_complete + n_incomplete)
    out = [train_episode(complete_setup, int(s)) for s in seeds[:n_complete]]
    out += [train_episode("B", int(s)) for s in seeds[n_complete:]]
    return tuple(out)
