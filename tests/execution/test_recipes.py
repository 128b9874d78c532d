"""Recipes: each part checks itself, changes are typed, ablations put one part back as CH has it."""

from __future__ import annotations

from pathlib import Path

import pytest

from vicarious.errors import ConfigError
from vicarious.execution import ColourSensor, WallSensor
from vicarious.execution.parts import kind_of
from vicarious.execution.recipes import (
    IMITATORS,
    JUDGED,
    RECIPES,
    ROLES,
    Recipe,
    SensorOptions,
    ablate,
    parse_change,
    recipe_named,
)
from vicarious.perception import conditions, wall_conditions
from vicarious.reactive import ALPHA


def test_the_faithful_recipes_are_chs_on_each_task() -> None:
    assert RECIPES["faithful"].beyond_paper() == {}
    assert RECIPES["faithful-wall"].beyond_paper() == {}
    # The wall's drive primitives stop as the effects come true: CH's on that task.
    assert RECIPES["faithful-wall"].rules.stop_early
    assert not RECIPES["faithful"].rules.stop_early
    assert RECIPES["improved"].beyond_paper() == {
        "rules.guard": "gripper",
        "rules.safe_exploration": True,
    }
    planned = RECIPES["ch-plans"].beyond_paper()
    assert planned["timing.t0"] == 1600.0 and planned["timing.rho"] == 1.0
    assert planned["rules.guard"] == "gripper"  # the improved recipe's parts stay
    assert {r.task for r in RECIPES.values()} == {"full-planning", "wall-building"}
    assert all(name == r.name for name, r in RECIPES.items())


def test_a_recipe_builds_its_tasks_sensor_and_perception() -> None:
    planning = RECIPES["ch-plans"]
    sensor = planning.sensor()
    assert isinstance(sensor, ColourSensor) and sensor.reach and not sensor.sides
    assert planning.perceive() is not conditions  # Hand-Empty and Reach-X besides
    assert RECIPES["faithful"].perceive() is conditions
    wall = RECIPES["improved-wall"]
    assert isinstance(wall.sensor(), WallSensor) and wall.sensor().sides
    assert wall.perceive() is wall_conditions


def test_changes_are_typed_and_every_bad_one_is_named() -> None:
    assert parse_change("observe.replay=3") == ("observe.replay", 3)
    assert parse_change("observe.alpha=1") == ("observe.alpha", 1.0)
    assert parse_change("rules.guard=gripper") == ("rules.guard", "gripper")
    assert parse_change("sensors.sides=true") == ("sensors.sides", True)
    changed = recipe_named("faithful", ["timing.t0=300", "rules.reflex=true"])
    assert changed.timing.t0 == 300.0 and changed.rules.reflex and changed.name == "faithful"
    assert RECIPES["faithful"].timing.t0 == 600.0  # the registry's recipe is untouched
    for bad, message in (
        ("replay=3", "not PART.FIELD"),
        ("observe.replays=3", "observe has no field 'replays'"),
        ("observe.replay=many", "observe.replay takes a int"),
        ("rules.reflex=1", "rules.reflex takes a bool"),
        ("observe.replay", "PART.FIELD=VALUE"),
        ("rules.guard=sometimes", "guard must be one of"),
        ("timing.t0=-1", "t0 must be a positive number"),
        ("observe.priming=telepathy", "priming must be one of"),
    ):
        with pytest.raises(ConfigError, match=message):
            recipe_named("faithful", [bad])
    with pytest.raises(ConfigError, match="unknown recipe 'best'"):
        recipe_named("best")


def test_sensor_options_belong_to_their_task() -> None:
    with pytest.raises(ConfigError, match=r"sensors\.nearest is for wall-building"):
        Recipe("x", "", sensors=SensorOptions(nearest=True))
    with pytest.raises(ConfigError, match=r"sensors\.reach is for full-planning"):
        Recipe("x", "", "wall-building", sensors=SensorOptions(reach=True))
    with pytest.raises(ConfigError, match="task must be one of"):
        Recipe("x", "", "juggling")
    with pytest.raises(ConfigError, match="waits for all its effects"):
        recipe_named("faithful", ["rules.success=goal"])


def test_ablate_puts_one_part_back_with_the_parts_that_work_through_it() -> None:
    improved = RECIPES["improved-wall"]
    no_alpha = ablate(improved, "observe.alpha")
    assert no_alpha.name == "improved-wall-ch-alpha"
    assert no_alpha.observe.alpha == ALPHA and improved.observe.alpha == ALPHA / 2
    assert no_alpha.observe.replay == improved.observe.replay  # nothing else moves
    no_guard = ablate(improved, "rules.guard")
    assert no_guard.rules.guard == "off" and not no_guard.rules.safe_exploration
    named = ablate(improved, "observe.inputs")
    assert named.observe.inputs == "named" and improved.observe.inputs == "goal"
    assert named.observe.cross_replay == improved.observe.cross_replay
    no_replay = ablate(improved, "observe.replay")
    assert no_replay.observe.replay == 0 and no_replay.observe.cross_replay == 0
    # Put back as CH has it on the wall: drive primitives still stop early.
    assert ablate(improved, "rules.reflex").rules.stop_early
    with pytest.raises(ConfigError, match="CH's already"):
        ablate(improved, "rules.stop_early")
    with pytest.raises(ConfigError, match="no field"):
        ablate(improved, "rules.patience")


def test_a_recipe_is_json_ready() -> None:
    doc = RECIPES["improved-wall"].to_json()
    assert doc["name"] == "improved-wall" and doc["task"] == "wall-building"
    assert doc["observe"]["replay"] == 10 and doc["rules"]["guard"] == "gripper"
    assert set(doc) == {"name", "task", "observe", "rules", "sensors", "timing"}


def test_the_docs_table_names_every_recipe_and_every_part() -> None:
    # docs/execution.md describes each recipe and each part.field; a new one must be added.
    docs = (Path(__file__).resolve().parents[2] / "docs" / "execution.md").read_text()
    for name in RECIPES:
        assert f"| `{name}` |" in docs, name
    for part, fields in RECIPES["faithful"].to_json().items():
        if isinstance(fields, dict):
            for field in fields:
                assert f"`{part}.{field}`" in docs, f"{part}.{field}"


def test_every_part_has_a_standing_and_ch_completed_has_p_parts_only() -> None:
    # Spec §10: CH, completed is as written plus [P] choices only; ours may go beyond.
    for part, fields in RECIPES["faithful"].to_json().items():
        if isinstance(fields, dict):
            for field in fields:
                assert kind_of(f"{part}.{field}", None).kind in ("P", "B")
    for task, roles in IMITATORS.items():
        assert set(roles) == set(ROLES)
        assert RECIPES[roles["as written"]].departures() == {}
        completed = RECIPES[roles["CH, completed"]]
        assert completed.task == task and JUDGED[task] == completed.name
        assert all(k.kind == "P" for k in completed.departures().values()), completed.name
    # The timeout must shrink as effects come true (CH §3.6): rho = 1 is beyond the paper.
    assert kind_of("timing.rho", 1.0).kind == "B" and kind_of("timing.rho", 0.9).kind == "P"
    assert kind_of("observe.inputs", "goal").kind == "B"
    with pytest.raises(ConfigError, match="no part 'rules\\.patience'"):
        kind_of("rules.patience", 1)
