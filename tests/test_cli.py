"""The command line: list, run, demo, and one-line errors with status 2."""

from __future__ import annotations

import json
import os
import subprocess
import sys
from pathlib import Path

import pytest

from vicarious.cli import COMMANDS, main
from vicarious.experiments import EXPERIMENTS, make_config
from vicarious.runner.results import run_experiment


def test_help_and_version_import_none_of_the_library() -> None:
    probe = (
        "import sys, contextlib, io\n"
        "from vicarious.cli import main\n"
        "with contextlib.redirect_stdout(io.StringIO()):\n"
        "    assert main(['--help']) == 0 and main(['--version']) == 0\n"
        "heavy = ('numpy', 'matplotlib', 'unified_planning', 'scipy', 'pyarrow')\n"
        "print(sorted(m for m in heavy if m in sys.modules))\n"
    )
    done = subprocess.run(
        [sys.executable, "-c", probe], capture_output=True, text=True, check=True, timeout=60
    )
    assert done.stdout.strip() == "[]", done.stdout  # start-up pays for nothing else


@pytest.mark.parametrize("command", sorted(COMMANDS))
def test_every_command_is_defined_by_its_module(
    command: str, capsys: pytest.CaptureFixture[str]
) -> None:
    assert main([command, "--help"]) == 0
    assert f"usage: vicarious {command}" in capsys.readouterr().out


def test_list_names_every_experiment(capsys: pytest.CaptureFixture[str]) -> None:
    assert main(["list"]) == 0
    assert "world-crossing" in capsys.readouterr().out


