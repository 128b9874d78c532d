"""Recorded demonstrations (spec §4): the Trace model, the recorder, Parquet and npz storage."""

from __future__ import annotations

from vicarious.demonstration.animate import animate, annotation
from vicarious.demonstration.npzfile import load_npz, save_npz
from vicarious.demonstration.recorder import RecordingWorld, record
from vicarious.demonstration.schema import (
    CACHE_PATH,
    DATA_PATH,
    FORMAT_VERSION,
    INFO_PATH,
    Column,
    columns,
)
from vicarious.demonstration.storage import load_trace, save_trace, trace_table
from vicarious.demonstration.trace import FPS, Trace
from vicarious.demonstration.validation import TraceError

__all__ = [
    "CACHE_PATH",
    "DATA_PATH",
    "FORMAT_VERSION",
    "FPS",
    "INFO_PATH",
    "Column",
    "RecordingWorld",
    "Trace",
    "TraceError",
    "animate",
    "annotation",
    "columns",
    "load_npz",
    "load_trace",
    "record",
    "save_npz",
    "save_trace",
    "trace_table",
]
