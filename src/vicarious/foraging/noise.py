"""GMMH §7's noisy experience vectors, counted: where the shout and the learner's truth differ.

GMMH §7 explains its learning curves by noise: "Due to the slow update of the camera
sensor ... it was very likely that there were more experience vectors with the approach
food behaviour than with the orient behaviour", and these "noisy experience vectors
were dominating over the correct ones even when more experience was acquired". A step's
vector is *noisy* here when the behaviour the teacher shouted differs from what the
teacher's tree gives for the learner's own true state at that step
(``TrainingEpisode.truth``).
"""

from __future__ import annotations

from collections import Counter
from collections.abc import Sequence

import numpy as np
import numpy.typing as npt

from vicarious.behaviours import Behaviour
from vicarious.errors import ConfigError
from vicarious.foraging.training import TrainingEpisode
from vicarious.perception import StateVariant

__all__ = ["APPROACH_VS_ORIENT", "behaviour_share", "noisy_pairs", "noisy_rows", "noisy_share"]

#: The pair GMMH §7 names first: the approach behaviour heard where orienting was right.
APPROACH_VS_ORIENT = (Behaviour.MOVE_SLOWLY, Behaviour.ORIENT_WITH_FOOD)


def noisy_rows(
    episode: TrainingEpisode,
    filtered: bool = False,
    variant: StateVariant = StateVariant.EUCLIDEAN,
) -> tuple[npt.NDArray[np.int8], npt.NDArray[np.int8]]:
    """(heard, truth) behaviours of the rows of the episode's experience file.

    With ``filtered`` the rows are those of its unique file (GMMH §6), each the first
    step at which its (vector, behaviour) pair was seen.

    Raises:
        ConfigError: for an episode recorded without its truth.
    """
    if len(episode.truth) != len(episode.heard):
        raise ConfigError("noisy_rows: the episode was recorded without the learner's truth")
    heard = np.array([int(b) for b in episode.heard], dtype=np.int8)
    truth = np.array([int(b) for b in episode.truth], dtype=np.int8)
    if filtered:
        keep = episode.experience(variant).unique_rows()
        heard, truth = heard[keep], truth[keep]
    return heard, truth


def noisy_share(
    episodes: Sequence[TrainingEpisode],
    filtered: bool = False,
    variant: StateVariant = StateVariant.EUCLIDEAN,
) -> float:
    """The share of noisy vectors in the pooled files of ``episodes`` (0 for none)."""
    rows = [noisy_rows(e, filtered, variant) for e in episodes]
    total = sum(len(h) for h, _ in rows)
    noisy = sum(int(np.count_nonzero(h != t)) for h, t in rows)
    return noisy / total if total else 0.0


def noisy_pairs(
    episodes: Sequence[TrainingEpisode],
    filtered: bool = False,
    variant: StateVariant = StateVariant.EUCLIDEAN,
) -> dict[str, float]:
    """The share of all rows that each (heard → true) pair of behaviours takes.

    ``APPROACH_VS_ORIENT`` comes first, then the others by share.
    """
    counts: Counter[tuple[int, int]] = Counter()
    total = 0
    for e in episodes:
        heard, truth = noisy_rows(e, filtered, variant)
        total += len(heard)
        counts.update((int(h), int(t)) for h, t in zip(heard, truth, strict=True) if h != t)
    first = (int(APPROACH_VS_ORIENT[0]), int(APPROACH_VS_ORIENT[1]))
    order = [first, *(k for k, _ in counts.most_common() if k != first)]
    return {
        f"{Behaviour(h).name} heard, {Behaviour(t).name} true": counts[(h, t)] / max(total, 1)
        for h, t in order
    }


def behaviour_share(episodes: Sequence[TrainingEpisode], behaviour: Behaviour) -> dict[str, float]:
    """The share of training steps at which ``behaviour`` was shouted and was right.

    GMMH §7's confusion of approach with orientation needs orientation in the files:
    with none heard and none true, no vector can be "noisy" that way.
    """
    heard = [b for e in episodes for b in e.heard]
    truth = [b for e in episodes for b in e.truth]
    return {
        "heard": sum(b is behaviour for b in heard) / max(len(heard), 1),
        "true": sum(b is behaviour for b in truth) / max(len(truth), 1),
    }
