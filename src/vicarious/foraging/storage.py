"""Experience files on disk: one Parquet file per training episode, self-describing metadata."""

from __future__ import annotations

import json
from pathlib import Path
from typing import Any

import numpy as np
import pyarrow as pa
import pyarrow.parquet as pq

from vicarious.behaviours import Behaviour
from vicarious.errors import DataError
from vicarious.fileio import atomic_path
from vicarious.foraging.experience import VECTOR_NAMES, ExperienceFile
from vicarious.perception import StateVariant

__all__ = ["EXPERIENCE_FORMAT_VERSION", "load_experience", "load_experience_dir", "save_experience"]

#: Version of the experience-file layout.
EXPERIENCE_FORMAT_VERSION = 1
_META_KEY = b"vicarious.experience"


def save_experience(experience: ExperienceFile, path: str | Path) -> Path:
    """Write ``experience`` to a Parquet file (atomically): 8 vector columns and ``behaviour``.

    The file's schema metadata holds the format version, the variant, the setup, whether
    the episode is complete and filtered, the seed, and the vocabularies.
    """
    target = Path(path)
    names = VECTOR_NAMES[experience.variant]
    columns: dict[str, Any] = {n: experience.vectors[:, k] for k, n in enumerate(names)}
    columns["behaviour"] = pa.array(
        [Behaviour(int(b)).name for b in experience.behaviours], type=pa.string()
    )
    meta = {
        "format_version": EXPERIENCE_FORMAT_VERSION,
        "variant": experience.variant.value,
        "setup": experience.setup,
        "complete": experience.complete,
        "filtered": experience.filtered,
        "seed": experience.seed,
        "vector_names": list(names),
        "behaviours": [b.name for b in Behaviour],
    }
    table = pa.table(columns).replace_schema_metadata({_META_KEY: json.dumps(meta).encode()})
    with atomic_path(target) as tmp:
        pq.write_table(table, tmp)
    return target


def load_experience(path: str | Path) -> ExperienceFile:
    """Read an experience file, checking its metadata, columns and values.

    Raises:
        DataError: naming the file and the first problem (unreadable, other format
            version, unknown variant or behaviour, missing column, NaN).
    """
    source = Path(path)
    try:
        table = pq.read_table(source)
    except (OSError, pa.ArrowException) as exc:
        raise DataError(f"experience file {source}: cannot read it as Parquet ({exc})") from exc
    raw = (table.schema.metadata or {}).get(_META_KEY)
    if raw is None:
        raise DataError(f"experience file {source}: no vicarious metadata (not an experience file)")
    try:
        meta = json.loads(raw)
        version = meta["format_version"]
        variant = StateVariant(meta["variant"])
        setup, complete, seed = str(meta["setup"]), bool(meta["complete"]), int(meta["seed"])
        filtered = bool(meta.get("filtered", False))
    except (ValueError, KeyError, TypeError) as exc:
        raise DataError(f"experience file {source}: malformed metadata ({exc!r})") from exc
    if version != EXPERIENCE_FORMAT_VERSION:
        raise DataError(f"experience file {source}: format version {version} is not supported")
    names = VECTOR_NAMES[variant]
    missing = [n for n in (*names, "behaviour") if n not in table.column_names]
    if missing:
        raise DataError(f"experience file {source}: missing column(s) {', '.join(missing)}")
    try:
        vectors = np.column_stack([table.column(n).to_numpy().astype(np.float64) for n in names])
    except (pa.ArrowException, ValueError, TypeError) as exc:
        raise DataError(
            f"experience file {source}: a vector column is not numeric ({exc})"
        ) from exc
    lookup = {b.name: int(b) for b in Behaviour}
    labels = table.column("behaviour").to_pylist()
    codes = np.empty(len(labels), dtype=np.int8)
    for row, label in enumerate(labels):
        if label not in lookup:
            raise DataError(f"experience file {source}: row {row} has unknown behaviour {label!r}")
        codes[row] = lookup[label]
    return ExperienceFile(vectors, codes, variant, setup, complete, seed, filtered, str(source))


def load_experience_dir(directory: str | Path) -> list[ExperienceFile]:
    """Every ``*.parquet`` experience file in ``directory``, in name order.

    Raises:
        DataError: if the directory holds none.
    """
    folder = Path(directory)
    files = sorted(folder.glob("*.parquet")) if folder.is_dir() else []
    if not files:
        raise DataError(f"{folder}: no experience files (*.parquet) found")
    return [load_experience(f) for f in files]
