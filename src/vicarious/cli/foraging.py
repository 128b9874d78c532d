"""Commands ``forage train`` and ``forage recall``: GMMH experience files and recall."""

from __future__ import annotations

import argparse
from collections import Counter
from pathlib import Path
from typing import Any

import numpy as np

from vicarious.behaviours import Behaviour
from vicarious.cli import COMMANDS
from vicarious.cli._args import output_dir, seed
from vicarious.errors import ConfigError
from vicarious.foraging import (
    PENALTIES,
    RecallLearner,
    load_experience_dir,
    recall_episode,
    save_experience,
    score,
    train_episode,
)
from vicarious.perception import StateVariant
from vicarious.world import TRAINING_SETUPS, gmmh_recall_scene

__all__ = ["add_commands"]


def add_commands(sub: Any) -> None:
    """Add ``forage train`` and ``forage recall`` to the subparsers ``sub``."""
    forage = sub.add_parser("forage", help=COMMANDS["forage"][1])
    fsub = forage.add_subparsers(dest="forage_command", required=True, metavar="STEP")

    train = fsub.add_parser("train", help="record N training episodes as experience files")
    train.add_argument("--episodes", type=int, default=10, help="episodes (default 10)")
    train.add_argument(
        "--setup",
        choices=TRAINING_SETUPS,
        default="A",
        help="GMMH §5 setup A or B, or R: robot and food at random places (beyond the paper)",
    )
    train.add_argument("--variant", choices=[v.value for v in StateVariant], default="euclidean")
    train.add_argument("--filtered", action="store_true", help="keep unique vectors only")
    train.add_argument("--seed", type=seed, default=0, help="root seed (default 0)")
    train.add_argument("--out", type=output_dir, required=True, help="directory for the files")
    train.set_defaults(handler=_train)

    recall = fsub.add_parser("recall", help="forage alone with the experience files in DIR...")
    recall.add_argument("dirs", nargs="+", type=Path, help="directories of experience files")
    recall.add_argument("--series", type=int, choices=(1, 2, 3, 4), default=3)
    recall.add_argument("--runs", type=int, default=5, help="recall episodes (default 5)")
    recall.add_argument("--vote", choices=("nearest", "knn"), default="nearest")
    recall.add_argument("--seed", type=seed, default=0, help="seed of the recall scenes")
    recall.set_defaults(handler=_recall)


def _train(args: argparse.Namespace) -> None:
    if args.episodes < 1:
        raise ConfigError(f"forage train: --episodes must be ≥ 1, got {args.episodes}")
    variant = StateVariant(args.variant)
    seeds = np.random.SeedSequence([args.seed, 5]).generate_state(args.episodes)
    for k, s in enumerate(seeds):
        episode = train_episode(args.setup, int(s))
        experience = episode.experience(variant)
        if args.filtered:
            experience = experience.unique()
        path = save_experience(experience, args.out / f"episode_{args.setup}{k:03d}.parquet")
        done = "complete" if episode.complete else "incomplete"
        print(f"{path}: {len(experience)} vectors, {episode.steps} steps, {done}")


#: Arena, food and step limit of each series (spec §8).
_SERIES = {1: (True, 1, 500), 2: (False, 2, 700), 3: (False, 2, 800), 4: (False, 2, 800)}


def _recall(args: argparse.Namespace) -> None:
    if args.runs < 1:
        raise ConfigError(f"forage recall: --runs must be ≥ 1, got {args.runs}")
    files = [f for d in args.dirs for f in load_experience_dir(d)]
    learner = RecallLearner(vote=args.vote).fit(files)
    counts = Counter(Behaviour(int(b)).name for f in files for b in f.behaviours)
    print(
        f"{len(files)} experience files, {sum(len(f) for f in files)} vectors "
        f"({learner.vectors_.shape[0]} distinct), variant {learner.variant_.value}"
    )
    print("behaviours: " + ", ".join(f"{name} {n}" for name, n in counts.most_common()))
    corridor, n_food, max_steps = _SERIES[args.series]
    penalty = PENALTIES[args.series]
    scores = []
    for r in range(args.runs):
        rng = np.random.default_rng(np.random.SeedSequence([args.seed, r]))
        scene = gmmh_recall_scene(rng, corridor=corridor, n_food=n_food)
        out = recall_episode(learner, scene, int(rng.integers(2**63 - 1)), rng, max_steps)
        value = score(out.correct, out.steps, penalty(out.total - out.collected, out.total))
        scores.append(value)
        print(
            f"run {r}: score {value:.1f}, food {out.collected}/{out.total}, "
            f"{out.steps} steps, {out.correct} correct"
        )
    print(f"mean score {np.mean(scores):.1f} over {args.runs} runs (series {args.series})")
