"""The controller interface: measured joint state and time in, joint torque out.

Gains are arguments of every call, not constructor settings, so that a scheduler (or a
learning agent) can change them at every control step. Controllers return the torque
their law asks for; saturation at the actuator limits is `saturation.TorqueLimiter`'s
job, applied (and counted) where the torque meets the plant.
"""

from __future__ import annotations

from abc import ABC, abstractmethod

import numpy as np

__all__ = ["Controller", "check_gains", "PAPER_KP", "PAPER_KD"]

PAPER_KP = 250.0
"""The paper's Kp = diag(250, 250, 250) [N m/rad for PD+]."""
PAPER_KD = 50.0
"""The paper's Kd = diag(50, 50, 50) [N m s/rad for PD+]."""


def check_gains(kp: float | np.ndarray, kd: float | np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Diagonal gains as two (3,) arrays; scalars apply to every joint.

    Raises:
        ValueError: a gain that is negative, not finite or of the wrong shape.
    """
    out = []
    for name, gain in (("kp", kp), ("kd", kd)):
        array = np.asarray(gain, dtype=float)
        if array.ndim == 0:
            array = np.full(3, float(array))
        if array.shape != (3,):
            raise ValueError(f"{name} must be a scalar or 3 values (diagonal), got {gain!r}")
        if not (np.isfinite(array).all() and (array >= 0.0).all()):
            raise ValueError(f"{name} must be finite and >= 0, got {array.tolist()}")
        out.append(array)
    return out[0], out[1]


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
