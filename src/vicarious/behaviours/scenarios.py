"""Named demonstration scenarios: a scene and the demonstrator that acts in it."""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass

import numpy as np

from vicarious.behaviours.ch_demonstrators import demonstrator_one, demonstrator_two, wall_builder
from vicarious.behaviours.demonstrator import Demonstrator
from vicarious.behaviours.foraging import Behaviour
from vicarious.behaviours.teacher import ForagingTeacher
from vicarious.errors import ConfigError, check_seed
from vicarious.world import (
    WorldConfig,
    ch_demo1_scene,
    ch_demo2_scene,
    ch_wall_scene,
    gmmh_recall_scene,
    gmmh_training_scene,
)

__all__ = ["SCENARIOS", "Scenario", "scenario", "scenario_seeds"]


@dataclass(frozen=True)
class Scenario:
    """A demonstration scenario.

    Attributes:
        name: Its name on the command line.
        description: One line for ``vicarious record --list``.
        scene: Builds the world's config from a generator (objects may be placed at random).
        demonstrator: Builds a fresh demonstrator.
        max_steps: Step cap of one recording.
    """

    name: str
    description: str
    scene: Callable[[np.random.Generator], WorldConfig]
    demonstrator: Callable[[], Demonstrator]
    max_steps: int


def _training(setup: str) -> Callable[[np.random.Generator], WorldConfig]:
    return lambda rng: gmmh_training_scene(setup)


#: Every recordable scenario by name.
SCENARIOS: dict[str, Scenario] = {
    s.name: s
    for s in (
        Scenario(
            "ch-demo1",
            "CH Fig. 7 demonstrator one: Go-Green, Pickup-Green, Go-Blue, Drop-Green",
            ch_demo1_scene,
            demonstrator_one,
            6000,
        ),
        Scenario(
            "ch-demo2",
            "CH Fig. 7 demonstrator two (red blocks green): Go-Red, Pickup-Red, Pull-Away, "
            "Drop-Red, Go-Green",
            ch_demo2_scene,
            demonstrator_two,
            6000,
        ),
        Scenario(
            "ch-wall",
            "CH §4.3 wall building: five blocks between two markers",
            ch_wall_scene,
            wall_builder,
            12000,
        ),
        Scenario(
            "gmmh-setup-a",
            "GMMH §5 training, setup A: teacher shouts, learner follows; complete episode",
            _training("A"),
            lambda: ForagingTeacher("gmmh-setup-a", 0, (1,)),
            3000,
        ),
        Scenario(
            "gmmh-setup-b",
            "GMMH §5 training, setup B (robot and food swapped): incomplete, stops after "
            "PICK_UP_FOOD",
            _training("B"),
            lambda: ForagingTeacher("gmmh-setup-b", 0, (1,), stop_after=Behaviour.PICK_UP_FOOD),
            3000,
        ),
        Scenario(
            "gmmh-teacher",
            "GMMH §7: the teacher alone clears the 600 x 650 mm arena of 2 foods",
            gmmh_recall_scene,
            lambda: ForagingTeacher("gmmh-teacher"),
            3000,
        ),
    )
}


def scenario(name: str) -> Scenario:
    """The scenario called ``name``.

    Raises:
        ConfigError: naming the known scenarios when there is none such.
    """
    try:
        return SCENARIOS[name]
    except KeyError:
        raise ConfigError(f"unknown scenario {name!r} (known: {', '.join(SCENARIOS)})") from None


def scenario_seeds(seed: int) -> tuple[np.random.Generator, int]:
    """The scene generator and the world seed of a recording with root ``seed``.

    The world is seeded with ``seed`` itself (so a trace's ``seed`` is the one given on
    the command line); the scene draws from the independent stream (seed, 1).
    """
    seed = check_seed(seed, "scenario_seeds")
    return np.random.default_rng(np.random.SeedSequence([seed, 1])), seed
