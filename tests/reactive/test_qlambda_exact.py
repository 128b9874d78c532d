"""Watkins's Q(λ) against value iteration on FrozenLake (deterministic 4×4), and the cut."""

from __future__ import annotations

import gymnasium as gym
import numpy as np
import pytest

from vicarious.reactive import WatkinsQLambda, run_episode

GAMMA = 0.8


def value_iteration(env: gym.Env, gamma: float) -> np.ndarray:
    """Q* of a toy-text env from its transition table."""
    P = env.unwrapped.P  # type: ignore[attr-defined]
    n_s, n_a = env.observation_space.n, env.action_space.n  # type: ignore[attr-defined]
    Q = np.zeros((n_s, n_a))
    for _ in range(500):
        V = Q.max(axis=1)
        Q = np.array(
            [
                [
                    sum(p * (r + (0.0 if d else gamma * V[s2])) for p, s2, r, d in P[s][a])
                    for a in range(n_a)
                ]
                for s in range(n_s)
            ]
        )
    return Q


@pytest.fixture(scope="module")
def lake() -> gym.Env:
    return gym.make("FrozenLake-v1", is_slippery=False)


def learn(env: gym.Env, cut: bool, seed: int, episodes: int = 3000) -> WatkinsQLambda:
    # Paper's α, λ, γ; a fixed ε = 0.5 so every action keeps being tried (constant α
    # reaches Q* exactly on a deterministic task once every TD error is zero).
    agent = WatkinsQLambda(16, 4, features="onehot", epsilon=0.5, cut=cut, seed=seed)
    for e in range(episodes):
        run_episode(agent, env, seed=seed * 100_000 + e, max_steps=100)
    return agent


@pytest.mark.parametrize("seed", [0, 1, 3])
def test_converges_to_q_star_at_start(lake: gym.Env, seed: int) -> None:
    q_star = value_iteration(lake, GAMMA)
    assert q_star[0].max() == pytest.approx(GAMMA**5)  # 6 steps to the goal
    agent = learn(lake, cut=True, seed=seed)
    assert np.abs(agent.q_values(0) - q_star[0]).max() < 1e-3
    # The greedy policy is optimal: it reaches the goal in the fewest steps.
    out = run_episode(agent, lake, seed=0, max_steps=100, learn=False)
    assert out.terminated and out.total_reward == 1.0 and out.steps == 6


def test_cut_stops_exploratory_returns_reaching_greedy_values() -> None:
    """One hand-made episode: 0 -a0-> 1 -a1 (non-greedy)-> terminal with r = −1."""
    results = {}
    for cut in (True, False):
        agent = WatkinsQLambda(3, 2, features="onehot", cut=cut, seed=0).initialize()
        agent.weights_[0, 1] = 1.0  # action 0 is greedy in state 1
        agent.start(0, action=0)
        assert agent.step(0.0, 1, next_action=1) == 1  # exploratory
        agent.step(-1.0, 2, terminated=True)
        results[cut] = agent.weights_.copy()
    alpha, gamma, lam = 0.15, 0.8, 0.2
    first = alpha * (0.0 + gamma * 1.0)  # Q(0, a0) after the first TD error
    np.testing.assert_allclose(results[True][0, 0], first, atol=1e-15)
    # Without the cut the −1 of the exploratory step leaks into Q(0, a0) via γλ.
    np.testing.assert_allclose(results[False][0, 0], first + alpha * gamma * lam * -1.0)
    np.testing.assert_allclose(results[True][1, 1], results[False][1, 1])


def test_without_cut_differs_from_watkins_along_learning(lake: gym.Env) -> None:
    """The same runs without the cut learn different (not the greedy policy's) values.

    On this deterministic task both end near Q* (δ = 0 at Q* for every action, so Q*
    is a fixed point with or without the cut — see docs/reactive.md); along the way the
    no-cut learner's start values carry exploratory returns and lag behind Watkins's.
    """
    q_star = value_iteration(lake, GAMMA)
    errs = {
        cut: np.abs(learn(lake, cut=cut, seed=0, episodes=3000).q_values(0) - q_star[0]).max()
        for cut in (True, False)
    }
    assert errs[True] < 1e-9
    assert errs[False] > 100 * errs[True]
