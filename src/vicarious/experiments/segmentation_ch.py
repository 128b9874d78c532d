"""``segmentation``: CH Figure 2 — the faithful induced segmenter on three streams, and rivals.

The Khepera streams are recorded from our own wall-building demonstrator (CH §4.3),
whose gripper moves at a finite speed and which does not stop to signal (spec §1, §3),
labelled by its +1 step signals. The Robix arm and sailboat streams of CH §4.1 were
never published: ``vicarious.segmentation.datasets`` generates PROXIES for them, and
every result on them is marked as such. Three more data sets go beyond the paper, REAL
recordings made by others (``vicarious.segmentation.realdata``), to show how each
segmenter holds up on data nobody here generated: ``motion`` (BasicMotions smart-watch
bouts joined end to end), and ``gunpoint`` and ``electric-devices``, the two series of
repeated patterns that ship with aeon. ClaSP (aeon) runs beside on every stream when the
``segment`` extra is installed; it alone is told the true number of boundaries.
"""

from __future__ import annotations

import dataclasses
import importlib
import time
from collections.abc import Callable
from dataclasses import dataclass
from typing import Any, Self

import numpy as np
import numpy.typing as npt
from matplotlib.figure import Figure

from vicarious.behaviours import scenario, scenario_seeds
from vicarious.demonstration import record
from vicarious.errors import ConfigError
from vicarious.fileio import atomic_path
from vicarious.runner.base import Experiment, ExperimentResult, register
from vicarious.runner.judging import Doc, Row, Verdict, level_of
from vicarious.segmentation import (
    INDUCED,
    SEGMENTERS,
    ClaSPSegmenter,
    SegmentationError,
    covering,
    datasets,
    matched_pairs,
    realdata,
)

__all__ = [
    "DATASETS",
    "PAPER_FIGURE_2",
    "SINGLE_SERIES",
    "SegmentationConfig",
    "clasp_available",
    "khepera_stream",
    "run",
]

#: The data sets of CH §4.1 in Figure 2's order, and whether ours is a proxy; then the
#: REAL recordings beyond the paper.
DATASETS = {
    "arm": True,
    "khepera": False,
    "sailboat": True,
    "motion": False,
    "gunpoint": False,
    "electric-devices": False,
}
#: The real series that exist once (no seed draws another): one stream each.
SINGLE_SERIES = ("gunpoint", "electric-devices")
#: ClaSP's window on the aeon series: the period length their loaders annotate.
_ANNOTATED_PERIOD = {"gunpoint": 10, "electric-devices": 10}
#: CH Figure 2 (spec §9): the faithful segmenter's precision and recall in %.
PAPER_FIGURE_2 = {
    "arm": {
        "exact": {"precision": 96.8, "recall": 83.6},
        "pm2": {"precision": 100.0, "recall": 86.3},
    },
    "khepera": {
        "exact": {"precision": 1.0, "recall": 95.2},
        "pm2": {"precision": 1.0, "recall": 100.0},
    },
    "sailboat": {
        "exact": {"precision": 4.0, "recall": 23.3},
        "pm2": {"precision": 13.8, "recall": 80.0},
    },
}
#: Samples kept of each Khepera stream in quick mode (ruptures' Pelt is slow on long ones).
_QUICK_SAMPLES = 800

Stream = tuple[npt.NDArray[np.float64], npt.NDArray[np.int64]]


@dataclass(frozen=True)
class SegmentationConfig:
    """Settings of ``segmentation``."""

    seed: int = 0
    """Root seed; stream k of every data set uses seed + k."""
    quick: bool = False
    """Shrink the experiment for tests: one stream per data set, Khepera cut to 800 samples."""
    streams: int = 5
    """Streams per data set (the paper had one of each)."""
    methods: tuple[str, ...] = INDUCED
    """Segmenters to run (``vicarious.segmentation.SEGMENTERS`` names); ``tango`` is CH's."""
    clasp: bool = True
    """Run aeon's ClaSP beside, told the true count (skipped, and said so, without aeon)."""
    datasets: tuple[str, ...] = tuple(DATASETS)
    """The data sets to run."""

    @property
    def n_streams(self) -> int:
        """Streams per data set after the quick flag."""
        return 1 if self.quick else self.streams

    def scaled(self) -> Self:
        """The config after the quick flag: the fields hold what the run used.

        Quick mode runs one stream per data set, without ElectricDevices (11,532 samples:
        ruptures' Pelt takes minutes on it) and without ClaSP (its first call compiles
        for about a minute).
        """
        if not self.quick:
            return self
        kept = tuple(d for d in self.datasets if d != "electric-devices")
        return dataclasses.replace(self, streams=1, clasp=False, datasets=kept)


