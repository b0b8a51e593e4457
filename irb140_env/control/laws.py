"""Tracking laws U(e, ė, Q*) of eq. (13): PD+ (eq. 11) and computed torque.

A law maps an error (e, ė), a reference Q* = (q*, q̇*, q̈*) and the measured state to a
torque, using the estimator's M̂, Ĉ, Ĝ at the measured q (the caller has already called
`estimator.set_position(q)`). A law does not know where the error comes from: a
time-based tracker gives e = q − q*(t), the orbital re-design gives y = q − Φ(θ) (eq. 14);
that is what makes the re-design a wrapper rather than a second law.
"""

from __future__ import annotations

from abc import ABC, abstractmethod

import numpy as np

from .estimator import ModelEstimator
from .reference import ReferenceState

__all__ = ["TrackingLaw", "PDPlusLaw", "ComputedTorqueLaw"]


class TrackingLaw(ABC):
    """τ = U(e, ė, Q*; q, q̇)."""

    name: str

    @abstractmethod
    def torque(
        self,
        estimator: ModelEstimator,
        qd: np.ndarray,
        error: np.ndarray,
        error_rate: np.ndarray,
        reference: ReferenceState,
        kp: np.ndarray,
        kd: np.ndarray,
    ) -> np.ndarray:
        """Torque [N m], shape (3,).

        Args:
            estimator: M̂, Ĉ, Ĝ, already evaluated at the measured q.
            qd: measured q̇ [rad/s], (3,).
            error, error_rate: e [rad] and ė [rad/s], (3,).
            reference: Q* at the error's reference point.
            kp, kd: diagonal gains, (3,).
        """


class PDPlusLaw(TrackingLaw):
    """PD+ of Paden and Panja, eq. (11):
    τ = M̂(q) q̈* + Ĉ(q, q̇) q̇* + Ĝ(q) − Kp e − Kd ė, with Kp [N m/rad], Kd [N m s/rad]."""

    name = "pdplus"

    def __init__(self) -> None:
        self._inertial = np.zeros(3)
        self._coriolis = np.zeros(3)

    def torque(self, estimator, qd, error, error_rate, reference, kp, kd):
        estimator.mass_times(reference.qdd, self._inertial)
        estimator.coriolis_times(qd, reference.qd, self._coriolis)
        return self._inertial + self._coriolis + estimator.gravity_nm - kp * error - kd * error_rate


class ComputedTorqueLaw(TrackingLaw):
    """Computed torque (inverse-dynamics PD):
    τ = M̂(q) (q̈* − Kp e − Kd ė) + Ĉ(q, q̇) q̇ + Ĝ(q), with Kp [1/s²], Kd [1/s]: the error
    dynamics are ë + Kd ė + Kp e = 0 when the model is exact."""

    name = "computed-torque"

    def __init__(self) -> None:
        self._inertial = np.zeros(3)
        self._bias = np.zeros(3)

    def torque(self, estimator, qd, error, error_rate, reference, kp, kd):
        estimator.mass_times(reference.qdd - kp * error - kd * error_rate, self._inertial)
        estimator.bias(qd, self._bias)
        return self._inertial + self._bias
