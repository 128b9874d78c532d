"""The Trace model: helpers (boundaries, labels, conditions, Khepera stream, frames) and checks."""

from __future__ import annotations

import dataclasses
from typing import Any

import numpy as np
import pytest

from vicarious.demonstration import FPS, Trace, TraceError
from vicarious.errors import ConfigError, DataError, VicariousError
from vicarious.perception import condition_vocabulary, conditions
from vicarious.world import Arm, Fingers, World, config_to_dict


def test_sizes_and_metadata(trace: Trace) -> None:
    assert len(trace) == 60
    assert (trace.n_robots, trace.n_objects) == (2, 3)
    assert trace.completed and trace.scenario == "test-scripted" and trace.seed == 3
    assert trace.demonstrator_robot == 1 and trace.episode_index == 0
    assert trace.labels == ("a", "b")
    assert trace.condition_names == condition_vocabulary()
    assert trace.conditions.shape == (60, len(condition_vocabulary()))
    np.testing.assert_array_equal(trace.frame_index, np.arange(60))
    assert trace.timestamp[10] == 1.0 and FPS == 10
    assert config_to_dict(trace.config) == trace.world_config
    assert "frames=60" in repr(trace)


def test_boundaries_come_from_positive_signals(trace: Trace) -> None:
    # +1 on frames 14, 29, 44 and 59; the last one ends the episode and is no boundary.
    np.testing.assert_array_equal(np.flatnonzero(trace.signal == 1), [14, 29, 44, 59])
    np.testing.assert_array_equal(trace.boundaries(), [15, 30, 45])
    assert trace.boundaries().dtype == np.int64
    np.testing.assert_array_equal(np.flatnonzero(trace.signal == -1), [20, 21, 22, 50])


def test_boundaries_keep_a_boundary_before_the_last_frame(trace: Trace) -> None:
    signal = np.zeros(len(trace), dtype=np.int8)
    signal[[0, 57, 58]] = 1
    other = dataclasses.replace(trace, signal=signal)
    np.testing.assert_array_equal(other.boundaries(), [1, 58, 59])


def test_labels_and_conditions_per_frame(trace: Trace) -> None:
    assert [trace.label_at(t) for t in (0, 14, 15, 29, 30, 59)] == ["a", "a", "b", "b", "a", "b"]
    assert trace.labels_at(15) == "b"
    assert trace.label_at(-1) == "b"
    assert trace.conditions_at(0) >= {"Near-Green", "Nextto-Green", "Facing-Green"}
    assert "Holding-Green" in trace.conditions_at(5)
    with pytest.raises(IndexError, match="frame 60"):
        trace.label_at(60)


def test_khepera_stream_is_the_demonstrators_commands(trace: Trace) -> None:
    stream = trace.khepera_stream()
    assert stream.shape == (60, 4) and stream.dtype == np.float64
    np.testing.assert_array_equal(stream, trace.action[:, 1, :])
    np.testing.assert_array_equal(stream[0], [0.0, 0.0, 0.0, 1.0])
    assert stream[20, 2] == 1.0 and stream[35, 2] == -1.0 and stream[45, 3] == -1.0
    turn = 0.02 * np.sin(7 / 6.0)
    np.testing.assert_allclose(stream[7, :2], [0.04 - turn, 0.04 + turn], rtol=0, atol=1e-15)


def test_world_at_reproduces_the_frame(trace: Trace) -> None:
    for t in (0, 5, 25, 40, 59):
        world = trace.world_at(t)
        assert world.robots[1].pose == tuple(trace.robot_pose[t, 1])
        assert world.robots[1].held == trace.robot_held[t, 1]
        assert world.objects[0].held_by == trace.object_held_by[t, 0]
        assert conditions(world, 1) == trace.conditions_at(t)
    reused = World(trace.config)
    assert trace.world_at(25, reused) is reused
    assert reused.robots[1].arm is Arm(int(trace.robot_arm[25, 1]))
    assert reused.robots[1].fingers is Fingers.HOLDING
    image = reused.render(scale=100)
    assert image.shape[2] == 3 and image.dtype == np.uint8


