"""GMMH Table 1: the decision tree and the ten behaviours."""

from __future__ import annotations

import numpy as np
import pytest

from vicarious.behaviours import (
    CORRECT_BEHAVIOUR,
    Behaviour,
    ForagingAgent,
    Situation,
    correct_behaviour,
    situation_of,
)
from vicarious.perception import ForagingState, PerceivedFood
from vicarious.world import (
    Arm,
    Fingers,
    FoodType,
    Kind,
    ObjectSpec,
    RobotSpec,
    World,
    WorldConfig,
    gmmh_arena,
    gmmh_recall_scene,
)


def _state(**kw: object) -> ForagingState:
    base: dict[str, object] = {
        "object_in_gripper": False,
        "food_distance": 0.3,
        "home_distance": 0.3,
        "at_home": False,
        "food_type": PerceivedFood.UNKNOWN,
        "gripper_up": False,
        "diagonal": 0.88,
    }
    base.update(kw)
    return ForagingState(**base)  # type: ignore[arg-type]


@pytest.mark.parametrize(
    ("fields", "expected"),
    [
        ({}, Situation.SEARCH),
        ({"food_distance": 0.1}, Situation.CLOSE_TO_FOOD),
        ({"food_distance": 0.045}, Situation.NEXT_TO_FOOD),
        ({"object_in_gripper": True}, Situation.ORIENTED_WITH_FOOD),
        (
            {"object_in_gripper": True, "food_type": PerceivedFood.LIFTABLE},
            Situation.READY_TO_PICK_UP_FOOD,
        ),
        (
            {"object_in_gripper": True, "food_type": PerceivedFood.PUSHABLE},
            Situation.READY_TO_PUSH_FOOD,
        ),
        (
            {"object_in_gripper": True, "food_type": PerceivedFood.POISONOUS},
            Situation.MUST_AVOID_FOOD,
        ),
        ({"object_in_gripper": True, "gripper_up": True}, Situation.FOOD_IN_HAND),
        ({"at_home": True}, Situation.AT_HOME_NO_FOOD),
        ({"at_home": True, "object_in_gripper": True}, Situation.AT_HOME_WITH_FOOD),
    ],
)
def test_decision_tree(fields: dict[str, object], expected: Situation) -> None:
    assert situation_of(_state(**fields)) is expected


def test_table_one_pairs_each_state_with_its_behaviour() -> None:
    assert len(CORRECT_BEHAVIOUR) == 10
    assert CORRECT_BEHAVIOUR[Situation.SEARCH] is Behaviour.SEARCH_FOR_FOOD
    assert CORRECT_BEHAVIOUR[Situation.AT_HOME_WITH_FOOD] is Behaviour.RELEASE_FOOD
    assert correct_behaviour(_state(food_distance=0.1)) is Behaviour.MOVE_SLOWLY


def _one_food(food_type: FoodType, food_at: tuple[float, float]) -> World:
    cfg = WorldConfig(
        gmmh_arena(),
        (RobotSpec(0.3, 0.3, 0.0),),
        (ObjectSpec("green", *food_at, kind=Kind.FOOD, food_type=food_type),),
        motor_noise=0.0,
    )
    return World(cfg, seed=0)


def test_orient_explore_pick_up_sequence() -> None:
    world = _one_food(FoodType.LIFTABLE, (0.33, 0.33))  # beside, 45° off the heading
    agent = ForagingAgent(0)
    seen = []
    for _ in range(60):
        b = correct_behaviour(agent.state(world))
        seen.append(b)
        world.step([agent.act(world, b)])
        if world.robots[0].arm is Arm.UP:
            break
    assert Behaviour.ORIENT_WITH_FOOD in seen
    assert Behaviour.EXPLORE_FOOD in seen
    assert agent.identified is FoodType.LIFTABLE
    assert world.robots[0].fingers is Fingers.HOLDING and world.robots[0].arm is Arm.UP


def test_poisonous_food_is_identified_and_avoided() -> None:
    world = _one_food(FoodType.POISONOUS, (0.3 + 0.042, 0.30))
    agent = ForagingAgent(0)
    seen = []
    for _ in range(40):
        b = correct_behaviour(agent.state(world))
        seen.append(b)
        world.step([agent.act(world, b)])
    assert Behaviour.AVOID_FOOD in seen
    assert world.robots[0].held == -1


@pytest.mark.parametrize("seed", [0, 1, 2])
def test_teacher_clears_the_recall_arena(seed: int) -> None:
    world = World(gmmh_recall_scene(np.random.default_rng(seed)), seed=seed)
    agent = ForagingAgent(0)
    for _ in range(1500):
        world.step([agent.act(world, correct_behaviour(agent.state(world)))])
        if all(o.collected for o in world.objects):
            break
    assert all(o.collected for o in world.objects)
