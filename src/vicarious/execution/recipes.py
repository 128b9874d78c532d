"""Recipes: an imitator described whole, in one frozen value, and the few that matter.

A ``Recipe`` joins what the imitator learns from its demonstrations
(``ObserveOptions``), what runs around each step's module (``StepRules``), what it
perceives (``SensorOptions``) and when it gives a step up (``Timing``). Each part checks
itself when made. ``RECIPES`` names the imitators the experiments run; spec §10's three
per task (``IMITATORS``) are

- *as written*: ``faithful`` (CH §4.4's planning) and ``faithful-wall`` (§4.3's wall),
  every part at the paper's or spec's value;
- *CH, completed*: ``ch-completed`` and ``ch-completed-wall``, as written with the
  fewest further ``[P]`` choices (``parts``) that were measured to reach the paper's
  result; the one the paper's claims are judged on (``JUDGED``);
- *ours*: ``ch-plans`` and ``improved-wall``, ``[B]`` mechanisms included.

``improved`` runs beside them. A variation of a recipe is a mapping ``{"part.field":
value}`` (``Recipe.changed``, ``vicarious imitate --set observe.replay=3``); ``ablate``
puts one part back as written.
"""

from __future__ import annotations

import dataclasses
import json
from collections.abc import Iterable, Mapping, Sequence
from dataclasses import dataclass
from typing import Any

from vicarious.demonstration import Trace
from vicarious.errors import ConfigError
from vicarious.execution.ch_task import COLOURS
from vicarious.execution.imitator import MAX_TIME, Imitator
from vicarious.execution.inputs import ColourSensor, ModuleSensor, WallSensor
from vicarious.execution.monitor import CH_TIMING, Timing
from vicarious.execution.observe import Observed, ObserveOptions, Perceive, observe
from vicarious.execution.parts import PartKind, kind_of
from vicarious.execution.sequence import WALL_RULES
from vicarious.execution.step import CH_RULES, StepRules
from vicarious.perception import (
    conditions,
    conditions_with_hand,
    reach_conditions,
    wall_conditions,
)
from vicarious.reactive import ALPHA
from vicarious.world import World

__all__ = [
    "COUPLED",
    "IMITATORS",
    "JUDGED",
    "PARTS",
    "RECIPES",
    "ROLES",
    "TASKS",
    "Recipe",
    "SensorOptions",
    "ablate",
    "parse_change",
    "recipe_named",
]

#: The tasks a recipe is made for: CH §4.4's planning and CH §4.3's wall.
TASKS = ("full-planning", "wall-building")
#: The parts of a recipe, as ``--set PART.FIELD=VALUE`` names them.
PARTS = ("observe", "rules", "sensors", "timing")


@dataclass(frozen=True)
class SensorOptions:
    """What the imitator perceives beyond CH's sensors; all off is CH (§3.2, Figure 6).

    Attributes:
        sides: The modules also read on which side of "dead ahead" an object in front
            lies (``ColourSensor(sides=True)``, ``WallSensor(sides=True)``).
        nearest: Wall only: the modules read the nearest loose block alone instead of
            every loose block (``WallSensor(nearest=True)``).
        reach: Planning only: the imitator perceives which objects are within the
            claw's reach, as a module input (``ColourSensor(reach=True)``) and, while it
            holds a block, as conditions ``Reach-X`` (``perception.reach_conditions``).
        hand_empty: Planning only: the imitator also perceives ``Hand-Empty``
            (``perception.conditions_with_hand``), so that its operators learn whether a
            step needs an empty gripper.
        graded: The modules' directions read 1 − d/R for the nearest object rather
            than its presence alone (``module_input(graded=True)``), as the
            vicarious-learning task's graded sectors do.
    """

    sides: bool = False
    nearest: bool = False
    reach: bool = False
    hand_empty: bool = False
    graded: bool = False


_CH_OBSERVE = ObserveOptions()
_CH_SENSORS = SensorOptions()


