"""The controller interface: measured joint state and time in, joint torque out.

Gains are arguments of every call, not constructor settings, so that a scheduler (or a
learning agent) can change them at every control step. Controllers return the torque
their law asks for; saturation at the actuator limits is `saturation.TorqueLimiter`'s
job, applied (and counted) where the torque meets the plant.
"""

from __future__ import annotations

import math
from abc import ABC, abstractmethod

import numpy as np

__all__ = ["Controller", "check_gains", "DEFAULT_CONTROL_PERIOD_S", "PAPER_KP", "PAPER_KD"]

DEFAULT_CONTROL_PERIOD_S = 0.004
"""The IRC5's sample time, used by the paper's experiments [s]."""

PAPER_KP = 250.0
"""The paper's Kp = diag(250, 250, 250) [N m/rad for PD+]."""
PAPER_KD = 50.0
"""The paper's Kd = diag(50, 50, 50) [N m s/rad for PD+]."""


def check_gains(kp: float | np.ndarray, kd: float | np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Diagonal gains as two (3,) arrays; scalars apply to every joint.

    Raises:
        ValueError: a gain that is negative, not finite or of the wrong shape.
    """
    return _gain("kp", kp), _gain("kd", kd)


def _gain(name: str, gain: float | np.ndarray) -> np.ndarray:
    if isinstance(gain, int | float):  # the common case, kept fast (once per control step)
        if not (gain >= 0.0 and math.isfinite(gain)):
            raise ValueError(f"{name} must be finite and >= 0, got {gain!r}")
        return np.full(3, float(gain))
    array = np.asarray(gain, dtype=float)
    if array.ndim == 0:
        array = np.full(3, float(array))
    if array.shape != (3,):
        raise ValueError(f"{name} must be a scalar or 3 values (diagonal), got {gain!r}")
    low = array.min()
    if not (low >= 0.0 and math.isfinite(array.max())):
        raise ValueError(f"{name} must be finite and >= 0, got {array.tolist()}")
    return array


class Controller(ABC):
    """τ = controller(q, q̇, t; Kp, Kd).

    Attributes:
        name: short name ("pdplus", "orbital", ...), as the CLI spells it.
    """

    name: str

    @abstractmethod
    def compute(
        self,
        q: np.ndarray,
        qd: np.ndarray,
        time_s: float,
        kp: float | np.ndarray,
        kd: float | np.ndarray,
    ) -> np.ndarray:
        """Joint torque [N m], shape (3,), for the measured q [rad] and q̇ [rad/s], shape (3,),
        at time t [s] (t = 0 when the reference is at θ = −π), with diagonal gains Kp and
        Kd (scalars or (3,); units depend on the law, see its docstring).

        Raises:
            ValueError: for negative or malformed gains.
        """

    def reset(self) -> None:  # noqa: B027 (optional hook, a no-op by default)
        """Forget any internal state (called at the start of each simulation)."""

    def info(self) -> dict:
        """The internal state worth reporting (an integral, a parameter estimate), by
        name; empty for a memoryless controller."""
        return {}
