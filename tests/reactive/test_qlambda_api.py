"""Watkins's Q(λ): determinism, priming, features and bad input."""

from __future__ import annotations

import math

import numpy as np
import pytest

from vicarious.reactive import FeatureMap, ReactiveError, WatkinsQLambda


def stream(seed: int, n: int = 500) -> tuple[np.ndarray, np.ndarray]:
    rng = np.random.default_rng(seed)
    return (rng.random((n, 6)) < 0.3).astype(float), (rng.random(n) < 0.05).astype(float)


def drive(agent: WatkinsQLambda, seed: int) -> list[int | None]:
    xs, rs = stream(seed)
    actions: list[int | None] = [agent.start(xs[0])]
    for k in range(1, len(xs)):
        actions.append(agent.step(rs[k], xs[k], terminated=k == len(xs) - 1))
    return actions


def test_same_seed_same_result_bit_for_bit() -> None:
    a, b = WatkinsQLambda(6, 3, seed=7), WatkinsQLambda(6, 3, seed=7)
    assert drive(a, 1) == drive(b, 1)
    assert np.array_equal(a.weights_, b.weights_)
    c = WatkinsQLambda(6, 3, seed=8)
    drive(c, 1)
    assert not np.array_equal(a.weights_, c.weights_)


def test_settings_are_stored_unchanged_and_learned_attributes_appear_on_use() -> None:
    agent = WatkinsQLambda(6, 3, alpha=0.3, seed=1)
    assert agent.alpha == 0.3 and not hasattr(agent, "weights_")
    agent.start(np.zeros(6))
    assert agent.weights_.shape == (3, 7) and agent.trace_.shape == (3, 7)


def test_positive_priming_raises_q_and_negative_lowers_it() -> None:
    x_m = np.array([0, 1, 0, 0, 0, 0.0])
    agent = WatkinsQLambda(6, 3, seed=0).prime(x_m, +1)
    # Spec §6: δ_a = 1 − 0 for every action, w_a += α δ φ(x_m) → Q = α‖φ‖² = 0.3.
    np.testing.assert_allclose(agent.q_values(x_m), [0.3, 0.3, 0.3])
    assert not agent.trace_.any()
    x_r = np.array([0, 0, 0, 0, 1, 0.0])
    before = agent.q_values(x_r)
    agent.prime(x_r, -1)
    assert (agent.q_values(x_r) < before).all()
    assert (agent.q_values(x_m) > agent.q_values(x_r)).all()


def test_trajectory_priming_credits_the_observed_path() -> None:
    path = [np.array([1, 0, 0, 0, 0, 0.0])]
    x_m = np.array([0, 1, 0, 0, 0, 0.0])
    plain = WatkinsQLambda(6, 3, seed=0).prime(x_m, 1)
    traj = WatkinsQLambda(6, 3, seed=0).prime(x_m, 1, path=path)
    assert plain.weights_[0, 1] == 0.0
    np.testing.assert_allclose(traj.weights_[:, 1], 0.15 * 0.16)  # decayed by γλ once


def test_action_priming_moves_only_the_seen_action_and_so_the_choice() -> None:
    x_m = np.array([0, 0, 0, 0, 1, 0.0])  # red in front, where the model bumped it
    seen = WatkinsQLambda(6, 3, seed=0).prime(x_m, -1, action=0)
    # δ = −1 − 0 for the seen action alone, its trace on the input's features only:
    # Q(x_m, 0) = −α = −0.15, the other actions stay 0, and so does every bias weight.
    np.testing.assert_allclose(seen.q_values(x_m), [-0.15, 0.0, 0.0])
    assert seen.greedy_action(x_m) != 0 and not seen.trace_.any()
    assert not seen.weights_[:, 0].any()
    np.testing.assert_allclose(seen.q_values(np.zeros(6)), 0.0)  # nothing seen: unchanged
    every = WatkinsQLambda(6, 3, seed=0).prime(x_m, -1)
    q = every.q_values(x_m)
    assert q[0] == q[1] == q[2]  # spec §6's priming moves every action alike
    with pytest.raises(ReactiveError, match="outside"):
        WatkinsQLambda(6, 3, seed=0).prime(x_m, -1, action=3)


def test_similarity_reward_adds_reward_at_primed_inputs() -> None:
    x_m = np.array([0, 1, 0, 0, 0, 0.0])
    agents = [WatkinsQLambda(6, 3, seed=0, similarity_reward=s).prime(x_m, 1) for s in (0.0, 0.5)]
    for agent in agents:
        agent.start(np.zeros(6), action=0)
        agent.step(0.0, x_m, terminated=True)
    assert agents[1].weights_[0, 0] > agents[0].weights_[0, 0]


def test_shaping_pays_steps_toward_the_primed_input_and_charges_steps_away() -> None:
    x_m = np.array([0, 1, 0, 1, 0, 0.0])
    far, near = np.zeros(6), np.array([0, 1, 0, 0, 0, 0.0])

    def first_update(shaping: float, frm: np.ndarray, to: np.ndarray) -> float:
        agent = WatkinsQLambda(6, 3, seed=0, shaping=shaping).prime(x_m, 1)
        before = agent.weights_[0, 0]
        agent.start(frm, action=0)
        agent.step(0.0, to, next_action=0)
        return float(agent.weights_[0, 0] - before)

    off = first_update(0.0, far, near)
    assert first_update(1.0, far, near) > off  # one feature closer to x_m
    assert first_update(1.0, near, far) < first_update(0.0, near, far)  # one feature away
    # without a positive priming there is no potential, so nothing changes
    plain = [WatkinsQLambda(6, 3, seed=0, shaping=s) for s in (0.0, 1.0)]
    for agent in plain:
        agent.start(far, action=0)
        agent.step(0.0, near, terminated=True)
    np.testing.assert_array_equal(plain[0].weights_, plain[1].weights_)


