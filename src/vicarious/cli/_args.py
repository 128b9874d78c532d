"""Argument types shared by the commands."""

from __future__ import annotations

import argparse
import dataclasses
import json
import typing

from vicarious.errors import ConfigError

__all__ = ["config_setting", "seed"]


def seed(text: str) -> int:
    """A seed: a whole number ≥ 0 (numpy's SeedSequence takes no other)."""
    try:
        value = int(text)
    except ValueError:
        raise argparse.ArgumentTypeError(
            f"a seed must be a whole number ≥ 0, got {text!r}"
        ) from None
    if value < 0:
        raise argparse.ArgumentTypeError(f"a seed must be a whole number ≥ 0, got {value}")
    return value


_KINDS = {"bool": "true or false", "int": "an integer", "float": "a number", "tuple": "a JSON list"}


def _field_kind(config_type: type, name: str, default: object) -> type:
    """The type a ``--set`` value must have: the default's, or, for a default of None,
    the annotation's other member (``compare_vote: str | None = None`` takes a str)."""
    if default is not None:
        return type(default)
    hint = typing.get_type_hints(config_type)[name]
    members = [typing.get_origin(t) or t for t in typing.get_args(hint) if t is not type(None)]
    return members[0] if len(members) == 1 and isinstance(members[0], type) else type(None)


def config_setting(where: str, config_type: type, item: str) -> tuple[str, object]:
    """``--set NAME=VALUE`` as a field of ``config_type`` and a value of the field's type.

    Raises:
        ConfigError: naming ``where`` (the command) for a malformed item, an unknown
            field or a value of the wrong type.
    """
    name, sep, text = item.partition("=")
    if not sep or not name:
        raise ConfigError(f"{where}: --set takes NAME=VALUE, got {item!r}")
    fields = {f.name: f for f in dataclasses.fields(config_type)}
    if name not in fields:
        raise ConfigError(f"{where}: unknown config field {name!r}; known: {sorted(fields)}")
    default = fields[name].default
    if text in ("none", "null") and "None" in str(fields[name].type):
        return name, None  # an optional field (e.g. beside=none): leave it unset
    kind = _field_kind(config_type, name, default)
    try:
        value: object = json.loads(text)
    except json.JSONDecodeError:
        value = text
    if kind is bool:
        ok = isinstance(value, bool)
    elif kind is int:
        ok = isinstance(value, int) and not isinstance(value, bool)
    elif kind is float:
        ok = isinstance(value, int | float) and not isinstance(value, bool)
        value = float(value) if ok else value  # type: ignore[arg-type]
    elif kind is str:
        ok, value = True, text
    elif kind is tuple:
        ok = isinstance(value, list)
        value = tuple(value) if ok else value  # type: ignore[arg-type]
    else:
        ok = False
    if not ok:
        needs = _KINDS.get(kind.__name__, kind.__name__)
        raise ConfigError(f"{where}: --set {name} needs {needs}, got {text!r}")
    return name, value
