"""GMMH §6 evaluation: a recall episode, the score 100·C/T + P and the series' penalties."""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass

import numpy as np

from vicarious.behaviours import Behaviour, ForagingAgent, correct_behaviour
from vicarious.errors import ConfigError
from vicarious.foraging.experience import encode
from vicarious.foraging.recall import RecallLearner
from vicarious.perception import foraging_state
from vicarious.world import World, WorldConfig

__all__ = [
    "PENALTIES",
    "RecallOutcome",
    "recall_episode",
    "score",
    "teacher_episode",
]


def _series1(uncollected: int, total: int) -> float:
    # GMMH §6 series 1: "The penalty for failing to collect the food was -20."
    return -20.0 if uncollected else 0.0


def _series2(uncollected: int, total: int) -> float:
    # Series 2: -20 for failing to collect any food, -5 for collecting one but not the other.
    if uncollected == 0:
        return 0.0
    return -20.0 if uncollected == total else -5.0


def _per_food(uncollected: int, total: int) -> float:
    # Series 3 and 4: "the penalty was -10 per uncollected food".
    return -10.0 * uncollected


#: Penalty P (≤ 0) of each series, from (uncollected, total food).
PENALTIES: dict[int, Callable[[int, int], float]] = {
    1: _series1,
    2: _series2,
    3: _per_food,
    4: _per_food,
}


def score(correct: int, steps: int, penalty: float) -> float:
    """GMMH eq. (1) in percent: 100·C/T + P (P ≤ 0 is the penalty for uncollected food)."""
    if steps < 1:
        raise ConfigError(f"score: T must be ≥ 1 step, got {steps}")
    return 100.0 * correct / steps + penalty


@dataclass(frozen=True)
class RecallOutcome:
    """One recall episode: steps T, correct behaviours C, food collected of total."""

    steps: int
    correct: int
    collected: int
    total: int
    orienting_failures: int = 0
    """Times the learner, next to food (the tree would orient), picked a travelling
    behaviour and its IR reflex turned it away (GMMH §7: "approaching it and thus
    avoiding it as an obstacle"); consecutive such steps count once."""


def _next_to_food(world: World, agent: ForagingAgent) -> bool:
    """Whether the tree would orient the agent, read from its true position (not the camera)."""
    true = foraging_state(world, agent.robot, agent.identified, use_camera=False)
    return correct_behaviour(true) is Behaviour.ORIENT_WITH_FOOD


def recall_episode(
    learner: RecallLearner,
    config: WorldConfig,
    world_seed: int,
    rng: np.random.Generator,
    max_steps: int,
) -> RecallOutcome:
    """The learner forages alone (GMMH §6) until its food is home or time runs out.

    Each step: perceive, form the input state vector, recall a behaviour, execute it.
    A step is correct when the recalled behaviour is what the teacher's tree gives for
    the learner's own state vector.
    """
    world = World(config, seed=world_seed)
    agent = ForagingAgent(0)
    correct = 0
    total = len(world.objects)
    failures = 0
    failing = False
    while world.t < max_steps:
        state = agent.state(world)
        chosen = learner.predict(encode(state, learner.variant_), rng)
        correct += chosen is correct_behaviour(state)
        action = agent.act(world, chosen)
        # The true state is read only when the reflex fired: most steps need none.
        fails = agent.reflexed and _next_to_food(world, agent)
        failures += fails and not failing
        failing = fails
        world.step([action])
        if all(o.collected for o in world.objects):
            break
    collected = sum(o.collected for o in world.objects)
    return RecallOutcome(world.t, correct, collected, total, failures)


def teacher_episode(config: WorldConfig, world_seed: int, max_steps: int) -> RecallOutcome:
    """The teacher alone in the same scene, for the steps comparison of GMMH §7."""
    world = World(config, seed=world_seed)
    agent = ForagingAgent(0)
    while world.t < max_steps:
        world.step([agent.act(world, correct_behaviour(agent.state(world)))])
        if all(o.collected for o in world.objects):
            break
    collected = sum(o.collected for o in world.objects)
    return RecallOutcome(world.t, world.t, collected, len(world.objects))
