"""The npz cache beside a Parquet episode: used when fresh, ignored and refreshed when not."""

from __future__ import annotations

import os
import shutil
from collections.abc import Callable
from pathlib import Path
from typing import Any

import pytest

from vicarious.demonstration import Trace, load_trace, npzfile, save_trace, storage
from vicarious.errors import DataError

DATA = "data/episode_000000.parquet"
INFO = "meta/info.json"
CACHE = "cache/episode_000000.npz"


def _age(directory: Path, seconds: float = 60.0) -> None:
    """Date the data and info files back, so a cache written now is clearly newer."""
    for name in (DATA, INFO):
        st = (directory / name).stat()
        os.utime(directory / name, ns=(st.st_atime_ns, st.st_mtime_ns - int(seconds * 1e9)))


@pytest.fixture
def reads(monkeypatch: pytest.MonkeyPatch) -> list[Path]:
    """Every Parquet file load_trace reads from now on."""
    seen: list[Path] = []
    original = storage._read_parquet

    def counting(path: Path, *args: Any) -> Trace:
        seen.append(path)
        return original(path, *args)

    monkeypatch.setattr(storage, "_read_parquet", counting)
    return seen


def test_cache_is_written_then_used(trace: Trace, saved: Path, reads: list[Path]) -> None:
    _age(saved)
    assert load_trace(saved) == trace
    assert (saved / CACHE).is_file() and len(reads) == 1
    assert load_trace(saved) == trace
    assert load_trace(saved) == trace
    assert len(reads) == 1


def test_no_cache_when_disabled(trace: Trace, saved: Path, reads: list[Path]) -> None:
    _age(saved)
    assert load_trace(saved, cache=False) == trace
    assert not (saved / CACHE).exists()
    load_trace(saved)
    assert (saved / CACHE).exists()
    assert load_trace(saved, cache=False) == trace  # reads the Parquet file although cached
    assert len(reads) == 3


def test_newer_data_invalidates_the_cache(saved: Path, reads: list[Path]) -> None:
    _age(saved)
    load_trace(saved)
    later = (saved / CACHE).stat().st_mtime_ns + 10**9
    os.utime(saved / DATA, ns=(later, later))
    load_trace(saved)
    assert len(reads) == 2


def test_a_cache_older_than_the_data_is_not_used(saved: Path, reads: list[Path]) -> None:
    _age(saved)
    load_trace(saved)
    # Same stamps as recorded, but the cache now claims to predate the data: distrust it
    # (a same-size rewrite within one clock tick would look like this).
    older = (saved / DATA).stat().st_mtime_ns
    os.utime(saved / CACHE, ns=(older, older))
    load_trace(saved)
    assert len(reads) == 2


def test_replaced_files_with_old_dates_invalidate_the_cache(
    make_trace: Callable[..., Trace], saved: Path, tmp_path: Path, reads: list[Path]
) -> None:
    _age(saved)
    load_trace(saved)
    other = make_trace(seed=5, max_steps=20)
    save_trace(other, tmp_path / "other")
    _age(tmp_path / "other", 120.0)
    for name in (DATA, INFO):  # copied with their (older) dates, as rsync -t would
        shutil.copy2(tmp_path / "other" / name, saved / name)
    assert load_trace(saved) == other
    assert len(reads) == 2
    _age(saved)
    assert load_trace(saved) == other
    assert load_trace(saved) == other
    assert len(reads) == 3


def test_saving_removes_the_cache(make_trace: Callable[..., Trace], saved: Path) -> None:
    _age(saved)
    load_trace(saved)
    assert (saved / CACHE).exists()
    other = make_trace(seed=6)
    save_trace(other, saved)
    assert not (saved / CACHE).exists()
    assert load_trace(saved) == other


def test_a_corrupt_cache_is_ignored_and_refreshed(
    trace: Trace, saved: Path, reads: list[Path]
) -> None:
    _age(saved)
    load_trace(saved)
    (saved / CACHE).write_bytes(b"not an npz")
    assert load_trace(saved) == trace
    assert len(reads) == 2
    assert load_trace(saved) == trace
    assert len(reads) == 2


def test_an_unwritable_cache_does_not_fail_the_load(
    trace: Trace, saved: Path, monkeypatch: pytest.MonkeyPatch
) -> None:
    def refuse(*args: Any) -> None:
        raise PermissionError("read-only file system")

    monkeypatch.setattr(npzfile, "_write", refuse)
    assert load_trace(saved) == trace
    assert not (saved / CACHE).exists()


def test_the_cache_never_stands_in_for_a_missing_source(saved: Path) -> None:
    _age(saved)
    load_trace(saved)
    (saved / DATA).unlink()
    with pytest.raises(DataError, match="missing"):
        load_trace(saved)
