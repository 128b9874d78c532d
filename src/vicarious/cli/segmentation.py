"""Command ``segment``: cut a recorded demonstration or a CSV stream into steps."""

from __future__ import annotations

import argparse
import csv
from pathlib import Path
from typing import Any

import numpy as np
import numpy.typing as npt

from vicarious.cli import COMMANDS
from vicarious.cli._args import output_file
from vicarious.demonstration import load_trace
from vicarious.errors import DataError, VicariousError
from vicarious.fileio import atomic_path
from vicarious.segmentation import INDUCED, SEGMENTERS, SegmentationError, precision_recall

__all__ = ["add_commands", "read_csv_stream"]

Stream = tuple[npt.NDArray[np.float64], npt.NDArray[np.int64] | None, list[str]]


def add_commands(sub: Any) -> None:
    """Add ``segment`` to the subparsers ``sub``."""
    seg = sub.add_parser("segment", help=COMMANDS["segment"][1])
    seg.add_argument("source", type=Path, help="a directory from `vicarious record`, or a CSV")
    seg.add_argument(
        "--method",
        default="change",
        choices=list(INDUCED),
        help="segmenter (default change; tango is CH's faithful one)",
    )
    seg.add_argument(
        "--plot", type=output_file, help="write a PNG of the stream and its boundaries"
    )
    seg.set_defaults(handler=_segment)


def read_csv_stream(path: Path) -> Stream:
    """Numeric columns of a CSV with a header; a ``boundary`` (0/1) or ``label`` column is truth.

    ``boundary`` = 1 marks the first sample of a new segment; with ``label``, a new
    segment starts wherever the label changes.

    Raises:
        DataError: naming the file, row and column of the first bad value.
    """
    try:
        with path.open(newline="", encoding="utf-8") as fh:
            rows = list(csv.reader(fh))
    except (OSError, UnicodeDecodeError) as exc:
        raise DataError(f"{path}: cannot read: {exc}") from None
    if len(rows) < 2:
        raise DataError(f"{path}: needs a header and at least one row of values")
    header = [h.strip() for h in rows[0]]
    truth_col = next((i for i, h in enumerate(header) if h in ("boundary", "label")), None)
    columns = [i for i in range(len(header)) if i != truth_col]
    if not columns:
        raise DataError(f"{path}: no numeric columns besides {header[truth_col or 0]!r}")
    values = np.empty((len(rows) - 1, len(columns)))
    truth_raw: list[str] = []
    for r, row in enumerate(rows[1:], start=2):
        if len(row) != len(header):
            raise DataError(f"{path}: row {r} has {len(row)} fields, the header {len(header)}")
        for j, c in enumerate(columns):
            try:
                values[r - 2, j] = float(row[c])
            except ValueError:
                raise DataError(  # noqa: B904 - the message says it all; no chained trace
                    f"{path}: row {r}, column {header[c]!r}: {row[c]!r} is not a number"
                )
        if truth_col is not None:
            truth_raw.append(row[truth_col].strip())
    truth: npt.NDArray[np.int64] | None = None
    if truth_col is not None and header[truth_col] == "boundary":
        bad = [k for k, v in enumerate(truth_raw) if v not in ("0", "1")]
        if bad:
            raise DataError(f"{path}: row {bad[0] + 2}, column 'boundary' must be 0 or 1")
        flags = np.array([v == "1" for v in truth_raw])
        flags[0] = False  # the first sample starts the stream, not a new segment
        truth = np.flatnonzero(flags).astype(np.int64)
    elif truth_col is not None:
        change = np.array([a != b for a, b in zip(truth_raw[1:], truth_raw[:-1], strict=True)])
        truth = (np.flatnonzero(change) + 1).astype(np.int64)
    return values, truth, [header[c] for c in columns]


def _load(source: Path) -> Stream:
    if source.is_dir():
        trace = load_trace(source)
        return (
            trace.khepera_stream(),
            trace.action_boundaries(),
            ["left", "right", "arm", "fingers"],
        )
    if source.is_file():
        return read_csv_stream(source)
    raise VicariousError(f"segment: {source} is neither a demonstration directory nor a file")


def _plot(
    path: Path,
    x: npt.NDArray[np.float64],
    names: list[str],
    truth: npt.NDArray[np.int64] | None,
    pred: npt.NDArray[np.int64],
    title: str,
) -> None:
    # Imported here: only a plot needs matplotlib, and it is slow to import.
    import matplotlib  # noqa: PLC0415

    matplotlib.use("Agg")
    from matplotlib import pyplot as plt  # noqa: PLC0415

    fig, grid = plt.subplots(
        x.shape[1], 1, sharex=True, squeeze=False, figsize=(12, 1.2 + 1.1 * x.shape[1])
    )
    axes: list[Any] = list(grid[:, 0])
    for j, ax in enumerate(axes):
        ax.plot(x[:, j], lw=0.8, color="black")
        ax.set_ylabel(names[j], rotation=0, ha="right", fontsize=8)
        if truth is not None:
            for b in truth:
                ax.axvline(b, color="tab:green", lw=1.6, alpha=0.5)
        for b in pred:
            ax.axvline(b, color="tab:red", lw=0.8, ls="--")
    axes[0].set_title(title + "  (green: true, red dashed: predicted)", fontsize=9)
    axes[-1].set_xlabel("sample")
    fig.tight_layout()
    with atomic_path(path) as tmp:
        fig.savefig(tmp, format="png", dpi=100)
    plt.close(fig)


def _segment(args: argparse.Namespace) -> None:
    x, truth, names = _load(args.source)
    try:
        fitted = SEGMENTERS[args.method]().fit(x)
        pred = fitted.predict()
        scores = {
            tau: precision_recall(truth, pred, tau, len(x)) for tau in (0, 2) if truth is not None
        }
    except SegmentationError as exc:
        raise VicariousError(f"segment {args.source}: {exc}") from None
    print(f"{args.source}: {len(x)} samples x {x.shape[1]}, method {args.method}")
    print(f"boundaries ({pred.size}): {' '.join(str(int(b)) for b in pred)}")
    if truth is not None:
        print(f"true boundaries ({truth.size}): {' '.join(str(int(b)) for b in truth)}")
        for tau, (p, r) in scores.items():
            label = "exact" if tau == 0 else f"±{tau}"
            print(f"{label}: precision {100 * p:.1f} %, recall {100 * r:.1f} %")
    if args.plot is not None:
        try:
            _plot(args.plot, x, names, truth, pred, f"{args.source.name}: {args.method}")
        except OSError as exc:
            raise VicariousError(f"segment: cannot write {args.plot}: {exc.strerror}") from None
        print(f"wrote {args.plot}")
