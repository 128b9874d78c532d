"""Feature maps φ for the linear Q-function: linear [1, x], one-hot (tabular), quadratic."""

from __future__ import annotations

import math
from typing import Any

import numpy as np
import numpy.typing as npt

from vicarious.reactive.errors import ReactiveError

__all__ = ["FEATURES", "FeatureMap", "make_features"]

#: The feature kinds by name (spec §6: linear is the paper's; the others are options).
FEATURES = ("linear", "onehot", "quadratic")

FloatArray = npt.NDArray[np.float64]


class FeatureMap:
    """φ(x) for one kind of features over inputs of a fixed size.

    Args:
        kind: ``"linear"``: φ(x) = [1, x] (CH §4.2, spec §6). ``"onehot"``: the input is
            a state index s in [0, n_inputs) and φ(s) is the unit vector e_s, so the
            linear learner is exactly tabular. ``"quadratic"`` (beyond the paper):
            φ(x) = [1, x, x_i x_j for i ≤ j], a second-order (bilinear) form.
        n_inputs: Input dimension (number of states for ``"onehot"``).
        bias: Whether φ starts with the constant feature 1 (linear and quadratic; one-hot
            has none). CH §3.5 speaks of a "weighted linear function" and gives no constant
            term; spec §6 wrote φ = [1, x]. Without it, an input with nothing in sight
            (x = 0) has Q = 0 for every action, so what is learnt where the goal is in
            view is not carried to where it is not (docs/decisions/vl-learner.md).
    """

    def __init__(self, kind: str, n_inputs: int, bias: bool = True) -> None:
        if kind not in FEATURES:
            raise ReactiveError(f"features must be one of {FEATURES}, got {kind!r}")
        if isinstance(n_inputs, bool) or not isinstance(n_inputs, int | np.integer):
            raise ReactiveError(f"n_inputs must be an int, got {n_inputs!r}")
        if n_inputs < 1:
            raise ReactiveError(f"n_inputs must be ≥ 1, got {n_inputs}")
        if not isinstance(bias, bool):
            raise ReactiveError(f"bias must be True or False, got {bias!r}")
        self.kind = kind
        self.n_inputs = int(n_inputs)
        self.bias = bias and kind != "onehot"
        offset = 1 if self.bias else 0
        self._offset = offset
        iu, ju = np.triu_indices(self.n_inputs)
        self._iu, self._ju = iu, ju
        self._shape = (self.n_inputs,)
        if kind == "linear":
            self.size = offset + self.n_inputs
        elif kind == "onehot":
            self.size = self.n_inputs
        else:
            self.size = offset + self.n_inputs + iu.size
        self._template = np.zeros(self.size)
        if self.bias:
            self._template[0] = 1.0  # the bias feature of φ(x) = [1, x, …]

    @property
    def has_bias(self) -> bool:
        """Whether φ_0 is the constant feature 1 (linear and quadratic with ``bias``)."""
        return self.bias

    def __call__(self, obs: Any, check_finite: bool = True) -> FloatArray:
        """φ(obs) as a new float64 vector of length ``size``.

        Args:
            obs: The input (a state index for ``"onehot"``).
            check_finite: Reject NaN and inf; the learner's hot loop turns this off and
                checks its Q-values instead, which any non-finite input poisons.

        Raises:
            ReactiveError: for an input of the wrong shape, a state index out of range
                or a non-finite entry.
        """
        if self.kind == "onehot":
            if isinstance(obs, bool) or not isinstance(obs, int | np.integer):
                arr = np.asarray(obs)
                if arr.shape != () or not np.issubdtype(arr.dtype, np.integer):
                    raise ReactiveError(f"one-hot input must be an int state index, got {obs!r}")
                obs = int(arr)
            s = int(obs)
            if not 0 <= s < self.n_inputs:
                raise ReactiveError(f"state index {s} is outside [0, {self.n_inputs})")
            phi = np.zeros(self.n_inputs)
            phi[s] = 1.0
            return phi
        x = np.asarray(obs, dtype=np.float64)
        if x.shape != self._shape:
            raise ReactiveError(f"observation must have shape ({self.n_inputs},), got {x.shape}")
        # A copy of a template with φ_0 = 1 already set: the cheapest way to build φ.
        phi = self._template.copy()
        start = self._offset
        phi[start : start + self.n_inputs] = x
        if self.kind == "quadratic":
            phi[start + self.n_inputs :] = x[self._iu] * x[self._ju]
        # NaN or inf anywhere makes the sum non-finite: one reduction checks them all.
        if check_finite and not math.isfinite(phi.sum()):
            raise ReactiveError(f"observation has a non-finite entry: {x.tolist()}")
        return phi


def make_features(kind: str, n_inputs: int, bias: bool = True) -> FeatureMap:
    """The feature map of ``kind`` for inputs of size ``n_inputs`` (see ``FeatureMap``)."""
    return FeatureMap(kind, n_inputs, bias)