def khepera_stream(seed: int, max_steps: int | None = None) -> Stream:
    """One ``ch-wall`` demonstration's (n_samples, 4) action stream and its true boundaries.

    The stream is left wheel, right wheel, arm and finger speeds at 10 Hz (CH §4.1); the
    truth is where the demonstrator signalled a finished step (CH §3.1.1).
    """
    sc = scenario("ch-wall")
    rng, world_seed = scenario_seeds(seed)
    steps = sc.max_steps if max_steps is None else max_steps
    trace = record(sc.scene(rng), sc.demonstrator(), seed=world_seed, max_steps=steps)
    return trace.khepera_stream(), trace.action_boundaries()


def _stream(name: str, seed: int, quick: bool) -> Stream:
    if name == "khepera":
        return khepera_stream(seed, _QUICK_SAMPLES if quick else None)
    if name == "arm":
        return datasets.robix_arm(seed)
    if name == "motion":
        return realdata.basic_motions(seed, recordings=6 if quick else 12)
    if name == "gunpoint":
        return realdata.gun_point()
    if name == "electric-devices":
        return realdata.electric_devices()
    return datasets.sailboat(seed, hours=1.0 if quick else 3.0)


def clasp_available() -> bool:
    """Whether aeon (the ``segment`` extra) imports, so that ClaSP can run.

    Installed but broken (numba refuses a NumPy newer than it supports) counts as absent.
    """
    try:
        importlib.import_module("aeon.segmentation")
    except ImportError:
        return False
    return True


def _record(
    name: str, method: str, seed: int, x: npt.NDArray[np.float64], truth: npt.NDArray[np.int64]
) -> dict[str, Any]:
    """Fit ``method`` on one stream and score it against ``truth``."""
    t0 = time.perf_counter()
    if method == "clasp":
        period = _ANNOTATED_PERIOD.get(name)
        clasp = ClaSPSegmenter(n_boundaries=max(int(truth.size), 1), period_length=period)
        pred = clasp.fit(x).predict()
    else:
        pred = SEGMENTERS[method]().fit(x).predict()
    elapsed = time.perf_counter() - t0
    n_samples = len(x)
    rec: dict[str, Any] = {
        "condition": f"{name}/{method}",
        "dataset": name,
        "method": method,
        "seed": seed,
        "proxy": DATASETS[name],
        "n_samples": n_samples,
        "n_true": int(truth.size),
        "n_pred": int(pred.size),
        "covering": covering(truth, pred, n_samples),
        "predicted": pred.tolist(),
        "truth": truth.tolist(),
        "time_s": elapsed,
    }
    for key, tau in (("exact", 0), ("pm2", 2), ("1pct", int(0.01 * n_samples))):
        rec[f"hits_{key}"] = len(matched_pairs(truth, pred, tau, n_samples))
    return rec


def _score(counts: dict[str, int], n_pred: int, n_true: int) -> tuple[float, float, float]:
    """Pooled precision, recall (fractions) and F1 from summed hit counts."""
    hits = counts
    p = hits["hits"] / n_pred if n_pred else float(n_true == 0)
    r = hits["hits"] / n_true if n_true else 1.0
    return p, r, (0.0 if p + r == 0 else 2 * p * r / (p + r))


def _summarise(rows: list[dict[str, Any]]) -> dict[str, Any]:
    """Figure 2's numbers for one (data set, method), pooled over its streams."""
    n_pred = sum(r["n_pred"] for r in rows)
    n_true = sum(r["n_true"] for r in rows)
    out: dict[str, Any] = {}
    f1: dict[str, float] = {}
    for key in ("exact", "pm2", "1pct"):
        p, rec, f = _score({"hits": sum(r[f"hits_{key}"] for r in rows)}, n_pred, n_true)
        f1[key] = round(f, 4)
        if key != "1pct":
            out[key] = {"precision": round(100 * p, 2), "recall": round(100 * rec, 2)}
    out.update(f1_exact=f1["exact"], f1_pm2=f1["pm2"], f1_1pct=f1["1pct"])
    # Covering is a per-stream score: its mean over the streams.
    out["covering"] = round(float(np.mean([r["covering"] for r in rows])), 4)
    # The segmenters' wall times stay in the records (``time_s``): metrics are the same
    # bit for bit for the same seed, and a clock is not.
    out["n_pred"], out["n_true"] = n_pred, n_true
    return out


