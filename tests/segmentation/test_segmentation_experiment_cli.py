"""The ``segmentation`` experiment (quick and paper scale) and ``vicarious segment``."""

from __future__ import annotations

from pathlib import Path
from typing import Any

import numpy as np
import pytest

from vicarious.behaviours import scenario, scenario_seeds
from vicarious.cli import main
from vicarious.demonstration import record, save_trace
from vicarious.errors import ConfigError
from vicarious.experiments import EXPERIMENTS, make_config, segmentation_ch
from vicarious.report import verdict
from vicarious.runner.results import run_experiment
from vicarious.segmentation import BASELINES, datasets


def test_quick_experiment_shape() -> None:
    result = segmentation_ch.run(segmentation_ch.SegmentationConfig(quick=True))
    for name in ("khepera", "arm", "sailboat", "motion", "gunpoint"):
        for method in ("tango", "change", *BASELINES):
            m = result.metrics[name][method]
            assert set(m["exact"]) == {"precision", "recall"} == set(m["pm2"])
            assert {"f1_exact", "f1_pm2", "f1_1pct", "covering"} <= set(m) and "time_s" not in m
            assert 0.0 <= m["covering"] <= 1.0
    assert "electric-devices" not in result.metrics  # quick mode leaves the long one out
    assert "did not run" in result.metrics["clasp"]  # and ClaSP, which compiles first
    assert all(r["time_s"] >= 0.0 for r in result.records)  # the clock, in the records
    assert "PROXY" in result.metrics["proxies"]["arm"]
    assert "REAL" in result.metrics["proxies"]["gunpoint"]
    assert result.paper_values["tango"]["khepera"]["exact"]["precision"] == 1.0
    assert "segmentation" in EXPERIMENTS
    assert set(result.figures) == {"segmentation.png"}
    # CH Figure 2's Khepera pattern with the revised gripper and signalling (spec §1, §3):
    # tango over-segments, yet finds nearly every true boundary.
    tango = result.metrics["khepera"]["tango"]
    assert tango["exact"]["precision"] < 10 and tango["exact"]["recall"] >= 90


def test_the_config_says_what_quick_mode_ran() -> None:
    quick = segmentation_ch.SegmentationConfig(quick=True).scaled()
    assert (quick.streams, quick.clasp) == (1, False)
    assert "electric-devices" not in quick.datasets
    full = segmentation_ch.SegmentationConfig()
    assert full.scaled() == full
    with pytest.raises(ConfigError, match="datasets"):
        segmentation_ch.run(segmentation_ch.SegmentationConfig(datasets=("nope",)))


def test_khepera_truth_is_where_the_actions_change() -> None:
    x, truth = segmentation_ch.khepera_stream(3, max_steps=800)
    assert truth.size >= 3
    # No still frame at the signals: every true boundary is a change of command.
    assert np.all(np.any(x[truth] != x[truth - 1], axis=1))
    assert not np.any(np.all(x[truth] == 0.0, axis=1))


def _tango_doc(arm: tuple[float, ...], khepera: tuple[float, ...]) -> dict[str, Any]:
    """A quick run's results document on arm and Khepera, tango's figures set to
    (exact P, exact R, ±2 P, ±2 R) on each."""
    exp = EXPERIMENTS["segmentation"]
    config = make_config(exp, quick=True, datasets=("arm", "khepera"), methods=("tango",))
    doc = run_experiment(exp, config, None)
    for name, (p, r, p2, r2) in (("arm", arm), ("khepera", khepera)):
        tango = doc["metrics"][name]["tango"]
        tango["exact"] = {"precision": p, "recall": r}
        tango["pm2"] = {"precision": p2, "recall": r2}
    return doc


def test_a_segmenter_that_misses_figure_2s_pattern_everywhere_is_not_reproduced() -> None:
    # The arm below P 90 / R 80; Khepera neither over-segmenting (P ≥ 10) nor finding
    # its boundaries (exact R < 90, ±2 R < 95).
    doc = _tango_doc(arm=(40.0, 30.0, 45.0, 35.0), khepera=(30.0, 50.0, 35.0, 60.0))
    judged = verdict(doc)
    assert judged.level == "not"
    assert judged.reason.count("misses") == 3 and "meets" not in judged.reason


def test_figure_2s_own_numbers_are_reproduced() -> None:
    paper = segmentation_ch.PAPER_FIGURE_2
    figures = {
        name: tuple(paper[name][m][w] for m in ("exact", "pm2") for w in ("precision", "recall"))
        for name in ("arm", "khepera")
    }
    doc = _tango_doc(arm=figures["arm"], khepera=figures["khepera"])
    assert verdict(doc).level == "reproduced"


@pytest.mark.slow
def test_paper_scale_goals() -> None:
    m = segmentation_ch.run(segmentation_ch.SegmentationConfig()).metrics
    assert m["arm"]["tango"]["exact"]["precision"] >= 90
    assert m["arm"]["tango"]["exact"]["recall"] >= 80
    khepera = m["khepera"]["tango"]
    assert khepera["exact"]["precision"] < 10 and khepera["exact"]["recall"] >= 90
    assert khepera["pm2"]["precision"] < 10 and khepera["pm2"]["recall"] >= 95
    assert m["arm"]["change"]["f1_pm2"] >= 0.95
    # On the real smart-watch recordings it holds up where the baselines do not.
    ours = m["motion"]["change"]
    for key in ("f1_1pct", "covering"):
        assert all(ours[key] > m["motion"][b][key] for b in BASELINES)


def test_cli_csv_with_boundaries(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    X, truth = datasets.robix_arm(2, n_programs=2, runs=2)
    flags = np.zeros(len(X), dtype=int)
    flags[truth] = 1
    path = tmp_path / "arm.csv"
    header = ",".join(f"s{j}" for j in range(X.shape[1])) + ",boundary"
    rows = [",".join(f"{v:g}" for v in x) + f",{f}" for x, f in zip(X, flags, strict=True)]
    path.write_text("\n".join([header, *rows]) + "\n")
    png = tmp_path / "out.png"
    assert main(["segment", str(path), "--plot", str(png)]) == 0
    out = capsys.readouterr().out
    assert "exact: precision 100.0 %, recall 100.0 %" in out
    assert png.read_bytes()[:4] == b"\x89PNG"


def test_cli_demo_directory(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    sc = scenario("ch-wall")
    rng, world_seed = scenario_seeds(0)
    trace = record(sc.scene(rng), sc.demonstrator(), seed=world_seed, max_steps=600)
    demo = tmp_path / "demo"
    save_trace(trace, demo)
    assert main(["segment", str(demo), "--method", "tango"]) == 0
    assert "±2: precision" in capsys.readouterr().out


@pytest.mark.parametrize(
    ("text", "message"),
    [
        ("a,b\n1,2\n3,x\n", "row 3, column 'b'"),
        ("a,boundary\n1,0\n2,7\n", "0 or 1"),
        ("a\n1\n", "1 sample"),
        ("a\n1\nnan\n", "finite"),
    ],
)
def test_cli_bad_csv(
    tmp_path: Path, capsys: pytest.CaptureFixture[str], text: str, message: str
) -> None:
    path = tmp_path / "bad.csv"
    path.write_text(text)
    assert main(["segment", str(path)]) == 2
    err = capsys.readouterr().err
    assert message in err and err.count("\n") == 1
