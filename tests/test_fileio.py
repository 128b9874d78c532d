"""Atomic writes: a failed write leaves the old file as it was."""

from __future__ import annotations

from pathlib import Path

import pytest

from vicarious.fileio import atomic_path, atomic_write_text


def test_failed_write_keeps_the_good_file(tmp_path: Path) -> None:
    target = tmp_path / "out.txt"
    atomic_write_text(target, "good")
    with pytest.raises(RuntimeError), atomic_path(target) as tmp:
        tmp.write_text("half")
        raise RuntimeError("disk on fire")
    assert target.read_text() == "good"
    assert [p.name for p in tmp_path.iterdir()] == ["out.txt"]


def test_written_file_is_readable_by_others(tmp_path: Path) -> None:
    target = tmp_path / "a" / "b.txt"
    atomic_write_text(target, "x")
    assert target.stat().st_mode & 0o044