@dataclass(frozen=True)
class Recipe:
    """One imitator, whole: its name, the task it was made for, and its four parts.

    Raises:
        ConfigError: for an unknown task or a sensor option the task's sensors lack.
    """

    name: str
    summary: str
    task: str = "full-planning"
    observe: ObserveOptions = _CH_OBSERVE
    rules: StepRules = CH_RULES
    sensors: SensorOptions = _CH_SENSORS
    timing: Timing = CH_TIMING

    def __post_init__(self) -> None:
        if self.task not in TASKS:
            raise ConfigError(
                f"recipe {self.name!r}: task must be one of {TASKS}, got {self.task!r}"
            )
        wall = self.task == "wall-building"
        if not wall and self.rules.success != "effects":
            raise ConfigError(
                f"recipe {self.name!r}: a planned step waits for all its effects (CH §3.6); "
                f"rules.success={self.rules.success!r} is for wall-building"
            )
        if not wall and self.rules.resume != "start":
            raise ConfigError(
                f"recipe {self.name!r}: the planning imitator plans again after a failure; "
                f"rules.resume={self.rules.resume!r} is for wall-building"
            )
        for option, planning_only in (("nearest", False), ("reach", True), ("hand_empty", True)):
            if getattr(self.sensors, option) and planning_only == wall:
                where = "full-planning" if planning_only else "wall-building"
                raise ConfigError(
                    f"recipe {self.name!r}: sensors.{option} is for {where}, not {self.task}"
                )

    def changed(self, changes: Mapping[str, object], name: str | None = None) -> Recipe:
        """This recipe with ``{"part.field": value}`` set, named ``name`` (default: its own).

        Raises:
            ConfigError: naming the change at fault: an unknown part or field, a value
                of the wrong type, or one its part rejects.
        """
        parts: dict[str, dict[str, object]] = {}
        for key, value in changes.items():
            part, field = _split(key)
            parts.setdefault(part, {})[field] = _typed(key, _default_of(part, field), value)
        replaced = {
            part: dataclasses.replace(getattr(self, part), **fields)
            for part, fields in parts.items()
        }
        return dataclasses.replace(self, name=self.name if name is None else name, **replaced)

    def sensor(self) -> ModuleSensor:
        """The modules' sensor on the recipe's task (CH §3.2's input, with ``sensors``)."""
        s = self.sensors
        if self.task == "wall-building":
            return WallSensor(sides=s.sides, nearest=s.nearest, graded=s.graded)
        return ColourSensor(COLOURS, sides=s.sides, reach=s.reach, graded=s.graded)

    def perceive(self) -> Perceive:
        """The conditions the imitator perceives on its task (Figure 6's, with ``sensors``)."""
        if self.task == "wall-building":
            return wall_conditions
        base = conditions_with_hand if self.sensors.hand_empty else conditions
        if not self.sensors.reach:
            return base

        def with_reach(world: World, robot: int) -> frozenset[str]:
            return base(world, robot) | reach_conditions(world, robot)

        return with_reach

    def observed(
        self,
        traces: Sequence[Trace],
        seed: int,
        *,
        options: ObserveOptions | None = None,
    ) -> Observed:
        """What this imitator takes from ``traces`` (``observe`` with its sensor, its
        perception and ``options``, default its own ``observe`` part).

        Planning reads the conditions the traces recorded (Figure 6's) unless the
        recipe perceives more; the wall always reads its own descriptives.
        """
        beyond = self.sensors.hand_empty or self.sensors.reach
        wall = self.task == "wall-building"
        return observe(
            traces,
            self.sensor(),
            seed,
            perceive=self.perceive() if wall or beyond else None,
            options=self.observe if options is None else options,
        )

    def imitator(
        self, observed: Observed, goal: frozenset[str], *, max_time: float = MAX_TIME
    ) -> Imitator:
        """The planning imitator of this recipe, with ``observed``'s operators and modules.

        Raises:
            ConfigError: for a recipe made for the wall (the sequence imitator's).
        """
        if self.task != "full-planning":
            raise ConfigError(f"recipe {self.name!r}: the planning imitator is for full-planning")
        return Imitator(
            observed,
            goal,
            timing=self.timing,
            max_time=max_time,
            perceive=self.perceive(),
            rules=self.rules,
        )

    def beyond_paper(self) -> dict[str, object]:
        """``{"part.field": value}`` for every part that differs from CH's on the task."""
        ch = RECIPES[IMITATORS[self.task]["as written"]]
        return {
            f"{part}.{f.name}": getattr(getattr(self, part), f.name)
            for part in PARTS
            for f in dataclasses.fields(getattr(self, part))
            if getattr(getattr(self, part), f.name) != getattr(getattr(ch, part), f.name)
        }

    def departures(self) -> dict[str, PartKind]:
        """``beyond_paper``'s parts with their standing: ``[P]`` or ``[B]`` (``parts``)."""
        return {field: kind_of(field, value) for field, value in self.beyond_paper().items()}

    def to_json(self) -> dict[str, Any]:
        """The recipe as a JSON-ready dict: its name, task and every part's fields."""
        out: dict[str, Any] = {"name": self.name, "task": self.task}
        out.update({part: dataclasses.asdict(getattr(self, part)) for part in PARTS})
        return out


