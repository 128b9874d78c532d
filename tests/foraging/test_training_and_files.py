"""GMMH §5 training episodes, experience files, filtering and storage."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pyarrow as pa
import pyarrow.parquet as pq
import pytest

from vicarious.behaviours import Behaviour
from vicarious.errors import ConfigError, DataError, VicariousError
from vicarious.foraging import (
    ExperienceFile,
    load_experience,
    load_experience_dir,
    save_experience,
    train_episode,
    training,
    training_pool,
)
from vicarious.perception import StateVariant


@pytest.fixture(scope="module")
def episode_a():  # type: ignore[no-untyped-def]
    return train_episode("A", 3)


def test_setup_a_is_complete_and_setup_b_stops_after_pick_up(episode_a) -> None:  # type: ignore[no-untyped-def]
    assert episode_a.complete
    heard = set(episode_a.heard)
    assert {Behaviour.SEARCH_FOR_FOOD, Behaviour.PICK_UP_FOOD, Behaviour.GO_HOME} <= heard
    b = train_episode("B", 3)
    assert not b.complete
    assert Behaviour.PICK_UP_FOOD in b.heard and Behaviour.GO_HOME not in b.heard
    assert b.steps < episode_a.steps


def test_setup_r_runs_to_the_end_from_places_drawn_from_its_seed() -> None:
    episodes = [train_episode("R", s) for s in range(3)]
    assert all(e.complete and e.setup == "R" for e in episodes)
    assert all(Behaviour.RELEASE_FOOD in e.heard for e in episodes)
    starts = {(e.states[0].food_distance, e.states[0].home_distance) for e in episodes}
    assert len(starts) == 3  # three different places
    again = train_episode("R", 1).experience()
    np.testing.assert_array_equal(again.vectors, episodes[1].experience().vectors)
    assert again.setup == "R" and again.complete


def test_the_correction_toward_the_teacher_can_be_left_out(monkeypatch) -> None:  # type: ignore[no-untyped-def]
    calls: list[int] = []
    real = training._correct
    monkeypatch.setattr(training, "_correct", lambda world: calls.append(world.t) or real(world))
    corrected = train_episode("B", 3)
    assert calls and len(calls) == corrected.steps
    calls.clear()
    alone = train_episode("B", 3, correct=False)
    assert not calls
    assert alone.experience().vectors.tobytes() != corrected.experience().vectors.tobytes()


def test_a_pool_of_complete_episodes_from_setup_b_is_refused() -> None:
    with pytest.raises(ConfigError, match="complete_setup must be one of"):
        training_pool(0, 1, 0, complete_setup="B")


def test_same_seed_same_experience(episode_a) -> None:  # type: ignore[no-untyped-def]
    again = train_episode("A", 3).experience()
    first = episode_a.experience()
    np.testing.assert_array_equal(again.vectors, first.vectors)
    np.testing.assert_array_equal(again.behaviours, first.behaviours)


def test_unique_keeps_each_pair_once(episode_a) -> None:  # type: ignore[no-untyped-def]
    f = episode_a.experience()
    u = f.unique()
    assert u.filtered and len(u) < len(f)
    pairs = {(tuple(v), int(b)) for v, b in zip(f.vectors, f.behaviours, strict=True)}
    assert len(u) == len(pairs)


def test_variants_encode_differently(episode_a) -> None:  # type: ignore[no-untyped-def]
    e = episode_a.experience(StateVariant.EUCLIDEAN)
    d = episode_a.experience(StateVariant.DISCRETISED)
    assert set(np.unique(d.vectors[:, 1])) <= {0.0, 0.5, 1.0}
    assert len(np.unique(e.vectors[:, 1])) > 10


def test_save_load_round_trip(tmp_path: Path, episode_a) -> None:  # type: ignore[no-untyped-def]
    f = episode_a.experience().unique()
    path = save_experience(f, tmp_path / "e.parquet")
    back = load_experience(path)
    np.testing.assert_array_equal(back.vectors, f.vectors)
    np.testing.assert_array_equal(back.behaviours, f.behaviours)
    assert (back.variant, back.setup, back.complete, back.filtered) == (
        f.variant,
        f.setup,
        f.complete,
        True,
    )
    assert len(load_experience_dir(tmp_path)) == 1


def test_bad_files_name_the_file_and_problem(tmp_path: Path, episode_a) -> None:  # type: ignore[no-untyped-def]
    good = save_experience(episode_a.experience(), tmp_path / "good.parquet")
    table = pq.read_table(good)
    meta = table.schema.metadata
    # An unknown behaviour name.
    labels = table.column("behaviour").to_pylist()
    labels[4] = "DANCE"
    bad = table.set_column(table.column_names.index("behaviour"), "behaviour", pa.array(labels))
    pq.write_table(bad.replace_schema_metadata(meta), tmp_path / "dance.parquet")
    with pytest.raises(DataError, match=r"dance\.parquet.*row 4.*DANCE"):
        load_experience(tmp_path / "dance.parquet")
    # NaN in a vector column.
    col = table.column("food_distance").to_numpy().copy()
    col[2] = np.nan
    nan = table.set_column(
        table.column_names.index("food_distance"), "food_distance", pa.array(col)
    )
    pq.write_table(nan.replace_schema_metadata(meta), tmp_path / "nan.parquet")
    with pytest.raises(DataError, match=r"nan\.parquet.*row 2"):
        load_experience(tmp_path / "nan.parquet")
    # Not Parquet at all, and no files.
    (tmp_path / "junk.parquet").write_bytes(b"not parquet")
    with pytest.raises(DataError, match="junk"):
        load_experience(tmp_path / "junk.parquet")
    with pytest.raises(VicariousError, match="no experience files"):
        load_experience_dir(tmp_path / "empty")
    # A file with no vectors is rejected.
    with pytest.raises(DataError):
        ExperienceFile(np.zeros((0, 8)), np.zeros(0, np.int8), StateVariant.EUCLIDEAN, "A", True, 0)
