"""Vicarious replay: the demonstrator's primitives read off its motion, fed to a module."""

from __future__ import annotations

import numpy as np
import pytest

from vicarious.demonstration import Trace
from vicarious.errors import ConfigError
from vicarious.execution import PRIMITIVES, ObserveOptions, WallSensor, observe, segments_of
from vicarious.execution.recipes import RECIPES
from vicarious.execution.replay import infer_primitives, replay_segment
from vicarious.experiments.wall_building import WallBuildingConfig, learn_from, watch_cycles
from vicarious.perception import wall_conditions


@pytest.fixture(scope="module")
def cycle() -> Trace:
    return watch_cycles(WallBuildingConfig(), 0)


def test_the_demonstrators_primitives_are_read_off_its_motion(cycle: Trace) -> None:
    spans = segments_of(cycle)
    go, pickup, *_, drop = (infer_primitives(cycle, s) for s in spans)
    names = [PRIMITIVES[p] for _, p in go]
    assert "forward" in names and "grasp" not in names
    assert [PRIMITIVES[p] for _, p in pickup] == ["grasp"]
    assert [PRIMITIVES[p] for _, p in drop] == ["release"]
    frames = [f for f, _ in go]
    assert frames == sorted(frames) and spans[0][0] <= frames[0]


def test_replay_learns_from_the_demonstrators_steps_and_none_is_a_no_op(cycle: Trace) -> None:
    span = segments_of(cycle)[0]
    observed = learn_from(cycle, RECIPES["faithful-wall"], seed=0)
    module = observed.modules["Op0"]
    before = module.learner.weights_.copy()
    world = cycle.world_at(span[0])
    assert replay_segment(module, cycle, span, world, passes=0) == 0
    assert np.array_equal(module.learner.weights_, before)
    n = replay_segment(module, cycle, span, world, passes=3)
    assert n > 0 and module.learner.n_updates_ == 3 * n
    assert not np.array_equal(module.learner.weights_, before)


def test_a_negative_replay_is_refused(cycle: Trace) -> None:
    with pytest.raises(ConfigError, match="replay"):
        observe(
            [cycle], WallSensor(), 0, perceive=wall_conditions, options=ObserveOptions(replay=-1)
        )