#: Fields that go out with another in an ablation: safe exploration works through the
#: guard, and replay across siblings is replay.
COUPLED: dict[str, tuple[str, ...]] = {
    "rules.guard": ("rules.safe_exploration",),
    "observe.replay": ("observe.cross_replay",),
}


def ablate(recipe: Recipe, field: str) -> Recipe:
    """``recipe`` with ``field`` (``"part.field"``) and those ``COUPLED`` to it as CH has
    them on the recipe's task, named ``{recipe}-ch-{field}``.

    Raises:
        ConfigError: for an unknown field, or one that is already CH's.
    """
    ch = RECIPES[IMITATORS[recipe.task]["as written"]]
    fields = (field, *COUPLED.get(field, ()))
    for key in fields:
        _default_of(*_split(key))
    part, name = _split(field)
    if getattr(getattr(recipe, part), name) == getattr(getattr(ch, part), name):
        raise ConfigError(f"ablate: {recipe.name}'s {field} is CH's already")
    values = {key: getattr(getattr(ch, p), n) for key in fields for p, n in [_split(key)]}
    return recipe.changed(values, name=f"{recipe.name}-ch-{name.replace('_', '-')}")


def parse_change(text: str, where: str = "recipe") -> tuple[str, object]:
    """``PART.FIELD=VALUE`` as a recipe change: the key and the value of the field's type.

    Raises:
        ConfigError: naming ``where`` for a malformed item, an unknown part or field, or
            a value of the wrong type.
    """
    key, sep, raw = text.partition("=")
    if not sep:
        raise ConfigError(f"{where}: a recipe change is PART.FIELD=VALUE, got {text!r}")
    default = _default_of(*_split(key))
    try:
        value: object = json.loads(raw)
    except json.JSONDecodeError:
        value = raw
    if isinstance(default, str):
        value = raw
    return key, _typed(key, default, value)


def recipe_named(name: str, changes: Iterable[str] = ()) -> Recipe:
    """The recipe ``name`` of ``RECIPES`` with ``changes`` (``PART.FIELD=VALUE`` each) set.

    Raises:
        ConfigError: for an unknown name or a bad change.
    """
    if name not in RECIPES:
        raise ConfigError(f"unknown recipe {name!r}; known: {sorted(RECIPES)}")
    return RECIPES[name].changed(dict(parse_change(c, f"recipe {name}") for c in changes))


def _split(key: str) -> tuple[str, str]:
    part, dot, field = key.partition(".")
    if not dot or part not in PARTS:
        raise ConfigError(f"recipe: {key!r} is not PART.FIELD with PART one of {PARTS}")
    return part, field


_PART_TYPES: dict[str, type] = {
    "observe": ObserveOptions,
    "rules": StepRules,
    "sensors": SensorOptions,
    "timing": Timing,
}


def _default_of(part: str, field: str) -> object:
    fields = {f.name: f.default for f in dataclasses.fields(_PART_TYPES[part])}
    if field not in fields:
        raise ConfigError(f"recipe: {part} has no field {field!r}; known: {sorted(fields)}")
    return fields[field]


