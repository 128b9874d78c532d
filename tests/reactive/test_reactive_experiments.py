"""The ``vl-curves`` and ``negative-signal`` experiments in quick mode, and the demonstration."""

from __future__ import annotations

from pathlib import Path

import numpy as np

from vicarious.experiments import EXPERIMENTS, make_config
from vicarious.experiments.vl_curves import demonstrate


def test_demonstration_signals_red_then_green() -> None:
    events = demonstrate(np.random.default_rng(3))
    assert [s for _, s in events][-1] == 1.0 and -1.0 in [s for _, s in events]
    x_green = events[-1][0]
    assert x_green.shape == (6,) and x_green[:3].any()  # green seen when touching it


def test_vl_curves_quick_is_deterministic_and_draws(tmp_path: Path) -> None:
    exp = EXPERIMENTS["vl-curves"]
    a = exp.run(make_config(exp, quick=True, seed=1))
    b = exp.run(make_config(exp, quick=True, seed=1))
    assert a.records == b.records
    assert set(a.metrics) == {"baseline", "positive", "positive+negative", "goals"}
    assert len(a.metrics["positive"]["steps"]) == 3
    path = tmp_path / "vl_curves.png"
    a.figures["vl_curves.png"](str(path))
    assert path.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"


def test_negative_signal_quick() -> None:
    exp = EXPERIMENTS["negative-signal"]
    res = exp.run(make_config(exp, quick=True))
    assert set(res.metrics["avg_distance_cm"]) == {"without", "with"}
    assert res.paper_values["avg_distance_cm"] == {"without": 33.83, "with": 84.30}
    assert res.paper_values["touches"] == {"without": 3.2, "with": 1.6}
