"""GMMH §6 recall: the candidate set at the minimum distance and the confidence level."""

from __future__ import annotations

import numpy as np
import pytest

from vicarious.behaviours import Behaviour
from vicarious.errors import ConfigError, DataError
from vicarious.foraging import ExperienceFile, RecallLearner
from vicarious.perception import StateVariant


def _file(
    rows: list[tuple[list[float], Behaviour]], complete: bool = True, **kw: object
) -> ExperienceFile:
    vectors = np.array([v + [0.0] * (8 - len(v)) for v, _ in rows], dtype=np.float64)
    behaviours = np.array([int(b) for _, b in rows], dtype=np.int8)
    return ExperienceFile(
        vectors,
        behaviours,
        kw.get("variant", StateVariant.EUCLIDEAN),
        "A",
        complete,
        0,  # type: ignore[arg-type]
    )


def test_confidence_level_is_count_over_candidate_set() -> None:
    near = [0.0, 0.1, 0.1]
    f = _file(
        [
            (near, Behaviour.MOVE_SLOWLY),
            (near, Behaviour.MOVE_SLOWLY),
            (near, Behaviour.MOVE_SLOWLY),
            (near, Behaviour.ORIENT_WITH_FOOD),
            ([0.0, 0.9, 0.9], Behaviour.GO_HOME),
        ]
    )
    learner = RecallLearner().fit([f])
    weights = learner.candidates(np.array(near + [0.0] * 5))
    assert weights[Behaviour.MOVE_SLOWLY] == 3 and weights[Behaviour.ORIENT_WITH_FOOD] == 1
    assert weights.sum() == 4  # the far vector is not in the candidate set
    rng = np.random.default_rng(0)
    picks = [learner.predict(np.array([0.0, 0.12, 0.1] + [0.0] * 5), rng) for _ in range(4000)]
    share = np.mean([p is Behaviour.MOVE_SLOWLY for p in picks])
    assert share == pytest.approx(0.75, abs=0.03)


def test_ties_at_the_minimum_distance_all_count() -> None:
    # Two distinct vectors equally far from the query: both are candidates.
    f = _file([([0.0, 0.2], Behaviour.SEARCH_FOR_FOOD), ([0.0, 0.0, 0.2], Behaviour.GO_HOME)])
    weights = RecallLearner().fit([f]).candidates(np.zeros(8))
    assert weights[Behaviour.SEARCH_FOR_FOOD] == 1 and weights[Behaviour.GO_HOME] == 1


def test_same_rng_same_choices() -> None:
    f = _file([([0.0, 0.1], Behaviour.MOVE_SLOWLY), ([0.0, 0.1], Behaviour.ORIENT_WITH_FOOD)])
    learner = RecallLearner().fit([f])
    x = np.array([0.0, 0.1] + [0.0] * 6)
    a = [learner.predict(x, np.random.default_rng(5)) for _ in range(1)]
    b = [learner.predict(x, np.random.default_rng(5)) for _ in range(1)]
    assert a == b


def test_bad_sets_and_inputs() -> None:
    complete = _file([([0.0, 0.1], Behaviour.MOVE_SLOWLY)])
    incomplete = _file([([0.0, 0.1], Behaviour.MOVE_SLOWLY)], complete=False)
    with pytest.raises(DataError, match="no experience files"):
        RecallLearner().fit([])
    with pytest.raises(DataError, match="only incomplete"):
        RecallLearner().fit([incomplete])
    other = _file([([0.0, 0.1], Behaviour.MOVE_SLOWLY)], variant=StateVariant.DISCRETISED)
    with pytest.raises(DataError, match="variant"):
        RecallLearner().fit([complete, other])
    with pytest.raises(ConfigError, match="vote"):
        RecallLearner(vote="magic").fit([complete])
    learner = RecallLearner().fit([complete, incomplete])
    with pytest.raises(DataError, match="8 finite"):
        learner.predict(np.full(8, np.nan), np.random.default_rng(0))
    with pytest.raises(ConfigError, match="fit"):
        RecallLearner().predict(np.zeros(8), np.random.default_rng(0))


def test_knn_votes_reach_beyond_the_nearest() -> None:
    f = _file(
        [
            ([0.0, 0.10], Behaviour.ORIENT_WITH_FOOD),
            ([0.0, 0.11], Behaviour.MOVE_SLOWLY),
            ([0.0, 0.12], Behaviour.MOVE_SLOWLY),
        ]
    )
    x = np.array([0.0, 0.10] + [0.0] * 6)
    assert RecallLearner().fit([f]).candidates(x)[Behaviour.MOVE_SLOWLY] == 0
    assert RecallLearner(vote="knn", k=3).fit([f]).candidates(x)[Behaviour.MOVE_SLOWLY] > 0
