"""The ``segmentation`` experiment (quick and paper scale) and ``vicarious segment``."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest

from vicarious.behaviours import scenario, scenario_seeds
from vicarious.cli import main
from vicarious.demonstration import record, save_trace
from vicarious.errors import ConfigError
from vicarious.experiments import EXPERIMENTS, segmentation_ch
from vicarious.segmentation import BASELINES, datasets


def test_quick_experiment_shape() -> None:
    result = segmentation_ch.run(segmentation_ch.SegmentationConfig(quick=True))
    for name in ("khepera", "arm", "sailboat", "motion"):
        for method in ("tango", "rest-change", "normal-change", *BASELINES):
            m = result.metrics[name][method]
            assert set(m["exact"]) == {"precision", "recall"} == set(m["pm2"])
            assert {"f1_exact", "f1_pm2", "f1_1pct"} <= set(m) and "time_s" not in m
    assert all(r["time_s"] >= 0.0 for r in result.records)  # the clock, in the records
    assert "PROXY" in result.metrics["proxies"]["arm"]
    assert "REAL" in result.metrics["proxies"]["motion"]
    assert result.paper_values["tango"]["khepera"]["exact"]["precision"] == 1.0
    assert "segmentation" in EXPERIMENTS
    assert result.metrics["khepera"]["rest-change"]["f1_pm2"] >= 0.95


@pytest.mark.slow
def test_paper_scale_goals() -> None:
    m = segmentation_ch.run(segmentation_ch.SegmentationConfig()).metrics
    assert m["arm"]["tango"]["exact"]["precision"] >= 90
    assert m["arm"]["tango"]["exact"]["recall"] >= 80
    assert m["khepera"]["tango"]["pm2"]["precision"] < 10
    assert m["khepera"]["tango"]["pm2"]["recall"] >= 90
    # With gripper moves that take time and no pauses, the exact pattern is the paper's.
    slow = m["khepera-slow-gripper"]["tango"]["exact"]
    assert slow["precision"] < 10 and slow["recall"] >= 90
    wins = 0
    for name in ("khepera", "arm", "sailboat"):
        ours = m[name]["rest-change"]["f1_pm2"]
        assert ours >= 0.95
        wins += all(ours > m[name][b]["f1_pm2"] for b in BASELINES)
    assert wins >= 2
    # The same default holds up on the real smart-watch recordings.
    real = m["motion"]
    assert real["rest-change"]["f1_1pct"] >= 0.75
    for key in ("f1_pm2", "f1_1pct"):
        assert all(real["rest-change"][key] > real[b][key] for b in (*BASELINES, "tango"))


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
    assert "cut by its changes: 0 interior rests" in out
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


def test_slow_gripper_holds_gripper_commands_and_drops_pauses() -> None:
    w, stop, grip = [0.02, 0.02, 0.0, 0.0], [0.0] * 4, [0.0, 0.0, 0.0, 1.0]
    # drive | pause, new step: grip | pause, new step: drive
    x = np.array([w, w, stop, grip, stop, w, w])
    slow, truth = segmentation_ch.slow_gripper(x, np.array([3, 5]), 3)
    assert slow.tolist() == [w, w, grip, grip, grip, w, w]
    assert truth.tolist() == [2, 5]
    kept, truth = segmentation_ch.slow_gripper(x, np.array([3, 5]), 3, keep_pauses=True)
    assert kept.tolist() == [w, w, stop, grip, grip, grip, stop, w, w]
    assert truth.tolist() == [3, 7]
    with pytest.raises(ConfigError, match="frames"):
        segmentation_ch.slow_gripper(x, np.array([3]), 0)
