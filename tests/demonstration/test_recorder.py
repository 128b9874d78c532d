"""record(): frames hold the state before acting, determinism per seed, and bad decisions."""

from __future__ import annotations

import dataclasses
from collections.abc import Callable
from pathlib import Path

import numpy as np
import pytest

from vicarious.behaviours import scenario, scenario_seeds
from vicarious.behaviours.demonstrator import Decision, Demonstrator
from vicarious.demonstration import RecordingWorld, Trace, record, save_trace
from vicarious.errors import ActionError, ConfigError, DataError
from vicarious.perception import condition_vocabulary, conditions
from vicarious.world import Action, World, WorldConfig


class Broken:
    """Like a demonstrator, but on frame ``bad_frame`` its decision is replaced by ``bad``."""

    name: str = "broken"
    robot: int = 0
    labels: tuple[str, ...] = ("go",)

    def __init__(self, bad_frame: int, bad: Decision) -> None:
        self.bad_frame, self.bad, self.frame = bad_frame, bad, 0

    def reset(self, world: World) -> None:
        self.frame = 0

    def decide(self, world: World) -> Decision:
        self.frame += 1
        if self.frame - 1 == self.bad_frame:
            return self.bad
        return Decision((Action(0.02, 0.02), Action()), "go")


def test_a_tiny_class_satisfies_the_protocol() -> None:
    assert isinstance(Broken(0, Decision((), "go")), Demonstrator)


def test_frames_are_states_before_each_decision(config: WorldConfig, trace: Trace) -> None:
    world = World(config, seed=3)
    start = world.get_state()
    np.testing.assert_array_equal(trace.robot_pose[0], start["robots"][:, :3])
    np.testing.assert_array_equal(trace.object_xy[0], start["objects"][:, :2])
    # Replaying the recorded actions on a world of the same seed gives every recorded frame.
    for t in range(len(trace)):
        state = world.get_state()
        np.testing.assert_array_equal(trace.robot_pose[t], state["robots"][:, :3])
        np.testing.assert_array_equal(trace.robot_fingers[t], state["robots"][:, 4])
        np.testing.assert_array_equal(trace.object_held_by[t], state["objects"][:, 2])
        hot = np.array([name in conditions(world, 1) for name in condition_vocabulary()])
        np.testing.assert_array_equal(trace.conditions[t], hot)
        world.step([tuple(a) for a in trace.action[t]])
    # The fingers closed on the block over frames 0-4 and opened over 45-49.
    assert trace.robot_held[4, 1] == -1 and trace.robot_held[5, 1] == 0
    assert trace.robot_held[49, 1] == 0 and trace.robot_held[50, 1] == -1


def test_same_seed_same_trace_and_file(make_trace: Callable[..., Trace], tmp_path: Path) -> None:
    a, b = make_trace(seed=11), make_trace(seed=11)
    assert a == b
    file_a, file_b = save_trace(a, tmp_path / "a"), save_trace(b, tmp_path / "b")
    assert file_a.read_bytes() == file_b.read_bytes()
    assert (tmp_path / "a/meta/info.json").read_bytes() == (
        tmp_path / "b/meta/info.json"
    ).read_bytes()


def test_other_seeds_differ_with_motor_noise(make_trace: Callable[..., Trace]) -> None:
    a, b = make_trace(seed=11), make_trace(seed=12)
    assert a != b
    assert not np.array_equal(a.robot_pose, b.robot_pose)
    np.testing.assert_array_equal(a.action, b.action)  # the commands do not depend on noise


def test_step_cap_gives_an_incomplete_trace(make_trace: Callable[..., Trace]) -> None:
    short = make_trace(max_steps=20)
    assert len(short) == 20 and not short.completed
    full = make_trace(max_steps=60)
    assert len(full) == 60 and full.completed
    np.testing.assert_array_equal(short.robot_pose, full.robot_pose[:20])


def test_scenario_episode_and_progress(
    make_trace: Callable[..., Trace], capsys: pytest.CaptureFixture[str]
) -> None:
    quiet = make_trace(seed=np.int64(3), scenario="other", episode_index=4)
    assert quiet.scenario == "other" and quiet.episode_index == 4
    assert type(quiet.seed) is int and quiet == dataclasses.replace(
        make_trace(), scenario="other", episode_index=4
    )
    assert capsys.readouterr().err == ""
    make_trace(progress=True)
    err = capsys.readouterr().err
    assert "test-scripted" in err and "60/100" in err


