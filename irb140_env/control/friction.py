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
The arithmetic of both is compiled once, `friction_torque`, on a `FRICTION` record (the
law's kernel adds it to its torque, `control.law_kernel`); an object names a model and
makes its record for an estimator.
"""

from __future__ import annotations

import math
from abc import ABC, abstractmethod
from enum import IntEnum

import numpy as np
from numba import njit

from ..robot.model import build_model
from ..robot.params import RobotParams
from .reference import ReferenceState

__all__ = [
    "FRICTION",
    "FRICTION_MODELS",
    "CoulombViscous",
    "FrictionCompensation",
    "FrictionKind",
    "SimulatorFriction",
    "friction_torque",
    "make_friction",
    "no_friction",
]

FRICTION_MODELS = ("none", "static", "simulator")


class FrictionKind(IntEnum):
    """Which friction a `FRICTION` record compensates."""

    NONE = 0
    STATIC = 1
    SIMULATOR = 2


FRICTION = np.dtype(
    [
        ("kind", np.int64),
        ("coulomb_nm", np.float64, (3,)),
        ("viscous_nm_s_rad", np.float64, (3,)),
        ("smoothing_rad_s", np.float64),
        ("coulomb_from_reference", np.bool_),
        ("regulariser", np.float64, (3,)),
        ("reference_damping_per_s", np.float64),
        ("samples_per_ms", np.int64),
    ]
)
"""A friction compensation's parameters: kind (`FrictionKind`); Coulomb F_c [N m] and
viscous B [N m s/rad] per joint (for `SIMULATOR` MuJoCo's frictionloss and damping);
`STATIC`: the tanh width v_s [rad/s] and whether the Coulomb sign follows q̇* (else q̇);
`SIMULATOR`: the soft constraint's regulariser R [rad/(N m s²)] per joint and reference
damping b [1/s] (force clip(−(q̈ + b q̇) / R, ±F_c)), and the sample points per ms of
hold where the Coulomb force flips inside it."""


def no_friction() -> np.void:
    """The `FRICTION` record of no compensation."""
    return np.zeros((), FRICTION)[()]


@njit(cache=True)
def _simulator_friction(model, qd, qdd):
    """Viscous damping + MuJoCo's frictionloss force as inverse dynamics sees it [N m]."""
    out = np.empty(3)
    for j in range(3):
        force = -(qdd[j] + model.reference_damping_per_s * qd[j]) / model.regulariser[j]
        force = min(max(force, -model.coulomb_nm[j]), model.coulomb_nm[j])
        out[j] = model.viscous_nm_s_rad[j] * qd[j] - force
    return out


@njit(cache=True)
def friction_torque(model, qd, ref_qd, qdd, hold_s: float) -> np.ndarray:
    """The mean friction compensation over a hold.

    Args:
        model: a `FRICTION` record.
        qd: the measured joint velocities [rad/s], (3,).
        ref_qd: the reference velocities q̇* [rad/s], (3,) (the static model's sign).
        qdd: the acceleration over the hold [rad/s²], (3,) (the reference's mean).
        hold_s: the hold [s]; 0 for the compensation at once.

    Returns:
        τ_f [N m], (3,).
    """
    out = np.zeros(3)
    if model.kind == FrictionKind.STATIC:
        for j in range(3):
            mid = qd[j] + 0.5 * hold_s * qdd[j]
            v = ref_qd[j] if model.coulomb_from_reference else mid
            out[j] = (
                model.coulomb_nm[j] * math.tanh(v / model.smoothing_rad_s)
                + model.viscous_nm_s_rad[j] * mid
            )
        return out
    if model.kind == FrictionKind.NONE:
        return out
    if hold_s == 0.0:
        return _simulator_friction(model, qd, qdd)
    # Damping is linear along the hold and a saturated Coulomb force constant: when
    # both ends saturate alike the mean is the mean of the ends, exactly.
    end_qd = (qd[0] + hold_s * qdd[0], qd[1] + hold_s * qdd[1], qd[2] + hold_s * qdd[2])
    start = _simulator_friction(model, qd, qdd)
    end = _simulator_friction(model, end_qd, qdd)
    same = True
    for j in range(3):
        damping = model.viscous_nm_s_rad[j]
        damping0, damping1 = damping * qd[j], damping * end_qd[j]
        coulomb0, coulomb1 = start[j] - damping0, end[j] - damping1
        if abs(coulomb1 - coulomb0) >= 1e-9:
            same = False
        out[j] = 0.5 * (damping0 + damping1) + coulomb0
    if same:
        return out
    n = max(1, math.ceil(hold_s * 1000.0 * model.samples_per_ms - 1e-9))
    out[:] = 0.0
    for k in range(n):
        tau = (k + 0.5) * hold_s / n
        mid_qd = (qd[0] + tau * qdd[0], qd[1] + tau * qdd[1], qd[2] + tau * qdd[2])
        out += _simulator_friction(model, mid_qd, qdd)
    return out / n


class FrictionCompensation(ABC):
    """τ_f [N m], (3,): the torque that cancels the joints' friction (its arithmetic is
    `friction_torque`; an object makes its `FRICTION` record)."""

    @abstractmethod
    def record(self, params: RobotParams) -> np.void:
        """The `FRICTION` record of this compensation for an estimator of `params`."""

    def torque(
        self,
        params: RobotParams | None,
        q: np.ndarray,
        qd: np.ndarray,
        reference: ReferenceState,
        hold_s: float,
    ) -> np.ndarray:
        """Mean compensation torque [N m], (3,), over a hold of `hold_s` [s] (0: at once)
        starting from the measured q [rad], q̇ [rad/s] and accelerating at reference.qdd
        [rad/s²], for an estimator of `params` (nominal if None); `reference` is the law's
        reference point (mid-interval for a hold)."""
        params = getattr(params, "params", params)  # a ModelEstimator gives its parameters
        return friction_torque(
            self.record(params or RobotParams.nominal()),
            np.asarray(qd, dtype=float),
            np.asarray(reference.qd, dtype=float),
            np.asarray(reference.qdd, dtype=float),
            float(hold_s),
        )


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

    def record(self, params: RobotParams) -> np.void:
        record = no_friction()
        record["kind"] = FrictionKind.STATIC
        record["coulomb_nm"] = self.coulomb_nm
        record["viscous_nm_s_rad"] = self.viscous_nm_s_rad
        record["smoothing_rad_s"] = self.smoothing_rad_s
        record["coulomb_from_reference"] = self.coulomb_from == "reference"
        return record


class SimulatorFriction(FrictionCompensation):
    """The estimator model's own friction (MuJoCo damping + frictionloss, as MuJoCo's
    inverse dynamics computes them), averaged over the hold interval along the predicted
    motion q̇(τ) = q̇ + τ q̈*.

    The damping is linear in q̇(τ), hence in τ, and a saturated frictionloss force is
    constant, so when the Coulomb parts at both ends of the interval agree the mean is the
    mean of the ends, exactly. Otherwise (a sign flip inside the interval, a few times
    a lap) the mean is taken by the midpoint rule on `samples_per_ms` points per ms.
    Joint-limit forces (beyond a joint's range only) are not compensated.

    Args:
        samples_per_ms: sample points per millisecond of hold when a flip is inside
            (>= 1; one point at least).
    """

    def __init__(self, samples_per_ms: int = 4) -> None:
        if int(samples_per_ms) != samples_per_ms or samples_per_ms < 1:
            raise ValueError(f"samples_per_ms must be an integer >= 1, got {samples_per_ms!r}")
        self.samples_per_ms = int(samples_per_ms)

    def record(self, params: RobotParams) -> np.void:
        """MuJoCo's soft frictionloss constraint of the model `build_model(params)`,
        whose inverse-dynamics force is clip(−(q̈ + b q̇) / R, ±F_c) (impedance d₀ at zero
        violation, reference damping b = 2 / (d_max timeconst),
        R = (1 − d₀) / d₀ · dof_invweight0), and its damping."""
        model = build_model(params)
        solref, solimp = model.dof_solref, model.dof_solimp
        timeconst = np.maximum(solref[:, 0], 2 * model.opt.timestep)
        if not np.all(solref[:, 1] == 1.0) or not np.allclose(timeconst, timeconst[0]):
            raise ValueError("simulator friction needs the default joint solref")
        d0 = np.clip(solimp[:, 0], 1e-4, 0.9999)
        record = no_friction()
        record["kind"] = FrictionKind.SIMULATOR
        record["viscous_nm_s_rad"] = model.dof_damping
        record["coulomb_nm"] = model.dof_frictionloss
        record["regulariser"] = np.maximum((1 - d0) / d0 * model.dof_invweight0, 1e-15)
        record["reference_damping_per_s"] = 2.0 / (solimp[0, 1] * timeconst[0])
        record["samples_per_ms"] = self.samples_per_ms
        return record


def make_friction(name: str, params: RobotParams | None = None) -> FrictionCompensation | None:
    """The compensation called `name` ("none", "static", "simulator"); None for "none"."""
    if name == "none":
        return None
    if name == "static":
        return CoulombViscous(params)
    if name == "simulator":
        return SimulatorFriction()
    raise ValueError(f"unknown friction compensation {name!r}; choose from {list(FRICTION_MODELS)}")