def test_run_quick_writes_results(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    assert main(["run", "world-crossing", "--quick", "--seed", "3", "--out", str(tmp_path)]) == 0
    doc = json.loads((tmp_path / "world-crossing" / "results.json").read_text())
    assert doc["config"]["seed"] == 3
    assert "wrote" in capsys.readouterr().out


def test_run_prints_a_summary_or_with_json_the_metrics(
    tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    args = ["run", "negative-signal", "--quick", "--no-progress", "--out", str(tmp_path)]
    assert main(args) == 0
    out = capsys.readouterr().out
    doc = json.loads((tmp_path / "negative-signal" / "results.json").read_text())
    assert out.splitlines()[1].startswith("verdict: ")
    assert "average distance from red, cm (with −1 signal)" in out and "84.3" in out
    assert '"avg_distance_cm"' not in out  # no raw JSON by default
    assert main([*args, "--json"]) == 0
    out = capsys.readouterr().out
    assert '"avg_distance_cm"' in out and "verdict: " not in out
    again = json.loads((tmp_path / "negative-signal" / "results.json").read_text())
    assert again["metrics"] == doc["metrics"]


def test_a_progress_bar_leaves_the_results_as_they_were() -> None:
    exp = EXPERIMENTS["vl-curves"]
    config = make_config(exp, quick=True, seed=4)
    with_bar = run_experiment(exp, config, None, progress=True)
    without = run_experiment(exp, config, None)
    assert with_bar["metrics"] == without["metrics"]


def test_run_sets_config_fields(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    args = ["run", "world-crossing", "--quick", "--out", str(tmp_path)]
    assert main([*args, "--set", "runs=2", "--set", "speed=0.03", "--set", "motor_noise=0"]) == 0
    config = json.loads((tmp_path / "world-crossing" / "results.json").read_text())["config"]
    assert (config["runs"], config["speed"], config["motor_noise"]) == (2, 0.03, 0.0)
    assert isinstance(config["motor_noise"], float)
    capsys.readouterr()
    for bad, says in (
        ("runs=two", "an integer"),
        ("runs=1.5", "an integer"),
        ("quick=1", "true or false"),
        ("bogus=1", "unknown config field 'bogus'"),
        ("runs", "NAME=VALUE"),
    ):
        assert main([*args, "--set", bad]) == 2
        err = capsys.readouterr().err
        assert err.count("\n") == 1 and says in err


def test_run_takes_a_recipe_beside_and_changes_to_every_recipe(
    tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    args = ["run", "full-planning", "--quick", "--out", str(tmp_path), "--set", "runs=1"]
    changes = ["--set", "beside=[]", "--recipe", "improved", "--set", "timing.t0=300"]
    assert main([*args, *changes]) == 0
    doc = json.loads((tmp_path / "full-planning" / "results.json").read_text())
    config = doc["config"]
    assert (config["beside"], config["changes"]) == (["improved"], ["timing.t0=300"])
    records = (tmp_path / "full-planning" / "records.jsonl").read_text().splitlines()
    ran = {json.loads(line)["condition"] for line in records}
    assert ran == {"ch-completed", "faithful", "ch-plans", "improved"}
    assert all(r["timing"]["t0"] == 300.0 for r in doc["metrics"]["recipes"].values())
    # The verdict judges CH, completed, whatever runs beside it, and names the change.
    out = capsys.readouterr().out
    assert "judged: CH, completed (ch-completed with timing.t0=300)" in out
    for bad, says in (
        ("timing.t0=soon", "timing.t0 takes a float"),
        ("observe.replays=1", "observe has no field 'replays'"),
        ('beside=["best"]', "unknown recipe 'best'"),
    ):
        assert main([*args, "--set", bad]) == 2
        err = capsys.readouterr().err
        assert err.count("\n") == 1 and says in err, err
    wall = ["run", "wall-building", "--quick", "--out", str(tmp_path), "--recipe", "faithful"]
    assert main(wall) == 2
    assert "made for full-planning" in capsys.readouterr().err
    segments = ["run", "segmentation", "--quick", "--out", str(tmp_path), "--recipe", "improved"]
    assert main(segments) == 2
    assert "this experiment runs none" in capsys.readouterr().err


def test_run_unsets_an_optional_field_with_none(tmp_path: Path) -> None:
    args = ["run", "negative-signal", "--quick", "--out", str(tmp_path)]
    assert main([*args, "--set", "beside=none"]) == 0
    doc = json.loads((tmp_path / "negative-signal" / "results.json").read_text())
    assert doc["config"]["beside"] is None and "beside" not in doc["metrics"]
    # a field that cannot be None keeps the text: priming=none is refused by name
    assert main([*args, "--set", "priming=none"]) == 2


def test_run_sets_an_optional_field_whose_default_is_none(tmp_path: Path) -> None:
    # forage-series4's compare_vote is ``str | None = None``: the annotation gives the type.
    args = ["run", "forage-series4", "--quick", "--out", str(tmp_path)]
    assert main([*args, "--set", "compare_vote=knn", "--set", "beside_setup=none"]) == 0
    doc = json.loads((tmp_path / "forage-series4" / "results.json").read_text())
    assert doc["config"]["compare_vote"] == "knn" and doc["metrics"]["beyond"]["vote"] == "knn"
    assert "spatial_variety" not in doc["metrics"]


def test_unknown_experiment_is_one_line_and_status_2(capsys: pytest.CaptureFixture[str]) -> None:
    assert main(["run", "no-such-thing"]) == 2
    err = capsys.readouterr().err
    assert err.count("\n") == 1 and "no-such-thing" in err and "Traceback" not in err


def test_unwritable_output_is_an_error_not_a_traceback(tmp_path: Path) -> None:
    blocker = tmp_path / "file"
    blocker.write_text("x")
    proc = subprocess.run(
        [
            sys.executable,
            "-m",
            "vicarious",
            "run",
            "world-crossing",
            "--quick",
            "--out",
            str(blocker),
        ],
        capture_output=True,
        text=True,
        check=False,
    )
    assert proc.returncode == 2, proc.stderr
    assert proc.stderr.count("\n") == 1 and "Traceback" not in proc.stderr


PDDL = Path(__file__).resolve().parents[1] / "data" / "pddl" / "blocks"


@pytest.mark.parametrize(
    ("command", "says"),
    [
        (
            ["plan", str(PDDL / "domain.pddl"), str(PDDL / "task01.pddl"), "--out", "{dir}"],
            "is a folder",
        ),
        (["show", "{dir}", "--out", "{dir}"], "is a folder"),
        (["imitate", "--out", "{dir}/run", "--gif", "{file}/x.gif"], "is a file"),
        (["segment", "{dir}", "--plot", "{file}/seg.png"], "is a file"),
        (["run", "world-crossing", "--quick", "--out", "{file}"], "is a file"),
        (["record", "ch-demo1", "--out", "{file}/rec"], "is a file"),
        (["demo", "--out", "{file}"], "is a file"),
        (["forage", "train", "--episodes", "1", "--out", "{file}"], "is a file"),
        (["reproduce", "--quick", "--no-progress", "--out", "{file}"], "is a file"),
        (["learn", "{dir}", "--out", "{file}/ops"], "is a file"),
    ],
    ids=[
        "plan",
        "show",
        "imitate-gif",
        "segment-plot",
        "run",
        "record",
        "demo",
        "forage-train",
        "reproduce",
        "learn",
    ],
)
def test_an_output_path_is_checked_before_any_work(
    command: list[str], says: str, tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    blocker = tmp_path / "file"
    blocker.write_text("x")
    argv = [a.format(dir=tmp_path, file=blocker) for a in command]
    assert main(argv) == 2
    err = capsys.readouterr().err
    assert err.count("\n") == 1 and says in err, err
    assert sorted(p.name for p in tmp_path.iterdir()) == ["file"]  # nothing written


def test_an_os_error_during_a_command_is_one_line_status_2(
    monkeypatch: pytest.MonkeyPatch, tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    def full_disk(*_: object, **__: object) -> None:
        raise OSError(28, "No space left on device", str(tmp_path / "results.json"))

    monkeypatch.setattr("vicarious.cli.experiments.run_experiment", full_disk)
    assert main(["run", "world-crossing", "--quick", "--out", str(tmp_path)]) == 2
    err = capsys.readouterr().err
    where = str(tmp_path / "results.json")
    assert err == f"vicarious: error: cannot use {where!r}: No space left on device\n"


def test_a_reader_that_goes_away_is_not_an_error() -> None:
    # ``vicarious plan … | head``: the pipe's reader is gone before the plan is printed.
    data = Path(__file__).resolve().parents[1] / "data" / "pddl" / "blocks"
    command = ["plan", str(data / "domain.pddl"), str(data / "task01.pddl")]
    read_end, write_end = os.pipe()
    os.close(read_end)
    try:
        proc = subprocess.run(
            [sys.executable, "-m", "vicarious", *command],
            stdout=write_end,
            stderr=subprocess.PIPE,
            text=True,
            check=False,
        )
    finally:
        os.close(write_end)
    assert proc.returncode == 141 and proc.stderr == ""


def test_negative_seeds_and_usage_errors_are_one_line_status_2(
    capsys: pytest.CaptureFixture[str],
) -> None:
    for argv in (
        ["record", "ch-demo1", "--seed", "-1", "--out", "x"],
        ["run", "vl-curves", "--seed", "-1"],
        ["demo", "--seed", "-3"],
        ["forage", "train", "--seed", "-1", "--out", "x"],
        ["imitate", "--seed", "-2", "--out", "x"],
        ["record", "--max-steps", "abc"],
    ):
        assert main(argv) == 2
        err = capsys.readouterr().err
        assert err.count("\n") == 1 and "error:" in err
