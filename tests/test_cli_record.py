"""`vicarious record` and `vicarious show` through the command line."""

from __future__ import annotations

import json
from pathlib import Path

import imageio.v3 as iio
import pytest

from vicarious.cli import imitation, main
from vicarious.cli.demonstrations import default_stride
from vicarious.demonstration import load_trace
from vicarious.execution import load_events
from vicarious.execution.recipes import Recipe
from vicarious.experiments.full_planning import (
    FullPlanningConfig,
)


def _files(directory: Path) -> dict[str, bytes]:
    return {
        str(p.relative_to(directory)): p.read_bytes()
        for p in sorted(directory.rglob("*"))
        if p.is_file() and "cache" not in p.parts
    }


def test_record_list(capsys: pytest.CaptureFixture[str]) -> None:
    assert main(["record", "--list"]) == 0
    out = capsys.readouterr().out
    for name in ("ch-demo1", "ch-demo2", "ch-wall", "gmmh-setup-a", "gmmh-setup-b"):
        assert name in out


def test_record_twice_same_seed_identical_files(tmp_path: Path) -> None:
    assert main(["record", "ch-demo1", "--seed", "7", "--out", str(tmp_path / "a")]) == 0
    assert main(["record", "ch-demo1", "--seed", "7", "--out", str(tmp_path / "b")]) == 0
    assert _files(tmp_path / "a") == _files(tmp_path / "b")
    assert main(["record", "ch-demo1", "--seed", "8", "--out", str(tmp_path / "c")]) == 0
    assert _files(tmp_path / "a") != _files(tmp_path / "c")
    trace = load_trace(tmp_path / "a")
    assert trace.seed == 7 and trace.completed and trace.scenario == "ch-demo1"


