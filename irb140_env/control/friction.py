"""Model-based joint friction compensation, added to a law's torque.

Two models of what the joints' friction is:

- `CoulombViscous`: the textbook static model, τ_f = F_c tanh(v / v_s) + B q̇, with the
  Coulomb sign from the reference velocity v = q̇* by default (the measured velocity
  chatters in sign at every reversal, the reference reverses once, on time).
- `SimulatorFriction`: the friction of the simulated plant's own model, evaluated by
  MuJoCo's inverse dynamics on the estimator's model. MuJoCo's `frictionloss` is a soft
  constraint: its force is −F_c sign(q̈_u + b q̇), q̈_u the unconstrained acceleration and
  b = 2 / (d_max · timeconst) ≈ 105 /s for the default solref, so it reverses about
  q̈/b ≈ 10 ms *before* the velocity does. A static Coulomb model therefore misses the
  plant's friction by 2 F_c for ~10 ms at every joint reversal (~0.7 mm path error at
  Kp = 250, measured); this model does not, which is what a perfectly identified
  friction model means for this plant.

Both return the mean friction torque over the coming hold interval (see `tracking`).
"""

from __future__ import annotations

import math
from abc import ABC, abstractmethod

import numpy as np

from ..robot.params import RobotParams
from .estimator import ModelEstimator
from .reference import ReferenceState

__all__ = ["FrictionCompensation", "CoulombViscous", "SimulatorFriction", "FRICTION_MODELS"]

FRICTION_MODELS = ("none", "static", "simulator")


class FrictionCompensation(ABC):
    """τ_f [N m], (3,): the torque that cancels the joints' friction."""

    @abstractmethod
    def torque(
        self,
        estimator: ModelEstimator,
        q: np.ndarray,
        qd: np.ndarray,
        reference: ReferenceState,
        hold_s: float,
    ) -> np.ndarray:
        """Mean compensation torque [N m], (3,), over a hold of `hold_s` [s] (0: at once)
        starting from the measured q [rad], q̇ [rad/s] and accelerating at reference.qdd
        [rad/s²]; `reference` is the law's reference point (mid-interval for a hold)."""


class CoulombViscous(FrictionCompensation):
    """F_c tanh(v / v_s) + B q̇ with the given parameters' Coulomb F_c and viscous B.

    Args:
        params: parameters whose `coulomb_nm` and `viscous_nm_s_rad` are used (nominal
            if None).
        smoothing_rad_s: v_s [rad/s], > 0: the Coulomb term's width around v = 0.
        coulomb_from: "reference" (v = q̇*) or "measured" (v = q̇).
    """

    def __init__(
        self,
        params: RobotParams | None = None,
        smoothing_rad_s: float = 1e-3,
        coulomb_from: str = "reference",
    ) -> None:
        params = params or RobotParams.nominal()
        if not (np.isfinite(smoothing_rad_s) and smoothing_rad_s > 0):
            raise ValueError(f"smoothing_rad_s must be > 0, got {smoothing_rad_s}")
        if coulomb_from not in ("reference", "measured"):
            raise ValueError(
                f"coulomb_from must be 'reference' or 'measured', got {coulomb_from!r}"
            )
        self.coulomb_nm = params.coulomb_nm.copy()
        self.viscous_nm_s_rad = params.viscous_nm_s_rad.copy()
        self.smoothing_rad_s = float(smoothing_rad_s)
        self.coulomb_from = coulomb_from

    def torque(self, estimator, q, qd, reference, hold_s):
        mid_qd = qd + 0.5 * hold_s * reference.qdd
        v = reference.qd if self.coulomb_from == "reference" else mid_qd
        return self.coulomb_nm * np.tanh(v / self.smoothing_rad_s) + self.viscous_nm_s_rad * mid_qd


class SimulatorFriction(FrictionCompensation):
    """The estimator model's own friction (MuJoCo damping + frictionloss), averaged over
    the hold interval along the predicted motion q(τ) = q + τ q̇ + ½ τ² q̈*,
    q̇(τ) = q̇ + τ q̈*.

    The damping is linear in q̇(τ), hence in τ, and a saturated frictionloss force is
    constant, so when the Coulomb parts at both ends of the interval agree the mean is the
    mean of the ends, exactly. Otherwise (a sign flip inside the interval, a few times
    a lap) the mean is taken by the midpoint rule on `samples_per_ms` points per ms.

    Args:
        samples_per_ms: sample points per millisecond of hold when a flip is inside
            (>= 1; one point at least).
    """

    def __init__(self, samples_per_ms: int = 4) -> None:
        if int(samples_per_ms) != samples_per_ms or samples_per_ms < 1:
            raise ValueError(f"samples_per_ms must be an integer >= 1, got {samples_per_ms!r}")
        self.samples_per_ms = int(samples_per_ms)

    def torque(self, estimator, q, qd, reference, hold_s):
        qdd = reference.qdd
        if hold_s == 0.0:
            return estimator.friction(q, qd, qdd)
        damping0, coulomb0 = estimator.friction_parts(q, qd, qdd)
        damping0, coulomb0 = damping0.copy(), coulomb0.copy()
        end_q = q + hold_s * qd + (0.5 * hold_s * hold_s) * qdd
        damping1, coulomb1 = estimator.friction_parts(end_q, qd + hold_s * qdd, qdd)
        if np.abs(coulomb1 - coulomb0).max() < 1e-9:
            return 0.5 * (damping0 + damping1) + coulomb0
        n = max(1, math.ceil(hold_s * 1000.0 * self.samples_per_ms - 1e-9))
        total = np.zeros(3)
        for j in range(n):
            tau = (j + 0.5) * hold_s / n
            total += estimator.friction(q + tau * qd + (0.5 * tau * tau) * qdd, qd + tau * qdd, qdd)
        return total / n


def make_friction(name: str, params: RobotParams | None = None) -> FrictionCompensation | None:
    """The compensation called `name` ("none", "static", "simulator"); None for "none"."""
    if name == "none":
        return None
    if name == "static":
        return CoulombViscous(params)
    if name == "simulator":
        return SimulatorFriction()
    raise ValueError(f"unknown friction compensation {name!r}; choose from {list(FRICTION_MODELS)}")
