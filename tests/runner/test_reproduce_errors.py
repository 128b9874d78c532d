"""``vicarious reproduce`` on bad input: foreign directories, torn lines, unknown names."""

from __future__ import annotations

import json
from pathlib import Path

import pytest

from vicarious.cli import main
from vicarious.errors import ConfigError
from vicarious.experiments import EXPERIMENTS
from vicarious.experiments.world_crossing import WorldCrossingConfig
from vicarious.runner.base import Experiment, ExperimentResult, TaskKey, register
from vicarious.runner.reproduce import MANIFEST_NAME
from vicarious.runner.store import STORE_NAME, TaskStore
from vicarious.runner.tasks import task_keys

#: Cheap experiments: one single-task, one split.
CHEAP = ["world-crossing", "negative-signal"]


def run(out: Path, *args: str) -> int:
    return main(["reproduce", "--quick", "--no-progress", "--out", str(out), *args])


def read(out: Path, name: str) -> tuple[object, str]:
    folder = out / "results" / name / "seed-0"
    doc = json.loads((folder / "results.json").read_text())
    return doc["metrics"], (folder / "records.jsonl").read_text()


@pytest.fixture(scope="module")
def cheap_run(tmp_path_factory: pytest.TempPathFactory) -> Path:
    out = tmp_path_factory.mktemp("cheap")
    assert run(out, "--only", *CHEAP) == 0
    return out


def test_every_registered_experiment_has_unique_task_keys() -> None:
    for exp in EXPERIMENTS.values():
        config = exp.config_type(quick=True)
        keys = task_keys(exp, config)
        assert keys and all(isinstance(k, TaskKey) for k in keys), exp.name
        assert len(set(keys)) == len(keys)


def test_registering_half_a_task_protocol_is_refused() -> None:
    with pytest.raises(ConfigError, match="tasks, run_task and collect"):
        register(
            Experiment(
                "half-split",
                "-",
                "-",
                WorldCrossingConfig,
                lambda c: ExperimentResult({}, {}),
                tasks=lambda c: [TaskKey("all", 0)],
            )
        )


def test_unknown_experiment_is_refused(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    assert run(tmp_path, "--only", "no-such-experiment") == 2
    err = capsys.readouterr().err
    assert "no-such-experiment" in err and err.count("\n") == 1


def test_torn_last_line_is_skipped_and_its_task_redone(
    cheap_run: Path, tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    (tmp_path / MANIFEST_NAME).write_text((cheap_run / MANIFEST_NAME).read_text())
    lines = (cheap_run / STORE_NAME).read_text().splitlines(keepends=True)
    torn = lines[-1][: len(lines[-1]) // 2]
    (tmp_path / STORE_NAME).write_text("".join(lines[:-1]) + torn)
    assert run(tmp_path, "--only", *CHEAP) == 0
    captured = capsys.readouterr()
    assert "half-written" in captured.err and "redone" in captured.err
    assert (tmp_path / STORE_NAME).read_text().count("\n") == len(lines)
    for name in CHEAP:
        assert read(tmp_path, name) == read(cheap_run, name)


def test_corrupt_middle_line_is_refused(cheap_run: Path, tmp_path: Path) -> None:
    (tmp_path / MANIFEST_NAME).write_text((cheap_run / MANIFEST_NAME).read_text())
    lines = (cheap_run / STORE_NAME).read_text().splitlines(keepends=True)
    lines[1] = "{not json\n"
    (tmp_path / STORE_NAME).write_text("".join(lines))
    assert run(tmp_path, "--only", *CHEAP) == 2
    with pytest.raises(Exception, match="--fresh"):
        TaskStore(tmp_path)


def test_report_says_when_it_rewrites_an_unreadable_results_json(
    cheap_run: Path, tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    for name in (MANIFEST_NAME, STORE_NAME):
        (tmp_path / name).write_text((cheap_run / name).read_text())
    assert main(["report", str(tmp_path)]) == 0
    good = read(tmp_path, "world-crossing")
    target = tmp_path / "results" / "world-crossing" / "seed-0" / "results.json"
    target.write_text("{torn")
    capsys.readouterr()
    assert main(["report", str(tmp_path)]) == 0
    out = capsys.readouterr().out
    assert f"{target}: could not be read; written anew from the task store" in out
    assert read(tmp_path, "world-crossing") == good
    assert main(["report", str(tmp_path)]) == 0
    assert "could not be read" not in capsys.readouterr().out  # a good file is no news


def test_other_version_is_refused_until_fresh(
    cheap_run: Path, tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    manifest = json.loads((cheap_run / MANIFEST_NAME).read_text())
    manifest["vicarious_version"] = "0.0.0-other"
    (tmp_path / MANIFEST_NAME).write_text(json.dumps(manifest))
    (tmp_path / STORE_NAME).write_text((cheap_run / STORE_NAME).read_text())
    assert run(tmp_path, "--only", "world-crossing") == 2
    err = capsys.readouterr().err
    assert "0.0.0-other" in err and "--fresh" in err
    assert run(tmp_path, "--only", "world-crossing", "--fresh") == 0
    assert read(tmp_path, "world-crossing") == read(cheap_run, "world-crossing")
    assert "negative-signal" not in json.loads((tmp_path / MANIFEST_NAME).read_text())["runs"]


def test_other_config_is_refused(
    cheap_run: Path, tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    for name in (MANIFEST_NAME, STORE_NAME):
        (tmp_path / name).write_text((cheap_run / name).read_text())
    # Without --quick the world-crossing config differs: never mix the two.
    status = main(
        ["reproduce", "--no-progress", "--out", str(tmp_path), "--only", "world-crossing"]
    )
    assert status == 2
    err = capsys.readouterr().err
    assert "world-crossing" in err and "quick" in err and "--fresh" in err


def test_store_without_manifest_is_refused(tmp_path: Path) -> None:
    (tmp_path / STORE_NAME).write_text("")
    assert run(tmp_path, "--only", "world-crossing") == 2


def test_bad_numbers_are_refused(tmp_path: Path) -> None:
    assert run(tmp_path, "--only", "world-crossing", "--seeds", "0") == 2
    assert run(tmp_path, "--only", "world-crossing", "--jobs", "0") == 2
    assert run(tmp_path, "--only", "world-crossing", "--scheduler", "tcp://x:1") == 2
    # Refused before anything is written: no store is started for a run that cannot run.
    assert not any(tmp_path.iterdir())


def test_report_of_an_empty_directory_is_refused(tmp_path: Path) -> None:
    assert main(["report", str(tmp_path)]) == 2
