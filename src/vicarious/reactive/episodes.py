"""Running a Q(λ) learner on any Gymnasium-style environment (duck-typed, no import of gym)."""

from __future__ import annotations

from dataclasses import dataclass
from typing import Any, Protocol

from vicarious.reactive.qlambda import WatkinsQLambda

__all__ = ["EpisodeResult", "StepEnv", "run_episode"]


class StepEnv(Protocol):
    """The part of the Gymnasium ``Env`` contract the learner needs."""

    def reset(
        self, *, seed: int | None = None, options: dict[str, Any] | None = None
    ) -> tuple[Any, dict[str, Any]]:
        """Start an episode."""
        ...

    def step(self, action: Any) -> tuple[Any, float, bool, bool, dict[str, Any]]:
        """Take one action."""
        ...


@dataclass(frozen=True)
class EpisodeResult:
    """What one episode came to.

    Attributes:
        steps: Actions taken.
        total_reward: Undiscounted sum of rewards.
        terminated: Ended in a terminal state (rather than by truncation or the cap).
    """

    steps: int
    total_reward: float
    terminated: bool


def run_episode(
    agent: WatkinsQLambda,
    env: StepEnv,
    *,
    seed: int | None = None,
    max_steps: int | None = None,
    learn: bool = True,
) -> EpisodeResult:
    """Run ``agent`` in ``env`` for one episode, learning as it goes (spec §6 loop).

    Args:
        agent: The learner.
        env: A Gymnasium-style environment.
        seed: Passed to ``env.reset``.
        max_steps: Stop (as a truncation) after this many steps; ``None``: the env decides.
        learn: ``False`` acts greedily and leaves the weights alone (evaluation).
    """
    obs, _ = env.reset(seed=seed)
    total, steps = 0.0, 0
    if not learn:
        while True:
            obs, r, term, trunc, _ = env.step(agent.greedy_action(obs))
            steps += 1
            total += float(r)
            if term or trunc or (max_steps is not None and steps >= max_steps):
                return EpisodeResult(steps, total, bool(term))
    action: int | None = agent.start(obs)
    while action is not None:
        obs, r, term, trunc, _ = env.step(action)
        steps += 1
        total += float(r)
        cap = max_steps is not None and steps >= max_steps
        action = agent.step(r, obs, terminated=bool(term), truncated=bool(trunc) or cap)
        if action is None:
            return EpisodeResult(steps, total, bool(term))
    return EpisodeResult(steps, total, False)  # pragma: no cover - start always acts