def test_exploration_can_be_kept_to_some_actions() -> None:
    agent = WatkinsQLambda(6, 5, epsilon=1.0, seed=0)
    x = np.zeros(6)
    assert {agent.start(x) for _ in range(200)} == {0, 1, 2, 3, 4}
    assert {agent.start(x, explore=(0, 1, 2)) for _ in range(200)} == {0, 1, 2}
    agent.start(x)
    assert {agent.step(0.0, x, explore=(3,)) for _ in range(50)} == {3}


def test_a_greedy_learner_does_not_explore() -> None:
    agent = WatkinsQLambda(6, 5, epsilon=1.0, seed=0)
    x = np.zeros(6)
    agent.initialize()
    agent.weights_[3, 0] = 1.0
    assert {agent.start(x, greedy=True) for _ in range(200)} == {3}
    assert {agent.step(0.0, x, greedy=True) for _ in range(50)} == {3}
    agent.greedy = False
    assert len({agent.start(x) for _ in range(200)}) == 5


def test_quadratic_and_onehot_features() -> None:
    phi = FeatureMap("quadratic", 3)(np.array([1.0, 2.0, 3.0]))
    np.testing.assert_allclose(phi, [1, 1, 2, 3, 1, 2, 3, 4, 6, 9])
    assert FeatureMap("onehot", 4)(2).tolist() == [0, 0, 1, 0]
    agent = WatkinsQLambda(6, 3, features="quadratic", seed=0)
    agent.start(np.ones(6))
    assert agent.weights_.shape == (3, 28)


def test_features_without_the_constant_feature() -> None:
    x = np.array([0.5, 0.0, 2.0])
    assert FeatureMap("linear", 3, bias=False)(x).tolist() == [0.5, 0.0, 2.0]
    quadratic = FeatureMap("quadratic", 2, bias=False)(np.array([1.0, 2.0]))
    assert quadratic.tolist() == [1.0, 2.0, 1.0, 2.0, 4.0]
    assert not FeatureMap("linear", 3, bias=False).has_bias
    assert FeatureMap("linear", 3).has_bias and not FeatureMap("onehot", 3).has_bias
    # Nothing in sight gives Q = 0 for every action, whatever was learnt elsewhere: the
    # credit of driving at green does not spread to where green is not seen.
    agent = WatkinsQLambda(3, 2, bias=False, seed=0).initialize()
    agent.prime(np.array([1.0, 0.0, 0.0]), 1.0, action=0)
    agent.start(np.array([1.0, 0.0, 0.0]), action=0)
    agent.step(1.0, np.array([1.0, 0.0, 0.0]), terminated=True)
    assert agent.q_values(np.zeros(3)).tolist() == [0.0, 0.0]
    with pytest.raises(ReactiveError, match="bias"):
        FeatureMap("linear", 3, bias=1)  # type: ignore[arg-type]


@pytest.mark.parametrize(
    ("kwargs", "match"),
    [
        ({"alpha": 0.0}, "alpha"),
        ({"alpha": -1.0}, "alpha"),
        ({"gamma": 0.0}, "gamma"),
        ({"gamma": 1.5}, "gamma"),
        ({"lam": 2.0}, "lam"),
        ({"epsilon": -0.1}, "epsilon"),
        ({"features": "cubic"}, "features"),
        ({"n_actions": 0}, "n_actions"),
        ({"shaping": -1.0}, "shaping"),
        ({"shaping": math.nan}, "shaping"),
    ],
)
def test_bad_settings(kwargs: dict[str, object], match: str) -> None:
    args = {"n_inputs": 6, "n_actions": 3, **kwargs}
    with pytest.raises(ReactiveError, match=match):
        WatkinsQLambda(**args).initialize()  # type: ignore[arg-type]


def test_bad_inputs() -> None:
    agent = WatkinsQLambda(6, 3, seed=0)
    with pytest.raises(ReactiveError, match="shape"):
        agent.start(np.zeros(5))
    with pytest.raises(ReactiveError, match="outside an episode"):
        agent.step(0.0, np.zeros(6))
    agent.start(np.zeros(6))
    with pytest.raises(ReactiveError, match="reward"):
        agent.step(math.nan, np.zeros(6))
    bad = np.zeros(6)
    bad[2] = np.nan
    with pytest.raises(ReactiveError, match="non-finite"):
        agent.step(0.0, bad)
    with pytest.raises(ReactiveError, match="action 3"):
        agent.step(0.0, np.zeros(6), next_action=3)
    with pytest.raises(ReactiveError, match="action"):
        agent.start(np.zeros(6), action=-1)
    with pytest.raises(ReactiveError, match=r"\+1 or -1"):
        agent.prime(np.zeros(6), 0.5)
    assert not agent.weights_.any()  # nothing bad reached the weights
    tab = WatkinsQLambda(4, 2, features="onehot")
    with pytest.raises(ReactiveError, match="outside"):
        tab.start(4)
    with pytest.raises(ReactiveError, match="int state index"):
        tab.start(1.5)
    assert issubclass(ReactiveError, ValueError)
