"""How many slow approaches each driving step of the Khepera stream holds (root seeds 1000-1002).

Run from the repository root: ``.venv/bin/python docs/decisions/probes/khepera_approaches.py``.

A driving step of the ``ch-wall`` demonstrator (no arm or finger speed in it) is cut
into runs of the slow approach speed (both wheels within 2 mm/s of 15 mm/s). The
probe prints how many steps hold two or more such runs, and the lengths of the runs
inside a step beside those that end one, and how many cuts ``change`` (at its
defaults) makes inside driving steps and inside gripper steps.
"""

from __future__ import annotations

import numpy as np

from vicarious.experiments.segmentation_ch import khepera_stream
from vicarious.segmentation import make_segmenter

SLOW = 0.015  # m/s, the behaviours' "slow" (spec §1)


def slow_runs(wheels: np.ndarray) -> list[int]:
    slow = np.abs(wheels - SLOW).max(axis=1) < 0.002
    edges = np.flatnonzero(np.diff(np.r_[0, slow.astype(int), 0]))
    return [int(b - a) for a, b in zip(edges[::2], edges[1::2], strict=True)]


def main() -> None:
    steps = multi = 0
    inner: list[int] = []
    final: list[int] = []
    cuts = {"driving": [0, 0], "gripper": [0, 0]}
    for seed in (1000, 1001, 1002):
        x, truth = khepera_stream(seed)
        edges = np.r_[0, truth, len(x)]
        predicted = make_segmenter("change").fit(x).predict()
        for start, end in zip(edges[:-1], edges[1:], strict=True):
            inside = int(np.sum((predicted > start + 2) & (predicted < end - 2)))
            kind = "gripper" if np.abs(x[start:end, 2:]).max() > 0 else "driving"
            cuts[kind][0] += 1
            cuts[kind][1] += inside
            if kind == "gripper":
                continue
            runs = slow_runs(x[start:end, :2])
            steps += 1
            multi += len(runs) >= 2
            inner += runs[:-1]
            final += runs[-1:]
    print(f"driving steps: {steps}, with two or more slow approaches: {multi}")
    print(f"slow runs inside a step: {np.percentile(inner, [5, 50, 95])} samples")
    print(f"slow runs ending a step: {np.percentile(final, [5, 50, 95])} samples")
    for kind, (n, k) in cuts.items():
        print(f"{kind} steps: {n}, cuts of change inside them (beyond ±2): {k} ({k / n:.2f} a step)")


if __name__ == "__main__":
    main()
