"""Traces on disk, LeRobot-style: data/episode_NNNNNN.parquet plus meta/info.json (spec §4)."""

from __future__ import annotations

import json
from pathlib import Path
from typing import Any

import numpy as np
import numpy.typing as npt
import pyarrow as pa
import pyarrow.parquet as pq

from vicarious.demonstration.npzfile import (
    file_stamp,
    one_line,
    read_cache,
    trace_from,
    write_cache,
)
from vicarious.demonstration.schema import (
    CACHE_PATH,
    CONDITION_PREFIX,
    DATA_PATH,
    INFO_PATH,
    META_KEYS,
    Column,
    Meta,
    columns,
    features,
    parse_meta,
    trace_meta,
)
from vicarious.demonstration.trace import Trace
from vicarious.demonstration.validation import ARRAY_FIELDS, TraceError
from vicarious.errors import DataError
from vicarious.fileio import atomic_path

__all__ = ["load_trace", "save_trace", "trace_table"]

_ARROW_TYPES: dict[str, tuple[Any, ...]] = {
    "float64": (pa.float64(),),
    "int64": (pa.int64(),),
    "int16": (pa.int16(),),
    "int8": (pa.int8(),),
    "bool": (pa.bool_(),),
    "string": (pa.string(), pa.large_string()),
}
_INFO_EXTRA = ("data_path", "features")


def _paths(root: Path, episode_index: int) -> tuple[Path, Path, Path]:
    """The data, info and cache files of an episode in ``root``."""
    return (
        root / DATA_PATH.format(episode_index=episode_index),
        root / INFO_PATH,
        root / CACHE_PATH.format(episode_index=episode_index),
    )


def trace_table(trace: Trace) -> pa.Table:
    """The Parquet table of ``trace``: one row per frame, the columns of ``schema.columns``."""
    arrays = []
    cols = columns(trace.n_robots, trace.n_objects, trace.condition_names)
    for c in cols:
        if c.field == "":
            values: Any = np.full(len(trace), trace.episode_index, dtype=np.int64)
        elif c.field == "label":
            values = [trace.labels[k] for k in trace.label.tolist()]
        else:
            values = np.ascontiguousarray(getattr(trace, c.field)[(slice(None), *c.index)])
        arrays.append(pa.array(values, type=_ARROW_TYPES[c.dtype][0]))
    return pa.Table.from_arrays(arrays, names=[c.name for c in cols])


def _info(trace: Trace) -> dict[str, Any]:
    meta = trace_meta(trace)
    info = {k: meta[k] for k in META_KEYS if k != "world_config"}
    info["data_path"] = DATA_PATH
    info["features"] = features(columns(trace.n_robots, trace.n_objects, trace.condition_names))
    info["world_config"] = meta["world_config"]
    return info


def save_trace(trace: Trace, directory: str | Path) -> Path:
    """Write ``trace`` as ``DIR/data/episode_NNNNNN.parquet`` and ``DIR/meta/info.json``.

    Both files are written to temporary files first and renamed into place, so
    a failed save leaves an earlier save whole. A stale npz cache is removed.

    Args:
        trace: The episode.
        directory: The dataset directory (created if needed).

    Returns:
        The path of the Parquet file.

    Raises:
        DataError: if the files cannot be written.
    """
    root = Path(directory)
    data_file, info_file, cache_file = _paths(root, trace.episode_index)
    table = trace_table(trace)
    text = json.dumps(_info(trace), indent=2, allow_nan=False) + "\n"
    try:
        with atomic_path(data_file) as tmp_data, atomic_path(info_file) as tmp_info:
            pq.write_table(table, tmp_data, write_page_checksum=True)
            tmp_info.write_text(text, encoding="utf-8")
        cache_file.unlink(missing_ok=True)
    except OSError as exc:
        raise DataError(f"{root}: cannot save the trace ({one_line(exc)})") from exc
    return data_file


def _read_info(info_file: Path) -> tuple[Meta, tuple[Column, ...]]:
    if not info_file.is_file():
        raise DataError(f"{info_file}: missing (is this a trace directory?)")
    try:
        data = json.loads(info_file.read_text(encoding="utf-8"))
    except json.JSONDecodeError as exc:
        raise DataError(
            f"{info_file}: not valid JSON ({exc.msg} at line {exc.lineno} column {exc.colno})"
        ) from exc
    except (OSError, UnicodeDecodeError) as exc:
        raise DataError(f"{info_file}: cannot read ({one_line(exc)})") from exc
    where = str(info_file)
    meta = parse_meta(data, where, _INFO_EXTRA)
    if data["data_path"] != DATA_PATH:
        raise DataError(
            f"{where}: key 'data_path': expected {DATA_PATH!r}, got {data['data_path']!r}"
        )
    cols = columns(meta.n_robots, meta.n_objects, meta.condition_names)
    stored = data["features"]
    if not isinstance(stored, dict):
        raise DataError(f"{where}: key 'features': expected an object of columns")
    expected = features(cols)
    for name in stored:
        if name not in expected:
            raise DataError(f"{where}: key 'features': {_unknown_column(name)}")
    for name, spec in expected.items():
        if name not in stored:
            raise DataError(f"{where}: key 'features': column {name!r} is missing")
        if stored[name] != spec:
            raise DataError(
                f"{where}: key 'features': column {name!r} is {stored[name]!r}, expected {spec!r}"
            )
    return meta, cols


