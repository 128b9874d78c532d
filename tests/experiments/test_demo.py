"""The demo writes its overview GIF, one animation and recording per demonstrator, a summary."""

from __future__ import annotations

from pathlib import Path

import imageio.v3 as iio

from vicarious.demonstration import load_trace
from vicarious.experiments.demo import RECORDED, run_demo


def test_demo_writes_gifs_recordings_and_summary(tmp_path: Path) -> None:
    small = {"ch-demo1": 20, "ch-demo2": 20, "gmmh-setup-b": 20}
    report = run_demo(tmp_path, seed=0, max_steps=30, imitator_time=120.0, recorded=small)
    frames = iio.imread(report.gif, index=None)
    assert frames.shape[0] >= 10 and frames.shape[-1] == 3
    text = report.summary.read_text()
    assert "CH: go to green" in text and "GMMH" in text
    assert set(small) <= set(RECORDED)
    for name in small:
        assert (tmp_path / f"{name}.gif").stat().st_size > 0
        trace = load_trace(tmp_path / "demonstrations" / name)
        assert trace.scenario == name and trace.completed
        assert name in text
    assert "CH imitator" in text
    assert (tmp_path / "imitator.gif").stat().st_size > 0
    run = load_trace(tmp_path / "imitator")
    assert len(run) > 1200 and (tmp_path / "imitator" / "meta" / "events.json").exists()
    assert (tmp_path / "recall.gif").stat().st_size > 0 and "GMMH learner" in text
    assert "| Op8 |" in (tmp_path / "operators.md").read_text()
