"""Parquet + meta/info.json storage: exact round trip, atomic saves, and every bad file named."""

from __future__ import annotations

import dataclasses
import json
from collections.abc import Callable
from pathlib import Path
from typing import Any

import numpy as np
import pyarrow as pa
import pyarrow.compute as pc
import pyarrow.parquet as pq
import pytest

from vicarious.demonstration import (
    FORMAT_VERSION,
    Trace,
    columns,
    load_trace,
    save_trace,
)
from vicarious.errors import DataError, VicariousError

DATA = "data/episode_000000.parquet"
INFO = "meta/info.json"


def _arrays(trace: Trace) -> dict[str, Any]:
    return {f.name: getattr(trace, f.name) for f in dataclasses.fields(trace)}


def test_round_trip_is_exact(trace: Trace, saved: Path) -> None:
    loaded = load_trace(saved, cache=False)
    for name, value in _arrays(trace).items():
        got = getattr(loaded, name)
        if isinstance(value, np.ndarray):
            assert got.dtype == value.dtype, name
            assert np.array_equal(got, value), name
        else:
            assert got == value, name
    assert loaded == trace


def test_layout_on_disk(trace: Trace, saved: Path) -> None:
    table = pq.read_table(saved / DATA)
    assert table.num_rows == 60
    assert table.column_names[:6] == [
        "episode_index",
        "frame_index",
        "timestamp",
        "robot0.x",
        "robot0.y",
        "robot0.theta",
    ]
    assert {"robot1.held", "object2.collected", "action1.fingers", "signal", "label"} <= set(
        table.column_names
    )
    assert "cond.Near-Green" in table.column_names
    assert table.column("label").to_pylist()[14:16] == ["a", "b"]
    assert table.column("robot1.x").to_numpy().tolist() == trace.robot_pose[:, 1, 0].tolist()
    info = json.loads((saved / INFO).read_text())
    assert info["format_version"] == FORMAT_VERSION and info["fps"] == 10
    assert info["n_frames"] == 60 and info["n_robots"] == 2 and info["n_objects"] == 3
    assert info["vocabularies"]["labels"] == ["a", "b"]
    assert info["vocabularies"]["arm"] == ["down", "up"]
    assert info["vocabularies"]["fingers"] == ["open", "closed", "holding"]
    assert list(info["features"]) == table.column_names
    assert info["features"]["robot0.arm"] == {"dtype": "int8", "shape": [1]}
    assert info["world_config"] == trace.world_config
    assert [c.name for c in columns(2, 3, trace.condition_names)] == table.column_names


def test_episode_index_names_the_file(trace: Trace, tmp_path: Path) -> None:
    path = save_trace(dataclasses.replace(trace, episode_index=7), tmp_path)
    assert path == tmp_path / "data/episode_000007.parquet"
    assert load_trace(tmp_path).episode_index == 7


def test_failed_save_leaves_the_good_files(
    make_trace: Callable[..., Trace], saved: Path, monkeypatch: pytest.MonkeyPatch
) -> None:
    before = {p: (saved / p).read_bytes() for p in (DATA, INFO)}

    def half_write(table: pa.Table, where: Any, **kwargs: Any) -> None:
        Path(where).write_bytes(b"PAR1" + b"\0" * 100)
        raise OSError("disk full")

    monkeypatch.setattr(pq, "write_table", half_write)
    with pytest.raises(DataError, match="disk full"):
        save_trace(make_trace(seed=99), saved)
    monkeypatch.undo()

    def no_text(*args: Any, **kwargs: Any) -> None:
        raise OSError("quota exceeded")

    monkeypatch.setattr(Path, "write_text", no_text)
    with pytest.raises(DataError, match="quota exceeded"):
        save_trace(make_trace(seed=99), saved)
    monkeypatch.undo()
    assert {p: (saved / p).read_bytes() for p in (DATA, INFO)} == before
    leftovers = [p.name for p in saved.rglob("*") if p.is_file()]
    assert sorted(leftovers) == ["episode_000000.parquet", "info.json"]
    assert load_trace(saved, cache=False).seed == 3


# -- bad files ------------------------------------------------------------------


def _rewrite(directory: Path, change: Callable[[pa.Table], pa.Table]) -> None:
    path = directory / DATA
    pq.write_table(change(pq.read_table(path)), path)


def _edit_info(directory: Path, change: Callable[[dict[str, Any]], object]) -> None:
    path = directory / INFO
    info = json.loads(path.read_text())
    change(info)
    path.write_text(json.dumps(info))


def _set(table: pa.Table, name: str, row: int, value: object) -> pa.Table:
    values = table.column(name).to_pylist()
    values[row] = value
    k = table.column_names.index(name)
    return table.set_column(k, name, pa.array(values, type=table.schema.field(name).type))


def _expect(directory: Path, file: str, *fragments: str) -> None:
    with pytest.raises(DataError) as info:
        load_trace(directory, cache=False)
    message = str(info.value)
    assert isinstance(info.value, VicariousError)
    assert "\n" not in message
    assert str(directory / file) in message, message
    for fragment in fragments:
        assert fragment in message, message


def test_missing_info(saved: Path) -> None:
    (saved / INFO).unlink()
    _expect(saved, INFO, "missing")


