"""`vicarious learn --method`: any registered segmenter cuts the demonstration."""

from __future__ import annotations

from pathlib import Path

import pytest

from vicarious.cli import main


@pytest.fixture(scope="module")
def demo(tmp_path_factory: pytest.TempPathFactory) -> Path:
    out = tmp_path_factory.mktemp("demo") / "ch-demo1"
    assert main(["record", "ch-demo1", "--out", str(out)]) == 0
    return out


def test_the_signals_give_the_four_steps(
    demo: Path, tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    capsys.readouterr()
    assert main(["learn", str(demo), "--out", str(tmp_path), "--method", "signal"]) == 0
    assert "4 operators" in capsys.readouterr().out
    assert "Op3" in (tmp_path / "operators.md").read_text()


def test_an_induced_segmenter_cuts_the_states_one_frame_after_the_actions(
    demo: Path, tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    # `change` finds the steps' ends and also changes inside the driving steps (the
    # demonstrator's commands are noise-free): more operators than steps, never fewer.
    capsys.readouterr()
    assert main(["learn", str(demo), "--out", str(tmp_path), "--method", "change"]) == 0
    n = int(capsys.readouterr().out.splitlines()[-1].split()[0])
    assert n >= 4
    assert "Op3" in (tmp_path / "operators.md").read_text()


def test_tango_over_segments_as_the_paper_found(
    demo: Path, tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    capsys.readouterr()
    assert main(["learn", str(demo), "--out", str(tmp_path), "--method", "tango"]) == 0
    n = int(capsys.readouterr().out.splitlines()[-1].split()[0])
    assert n > 8


def test_unknown_method_is_one_line_status_2(demo: Path, tmp_path: Path) -> None:
    assert main(["learn", str(demo), "--out", str(tmp_path), "--method", "nope"]) == 2