def test_world_at_refuses_another_scene(trace: Trace) -> None:
    config = dataclasses.replace(trace.config, robots=trace.config.robots[:1])
    with pytest.raises(ConfigError, match="world_at"):
        trace.world_at(0, World(config))


def test_arrays_are_read_only_and_traces_compare_by_value(trace: Trace) -> None:
    with pytest.raises(ValueError, match="read-only"):
        trace.signal[0] = 1
    with pytest.raises(dataclasses.FrozenInstanceError):
        trace.seed = 4  # type: ignore[misc]
    same = dataclasses.replace(trace)
    assert same == trace and same is not trace
    assert dataclasses.replace(trace, seed=4) != trace
    pose = trace.robot_pose.copy()
    pose[3, 0, 2] += 1e-12
    assert dataclasses.replace(trace, robot_pose=pose) != trace


def _bad(trace: Trace, field: str, row: int | None, **change: Any) -> TraceError:
    with pytest.raises(TraceError) as info:
        dataclasses.replace(trace, **change)
    err = info.value
    assert isinstance(err, DataError) and isinstance(err, VicariousError)
    assert err.field == field and err.row == row
    assert f"trace field {field!r}" in str(err) and "\n" not in str(err)
    return err


def _edit(array: np.ndarray, index: tuple[int | slice, ...], value: object) -> np.ndarray:
    out = array.copy()
    out[index] = value
    return out


def test_bad_values_name_field_and_first_row(trace: Trace) -> None:
    _bad(trace, "signal", 7, signal=_edit(trace.signal, (7,), 2))
    _bad(trace, "label", 3, label=_edit(trace.label, (3,), 2))
    err = _bad(trace, "robot_pose", 4, robot_pose=_edit(trace.robot_pose, (4, 1, 2), np.nan))
    assert "robot 1 theta" in str(err) and "nan" in str(err)
    _bad(trace, "object_xy", 2, object_xy=_edit(trace.object_xy, (2, 1, 0), np.inf))
    _bad(trace, "action", 9, action=_edit(trace.action, (9, 0, 0), 0.5))
    _bad(trace, "robot_arm", 1, robot_arm=_edit(trace.robot_arm, (1, 0), 5))
    _bad(trace, "robot_fingers", 1, robot_fingers=_edit(trace.robot_fingers, (1, 0), -1))
    _bad(trace, "robot_held", 2, robot_held=_edit(trace.robot_held, (2, 1), 3))
    _bad(trace, "object_held_by", 0, object_held_by=_edit(trace.object_held_by, (0, 2), 2))
    _bad(trace, "frame_index", 5, frame_index=_edit(trace.frame_index, (5,), 6))
    _bad(trace, "timestamp", 8, timestamp=_edit(trace.timestamp, (8,), 0.9))


def test_held_object_and_holder_must_agree(trace: Trace) -> None:
    # Frame 5: robot 1 holds object 0. Say object 0 is free: the two disagree.
    assert trace.robot_held[5, 1] == 0
    err = _bad(
        trace, "robot_held", 5, object_held_by=_edit(trace.object_held_by, (slice(1, 10), 0), -1)
    )
    assert err.index == (1,)
    fingers = _edit(trace.robot_fingers, (50, 1), int(Fingers.HOLDING))
    _bad(trace, "robot_held", 50, robot_fingers=fingers)


def test_bad_shapes_dtypes_and_metadata(trace: Trace) -> None:
    _bad(trace, "signal", None, signal=trace.signal.astype(np.int64))
    _bad(trace, "label", None, label=trace.label[:-1])
    _bad(trace, "conditions", None, conditions=trace.conditions[:, :-1])
    _bad(trace, "robot_pose", None, robot_pose=trace.robot_pose.tolist())
    _bad(trace, "labels", None, labels=("a", "a"))
    _bad(trace, "seed", None, seed=-1)
    _bad(trace, "completed", None, completed=1)
    _bad(trace, "demonstrator_robot", None, demonstrator_robot=2)
    err = _bad(trace, "world_config", None, world_config={"arena": {}})
    assert "malformed" in str(err)
    config = dict(trace.world_config)
    config["robots"] = config["robots"][:1]
    _bad(trace, "robot_pose", None, world_config=config)