def test_info_not_json(saved: Path) -> None:
    (saved / INFO).write_text('{"format_version": 1,\n "fps": ')
    _expect(saved, INFO, "not valid JSON", "line 2")


@pytest.mark.parametrize(
    ("change", "fragments"),
    [
        (lambda i: i.update(format_version=2), ("format_version 2 is not supported",)),
        (lambda i: i.pop("vocabularies"), ("missing key(s) vocabularies",)),
        (lambda i: i.update(colour="red"), ("unknown key(s) colour",)),
        (lambda i: i.update(fps=30), ("'fps'", "30")),
        (lambda i: i.update(seed="three"), ("'seed'", "'three'")),
        (lambda i: i.update(completed="yes"), ("'completed'",)),
        (lambda i: i.update(n_robots=3), ("'n_robots' is 3", "world_config has 2 robots")),
        (lambda i: i.update(n_objects=1), ("'n_objects' is 1",)),
        (lambda i: i.update(demonstrator_robot=5), ("robot 5 does not exist",)),
        (lambda i: i["vocabularies"].update(arm=["up", "down"]), ("vocabularies.arm",)),
        (lambda i: i["vocabularies"].update(labels=["a", "a"]), ("'a' appears twice",)),
        (lambda i: i["world_config"].pop("robots"), ("world_config", "malformed")),
        (lambda i: i.update(data_path="x.parquet"), ("'data_path'",)),
        (lambda i: i["features"].pop("signal"), ("'features'", "'signal' is missing")),
        (lambda i: i["features"].update(signal={"dtype": "int64"}), ("'signal' is",)),
        (lambda i: i["features"].update(speed={"dtype": "float64"}), ("'speed'",)),
    ],
)
def test_bad_info(
    saved: Path, change: Callable[[dict[str, Any]], object], fragments: tuple[str, ...]
) -> None:
    _edit_info(saved, change)
    _expect(saved, INFO, *fragments)


def test_n_frames_must_match_the_rows(saved: Path) -> None:
    _edit_info(saved, lambda i: i.update(n_frames=61))
    _expect(saved, DATA, "60 rows", "n_frames is 61")


def test_missing_parquet(saved: Path) -> None:
    (saved / DATA).unlink()
    _expect(saved, DATA, "missing")


def test_truncated_parquet(saved: Path) -> None:
    data = (saved / DATA).read_bytes()
    (saved / DATA).write_bytes(data[: len(data) // 2])
    _expect(saved, DATA, "not a readable Parquet file")


def test_corrupt_parquet_pages(saved: Path) -> None:
    data = bytearray((saved / DATA).read_bytes())
    for k in range(200, 2200, 7):  # scribble over the first column chunks' pages
        data[k] ^= 0x5A
    (saved / DATA).write_bytes(bytes(data))
    _expect(saved, DATA, "not a readable Parquet file")


def test_missing_column(saved: Path) -> None:
    _rewrite(saved, lambda t: t.drop_columns(["robot1.theta"]))
    _expect(saved, DATA, "column 'robot1.theta' is missing")


def test_extra_column(saved: Path) -> None:
    _rewrite(saved, lambda t: t.append_column("speed", pa.array(np.zeros(60))))
    _expect(saved, DATA, "column 'speed'")


def test_condition_not_in_vocabulary(saved: Path) -> None:
    def rename(t: pa.Table) -> pa.Table:
        return t.rename_columns(
            ["cond.Near-Purple" if n == "cond.Near-Green" else n for n in t.column_names]
        )

    _rewrite(saved, rename)
    _expect(saved, DATA, "condition 'Near-Purple' is not in vocabularies.conditions")


def test_wrong_dtype(saved: Path) -> None:
    _rewrite(
        saved,
        lambda t: t.set_column(
            t.column_names.index("signal"), "signal", pc.cast(t.column("signal"), pa.int64())
        ),
    )
    _expect(saved, DATA, "column 'signal' has type int64, expected int8")


def test_label_not_in_vocabulary(saved: Path) -> None:
    _rewrite(saved, lambda t: _set(t, "label", 17, "zzz"))
    _expect(saved, DATA, "column 'label' row 17", "'zzz'")


def test_nan_in_a_numeric_column(saved: Path) -> None:
    _rewrite(saved, lambda t: _set(t, "object1.y", 23, float("nan")))
    _expect(saved, DATA, "column 'object1.y' row 23", "NaN")


def test_null_in_a_column(saved: Path) -> None:
    _rewrite(saved, lambda t: _set(t, "robot0.held", 4, None))
    _expect(saved, DATA, "column 'robot0.held' row 4", "null")


@pytest.mark.parametrize(
    ("column", "row", "value", "fragment"),
    [
        ("signal", 12, 3, "is not one of -1, 0, +1"),
        ("robot1.arm", 2, 9, "is not an Arm value"),
        ("object0.held_by", 30, 5, "is not -1 or a robot"),
        ("frame_index", 6, 60, "is not the row number"),
        ("action0.left", 8, 2.0, "outside the world's range"),
        ("episode_index", 9, 1, "says episode 0"),
    ],
)
def test_bad_value(saved: Path, column: str, row: int, value: object, fragment: str) -> None:
    _rewrite(saved, lambda t: _set(t, column, row, value))
    _expect(saved, DATA, f"column {column!r} row {row}", fragment)
