"""Traces as numpy .npz files (no pickle), and the npz cache kept beside a Parquet episode."""

from __future__ import annotations

import json
import zipfile
from pathlib import Path
from typing import Any

import numpy as np
import numpy.typing as npt

from vicarious.demonstration.schema import Meta, parse_meta, trace_meta
from vicarious.demonstration.trace import Trace
from vicarious.demonstration.validation import ARRAY_FIELDS, TraceError
from vicarious.errors import DataError
from vicarious.fileio import atomic_path

__all__ = ["file_stamp", "load_npz", "one_line", "read_cache", "save_npz", "write_cache"]

#: A file's identity for the cache: (modification time in ns, size in bytes).
Stamp = list[int]
_META = "meta"
_SOURCE = "source"
_ARRAYS = tuple(name for name, _, _ in ARRAY_FIELDS)


def one_line(exc: BaseException) -> str:
    """An exception's message on one line (library messages may span several)."""
    return " ".join(str(exc).split()) or type(exc).__name__


def file_stamp(path: Path) -> Stamp | None:
    """The stamp of ``path``, or None if it cannot be read."""
    try:
        st = path.stat()
    except OSError:
        return None
    return [st.st_mtime_ns, st.st_size]


def trace_from(meta: Meta, arrays: dict[str, npt.NDArray[Any]]) -> Trace:
    """Build a Trace from checked metadata and its arrays (validated by Trace)."""
    return Trace(
        **arrays,
        labels=meta.labels,
        condition_names=meta.condition_names,
        scenario=meta.scenario,
        seed=meta.seed,
        demonstrator_robot=meta.demonstrator_robot,
        completed=meta.completed,
        world_config=meta.world_config,
        episode_index=meta.episode_index,
    )


def _write(trace: Trace, path: Path, source: dict[str, Stamp] | None) -> None:
    meta = trace_meta(trace)
    if source is not None:
        meta[_SOURCE] = source
    text = json.dumps(meta, allow_nan=False)
    arrays = {name: np.asarray(getattr(trace, name)) for name in _ARRAYS}
    with atomic_path(path) as tmp, tmp.open("wb") as fh:
        np.savez(fh, allow_pickle=False, **{_META: np.array([text])}, **arrays)


def _read(path: Path, extra: tuple[str, ...]) -> tuple[Trace, dict[str, Any]]:
    if not path.is_file():
        raise DataError(f"{path}: missing")
    unreadable = (OSError, ValueError, EOFError, KeyError, zipfile.BadZipFile)
    try:
        loaded = np.load(path, allow_pickle=False)
    except unreadable as exc:
        raise DataError(f"{path}: not a readable .npz archive ({one_line(exc)})") from exc
    if not isinstance(loaded, np.lib.npyio.NpzFile):
        raise DataError(f"{path}: a single .npy array, not an .npz archive of a trace")
    try:
        with loaded:
            stored: dict[str, npt.NDArray[Any]] = {k: loaded[k] for k in loaded.files}
    except unreadable as exc:
        raise DataError(f"{path}: not a readable .npz archive ({one_line(exc)})") from exc
    missing = [k for k in (_META, *_ARRAYS) if k not in stored]
    if missing:
        raise DataError(f"{path}: missing array(s) {', '.join(missing)}")
    unknown = sorted(set(stored) - {_META, *_ARRAYS})
    if unknown:
        raise DataError(f"{path}: unknown array(s) {', '.join(unknown)}")
    text = stored[_META]
    if text.dtype.kind != "U" or text.shape != (1,):
        raise DataError(f"{path}: array 'meta' must hold one JSON string")
    try:
        raw = json.loads(str(text[0]))
    except json.JSONDecodeError as exc:
        raise DataError(
            f"{path}: array 'meta' is not valid JSON ({exc.msg} at column {exc.colno})"
        ) from exc
    meta = parse_meta(raw, f"{path} (meta)", extra)
    try:
        trace = trace_from(meta, {k: stored[k] for k in _ARRAYS})
    except TraceError as exc:
        raise DataError(f"{path}: {exc}") from exc
    if len(trace) != meta.n_frames:
        raise DataError(f"{path}: {len(trace)} frames, but its meta says n_frames {meta.n_frames}")
    return trace, raw


def save_npz(trace: Trace, path: str | Path) -> Path:
    """Write ``trace`` to one .npz file (arrays by field name, metadata as JSON), atomically.

    Raises:
        DataError: if the file cannot be written; an existing file is then left as it was.
    """
    target = Path(path)
    try:
        _write(trace, target, None)
    except OSError as exc:
        raise DataError(f"{target}: cannot write ({one_line(exc)})") from exc
    return target


def load_npz(path: str | Path) -> Trace:
    """Read a trace written by ``save_npz``; pickled content is refused.

    Raises:
        DataError: naming the file and the first missing, malformed or bad entry.
    """
    return _read(Path(path), ())[0]


def write_cache(trace: Trace, path: Path, source: dict[str, Stamp]) -> bool:
    """Write the cache of ``trace``, read from files with stamps ``source``; False on failure."""
    try:
        _write(trace, path, source)
    except OSError:
        return False
    return True


def read_cache(path: Path, source: dict[str, Path]) -> Trace | None:
    """The cached trace, if the cache is newer than every source file and was made from them.

    Any problem (no cache, stale, unreadable) gives None: the caller reads the sources.
    """
    own = file_stamp(path)
    stamps = {key: file_stamp(p) for key, p in source.items()}
    if own is None or any(s is None or s[0] >= own[0] for s in stamps.values()):
        return None
    try:
        trace, raw = _read(path, (_SOURCE,))
    except DataError:
        return None
    return trace if raw[_SOURCE] == stamps else None
