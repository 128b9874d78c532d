"""Vicarious priming (CH §3.2, spec §6): a demonstrator's signal updates the imitator's weights."""

from __future__ import annotations

from collections.abc import Sequence

import numpy as np
import numpy.typing as npt

from vicarious.reactive.errors import ReactiveError

__all__ = ["SIGNALS", "check_signal", "primed_update", "trajectory_trace"]

FloatArray = npt.NDArray[np.float64]

#: The vicarious signals: the demonstrator's pleasure (+1) and displeasure (−1) (CH §3.1.1).
SIGNALS = (1.0, -1.0)


def check_signal(signal: float) -> float:
    """``signal`` as a float if it is +1 or −1.

    Raises:
        ReactiveError: for any other value.
    """
    value = float(signal)
    if value not in SIGNALS:
        raise ReactiveError(f"a vicarious signal must be +1 or -1, got {signal!r}")
    return value


def trajectory_trace(phis: Sequence[FloatArray], decay: float) -> FloatArray:
    """The replacing trace left by walking the observed path ``phis`` (oldest first).

    Beyond the paper (spec §6 variant): at each observed input the trace decays by
    ``decay`` (= γλ) and the input's active features are set to φ — the same
    recursion the learner runs along its own path, here along the demonstrator's.
    """
    if len(phis) == 0:
        raise ReactiveError("a trajectory trace needs at least one input")
    z = np.zeros_like(phis[0])
    for phi in phis:
        z *= decay
        active = phi != 0.0
        z[active] = phi[active]
    return z


def primed_update(
    weights: FloatArray,
    trace: FloatArray,
    phi_m: FloatArray,
    signal: float,
    alpha: float,
    action: int | None = None,
) -> None:
    """Spec §6 priming, in place: for every action a, δ_a = σ − Q(x_m, a); w_a += α δ_a z_a.

    The model's action is not observed, so every action's trace is set (z_a = ``trace``,
    φ(x_m) in the paper's form) and every action is moved toward the signal.

    Args:
        weights: The (n_actions, n_features) weights, updated in place.
        trace: The trace shared by all actions (φ(x_m), or a trajectory trace).
        phi_m: φ of the demonstrator's input at the signal, as the imitator senses it.
        signal: σ, +1 or −1.
        alpha: The step size.
        action: Beyond the paper: the model's action, seen in its motion. Only that
            action's trace is set and only its weights move — CH §3.2's vicarious
            learning "by observing both the actions of and rewards to the other agent".
    """
    if action is not None:
        weights[action] += alpha * (signal - float(weights[action] @ phi_m)) * trace
        return
    deltas = signal - weights @ phi_m
    weights += alpha * np.outer(deltas, trace)