def test_an_existing_recording_is_kept_unless_forced(
    tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    out = tmp_path / "a"
    assert main(["record", "ch-demo1", "--seed", "7", "--out", str(out)]) == 0
    before = _files(out)
    assert main(["record", "ch-demo1", "--seed", "8", "--out", str(out)]) == 2
    assert "holds a recording; --force replaces it" in capsys.readouterr().err
    assert _files(out) == before
    assert main(["record", "ch-demo1", "--seed", "8", "--out", str(out), "--force"]) == 0
    assert load_trace(out).seed == 8


def test_show_writes_only_a_gif(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    demo = tmp_path / "demo"
    assert main(["record", "ch-demo1", "--out", str(demo)]) == 0
    assert main(["show", str(demo), "--out", str(tmp_path / "x.png")]) == 2
    assert "must end in .gif" in capsys.readouterr().err
    assert not (tmp_path / "x.png").exists()


def test_show_writes_an_annotated_gif(tmp_path: Path) -> None:
    demo = tmp_path / "demo"
    assert main(["record", "gmmh-setup-b", "--out", str(demo)]) == 0
    gif = tmp_path / "b.gif"
    assert main(["show", str(demo), "--out", str(gif), "--every", "5"]) == 0
    frames = iio.imread(gif, index=None)
    trace = load_trace(demo)
    assert frames.shape[0] == len(range(0, len(trace), 5)) + (1 if (len(trace) - 1) % 5 else 0)


def test_bad_inputs_are_one_line_status_2(
    tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    assert main(["record", "ch-demo9", "--out", str(tmp_path)]) == 2
    assert main(["record"]) == 2
    assert main(["show", str(tmp_path / "nothing"), "--out", str(tmp_path / "x.gif")]) == 2
    demo = tmp_path / "demo"
    assert main(["record", "ch-demo1", "--out", str(demo), "--max-steps", "50"]) == 0
    parquet = next((demo / "data").glob("*.parquet"))
    parquet.write_bytes(parquet.read_bytes()[:200])  # truncated
    capsys.readouterr()
    assert main(["show", str(demo), "--out", str(tmp_path / "y.gif")]) == 2
    err = capsys.readouterr().err
    assert err.count("\n") == 1 and parquet.name in err
    assert not (tmp_path / "y.gif").exists()


def test_imitate_writes_a_run_that_show_draws_with_its_events(
    tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    run = tmp_path / "run"
    gif = tmp_path / "run.gif"
    args = ["imitate", "--out", str(run), "--max-time", "300", "--gif", str(gif), "--every", "500"]
    assert main(args) == 0
    assert "full-planning run 0" in capsys.readouterr().out
    assert (run / "meta" / "events.json").exists() and iio.imread(gif, index=None).shape[0] > 2
    shown = tmp_path / "shown.gif"
    assert main(["show", str(run), "--out", str(shown), "--every", "500"]) == 0
    assert "events, every 500 drawn ->" in capsys.readouterr().out
    assert iio.imread(shown, index=None).shape == iio.imread(gif, index=None).shape
    assert main(["imitate", "--out", str(run), "--every", "0"]) == 2
    for bad in (["--max-time", "0"], ["--seed", "-1"], ["--run", "-1"]):
        assert main(["imitate", "--out", str(tmp_path / "bad"), *bad]) == 2
        assert not (tmp_path / "bad").exists()


def test_show_draws_at_most_about_a_thousand_frames_by_default() -> None:
    assert [default_stride(n) for n in (10, 2000, 2001, 149_902)] == [2, 2, 3, 150]


def test_imitate_a_wall_builder(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    run = tmp_path / "wall"
    args = ["imitate", "--recipe", "improved-wall", "--out", str(run)]
    assert main([*args, "--max-time", "200"]) == 0
    out = capsys.readouterr().out
    assert "wall-building run 0 (seed 0)" in out and "improved-wall imitator" in out
    log = load_events(run)
    assert log is not None and log.plans() == [("Op0", "Op1", "Op2", "Op3", "Op4")]
    bad = ["imitate", "--task", "wall-building", "--run", "-1", "--out", str(tmp_path / "bad")]
    assert main(bad) == 2 and not (tmp_path / "bad").exists()
    assert "run index" in capsys.readouterr().err


def test_imitate_a_wall_builder_that_watched_two_cycles(
    tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    run = tmp_path / "wall2"
    args = ["imitate", "--recipe", "improved-wall", "--watched", "2"]
    assert main([*args, "--max-time", "200", "--out", str(run)]) == 0
    assert "improved-wall-watched-2 imitator" in capsys.readouterr().out
    log = load_events(run)
    assert log is not None and log.plans() == [("Op0", "Op1", "Op2", "Op3", "Op4")]
    for bad in (["--watched", "2"], [*args[1:3], "--watched", "9"]):
        assert main(["imitate", *bad, "--out", str(tmp_path / "bad")]) == 2
        err = capsys.readouterr().err
        assert ("--watched" in err or "watches 1-" in err) and err.count("\n") == 1
    nearest = ["--set", "sensors.nearest=true"]
    assert main(["imitate", *nearest, "--out", str(tmp_path / "bad")]) == 2
    assert "sensors.nearest is for wall-building" in capsys.readouterr().err
    assert not (tmp_path / "bad").exists()
    near = tmp_path / "wall2-nearest"
    assert main([*args, *nearest, "--max-time", "200", "--out", str(near)]) == 0
    assert "improved-wall-watched-2 imitator (1 change(s))" in capsys.readouterr().out


def test_imitate_the_improved_full_planning_imitator(
    tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    args = ["imitate", "--recipe", "improved", "--max-time", "300"]
    assert main([*args, "--out", str(tmp_path / "run")]) == 0
    assert "full-planning run 0" in (out := capsys.readouterr().out)
    assert "improved imitator" in out


def test_imitate_the_full_planning_imitator_that_makes_chs_plans(
    tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    args = ["imitate", "--recipe", "ch-plans", "--max-time", "300"]
    assert main([*args, "--out", str(tmp_path / "run")]) == 0
    assert "ch-plans imitator" in capsys.readouterr().out
    wrong = ["imitate", "--task", "wall-building", "--recipe", "ch-plans"]
    assert main([*wrong, "--out", str(tmp_path / "wall")]) == 2
    assert "'ch-plans' is made for full-planning, not wall-building" in capsys.readouterr().err


def test_imitate_set_changes_the_recipe(
    tmp_path: Path, capsys: pytest.CaptureFixture[str], monkeypatch: pytest.MonkeyPatch
) -> None:
    seen: list[Recipe] = []
    real = imitation.record_imitator_run

    def spy(config: FullPlanningConfig, k: int, recipe: Recipe) -> object:
        seen.append(recipe)
        return real(config, k, recipe)

    monkeypatch.setattr(imitation, "record_imitator_run", spy)
    args = ["imitate", "--recipe", "ch-plans", "--max-time", "60"]
    settings = ["--set", "timing.t0=600", "--set", "rules.reflex=false", "--set", "timing.rho=0.9"]
    assert main([*args, *settings, "--out", str(tmp_path / "run")]) == 0
    (recipe,) = seen
    assert recipe.name == "ch-plans"
    assert (recipe.timing.t0, recipe.timing.rho, recipe.rules.reflex) == (600.0, 0.9, False)
    assert recipe.observe.negative_preconditions and recipe.sensors.reach  # the rest stays
    capsys.readouterr()
    assert main([*args, "--set", "nope=1", "--out", str(tmp_path / "bad")]) == 2
    err = capsys.readouterr().err
    assert "'nope' is not PART.FIELD" in err and len(err.strip().splitlines()) == 1
    assert main([*args, "--set", "timing.rho=fast", "--out", str(tmp_path / "bad")]) == 2
    assert "timing.rho takes a float" in capsys.readouterr().err


def test_recipes_lists_the_imitators_and_shows_one_part_by_part(
    capsys: pytest.CaptureFixture[str],
) -> None:
    assert main(["recipes"]) == 0
    listed = capsys.readouterr().out.splitlines()
    assert [line.split()[0] for line in listed] == [
        "faithful",
        "faithful-wall",
        "improved",
        "improved-wall",
        "ch-plans",
        "ch-completed",
        "ch-completed-wall",
    ]
    roles = {line.split()[0]: line.split()[2] for line in listed}
    assert (
        roles["faithful"] == "as"
        and roles["ch-completed"] == "CH,"
        and roles["improved"] == "beside"
    )
    assert main(["recipes", "improved"]) == 0
    out = capsys.readouterr().out
    assert "rules.guard = gripper" in out and "timing: t0=600.0 rho=0.5" in out
    assert main(["recipes", "faithful", "--set", "timing.t0=300"]) == 0
    assert "timing.t0 = 300.0" in capsys.readouterr().out
    assert main(["recipes", "ch-plans", "--json"]) == 0
    doc = json.loads(capsys.readouterr().out)
    assert doc["name"] == "ch-plans" and doc["timing"]["t0"] == 1600.0
    for bad in (["recipes", "best"], ["recipes", "--set", "timing.t0=1"]):
        assert main(bad) == 2
        assert capsys.readouterr().err.count("\n") == 1
