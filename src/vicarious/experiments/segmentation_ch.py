"""``segmentation``: CH Figure 2 — the faithful induced segmenter on three streams, and rivals.

The Khepera streams are recorded from our own wall-building demonstrator (CH §4.3,
labelled by its +1 step signals). The Robix arm and sailboat streams of CH §4.1 were
never published: ``vicarious.segmentation.datasets`` generates PROXIES for them, and
every result on them is marked as such. One more data set goes beyond the paper:
``motion``, REAL smart-watch recordings made by others (BasicMotions, UEA archive; see
``vicarious.segmentation.realdata``), to show how each segmenter holds up on sensor
data nobody here generated. And one is a COUNTERFACTUAL, ``khepera-slow-gripper``:
the same Khepera streams as a robot whose gripper moves take time and which does not
pause at its signals would have made them (``slow_gripper``), to measure why the
faithful segmenter's exact recall on Khepera falls short of the paper's.
"""

from __future__ import annotations

import dataclasses
import time
from dataclasses import dataclass
from typing import Any, Self

import numpy as np
import numpy.typing as npt

from vicarious.behaviours import scenario, scenario_seeds
from vicarious.demonstration import record
from vicarious.errors import ConfigError
from vicarious.experiments.base import Experiment, ExperimentResult, register
from vicarious.segmentation import INDUCED, SEGMENTERS, datasets, matched_pairs, realdata

__all__ = [
    "DATASETS",
    "GRIPPER_FRAMES",
    "PAPER_FIGURE_2",
    "SegmentationConfig",
    "khepera_stream",
    "run",
    "slow_gripper",
]

#: The data sets of CH §4.1 in Figure 2's order, and whether ours is a proxy; then the
#: real sensor recordings of BasicMotions (beyond the paper).
DATASETS = {
    "arm": True,
    "khepera": False,
    "sailboat": True,
    "motion": False,
    "khepera-slow-gripper": False,
}
#: Frames each arm or finger command lasts in ``khepera-slow-gripper`` (half a second; in
#: our world a gripper move takes one frame).
GRIPPER_FRAMES = 5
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

    @property
    def n_streams(self) -> int:
        """Streams per data set after the quick flag."""
        return 1 if self.quick else self.streams

    def scaled(self) -> Self:
        """The config after the quick flag: the fields hold what the run used."""
        return dataclasses.replace(self, streams=self.n_streams)


def khepera_stream(seed: int, max_steps: int | None = None) -> Stream:
    """One ``ch-wall`` demonstration's (n_samples, 4) action stream and its true boundaries.

    The stream is left wheel, right wheel, arm and finger speeds at 10 Hz (CH §4.1); the
    truth is where the demonstrator signalled a finished step (CH §3.1.1).
    """
    sc = scenario("ch-wall")
    rng, world_seed = scenario_seeds(seed)
    steps = sc.max_steps if max_steps is None else max_steps
    trace = record(sc.scene(rng), sc.demonstrator(), seed=world_seed, max_steps=steps)
    return trace.khepera_stream(), trace.boundaries()


def slow_gripper(
    x: npt.NDArray[np.float64],
    truth: npt.NDArray[np.int64],
    frames: int,
    *,
    keep_pauses: bool = False,
) -> Stream:
    """A COUNTERFACTUAL Khepera stream: gripper moves last ``frames`` frames, no pauses.

    Two things set our demonstrator's stream apart from what CH's simulator recorded:
    a gripper move takes one frame here (an arm or finger command is a one-frame
    impulse), and the demonstrator stands still for one frame at each +1 signal. This
    holds every frame with an arm or finger command ``frames`` times and drops the
    still frames (every speed exactly 0); each true boundary moves with its sample.
    ``keep_pauses`` keeps the still frames, changing the gripper alone.
    """
    if frames < 1:
        raise ConfigError(f"slow_gripper: frames must be ≥ 1, got {frames}")
    gripping = np.abs(x[:, 2:]).sum(axis=1) > 0
    still = np.all(x == 0.0, axis=1)
    moving = np.ones_like(still) if keep_pauses else ~still
    repeats = np.where(gripping, frames, 1) * moving
    starts = np.concatenate([[0], np.cumsum(repeats)[:-1]])
    return np.repeat(x, repeats, axis=0), np.unique(starts[truth]).astype(np.int64)


def _stream(name: str, seed: int, quick: bool) -> Stream:
    if name == "khepera":
        return khepera_stream(seed, _QUICK_SAMPLES if quick else None)
    if name == "khepera-slow-gripper":
        x, truth = khepera_stream(seed, _QUICK_SAMPLES if quick else None)
        return slow_gripper(x, truth, GRIPPER_FRAMES)
    if name == "arm":
        return datasets.robix_arm(seed)
    if name == "motion":
        return realdata.basic_motions(seed, recordings=6 if quick else 12)
    return datasets.sailboat(seed, hours=1.0 if quick else 3.0)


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
    records: list[dict[str, Any]] = []
    for name, proxy in DATASETS.items():
        for k in range(config.n_streams):
            x, truth = _stream(name, config.seed + k, config.quick)
            n_samples = len(x)
            for method in config.methods:
                t0 = time.perf_counter()
                pred = SEGMENTERS[method]().fit(x).predict()
                elapsed = time.perf_counter() - t0
                rec: dict[str, Any] = {
                    "condition": f"{name}/{method}",
                    "dataset": name,
                    "method": method,
                    "seed": config.seed + k,
                    "proxy": proxy,
                    "n_samples": n_samples,
                    "n_true": int(truth.size),
                    "n_pred": int(pred.size),
                    "time_s": elapsed,
                }
                for key, tau in (("exact", 0), ("pm2", 2), ("1pct", int(0.01 * n_samples))):
                    rec[f"hits_{key}"] = len(matched_pairs(truth, pred, tau, n_samples))
                records.append(rec)
    metrics: dict[str, Any] = {
        name: {
            method: _summarise(
                [r for r in records if r["dataset"] == name and r["method"] == method]
            )
            for method in config.methods
        }
        for name in DATASETS
    }
    metrics["proxies"] = {
        "arm": "PROXY: generated by vicarious.segmentation.datasets.robix_arm; CH's data "
        "was not published",
        "sailboat": "PROXY: generated by vicarious.segmentation.datasets.sailboat; CH's data "
        "was not published",
        "khepera": "recorded from our ch-wall demonstrator, labelled by its step signals",
        "motion": "REAL: BasicMotions smart-watch recordings (UEA archive), bouts of "
        "different activities joined end to end; the joins are the true boundaries",
        "khepera-slow-gripper": "COUNTERFACTUAL: the khepera streams with every gripper "
        f"command held {GRIPPER_FRAMES} frames and the still frame at each signal dropped",
    }
    paper = {
        "tango": PAPER_FIGURE_2,
        "note": "CH Figure 2, the paper's induced segmenter only; arm and sailboat here are "
        "proxies for the paper's unpublished data",
    }
    return ExperimentResult(metrics=metrics, paper_values=paper, records=records)


EXPERIMENT = register(
    Experiment(
        name="segmentation",
        paper="CH §4.1 Figure 2 (induced segmentation: precision/recall, exact and ±2)",
        summary="Faithful TANGO segmenter, our rest-change segmenter and ruptures baselines "
        "on Khepera, arm (proxy) and sailboat (proxy) streams.",
        config_type=SegmentationConfig,
        run=run,
    )
)