def _typed(key: str, default: object, value: object) -> object:
    """``value`` as the type of ``default``, or ConfigError naming ``key``."""
    if isinstance(default, bool):
        ok = isinstance(value, bool)
    elif isinstance(default, int):
        ok = isinstance(value, int) and not isinstance(value, bool)
    elif isinstance(default, float):
        ok = isinstance(value, int | float) and not isinstance(value, bool)
        value = float(value) if ok else value  # type: ignore[arg-type]
    else:
        ok = isinstance(value, str)
    if not ok:
        raise ConfigError(f"recipe: {key} takes a {type(default).__name__}, got {value!r}")
    return value


_IMPROVED = Recipe(
    "improved",
    "the gripper's load guarded, no random grasp or release while carrying",
    rules=StepRules(guard="gripper", safe_exploration=True),
)
#: ``ch-plans``'s timeout: every attempt gets this long, however many effects come true
#: (chosen on root seeds 1000-1004 among 1200, 1600, 2400 and 3600 s: docs/decisions/ours.md).
CH_PLANS_T0 = 1600.0

#: The imitators that matter, by name (docs/execution.md has the table; the evidence for
#: each part beyond the paper is in docs/decisions/).
RECIPES: dict[str, Recipe] = {
    "faithful": Recipe("faithful", "CH's imitator for planning (§3, §4.4)"),
    "faithful-wall": Recipe(
        "faithful-wall", "CH's imitator for the wall (§4.3)", "wall-building", rules=WALL_RULES
    ),
    "improved": _IMPROVED,
    "improved-wall": Recipe(
        "improved-wall",
        "replay, shaping, the goal waited for and read, the gripper's load guarded, the "
        "reflex, the nearest block read alone",
        "wall-building",
        observe=ObserveOptions(
            replay=10,
            cross_replay=5,
            shaping=1.0,
            inputs="goal",
            gamma=0.95,
            alpha=ALPHA / 2,
        ),
        rules=StepRules(
            stop_early=True,
            guard="gripper",
            safe_exploration=True,
            reflex=True,
            greedy_for=10.0,
            success="goal",
        ),
        sensors=SensorOptions(sides=True, nearest=True),
    ),
    "ch-plans": dataclasses.replace(
        _IMPROVED.changed(
            {
                "sensors.hand_empty": True,
                "sensors.reach": True,
                "observe.effectors": "gripper-steps",
                "observe.negative_preconditions": True,
                "observe.gripper_replay": 10,
                "rules.undo_wrong_grasp": True,
                "rules.reflex": True,
                "timing.t0": CH_PLANS_T0,
                "timing.rho": 1.0,
            }
        ),
        name="ch-plans",
        summary="the improved recipe, and what makes CH §4.4's plans",
    ),
}
# Spec §10's CH, completed: as written and the [P] parts chosen by forward selection on
# root seeds 1000-1004 (docs/decisions/ch-completed.md).
RECIPES["ch-completed"] = Recipe(
    "ch-completed",
    "CH's imitator for planning, completed with [P] choices only: graded sectors, the "
    "front's sides",
    sensors=SensorOptions(sides=True, graded=True),
)
RECIPES["ch-completed-wall"] = Recipe(
    "ch-completed-wall",
    "CH's imitator for the wall, completed with [P] choices only: the gripper in the "
    "steps that worked it, graded sectors, a step waits for what it changes",
    "wall-building",
    observe=ObserveOptions(effectors="gripper-steps"),
    rules=dataclasses.replace(WALL_RULES, success="changes"),
    sensors=SensorOptions(graded=True),
)

#: Spec §10's three imitators, in the report's order.
ROLES = ("as written", "CH, completed", "ours")
#: Each task's three imitators by role (``ROLES``), as recipe names.
IMITATORS: dict[str, dict[str, str]] = {
    "full-planning": {
        "as written": "faithful",
        "CH, completed": "ch-completed",
        "ours": "ch-plans",
    },
    "wall-building": {
        "as written": "faithful-wall",
        "CH, completed": "ch-completed-wall",
        "ours": "improved-wall",
    },
}
#: The imitator each task's claims are judged on: CH, completed (spec §10).
JUDGED = {task: roles["CH, completed"] for task, roles in IMITATORS.items()}