def run(config: SegmentationConfig) -> ExperimentResult:
    """Run every method on every stream of every data set; pool the counts per data set."""
    unknown = [m for m in config.methods if m not in SEGMENTERS or m == "signal"]
    if unknown or not config.methods:
        raise ConfigError(f"segmentation: methods must be among {list(INDUCED)}, got {unknown}")
    if config.streams < 1:
        raise ConfigError(f"segmentation: streams must be ≥ 1, got {config.streams}")
    bad = [d for d in config.datasets if d not in DATASETS]
    if bad or not config.datasets:
        raise ConfigError(f"segmentation: datasets must be among {list(DATASETS)}, got {bad}")
    config = config.scaled()
    with_clasp = config.clasp and clasp_available()
    methods = (*config.methods, "clasp") if with_clasp else config.methods
    records: list[dict[str, Any]] = []
    shown: dict[str, npt.NDArray[np.float64]] = {}
    for name in config.datasets:
        streams = 1 if name in SINGLE_SERIES else config.n_streams
        for k in range(streams):
            x, truth = _stream(name, config.seed + k, config.quick)
            if k == 0:
                shown[name] = x
            for method in methods:
                try:
                    records.append(_record(name, method, config.seed + k, x, truth))
                except SegmentationError as err:
                    raise ConfigError(f"segmentation: {name}/{method}: {err}") from None
    metrics: dict[str, Any] = {
        name: {
            method: _summarise(
                [r for r in records if r["dataset"] == name and r["method"] == method]
            )
            for method in methods
        }
        for name in config.datasets
    }
    metrics["clasp"] = (
        "ClaSP (aeon) ran beside, told the true number of boundaries"
        if with_clasp
        else "ClaSP did not run: "
        + ("aeon is not installed (the segment extra)" if config.clasp else "switched off")
    )
    metrics["proxies"] = {
        "arm": "PROXY: generated by vicarious.segmentation.datasets.robix_arm; CH's data "
        "was not published",
        "sailboat": "PROXY: generated by vicarious.segmentation.datasets.sailboat; CH's data "
        "was not published",
        "khepera": "recorded from our ch-wall demonstrator, labelled by its step signals",
        "motion": "REAL: BasicMotions smart-watch recordings (UEA archive), bouts of "
        "different activities joined end to end; the joins are the true boundaries",
        "gunpoint": "REAL: aeon's GunPoint segmentation series (UCR GunPoint grouped by "
        "class); its loader's change point",
        "electric-devices": "REAL: aeon's ElectricDevices segmentation series (UCR "
        "ElectricDevices grouped by class); its loader's change points",
    }
    paper = {
        "tango": PAPER_FIGURE_2,
        "note": "CH Figure 2, the paper's induced segmenter only; arm and sailboat here are "
        "proxies for the paper's unpublished data",
    }
    first = {r["condition"]: r for r in records if r["seed"] == config.seed}
    return ExperimentResult(
        metrics=metrics,
        paper_values=paper,
        records=records,
        figures={"segmentation.png": _figure(shown, first)},
    )


#: The segmenters whose boundaries the figure draws, with their colours.
_DRAWN = {"change": "tab:blue", "clasp": "tab:green"}


