"""`vicarious forage train` and `vicarious forage recall`."""

from __future__ import annotations

from pathlib import Path

import pytest

from vicarious.cli import main
from vicarious.foraging import load_experience_dir


def test_train_then_recall(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    out = tmp_path / "exp"
    assert main(["forage", "train", "--episodes", "2", "--filtered", "--out", str(out)]) == 0
    assert main(["forage", "train", "--episodes", "1", "--setup", "B", "--out", str(out)]) == 0
    assert main(["forage", "train", "--episodes", "1", "--setup", "R", "--out", str(out)]) == 0
    files = load_experience_dir(out)
    assert len(files) == 4 and sum(f.complete for f in files) == 3
    assert sorted(f.setup for f in files) == ["A", "A", "B", "R"]
    capsys.readouterr()
    assert main(["forage", "recall", str(out), "--runs", "1", "--series", "3"]) == 0
    text = capsys.readouterr().out
    assert "4 experience files" in text and "mean score" in text


def test_mixed_variants_and_missing_files_are_errors(
    tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    a, d = tmp_path / "a", tmp_path / "d"
    assert main(["forage", "train", "--episodes", "1", "--out", str(a)]) == 0
    assert (
        main(["forage", "train", "--episodes", "1", "--variant", "discretised", "--out", str(d)])
        == 0
    )
    capsys.readouterr()
    assert main(["forage", "recall", str(a), str(d), "--runs", "1"]) == 2
    err = capsys.readouterr().err
    assert "variant" in err and err.count("\n") == 1
    assert main(["forage", "recall", str(tmp_path / "none")]) == 2
    assert main(["forage", "recall", str(a), "--runs", "0"]) == 2
    b = tmp_path / "b"
    assert main(["forage", "train", "--episodes", "1", "--setup", "B", "--out", str(b)]) == 0
    assert main(["forage", "recall", str(b), "--runs", "1"]) == 2  # only incomplete files
