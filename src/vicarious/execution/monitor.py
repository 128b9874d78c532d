"""Execution monitoring (CH §3.6, spec §7): success when every effect holds, failure by timeout."""

from __future__ import annotations

import math
from dataclasses import dataclass, field

from vicarious.errors import ConfigError
from vicarious.planning import Operator

__all__ = ["CH_TIMING", "RHO", "T0", "StepMonitor", "Timing"]

#: Initial timeout of an operator, simulated seconds (spec §7 [P]).
T0 = 600.0
#: The timeout is multiplied by this each time one more expected effect becomes true
#: (CH §3.6: "the timeout value is decreased whenever an expected effect of the operator
#: becomes true"; the factor is spec §7's choice).
RHO = 0.5


@dataclass(frozen=True)
class Timing:
    """When an attempt is given up (spec §7): after ``t0`` seconds, times ``rho`` per
    expected effect that comes true (CH §3.6).

    Raises:
        ConfigError: for a ``t0`` that is not a positive number or a ``rho`` outside (0, 1].
    """

    t0: float = T0
    rho: float = RHO

    def __post_init__(self) -> None:
        if not (self.t0 > 0 and math.isfinite(self.t0)):
            raise ConfigError(f"timing: t0 must be a positive number of seconds, got {self.t0!r}")
        if not 0 < self.rho <= 1:
            raise ConfigError(f"timing: rho must be in (0, 1], got {self.rho!r}")


#: Spec §7's timing.
CH_TIMING = Timing()


@dataclass
class StepMonitor:
    """Watches one attempt at one operator.

    Attributes:
        operator: The operator under way (its effects are its add list).
        started: Simulated time the attempt began.
        held: The conditions that held when it began. Its effects among them are seen,
            but they did not *become* true, so they leave the timeout as it is (CH §3.6:
            "the timeout value is decreased whenever an expected effect of the operator
            becomes true"): a carrying step's Holding-X does not halve its time.
        timeout: The current timeout, seconds from ``started``.
        seen: Effects seen true at least once during the attempt.
    """

    operator: Operator
    started: float
    t0: float = T0
    rho: float = RHO
    held: frozenset[str] = frozenset()
    timeout: float = 0.0
    seen: set[str] = field(default_factory=set)

    def __post_init__(self) -> None:
        self.timeout = self.t0
        self.seen = set(self.operator.add & self.held)

    def update(self, state: frozenset[str], now: float) -> str:
        """``"succeeded"``, ``"failed"`` or ``"running"`` given the state at time ``now``."""
        effects = self.operator.add
        if effects <= state:
            return "succeeded"
        new = (effects & state) - self.seen
        for _ in new:
            self.timeout *= self.rho
        self.seen |= new
        if now - self.started >= self.timeout:
            return "failed"
        return "running"

    @property
    def suspects(self) -> frozenset[str]:
        """Effects never seen true: the ones repair deletes (CH §3.6)."""
        return frozenset(self.operator.add - self.seen)
