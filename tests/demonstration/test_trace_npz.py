"""npz files: exact round trip, no pickle, and bad archives named."""

from __future__ import annotations

import json
import zipfile
from pathlib import Path
from typing import Any

import numpy as np
import pytest

from vicarious.demonstration import Trace, load_npz, save_npz
from vicarious.errors import DataError


def _contents(path: Path) -> dict[str, Any]:
    with np.load(path, allow_pickle=False) as z:
        return {k: z[k] for k in z.files}


def _expect(path: Path, *fragments: str) -> None:
    with pytest.raises(DataError) as info:
        load_npz(path)
    message = str(info.value)
    assert message.startswith(str(path)) and "\n" not in message, message
    for fragment in fragments:
        assert fragment in message, message


def test_round_trip_is_exact(trace: Trace, tmp_path: Path) -> None:
    path = save_npz(trace, tmp_path / "t.npz")
    loaded = load_npz(path)
    assert loaded == trace
    for name in ("robot_pose", "action", "object_xy", "timestamp"):
        assert getattr(loaded, name).tobytes() == getattr(trace, name).tobytes()
    meta = json.loads(str(_contents(path)["meta"][0]))
    assert meta["n_frames"] == 60 and meta["vocabularies"]["labels"] == ["a", "b"]


def test_any_suffix_is_kept(trace: Trace, tmp_path: Path) -> None:
    path = save_npz(trace, tmp_path / "episode.cache")
    assert path.is_file() and not (tmp_path / "episode.cache.npz").exists()
    assert load_npz(path) == trace


def test_failed_save_keeps_the_old_file(
    trace: Trace, tmp_path: Path, monkeypatch: pytest.MonkeyPatch
) -> None:
    path = save_npz(trace, tmp_path / "t.npz")
    before = path.read_bytes()

    def broken(file: Any, *args: Any, **kwargs: Any) -> None:
        file.write(b"PK\x03\x04 half")
        raise OSError("device gone")

    monkeypatch.setattr(np, "savez", broken)
    with pytest.raises(DataError, match="device gone"):
        save_npz(trace, path)
    assert path.read_bytes() == before
    assert [p.name for p in tmp_path.iterdir()] == ["t.npz"]


def _resave(path: Path, **change: Any) -> None:
    contents = _contents(path)
    contents.update(change)
    for key in [k for k, v in change.items() if v is None]:
        del contents[key]
    np.savez(path, **contents)


@pytest.fixture
def npz(trace: Trace, tmp_path: Path) -> Path:
    return save_npz(trace, tmp_path / "t.npz")


def test_missing_file(tmp_path: Path) -> None:
    _expect(tmp_path / "none.npz", "missing")


def test_truncated(npz: Path) -> None:
    data = npz.read_bytes()
    npz.write_bytes(data[: len(data) // 3])
    _expect(npz, "not a readable .npz archive")


def test_not_an_archive(npz: Path) -> None:
    np.save(npz.with_suffix(".npy"), np.zeros(3))
    npz.with_suffix(".npy").rename(npz)
    _expect(npz, "not an .npz archive")


def test_pickled_content_is_refused(npz: Path) -> None:
    contents = _contents(npz)
    contents["signal"] = np.array([{"evil": 1}], dtype=object)
    with zipfile.ZipFile(npz, "w") as zf:
        for key, value in contents.items():
            with zf.open(f"{key}.npy", "w") as fh:
                np.lib.format.write_array(fh, value, allow_pickle=True)
    _expect(npz, "allow_pickle")


def test_missing_and_unknown_arrays(npz: Path) -> None:
    _resave(npz, label=None)
    _expect(npz, "missing array(s) label")
    _resave(npz, label=np.zeros(60, dtype=np.int16), extra=np.zeros(2))
    _expect(npz, "unknown array(s) extra")


def test_bad_meta(npz: Path) -> None:
    _resave(npz, meta=np.array(["{not json"]))
    _expect(npz, "'meta' is not valid JSON")
    _resave(npz, meta=np.array([1.0]))
    _expect(npz, "'meta' must hold one JSON string")
    _resave(npz, meta=np.array([json.dumps({"format_version": 9})]))
    _expect(npz, "(meta)", "format_version 9")


def test_bad_arrays(npz: Path, trace: Trace) -> None:
    signal = trace.signal.copy()
    signal[4] = 7
    _resave(npz, signal=signal)
    _expect(npz, "trace field 'signal' row 4")
    pose = trace.robot_pose.copy()
    pose[9, 0, 1] = np.nan
    _resave(npz, signal=trace.signal, robot_pose=pose)
    _expect(npz, "'robot_pose' row 9", "robot 0 y")
    _resave(npz, robot_pose=trace.robot_pose, label=trace.label.astype(np.int64))
    _expect(npz, "'label'", "dtype int64")


def test_n_frames_must_match(npz: Path, trace: Trace) -> None:
    meta = json.loads(str(_contents(npz)["meta"][0]))
    meta["n_frames"] = 10
    _resave(npz, meta=np.array([json.dumps(meta)]))
    _expect(npz, "60 frames", "n_frames 10")