def _unknown_column(name: str) -> str:
    if name.startswith(CONDITION_PREFIX):
        condition = name[len(CONDITION_PREFIX) :]
        return f"column {name!r}: condition {condition!r} is not in vocabularies.conditions"
    return f"column {name!r} is not a column of this layout (robots, objects, conditions)"


def _read_table(data_file: Path, meta: Meta) -> pa.Table:
    if not data_file.is_file():
        raise DataError(
            f"{data_file}: missing ({INFO_PATH} describes episode {meta.episode_index})"
        )
    try:
        with pq.ParquetFile(data_file, page_checksum_verification=True) as pf:
            return pf.read()
    except (pa.ArrowException, OSError, ValueError) as exc:
        raise DataError(f"{data_file}: not a readable Parquet file ({one_line(exc)})") from exc


def _column_arrays(
    data_file: Path, table: pa.Table, meta: Meta, cols: tuple[Column, ...]
) -> dict[str, npt.NDArray[Any]]:
    """Each column as a numpy array, after checking names, types, nulls and NaNs."""
    names: list[str] = list(table.column_names)
    for k, name in enumerate(names):
        if name in names[:k]:
            raise DataError(f"{data_file}: column {name!r} appears twice")
        if name not in {c.name for c in cols}:
            raise DataError(f"{data_file}: {_unknown_column(name)} of {INFO_PATH}")
    rows = int(table.num_rows)
    if rows != meta.n_frames:
        raise DataError(
            f"{data_file}: {rows} rows, but {INFO_PATH} says n_frames is {meta.n_frames}"
        )
    out: dict[str, npt.NDArray[Any]] = {}
    for c in cols:
        if c.name not in names:
            raise DataError(f"{data_file}: column {c.name!r} is missing")
        column = table.column(c.name)
        if not any(column.type == t for t in _ARROW_TYPES[c.dtype]):
            raise DataError(
                f"{data_file}: column {c.name!r} has type {column.type}, expected {c.dtype}"
            )
        if column.null_count:
            row = int(np.argmax(np.asarray(column.is_null().to_numpy(zero_copy_only=False))))
            raise DataError(f"{data_file}: column {c.name!r} row {row}: missing value (null)")
        values: npt.NDArray[Any] = np.asarray(column.to_numpy())
        if c.dtype == "float64" and not np.all(np.isfinite(values)):
            row = int(np.argmax(~np.isfinite(values)))
            what = "NaN" if np.isnan(values[row]) else f"{values[row]} (not finite)"
            raise DataError(f"{data_file}: column {c.name!r} row {row}: {what}")
        out[c.name] = values
    return out


def _read_parquet(data_file: Path, meta: Meta, cols: tuple[Column, ...]) -> Trace:
    values = _column_arrays(data_file, _read_table(data_file, meta), meta, cols)
    wrong = values["episode_index"] != meta.episode_index
    if wrong.any():
        row = int(np.argmax(wrong))
        raise DataError(
            f"{data_file}: column 'episode_index' row {row}: {values['episode_index'][row]}, "
            f"but {INFO_PATH} says episode {meta.episode_index}"
        )
    index = {name: k for k, name in enumerate(meta.labels)}
    label = np.empty(meta.n_frames, dtype=np.int16)
    for t, name in enumerate(values["label"].tolist()):
        if name not in index:
            raise DataError(
                f"{data_file}: column 'label' row {t}: label {name!r} is not in "
                f"vocabularies.labels of {INFO_PATH}"
            )
        label[t] = index[name]
    dims = {"T": meta.n_frames, "n": meta.n_robots, "m": meta.n_objects}
    dims["K"] = len(meta.condition_names)
    arrays: dict[str, npt.NDArray[Any]] = {
        name: np.empty(tuple(dims[s] if isinstance(s, str) else s for s in shape), dtype=dtype)
        for name, dtype, shape in ARRAY_FIELDS
    }
    arrays["label"] = label
    for c in cols:
        if c.field not in ("", "label"):
            key: tuple[slice | int, ...] = (slice(None), *c.index)
            arrays[c.field][key] = values[c.name]
    try:
        return trace_from(meta, arrays)
    except TraceError as exc:
        column = {(c.field, c.index): c.name for c in cols}.get((exc.field, exc.index))
        if column is None or exc.row is None:
            raise DataError(f"{data_file}: {exc}") from exc
        raise DataError(f"{data_file}: column {column!r} row {exc.row}: {exc.reason}") from exc


def load_trace(directory: str | Path, *, cache: bool = True) -> Trace:
    """Read and validate an episode written by ``save_trace``.

    Args:
        directory: The dataset directory.
        cache: Use ``DIR/cache/episode_NNNNNN.npz`` when it is newer than, and was
            made from, the current data and info files; otherwise read the Parquet
            file and refresh the cache (silently skipped if it cannot be written).

    Raises:
        DataError: naming the file and the first problem: a missing or malformed
            info.json, an unreadable Parquet file, a missing, extra or mistyped
            column, a NaN or null, a label or condition outside the vocabulary,
            or dimensions that disagree with the data.
    """
    root = Path(directory)
    info_stamp = file_stamp(root / INFO_PATH)
    meta, cols = _read_info(root / INFO_PATH)
    data_file, info_file, cache_file = _paths(root, meta.episode_index)
    sources = {"data": data_file, "info": info_file}
    if cache and (cached := read_cache(cache_file, sources)) is not None:
        return cached
    data_stamp = file_stamp(data_file)
    trace = _read_parquet(data_file, meta, cols)
    if cache and info_stamp is not None and data_stamp is not None:
        write_cache(trace, cache_file, {"data": data_stamp, "info": info_stamp})
    return trace
