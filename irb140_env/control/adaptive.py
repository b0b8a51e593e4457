"""Adaptive control (`adaptive`, and `orbital-adaptive` through the orbital re-design):
the inertial parameters π of link 3 (forearm, wrist and payload lumped) estimated online
from the rigid model's regressor, in one of two forms (`form`).

Slotine-Li (`form="slotine-li"`):

    q̇r = q̇* − Λe,  q̈r = q̈* − Λė,  s = ė + Λe = q̇ − q̇r,
    τ = M̂(q) q̈r + Ĉ(q, q̇) q̇r + Ĝ(q) − K_D s + friction compensation,
    π̂̇ = −Γ Yᵀ(q, q̇, q̇r, q̈r) s,  then projected onto physical bounds,

with K_D = Kd and Λ = Kd⁻¹ Kp (per joint), so that K_D s = Kp e + Kd ė: near π̂ = π the
law is PD+ with the same stiffness plus the terms −M̂Λė − ĈΛe that make V =
½ sᵀMs + ½ π̃ᵀΓ⁻¹π̃ decrease. The link-3 part of M̂, Ĉ, Ĝ is Y(q, q̇, q̇r, q̈r) π̂; links 1
and 2, the armature and the friction compensation stay nominal.

Adaptive PD+ (`form="pd+"`, the default): τ = M̂ q̈* + Ĉ q̇* + Ĝ − Kp e − Kd ė with the
link-3 part Y(q, q̇, q̇*, q̈*) π̂, and π̂̇ = −Γ Yᵀ(q, q̇, q̇*, q̈*) s with the same s: with
π̂ = π it is PD+ (eq. 11) on the true model, and with Γ = 0 it is PD+ (see FORMS for
why it is the default).

Form: the kernel's law on the nominal model, plus the correction Y(q̂, q̂̇, v, a)
(π̂ − π_nominal) with (v, a) what the law's model terms act on: (q̇r, q̈r) for the
Slotine-Li law (`Law.SLOTINE_LI`, PD+ with q̇r, q̈r; `form="slotine-li"`), or
(q̇*, q̈*) for adaptive PD+ (`Law.PDPLUS`, the default `form="pd+"`, see FORMS);
both at the state the kernel predicts over the delay and the hold (its `LAW_OUTPUT`,
`control.law_kernel`), so that hold and delay compensation are the kernel's. The
update is integrated once per control period (explicit Euler, π̂ ← Proj(π̂ − T Γ Yᵀ s)).

Projection: a box around the nominal π that admits a payload allowance
(`parameter_bounds`), and physical consistency: the second moment of mass about the
COM, Σ_c = ½ tr(I_o) 1 − I_o − h hᵀ / m, positive definite (smallest eigenvalue >=
`MIN_SECOND_MOMENT_KG_M2`), which is exactly "a rigid body with positive mass, inertia
and the triangle inequality" (`link3_inertial` accepts it). An estimate is clipped
into the box; if it is not physical, its inertia is replaced by the nearest one that
is for its m and h (`second_moment_floor`: Σ_c's eigenvalues clipped); should that
leave the box, it moves back along the segment towards the nominal π (the admissible
set is convex) to the last admissible point. (Σ_c of the nominal forearm has a smallest
eigenvalue of only 0.03 kg m², across the forearm: a change of 0.1 kg m in its first
moment h_y alone already violates it, so retracting the whole update would freeze the
estimate; the floor lets m and h move and the inertia follow.) The projection is
Euclidean in Σ_c, not in the Γ⁻¹ metric of the Lyapunov proof.
"""

from __future__ import annotations

import math
from typing import Any

import numpy as np

from ..robot.params import RobotParams
from ..robot.regressor import Link3Regressor, link3_parameters
from .base import DEFAULT_CONTROL_PERIOD_S
from .law_kernel import Law
from .law_state import LawState, check_options, number_array
from .laws import TrackingLaw

__all__ = [
    "ADAPTIVE_OPTIONS",
    "DEFAULT_GAMMA",
    "DEFAULT_PAYLOAD_MAX_KG",
    "DEFAULT_MASS_SCALE_RANGE",
    "PAYLOAD_OFFSET_M",
    "MIN_SECOND_MOMENT_KG_M2",
    "SlotineLiLaw",
    "ParameterAdaptation",
    "parameter_bounds",
    "is_physical",
    "second_moment_floor",
]

