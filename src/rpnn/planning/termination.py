"""When a planner stops (paper §4.3)."""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from rpnn.errors import ConfigError


@dataclass(frozen=True)
class Termination:
    """Stop at ``cost <= (1 + epsilon) c*`` or after ``max_samples`` samples.

    Parameters
    ----------
    epsilon : float or None
        Relative tolerance on the optimal cost (paper: 0.03); ``None``: no target cost,
        the whole budget runs (and :func:`rpnn.plan` does not call the oracle).
    max_samples : int
        Sample budget (paper: 5 000). Large budgets (e.g. 200 000) suit convergence studies.
    time_limit_s : float or None
        Optional wall-clock limit.
    """

    epsilon: float | None = 0.03
    max_samples: int = 5000
    time_limit_s: float | None = None

    def __post_init__(self) -> None:
        if self.epsilon is not None and not self.epsilon >= 0:
            raise ConfigError(f"epsilon must be >= 0, got {self.epsilon}")
        if self.max_samples < 1:
            raise ConfigError(f"max_samples must be at least 1, got {self.max_samples}")
        if self.time_limit_s is not None and not self.time_limit_s > 0:
            raise ConfigError(f"time limit must be > 0 seconds, got {self.time_limit_s}")

    def target(self, c_star: float | None) -> float:
        """The cost that counts as success; ``nan`` without a known ``c*`` or a target."""
        if c_star is None or self.epsilon is None:
            return float("nan")
        return (1.0 + self.epsilon) * float(c_star)

    @staticmethod
    def reached(cost: float, target: float) -> bool:
        if np.isnan(target):
            return bool(np.isfinite(cost))
        return bool(cost <= target)
