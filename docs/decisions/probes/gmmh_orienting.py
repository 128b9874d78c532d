"""GMMH §7's orienting, probed: the [P] choices that decide whether the teacher orients.

Run from the repository root, one setting per process, e.g.::

    .venv/bin/python docs/decisions/probes/gmmh_orienting.py --d-next 80 --ir-avoid 300 \\
        --orient-creeps-anywhere 1000 1001 1002

For each root seed (≥ 1000, apart from the experiments' own) it prints the teacher's mean
steps to clear the recall arena of 2 foods (20 scenes), then per series its score at
every n, the share of training steps at which the teacher orients, the approach-for-orient
share of the unfiltered files at the first and last n, the filtered files' noisy share at
the last n, and the orienting failures per recall episode at the first and last n.

The settings replace module constants, which is what the tree, the state vector and the
behaviours read; nothing here is an option of the library:
- ``--d-next``: spec §3's D_next, mm (50);
- ``--ir-avoid``: the front IR reading above which the travelling behaviours turn away (750);
- ``--orient-creeps-anywhere``: orienting creeps forward whenever it faces the food, not
  only within D_next + 10 mm of it;
- ``--camera-period``: steps between camera refreshes (spec §1: 3).
"""

from __future__ import annotations

import argparse

import numpy as np

import vicarious.behaviours.foraging as behaviours
import vicarious.perception.foraging as perception
from vicarious.experiments import EXPERIMENTS
from vicarious.foraging import teacher_episode
from vicarious.runner.base import make_config
from vicarious.world import constants, gmmh_recall_scene

PAIR = "MOVE_SLOWLY heard, ORIENT_WITH_FOOD true"


def apply(args: argparse.Namespace) -> None:
    """Every reader of each setting."""
    d_next = args.d_next / 1000.0
    perception.D_NEXT = d_next
    behaviours.D_NEXT = d_next
    behaviours._ORIENT_REACH = 10.0 if args.orient_creeps_anywhere else d_next + 0.010
    behaviours.IR_AVOID = args.ir_avoid
    constants.CAMERA_PERIOD = args.camera_period


def teacher_steps(seed: int) -> float:
    steps = []
    for k in range(20):
        rng = np.random.default_rng(np.random.SeedSequence([seed, 7, k]))
        steps.append(teacher_episode(gmmh_recall_scene(rng, n_food=2), k, 3000).steps)
    return float(np.mean(steps))


def series_line(series: int, seed: int) -> str:
    exp = EXPERIMENTS[f"forage-series{series}"]
    config = make_config(exp, seed=seed, beside_setup=None)
    metrics = exp.collect(config, [exp.run_task(config, key) for key in exp.tasks(config)]).metrics
    by_n = metrics["by_n"]
    ns = sorted(by_n, key=int)
    first, last = by_n[ns[0]], by_n[ns[-1]]
    scores = " → ".join(f"{by_n[n]['score']['mean']:.0f}" for n in ns)
    orient = 100 * metrics["pool"]["orient_share"]["heard"]
    pair = "/".join(
        f"{100 * b['noisy_pairs_unfiltered'].get(PAIR, 0.0):.1f}" for b in (first, last)
    )
    filtered = 100 * last["noisy_share"]["filtered"]
    fails = "/".join(f"{b['orienting_failures_per_episode']:.1f}" for b in (first, last))
    return (
        f"  series {series}: {scores} | orients {orient:.1f} % | approach-for-orient "
        f"{pair} % | filtered noisy {filtered:.1f} % | orienting failures {fails}"
    )


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("seeds", nargs="*", type=int, default=[1000, 1001, 1002])
    parser.add_argument("--d-next", type=float, default=50.0)
    parser.add_argument("--ir-avoid", type=float, default=750.0)
    parser.add_argument("--orient-creeps-anywhere", action="store_true")
    parser.add_argument("--camera-period", type=int, default=3)
    args = parser.parse_args()
    apply(args)
    print(
        f"D_next {args.d_next:.0f} mm, IR avoid {args.ir_avoid:.0f}, orient creeps "
        f"{'anywhere' if args.orient_creeps_anywhere else 'within reach'}, camera every "
        f"{args.camera_period} steps"
    )
    for seed in args.seeds:
        print(f"seed {seed}: teacher {teacher_steps(seed):.0f} steps", flush=True)
        for series in (1, 2, 3, 4):
            print(series_line(series, seed), flush=True)


if __name__ == "__main__":
    main()