ADAPTIVE_OPTIONS = ("form", "gamma", "payload_max_kg", "mass_scale_range")
"""The `controller_options` keys of `adaptive` and `orbital-adaptive`."""
FORMS = ("pd+", "slotine-li")
"""`form`: "pd+" (default), adaptive PD+: the model terms on q̇*, q̈*, Y(q, q̇, q̇*, q̈*) π̂,
so that with π̂ = π the law is exactly PD+ (eq. 11) on the true model; "slotine-li":
Slotine-Li's law, the model terms on q̇r, q̈r (module docstring). Both adapt with
π̂̇ = −Γ Yᵀ s, s = ė + Λe, Y the regressor the torque used. On the flexible plant with
a one-sample delay the Slotine-Li law's −M̂Λė, −ĈΛe (a velocity feedback through the
full inertia on the motor-side speed) degrade the loop even without adaptation, so
the default is adaptive PD+ (README, measured)."""
DEFAULT_GAMMA = 0.01
"""γ [1/(N m rad)]: Γ = γ diag(w)², w the half-widths of the parameter box (measured on
`paper` robots, flexible plant, one-sample delay: 0.005 and 0.02 do worse)."""
DEFAULT_PAYLOAD_MAX_KG = 10.0
"""The payload the bounds admit [kg]: the rated 6 kg and a margin for heavier tools."""
DEFAULT_MASS_SCALE_RANGE = (0.5, 1.5)
"""Factors on the nominal link-3 mass, first moment and inertia the bounds admit
(wider than every randomisation preset's ±20 %)."""
PAYLOAD_OFFSET_M = 0.2
"""How far from the flange a payload's COM may sit [m] (sizes the bounds' allowance)."""
MIN_SECOND_MOMENT_KG_M2 = 1e-4
"""The smallest eigenvalue of Σ_c admitted [kg m²] (a 21 kg body 2 mm thick)."""
SPEED_LIMIT_FRACTION = 0.97
"""A joint whose (predicted) speed is above this fraction of its limit does not adapt."""
_BISECTIONS = 30


class SlotineLiLaw(TrackingLaw):
    """Slotine-Li's law on the model it is given (no adaptation):
    τ = M̂ q̈r + Ĉ q̇r + Ĝ − Kp e − Kd ė, q̇r = q̇* − Kd⁻¹Kp e (Kp [N m/rad], Kd [N m s/rad])."""

    name = "adaptive"
    code = Law.SLOTINE_LI


def is_physical(pi: np.ndarray) -> np.ndarray:
    """Whether each π (..., 10) is a rigid body with Σ_c − εI positive definite
    (ε = MIN_SECOND_MOMENT_KG_M2), (...,) bool. Sylvester's criterion on the 3 x 3 matrix
    (a few products, no eigen-decomposition: this runs every control period)."""
    pi = np.asarray(pi, dtype=float)
    mass = pi[..., 0]
    inv = 1.0 / np.where(mass > 0, mass, 1.0)
    hx, hy, hz = pi[..., 1], pi[..., 2], pi[..., 3]
    ixx, iyy, izz, ixy, ixz, iyz = (pi[..., 4 + k] for k in range(6))
    half = 0.5 * (ixx + iyy + izz) - MIN_SECOND_MOMENT_KG_M2
    # Σ_c = ½ tr(I_o) 1 − I_o − h hᵀ / m, less ε on the diagonal
    a00 = half - ixx - hx * hx * inv
    a11 = half - iyy - hy * hy * inv
    a22 = half - izz - hz * hz * inv
    a01 = -ixy - hx * hy * inv
    a02 = -ixz - hx * hz * inv
    a12 = -iyz - hy * hz * inv
    minor2 = a00 * a11 - a01 * a01
    det = (
        a00 * (a11 * a22 - a12 * a12)
        - a01 * (a01 * a22 - a12 * a02)
        + a02 * (a01 * a12 - a11 * a02)
    )
    return (mass > 0) & (a00 > 0) & (minor2 > 0) & (det > 0)


def second_moment_floor(pi: np.ndarray) -> np.ndarray:
    """π (k, 10) with m, h kept and the inertia replaced by the nearest (Frobenius norm
    of Σ_c) whose Σ_c has every eigenvalue >= 1.01 ε: Σ_c's eigenvalues clipped, then
    I_o = tr(Σ) 1 − Σ with Σ = Σ_c + h hᵀ / m. Needs m > 0 (the box guarantees it)."""
    pi = np.array(pi, dtype=float)
    mass, h = pi[:, 0], pi[:, 1:4]
    ixx, iyy, izz, ixy, ixz, iyz = (pi[:, 4 + k] for k in range(6))
    inertia = np.stack(
        [
            np.stack([ixx, ixy, ixz], -1),
            np.stack([ixy, iyy, iyz], -1),
            np.stack([ixz, iyz, izz], -1),
        ],
        -2,
    )
    outer = h[:, :, None] * h[:, None, :] / mass[:, None, None]
    trace = np.trace(inertia, axis1=-2, axis2=-1)
    sigma_c = 0.5 * trace[:, None, None] * np.eye(3) - inertia - outer
    values, vectors = np.linalg.eigh(sigma_c)
    values = np.maximum(values, 1.01 * MIN_SECOND_MOMENT_KG_M2)
    sigma = np.einsum("nij,nj,nkj->nik", vectors, values, vectors) + outer
    inertia = np.trace(sigma, axis1=-2, axis2=-1)[:, None, None] * np.eye(3) - sigma
    pi[:, 4:7] = inertia[:, [0, 1, 2], [0, 1, 2]]
    pi[:, 7], pi[:, 8], pi[:, 9] = inertia[:, 0, 1], inertia[:, 0, 2], inertia[:, 1, 2]
    return pi


