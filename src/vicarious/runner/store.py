"""The task store of a reproduction: one JSON line per finished task, appended and synced.

A line is written whole, flushed and fsync'ed before the next task is counted done, so
a run killed at any moment loses at most the task in flight. A torn last line (the
write the kill interrupted) is dropped on open and its task is redone; a corrupt line
elsewhere means the file was edited or mixed, and is refused.
"""

from __future__ import annotations

import json
import os
from pathlib import Path
from typing import Any

from vicarious.errors import DataError
from vicarious.runner.results import to_json

__all__ = ["STORE_NAME", "STORE_VERSION", "TaskStore"]

#: File name of the store inside the output directory.
STORE_NAME = "tasks.jsonl"
#: Version of a store line's layout.
STORE_VERSION = 1

Ident = tuple[str, int, str, int]
_FIELDS = ("experiment", "root_seed", "condition", "seed", "record")


def _ident(line: dict[str, Any]) -> Ident:
    return (
        str(line["experiment"]),
        int(line["root_seed"]),
        str(line["condition"]),
        int(line["seed"]),
    )


class TaskStore:
    """The finished tasks of one output directory.

    Attributes:
        path: The JSON-lines file.
        done: Finished tasks by (experiment, root seed, condition, seed): record and seconds.
        warnings: What opening the store repaired (a torn last line), for the user.
    """

    def __init__(self, directory: Path) -> None:
        self.path = directory / STORE_NAME
        self.done: dict[Ident, tuple[dict[str, Any], float]] = {}
        self.warnings: list[str] = []
        if self.path.exists():
            self._load()

    def _load(self) -> None:
        data = self.path.read_bytes()
        lines = data.split(b"\n")
        offset = 0
        for number, raw in enumerate(lines, start=1):
            last = number == len(lines) or (number == len(lines) - 1 and lines[-1] == b"")
            if raw.strip() == b"":
                offset += len(raw) + 1
                continue
            try:
                line = json.loads(raw)
                if not isinstance(line, dict) or any(f not in line for f in _FIELDS):
                    raise ValueError("missing fields")
                ident = _ident(line)
                complete = number < len(lines)  # a newline follows it
            except ValueError as exc:
                if not last:
                    raise DataError(
                        f"{self.path}: line {number} is corrupt ({exc}) and is not the last "
                        "line, so it is not an interrupted write; start over with "
                        "`vicarious reproduce --fresh`"
                    ) from exc
                complete = False
                ident = None
            if not complete:
                # The write a kill interrupted: cut it off so the next append starts clean.
                self.warnings.append(
                    f"{self.path.name}: line {number} was half-written (an interrupted run); "
                    "skipped it, its task will be redone"
                )
                with open(self.path, "r+b") as handle:
                    handle.truncate(offset)
                    os.fsync(handle.fileno())
                return
            assert ident is not None
            # A task finished twice (two runs at once) gives the same record: keep the first.
            self.done.setdefault(ident, (line["record"], float(line.get("seconds", 0.0))))
            offset += len(raw) + 1

    def append(self, ident: Ident, record: dict[str, Any], seconds: float) -> None:
        """Append one finished task as a whole line, flushed and synced to disk."""
        experiment, root_seed, condition, seed = ident
        line = {
            "store_version": STORE_VERSION,
            "experiment": experiment,
            "root_seed": root_seed,
            "condition": condition,
            "seed": seed,
            "seconds": round(seconds, 3),
            "record": to_json(record),
        }
        text = json.dumps(line, sort_keys=True, allow_nan=False) + "\n"
        self.path.parent.mkdir(parents=True, exist_ok=True)
        with open(self.path, "a", encoding="utf-8") as handle:
            handle.write(text)
            handle.flush()
            os.fsync(handle.fileno())
        # Keep what a reload would give, so a resumed run collects the very same values.
        self.done.setdefault(ident, (json.loads(text)["record"], float(line["seconds"])))
