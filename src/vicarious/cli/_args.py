"""Argument types shared by the commands."""

from __future__ import annotations

import argparse
import os
import typing
from pathlib import Path

from vicarious.errors import ConfigError

__all__ = ["config_setting", "output_dir", "output_file", "seed"]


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


def _writable_place(path: Path, text: str) -> None:
    """Raise ``ArgumentTypeError`` unless the nearest of ``path`` and its ancestors that
    exists is a folder this process may write into (so ``path`` can be made there)."""
    here = path.absolute()
    for place in (here, *here.parents):
        if place.exists():
            if not place.is_dir():
                raise argparse.ArgumentTypeError(f"{text!r}: {str(place)!r} is a file")
            if not os.access(place, os.W_OK | os.X_OK):
                raise argparse.ArgumentTypeError(f"{text!r}: cannot write in {str(place)!r}")
            return


def output_file(text: str) -> Path:
    """A file to write: checked when the command line is read, before any work.

    Not an existing folder, and in a place that can be made and written.
    """
    path = Path(text)
    if path.is_dir():
        raise argparse.ArgumentTypeError(f"{text!r} is a folder; give the file to write")
    if path.exists() and not os.access(path, os.W_OK):
        raise argparse.ArgumentTypeError(f"{text!r} cannot be written")
    _writable_place(path.parent, text)
    return path


def output_dir(text: str) -> Path:
    """A folder to write into: checked when the command line is read, before any work.

    Not an existing file, and either writable or in a place where it can be made.
    """
    path = Path(text)
    if path.exists() and not path.is_dir():
        raise argparse.ArgumentTypeError(f"{text!r} is a file; give a folder to write into")
    _writable_place(path, text)
    return path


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
    # Here, not at the top: the commands without --set (plan, show) start without them.
    import dataclasses  # noqa: PLC0415
    import json  # noqa: PLC0415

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
