"""GMMH §6 recall: choose a behaviour by nearest neighbour with a "confidence level"."""

from __future__ import annotations

from collections.abc import Sequence

import numpy as np
import numpy.typing as npt
from scipy.spatial import cKDTree

from vicarious.behaviours import Behaviour
from vicarious.errors import ConfigError, DataError
from vicarious.foraging.experience import ExperienceFile
from vicarious.perception import StateVariant

__all__ = ["VOTES", "RecallLearner"]

#: How the candidate behaviours are weighed: ``nearest`` is GMMH §6 (every stored vector
#: at the minimum distance, each behaviour with probability count / set size);
#: ``knn`` (beyond the paper) lets the k nearest distinct vectors vote, each with weight
#: count / (distance + ``bandwidth``), and draws a behaviour in proportion to its votes.
VOTES = ("nearest", "knn")
#: Two distances this close count as equal (ties of the candidate set).
_TIE = 1e-9
#: Distinct query vectors whose weights are kept (our choice).
_CACHE_SIZE = 65_536
_BEHAVIOURS = tuple(Behaviour)


class RecallLearner:
    """The GMMH learner's memory: ``fit(experience_files)``, then ``predict(vector, rng)``.

    Args:
        vote: ``"nearest"`` (faithful, GMMH §6) or ``"knn"`` (beyond the paper).
        k: Neighbours that vote with ``knn``.
        bandwidth: Distance added before inverting in ``knn`` weights.
        cache: Remember the weights of query vectors seen before (the result is the same).

    Attributes (after ``fit``):
        vectors_: (U, 8) the distinct stored state vectors.
        counts_: (U, 10) how often each behaviour was stored with each of them.
        variant_: The state-vector variant of the files.
        n_files_: Experience files learned from.
    """

    def __init__(
        self, vote: str = "nearest", k: int = 5, bandwidth: float = 0.01, cache: bool = True
    ) -> None:
        self.vote = vote
        self.k = k
        self.bandwidth = bandwidth
        self.cache = cache

    def fit(self, files: Sequence[ExperienceFile]) -> RecallLearner:
        """Learn from a set of experience files (GMMH §5 "a combination (set)").

        Raises:
            ConfigError: for bad settings.
            DataError: for zero files, files of different variants, or a set of only
                incomplete files (GMMH §5: those "must be used in conjunction with the
                complete training episodes").
        """
        if self.vote not in VOTES:
            raise ConfigError(f"RecallLearner: vote must be one of {VOTES}, got {self.vote!r}")
        if self.k < 1 or not self.bandwidth > 0:
            raise ConfigError(
                f"RecallLearner: k ≥ 1 and bandwidth > 0, got {self.k}, {self.bandwidth}"
            )
        if not files:
            raise DataError("RecallLearner.fit: no experience files given")
        variant = files[0].variant
        for f in files:
            if f.variant is not variant:
                raise DataError(
                    f"experience file {f.source}: state-vector variant {f.variant.value}, "
                    f"but {files[0].source} is {variant.value}"
                )
        if not any(f.complete for f in files):
            names = ", ".join(f.source for f in files)
            raise DataError(f"a set of only incomplete experience files cannot forage: {names}")
        vectors = np.concatenate([f.vectors for f in files])
        behaviours = np.concatenate([f.behaviours for f in files]).astype(np.intp)
        unique, inverse = np.unique(vectors, axis=0, return_inverse=True)
        counts = np.zeros((unique.shape[0], len(Behaviour)), dtype=np.float64)
        np.add.at(counts, (inverse.ravel(), behaviours), 1.0)
        self.vectors_ = unique
        self.counts_ = counts
        self.variant_: StateVariant = variant
        self.n_files_ = len(files)
        self._tree = cKDTree(unique)
        self._cache: dict[bytes, npt.NDArray[np.float64]] = {}
        return self

    def candidates(self, vector: npt.NDArray[np.float64]) -> npt.NDArray[np.float64]:
        """Behaviour weights for ``vector``: counts over the candidate set (or knn votes)."""
        return self._weights(self._check(vector))

    def _check(self, vector: npt.NDArray[np.float64]) -> npt.NDArray[np.float64]:
        if not hasattr(self, "_tree"):
            raise ConfigError("RecallLearner: call fit() before predict()")
        x = np.asarray(vector, dtype=np.float64)
        if x.shape != (self.vectors_.shape[1],) or not np.isfinite(x).all():
            raise DataError(f"RecallLearner: state vector must be 8 finite numbers, got {x!r}")
        return x

    def _weights(self, x: npt.NDArray[np.float64]) -> npt.NDArray[np.float64]:
        if self.vote == "knn":
            k = min(self.k, self.vectors_.shape[0])
            dist, idx = self._tree.query(x, k=k)
            dist, idx = np.atleast_1d(dist), np.atleast_1d(idx)
            weights = self.counts_[idx] / (dist[:, None] + self.bandwidth)
            return np.asarray(weights.sum(axis=0))
        if self.vectors_.shape[0] == 1:
            return np.asarray(self.counts_[0])
        found = self._tree.query(x, k=2)
        dist = np.asarray(found[0], dtype=np.float64)
        idx = np.asarray(found[1], dtype=np.intp)
        if dist[1] > dist[0] + _TIE:  # one nearest vector: the usual case
            return np.asarray(self.counts_[idx[0]])
        ball = self._tree.query_ball_point(x, float(dist[0]) + _TIE)
        return np.asarray(self.counts_[np.asarray(ball, dtype=np.intp)].sum(axis=0))

    def predict(self, vector: npt.NDArray[np.float64], rng: np.random.Generator) -> Behaviour:
        """The behaviour to execute for ``vector``, drawn in proportion to its weight.

        ``nearest``: probability (its count) / (candidate set size), the "confidence
        level" of GMMH §6. ``knn``: in proportion to its votes. Repeated queries (the
        camera refreshes only every few steps) reuse the weights.
        """
        x = self._check(vector)
        key = x.tobytes()
        cumulative = self._cache.get(key) if self.cache else None
        if cumulative is None:
            cumulative = np.cumsum(self._weights(x))
            if self.cache:
                if len(self._cache) >= _CACHE_SIZE:
                    self._cache.clear()
                self._cache[key] = cumulative
        pick = rng.random() * cumulative[-1]
        return _BEHAVIOURS[int(np.searchsorted(cumulative, pick, side="right"))]
