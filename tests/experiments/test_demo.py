"""The demo writes its GIF and summary."""

from __future__ import annotations

from pathlib import Path

import imageio.v3 as iio

from vicarious.experiments.demo import run_demo


def test_demo_writes_gif_and_summary(tmp_path: Path) -> None:
    report = run_demo(tmp_path, seed=0, max_steps=30)
    frames = iio.imread(report.gif, index=None)
    assert frames.shape[0] >= 10 and frames.shape[-1] == 3
    text = report.summary.read_text()
    assert "CH: go to green" in text and "GMMH" in text
    assert len(report.lines) == 3
