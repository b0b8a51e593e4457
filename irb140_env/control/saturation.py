"""Torque saturation at the actuator limits, with a count of the saturated steps."""

from __future__ import annotations

import numpy as np
from numba import njit

__all__ = ["TorqueLimiter", "clip_torque"]


@njit(cache=True, nogil=True)
def clip_torque(tau_nm, tau_max_nm, out):
    """out (3,) = tau_nm (3,) [N m] clipped to ±tau_max_nm (3,); returns whether a joint
    was clipped (a non-finite torque passes unclipped and counts as clipped)."""
    clipped = False
    for j in range(tau_nm.shape[0]):
        value = tau_nm[j]  # NaN fails both comparisons: passed through
        if value > tau_max_nm[j]:
            value = tau_max_nm[j]
        elif value < -tau_max_nm[j]:
            value = -tau_max_nm[j]
        out[j] = value
        clipped |= value != tau_nm[j]
    return clipped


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
        self.reset()

    def reset(self) -> None:
        """Zero the counters."""
        self.steps = 0
        self.saturated_steps = 0

    def count(self, saturated: bool) -> None:
        """Count one torque, clipped elsewhere (`saturate`) if `saturated`."""
        self.steps += 1
        self.saturated_steps += bool(saturated)

    @property
    def saturation_fraction(self) -> float:
        """Fraction of calls with a clipped joint (0 before the first call)."""
        return self.saturated_steps / self.steps if self.steps else 0.0
