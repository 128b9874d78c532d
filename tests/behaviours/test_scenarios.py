"""The named scenarios: each records a real demonstration with the true step boundaries."""

from __future__ import annotations

import numpy as np
import pytest

from vicarious.behaviours import SCENARIOS, scenario, scenario_seeds
from vicarious.demonstration import record
from vicarious.errors import ConfigError
from vicarious.experiments import EXPERIMENTS, make_config
from vicarious.experiments.demonstrators import MEASURED


@pytest.mark.parametrize("name", ["ch-demo1", "ch-demo2"])
def test_ch_streams_carry_the_step_boundaries(name: str) -> None:
    sc = scenario(name)
    rng, seed = scenario_seeds(5)
    trace = record(sc.scene(rng), sc.demonstrator(), seed=seed, max_steps=sc.max_steps)
    assert trace.completed
    stream = trace.khepera_stream()
    assert stream.shape == (len(trace), 4)
    # A new segment starts right after each +1 signal, where the plan step changes.
    labels = [trace.label_at(t) for t in range(len(trace))]
    changes = [t for t in range(1, len(trace)) if labels[t] != labels[t - 1]]
    assert list(trace.boundaries()) == changes
    assert len(trace.boundaries()) == len(sc.demonstrator().labels) - 1
    # Signalling does not stop the demonstrator (spec §3): on the frame it signals it
    # already acts for the next step, so the actions change there, one frame before
    # the states' segments do, and no still frame marks the boundary.
    signalled = np.flatnonzero(trace.signal == 1)
    inner = signalled[signalled < len(trace) - 1]
    assert list(trace.action_boundaries()) == list(inner)
    assert list(trace.action_boundaries() + 1) == list(trace.boundaries())
    assert not np.any(np.all(stream[inner] == 0.0, axis=1))


def test_setup_b_stops_after_pick_up() -> None:
    sc = scenario("gmmh-setup-b")
    rng, seed = scenario_seeds(0)
    trace = record(sc.scene(rng), sc.demonstrator(), seed=seed, max_steps=sc.max_steps)
    assert trace.completed
    labels = [trace.label_at(t) for t in range(len(trace))]
    assert "PICK_UP_FOOD" in labels and "RELEASE_FOOD" not in labels
    assert trace.robot_held[-1, 0] >= 0  # the teacher holds its food at the end


def test_unknown_scenario_names_the_known_ones() -> None:
    with pytest.raises(ConfigError, match="ch-demo1"):
        scenario("ch-demo9")


def test_every_scenario_has_a_description_and_cap() -> None:
    for sc in SCENARIOS.values():
        assert sc.description and sc.max_steps > 0


@pytest.mark.slow
def test_every_demonstrator_succeeds_in_19_of_20() -> None:
    exp = EXPERIMENTS["demonstrators"]
    metrics = exp.run(make_config(exp, runs=20)).metrics
    for name in MEASURED:
        assert metrics[name]["succeeded"] >= 19, name
