"""CH Figure 4 in its own scene (spec §1 revised): where each imitator spends its time.

Run from the repository root::

    .venv/bin/python docs/decisions/probes/negative_signal_time.py 1000 1001 1002 1003

For each root seed it runs ``negative-signal``'s runs (10 runs of 7 episodes, red on the
way to green) for the imitator primed with +1 only and the one primed with +1 and −1,
with the experiment's priming (``--priming point`` for spec §6's first form), and
prints, per kind of imitator over all its steps:
- the average distance from red, the experiment's measure (an episode ends when green is
  touched, so every step is on the way there or wandering);
- the share of steps within 5 cm of red (at it, or pressed against it) and beyond 60 cm;
- the episodes that reached green, and their mean length in seconds.
The episodes are the experiment's own (``go_to_green.make_imitator``, ``make_env``); the
loop is ``imitator_episode``'s, with each step's distance kept.
"""

from __future__ import annotations

import argparse
import json
import sys
from typing import Any

import numpy as np

from vicarious.execution.go_to_green import make_env, make_imitator
from vicarious.experiments.negative_signal import CONDITIONS, NegativeSignalConfig


def _episode(agent: Any, env: Any, decision_steps: int, seed: int) -> list[float]:
    """Distances from red (cm), one per step, until green is touched or the cap."""
    obs, info = env.reset(seed=seed)
    action = agent.start(obs)
    out: list[float] = []
    while action is not None:
        reward, terminated, truncated = 0.0, False, False
        for _ in range(decision_steps):
            obs, r, terminated, truncated, info = env.step(action)
            reward += r
            out.append(100.0 * float(info["distance_to_red"]))
            if terminated or truncated:
                break
        action = agent.step(reward, obs, terminated=terminated, truncated=truncated)
    return out


def probe(seed: int, priming: str) -> dict[str, Any]:
    """Both imitators' steps on root seed ``seed``, summarised."""
    config = NegativeSignalConfig(seed=seed, priming=priming, beside=None)
    vl = config.as_vl()
    out: dict[str, Any] = {"seed": seed, "priming": priming}
    for name, signals in CONDITIONS.items():
        steps: list[float] = []
        reached, lengths = 0, []
        for k in range(config.runs):
            rng = np.random.default_rng([seed, k])
            demo_rng = np.random.default_rng([seed, k, 1])
            agent = make_imitator(vl, signals, int(rng.integers(2**63 - 1)), demo_rng)
            env = make_env(vl)
            for _ in range(config.episodes):
                d = _episode(agent, env, vl.decision_steps, int(rng.integers(2**31 - 1)))
                steps += d
                lengths.append(len(d))
                reached += len(d) < vl.max_steps
        a = np.array(steps)
        out[name] = {
            "distance_cm": round(float(a.mean()), 1),
            "within_5cm": round(float((a < 5.0).mean()), 3),
            "beyond_60cm": round(float((a > 60.0).mean()), 3),
            "reached": reached,
            "episodes": config.runs * config.episodes,
            "mean_episode_s": round(0.1 * float(np.mean(lengths)), 1),
        }
    return out


def main(argv: list[str]) -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("seeds", nargs="+", type=int)
    parser.add_argument("--priming", default="action")
    args = parser.parse_args(argv)
    for seed in args.seeds:
        print(json.dumps(probe(seed, args.priming)), flush=True)


if __name__ == "__main__":
    main(sys.argv[1:])