def parameter_bounds(
    params: RobotParams,
    payload_max_kg: float = DEFAULT_PAYLOAD_MAX_KG,
    mass_scale_range: tuple[float, float] = DEFAULT_MASS_SCALE_RANGE,
) -> tuple[np.ndarray, np.ndarray]:
    """The box (low, high), each (10,), around π of `params`' link 3 (payload included).

    With (lo, hi) = `mass_scale_range`, P = `payload_max_kg` and r = |flange| +
    PAYLOAD_OFFSET_M (the farthest a payload's COM sits from joint 3):
    m ∈ [lo m₀, hi m₀ + P]; each first moment h_i ∈ h₀ᵢ ± ((hi − 1) |h₀| + P r);
    each diagonal inertia I_ii ∈ [lo I₀,ii, hi I₀,ii + P r²]; each product of inertia
    I_ij ∈ I₀,ij ± ((hi − 1) max I₀,kk + P r²).
    """
    lo, hi = mass_scale_range
    pi0 = link3_parameters(params)
    reach = float(np.linalg.norm(params.flange_m)) + PAYLOAD_OFFSET_M
    low, high = np.empty(10), np.empty(10)
    low[0], high[0] = lo * pi0[0], hi * pi0[0] + payload_max_kg
    slack = (hi - 1.0) * float(np.linalg.norm(pi0[1:4])) + payload_max_kg * reach
    low[1:4], high[1:4] = pi0[1:4] - slack, pi0[1:4] + slack
    low[4:7], high[4:7] = lo * pi0[4:7], hi * pi0[4:7] + payload_max_kg * reach**2
    slack = (hi - 1.0) * float(pi0[4:7].max()) + payload_max_kg * reach**2
    low[7:], high[7:] = pi0[7:] - slack, pi0[7:] + slack
    return low, high


def _check_options(options: dict[str, Any] | None, controller: str) -> dict[str, Any]:
    options = check_options(controller, options, ADAPTIVE_OPTIONS)
    form = options.get("form", "pd+")
    if form not in FORMS:
        raise ValueError(f"unknown form {form!r}; choose from {list(FORMS)}")
    gamma = options.get("gamma", DEFAULT_GAMMA)
    array = number_array(gamma, (1, 10))
    if array is None:
        raise ValueError(f"gamma must be one number or 10 (per parameter), got {gamma!r}")
    if not (np.isfinite(array).all() and (array >= 0).all()):
        raise ValueError(f"gamma must be >= 0 and finite, got {gamma!r}")
    payload = options.get("payload_max_kg", DEFAULT_PAYLOAD_MAX_KG)
    if (
        isinstance(payload, bool)
        or not isinstance(payload, int | float)
        or not (math.isfinite(payload) and payload >= 0)
    ):
        raise ValueError(f"payload_max_kg must be a number >= 0 [kg], got {payload!r}")
    scale = options.get("mass_scale_range", DEFAULT_MASS_SCALE_RANGE)
    pair = number_array(scale, (2,)) if isinstance(scale, list | tuple) else None
    if pair is None:
        raise ValueError(f"mass_scale_range must be (low, high), got {scale!r}")
    lo, hi = (float(v) for v in pair)
    if not (0 < lo <= 1 <= hi < math.inf):
        raise ValueError(f"mass_scale_range must satisfy 0 < low <= 1 <= high, got {scale!r}")
    return {
        "form": form,
        "gamma": array,
        "payload_max_kg": float(payload),
        "mass_scale_range": (lo, hi),
    }


