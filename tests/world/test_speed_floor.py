"""A loose speed floor for the simulator (the real figures come from `make bench`)."""

from __future__ import annotations

import time

from vicarious.world import Action, World, gmmh_training_scene


def test_gmmh_scene_steps_well_above_a_loose_floor() -> None:
    world = World(gmmh_training_scene("A"), seed=0)
    actions = [Action(0.04, 0.035), Action(0.03, 0.04)]
    steps = 2000
    start = time.perf_counter()
    for _ in range(steps):
        world.step(actions)
    rate = 2 * steps / (time.perf_counter() - start)
    # A tenth of the 30,000 robot-steps/s goal: only a gross slowdown trips it.
    assert rate > 3000, f"{rate:.0f} robot-steps/s"
