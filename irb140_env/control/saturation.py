"""Torque saturation at the actuator limits, with a count of the saturated steps."""

from __future__ import annotations

import numpy as np

__all__ = ["TorqueLimiter"]


class TorqueLimiter:
    """Clip joint torques to ±tau_max_nm and count how often that happened.

    Args:
        tau_max_nm: per-joint torque limits [N m], shape (3,), > 0.

    Attributes:
        steps: number of torques clipped so far (calls).
        saturated_steps: calls in which at least one joint was clipped.
    """

    def __init__(self, tau_max_nm: np.ndarray) -> None:
        limits = np.asarray(tau_max_nm, dtype=float)
        if limits.shape != (3,) or not (np.isfinite(limits).all() and (limits > 0).all()):
            raise ValueError(f"tau_max_nm must be 3 positive numbers, got {tau_max_nm!r}")
        self.tau_max_nm = limits
        self._low = -limits
        self.reset()

    def reset(self) -> None:
        """Zero the counters."""
        self.steps = 0
        self.saturated_steps = 0

    def __call__(self, tau_nm: np.ndarray) -> tuple[np.ndarray, bool]:
        """(clipped torque (3,) [N m], whether any joint was clipped). A non-finite torque
        is passed through unclipped for the caller to detect."""
        self.steps += 1
        clipped = np.minimum(np.maximum(tau_nm, self._low), self.tau_max_nm)
        saturated = bool((clipped != tau_nm).any())
        self.saturated_steps += saturated
        return clipped, saturated

    @property
    def saturation_fraction(self) -> float:
        """Fraction of calls with a clipped joint (0 before the first call)."""
        return self.saturated_steps / self.steps if self.steps else 0.0