class ParameterAdaptation(LawState):
    """π̂ of link 3 per robot, its torque Y (π̂ − π_nominal) and its update (see the
    module docstring).

    Args:
        estimator: the controller's model (its link 3 is π_nominal, the start of π̂; its
            kinematics give the regressor).
        options: `controller_options` (keys ADAPTIVE_OPTIONS, all optional).
        period_s: the control period T [s].
        n: number of robots.

    Attributes:
        estimate: π̂, (N, 10) [kg, kg m, kg m²] (`robot.regressor.LINK3_PARAMETER_NAMES`).
        low, high: the box of the projection, (10,).
        gamma: the diagonal of Γ, (10,).
    """

    def __init__(
        self,
        estimator: RobotParams,
        options: dict[str, Any] | None = None,
        period_s: float = DEFAULT_CONTROL_PERIOD_S,
        n: int = 1,
        controller: str = "adaptive",
    ) -> None:
        if not (math.isfinite(period_s) and period_s > 0):
            raise ValueError(f"period_s must be > 0, got {period_s}")
        self.options = _check_options(options, controller)
        self.estimator = estimator
        self.period_s = float(period_s)
        self.n = int(n)
        self.nominal = link3_parameters(estimator)
        self.low, self.high = parameter_bounds(
            estimator, self.options["payload_max_kg"], self.options["mass_scale_range"]
        )
        if not is_physical(self.nominal):
            raise ValueError("the estimator's link 3 is not a physical rigid body")
        self.gamma = self.options["gamma"] * (0.5 * (self.high - self.low)) ** 2
        self.regressor = Link3Regressor(estimator)
        self.qd_max_rad_s = np.asarray(estimator.qd_max_rad_s, dtype=float)
        self.tau_max_nm = np.asarray(estimator.tau_max_nm, dtype=float)
        self.estimate = np.tile(self.nominal, (self.n, 1))
        self._controller = controller

    def resized(self, n: int) -> ParameterAdaptation:
        return ParameterAdaptation(
            self.estimator, dict(self.options), self.period_s, n, self._controller
        )

    def reset(self, rows=None) -> None:
        self.estimate[slice(None) if rows is None else rows] = self.nominal

    def apply(self, kernel_out, tau, kp, kd, active=None) -> None:
        rows = np.isfinite(tau).all(axis=1)
        if active is not None:
            rows &= active
        if rows.all():
            self._apply(kernel_out, tau, kp, kd, self.estimate)
        elif rows.any():
            sub_tau = tau[rows]
            estimate = self.estimate[rows]
            self._apply(kernel_out[rows], sub_tau, kp[rows], kd[rows], estimate)
            tau[rows] = sub_tau
            self.estimate[rows] = estimate

    def _apply(self, kernel_out, tau, kp, kd, estimate) -> None:
        """Torque and update for rows that all run (arrays modified in place)."""
        q, qd = kernel_out["q_hat"], kernel_out["qd_hat"]
        v, a = kernel_out["v"], kernel_out["a"]
        y = self.regressor(q, qd, v, a)  # (n, 3, 10)
        tau += np.einsum("nji,ni->nj", y, estimate - self.nominal)
        if self.options["form"] == "slotine-li":
            s = qd - v  # = ė + Λe, v = q̇r
        else:  # v = q̇*: s = ė + Λe from the kernel's error
            lam = np.divide(kp, kd, out=np.zeros_like(kp), where=kd > 0)
            s = qd - v + lam * (q - kernel_out["q_ref"])
        # A joint at its speed limit (the drive clamps it) or its torque limit does not
        # follow the law: its error says nothing about the model (anti-windup).
        limited = (np.abs(qd) >= SPEED_LIMIT_FRACTION * self.qd_max_rad_s) | (
            np.abs(tau) >= self.tau_max_nm
        )
        s = np.where(limited, 0.0, s)
        estimate -= self.period_s * self.gamma * np.einsum("nji,nj->ni", y, s)
        estimate[:] = self.project(estimate)

    def project(self, pi: np.ndarray) -> np.ndarray:
        """π (N, 10) made admissible (see the module docstring); a new array."""
        pi = np.clip(pi, self.low, self.high)
        bad = ~is_physical(pi)
        if not bad.any():
            return pi
        pi[bad] = second_moment_floor(pi[bad])
        bad = ~(is_physical(pi) & ((pi >= self.low) & (pi <= self.high)).all(axis=-1))
        if not bad.any():
            return pi
        start = self.nominal
        direction = pi[bad] - start
        inside = np.zeros(direction.shape[0])
        outside = np.ones(direction.shape[0])
        for _ in range(_BISECTIONS):  # the admissible set is convex and holds the nominal π
            middle = 0.5 * (inside + outside)
            trial = start + middle[:, None] * direction
            ok = is_physical(trial) & ((trial >= self.low) & (trial <= self.high)).all(axis=-1)
            inside = np.where(ok, middle, inside)
            outside = np.where(ok, outside, middle)
        pi[bad] = start + inside[:, None] * direction
        return pi

    def info(self) -> dict[str, np.ndarray]:
        """link3_mass_estimate_kg (N,) and link3_parameter_estimate (N, 10)."""
        return {
            "link3_mass_estimate_kg": self.estimate[:, 0].copy(),
            "link3_parameter_estimate": self.estimate.copy(),
        }