def _figure(
    streams: dict[str, npt.NDArray[np.float64]], first: dict[str, dict[str, Any]]
) -> Callable[[str], None]:
    """One stream per data set, z-scored, with its true boundaries (black) and those that
    ``change`` and ClaSP found (ticks above and below)."""

    def write(path: str) -> None:
        fig = Figure(figsize=(10.0, 1.7 * len(streams)))
        axes = fig.subplots(len(streams), 1, squeeze=False)[:, 0]
        for ax, (name, x) in zip(axes, streams.items(), strict=True):
            std = x.std(axis=0)
            z = (x - x.mean(axis=0)) / np.where(std > 0, std, 1.0)
            for d in range(min(z.shape[1], 4)):
                ax.plot(z[:, d], lw=0.6, alpha=0.8)
            low, high = ax.get_ylim()
            truth = first.get(f"{name}/change", {}).get("truth", [])
            for b in truth:
                ax.axvline(b, color="black", lw=1.0, ls="--")
            for k, (method, colour) in enumerate(_DRAWN.items()):
                rec = first.get(f"{name}/{method}")
                if rec is None:
                    continue
                y = high if k == 0 else low
                ax.plot(
                    rec["predicted"],
                    [y] * len(rec["predicted"]),
                    "v" if k == 0 else "^",
                    color=colour,
                    ms=5,
                    label=f"{method}: {rec['n_pred']} found",
                    ls="",
                )
            tag = " (PROXY)" if DATASETS[name] else ""
            ax.set_title(
                f"{name}{tag}: {len(truth)} true boundaries (dashed)", fontsize=9, loc="left"
            )
            ax.set_xlim(0, len(z))
            ax.set_yticks([])
            ax.legend(fontsize="x-small", loc="upper right", ncols=2)
        axes[-1].set_xlabel("sample")
        fig.tight_layout()
        with atomic_path(path) as tmp:
            fig.savefig(tmp, dpi=90, format="png")

    return write


# -- the comparison with the paper (report) ----------------------------------------


def _seg_rows(doc: Doc) -> list[Row]:
    paper = doc["paper_values"].get("tango", {})
    rows = []
    for name in ("arm", "khepera", "sailboat"):
        ours = doc["metrics"].get(name, {}).get("tango")
        tag = f"{name} (PROXY)" if name in ("arm", "sailboat") else name
        for match, words in (("exact", "exact"), ("pm2", "±2")):
            for what in ("precision", "recall"):
                rows.append(
                    Row(
                        f"{tag}, {words}: {what} %",
                        paper.get(name, {}).get(match, {}).get(what),
                        None if ours is None else ours[match][what],
                    )
                )
    # Beyond the paper: every segmenter on every data set, F1 at ±2 and ±1 % and covering.
    for name, by_method in doc["metrics"].items():
        if not isinstance(by_method, dict) or name == "proxies":
            continue
        tag = " (PROXY)" if name in ("arm", "sailboat") else ""
        for method, ours in by_method.items():
            if method == "tango" and name in ("arm", "khepera", "sailboat"):
                continue
            rows.append(
                Row(
                    f"beyond: {method} on {name}{tag}, F1 ±2 / ±1 % / covering",
                    None,
                    f"{ours['f1_pm2']:.2f} / {ours['f1_1pct']:.2f} / {ours['covering']:.2f}",
                )
            )
    return rows


def _seg_verdict(doc: Doc) -> Verdict:
    m = doc["metrics"]
    arm, khep = m["arm"]["tango"]["exact"], m["khepera"]["tango"]["exact"]
    khep2 = m["khepera"]["tango"]["pm2"]
    arm_ok = arm["precision"] >= 90 and arm["recall"] >= 80
    khep_ok = khep["precision"] < 10 and khep["recall"] >= 90
    khep2_ok = khep2["precision"] < 10 and khep2["recall"] >= 95
    return Verdict(
        level_of([arm_ok, khep_ok, khep2_ok]),
        f"arm (proxy) exact P {arm['precision']:.1f} / R {arm['recall']:.1f} "
        f"({'meets' if arm_ok else 'misses'} P ≥ 90, R ≥ 80); Khepera exact P "
        f"{khep['precision']:.1f} / R {khep['recall']:.1f} "
        f"({'meets' if khep_ok else 'misses'} P < 10, R ≥ 90) and ±2 P "
        f"{khep2['precision']:.1f} / R {khep2['recall']:.1f} "
        f"({'meets' if khep2_ok else 'misses'} P < 10, R ≥ 95): the paper's over-segmentation",
    )


EXPERIMENT = register(
    Experiment(
        compare=_seg_rows,
        judge=_seg_verdict,
        name="segmentation",
        paper="CH §4.1 Figure 2 (induced segmentation: precision/recall, exact and ±2)",
        summary="Faithful TANGO segmenter, our change segmenter, ruptures baselines and "
        "ClaSP on Khepera, arm (proxy), sailboat (proxy) and three real data sets.",
        config_type=SegmentationConfig,
        run=run,
    )
)