@pytest.mark.parametrize(
    ("bad", "match"),
    [
        (Decision((Action(), Action()), "stop"), r"frame 3: label 'stop' is not one of"),
        (Decision((Action(), Action()), "go", signal=2), "frame 3: signal 2"),
        (Decision((Action(),), "go"), "frame 3: the demonstrator gave 1 actions for 2 robots"),
        (Decision(((0.0, 0.0, 0.0), Action()), "go"), "frame 3: the action for robot 0 must be"),  # type: ignore[arg-type]
    ],
)
def test_bad_decisions_name_the_frame(config: WorldConfig, bad: Decision, match: str) -> None:
    with pytest.raises(DataError, match=match):
        record(config, Broken(3, bad), seed=0, max_steps=10)


def test_out_of_range_actions_are_the_worlds_error(config: WorldConfig) -> None:
    bad = Decision((Action(0.5, 0.0), Action()), "go")
    with pytest.raises(ActionError, match="left"):
        record(config, Broken(3, bad), seed=0, max_steps=10)


def test_bad_settings(config: WorldConfig) -> None:
    ok = Decision((Action(), Action()), "go")
    for kwargs in (
        {"seed": -1, "max_steps": 5},
        {"seed": 0, "max_steps": 0},
        {"seed": 0.5, "max_steps": 5},
    ):
        with pytest.raises(ConfigError):
            record(config, Broken(99, ok), **kwargs)  # type: ignore[arg-type]
    stranger = Broken(99, ok)
    stranger.robot = 2
    with pytest.raises(ConfigError, match="robot 2"):
        record(config, stranger, seed=0, max_steps=5)
    one_robot = dataclasses.replace(config, robots=config.robots[:1])
    with pytest.raises(DataError, match="2 actions for 1 robots"):
        record(one_robot, Broken(99, ok), seed=0, max_steps=5)


def test_a_recording_world_keeps_the_frames_record_would() -> None:
    sc = scenario("ch-demo1")
    rng, seed = scenario_seeds(3)
    config = sc.scene(rng)
    reference = record(config, sc.demonstrator(), seed=seed, max_steps=40)
    world = RecordingWorld(config, seed)
    demonstrator = sc.demonstrator()
    demonstrator.reset(world)
    labels, signals = [], []
    for _ in range(39):
        decision = demonstrator.decide(world)
        labels.append(decision.label)
        signals.append(decision.signal)
        world.step(decision.actions)
    decision = demonstrator.decide(world)
    trace = world.trace(
        [*labels, decision.label],
        [*signals, decision.signal],
        vocabulary=tuple(demonstrator.labels),
        scenario=reference.scenario,
        completed=False,
    )
    assert world.n_frames == 40 == len(trace)
    assert np.array_equal(trace.robot_pose, reference.robot_pose)
    assert np.array_equal(trace.conditions, reference.conditions)
    assert np.array_equal(trace.action[:-1], reference.action[:-1])
    with pytest.raises(DataError, match="labels"):
        world.trace(["nope"] * 40, [0] * 40, vocabulary=("a",), scenario="x", completed=False)
    with pytest.raises(DataError, match="40 frames"):
        world.trace([], [], vocabulary=("a",), scenario="x", completed=False)


def test_a_recording_world_keeps_nothing_of_a_bad_step_and_forgets_on_reset() -> None:
    sc = scenario("ch-demo1")
    rng, seed = scenario_seeds(3)
    world = RecordingWorld(sc.scene(rng), seed)
    world.step([Action(0.01, 0.01)])
    with pytest.raises(ActionError):
        world.step([Action(5.0, 5.0)])
    assert world.n_frames == 2
    world.reset()
    assert world.n_frames == 1 and world.t == 0
    with pytest.raises(ConfigError, match="robot 3"):
        RecordingWorld(sc.scene(rng), seed, robot=3)


def test_a_recording_world_keeps_a_domains_own_conditions() -> None:
    sc = scenario("ch-demo1")
    rng, seed = scenario_seeds(3)
    config = sc.scene(rng)

    def perceive(world: World, robot: int) -> frozenset[str]:
        return conditions(world, robot) | {"Busy"}

    names = (*condition_vocabulary(), "Busy")
    world = RecordingWorld(config, seed, perceive=perceive, vocabulary=names)
    world.step([Action(0.01, 0.01)])
    trace = world.trace(["a"] * 2, [0, 0], vocabulary=("a",), scenario="x", completed=False)
    assert trace.condition_names == names and "Busy" in trace.conditions_at(0)
    with pytest.raises(ConfigError, match="vocabulary"):
        RecordingWorld(config, seed, perceive=perceive)
    short = RecordingWorld(config, seed, perceive=perceive, vocabulary=condition_vocabulary())
    with pytest.raises(DataError, match="'Busy'"):
        short.step([Action(0.01, 0.01)])
    assert short.n_frames == 1  # nothing kept of the step that failed
