"""The control laws over a batch of robots, compiled: the one implementation that the
controllers, the closed loop of `irb140 simulate`, the env and the batched env run.

Every law-based controller (see `tracking` for the maths) is one call of
`batch_torque` for N robots at once: measured states (N, 3) in, torques (N, 3) out, the
loop over robots compiled by Numba (a Python loop over robots, or numpy on (1, 3)
arrays, costs ~20x more per robot at the sizes here, measured by
`scripts/benchmark_env.py`). The pieces, each written once:

- the reference: Φ, Φ′, Φ″ from `PathReference`'s quintic Hermite table; h, θ̈, θ*(t)
  and t(θ) from a `SampledProfile`'s knots (h² linear between them);
- the projection θ = Pr(q) = atan2 of the forward-kinematics flange about the circle's
  centre (eq. 6);
- M̂ v, Ĉ(q, q̇) w and Ĝ from a recursive Newton-Euler pass on the estimator's
  parameters (armature included; Ĉ in Christoffel form by
  Ĉ(q, q̇) w = ¼ [c(q, q̇ + w) − c(q, q̇ − w)], the form PD+ needs);
- the laws PD (no model terms: the feedback of `control.flexible`), PD+ (eq. 11),
  Slotine-Li (PD+ on the reference velocity q̇r = q̇* − Λe,
  Λ = Kd⁻¹Kp, which is PD+ with q̇*, q̈* replaced by q̇r, q̈r) and computed torque,
  time-based (eq. 12) or orbital (eq. 16);
- the zero-order-hold compensation (mean reference acceleration over the hold);
- the friction compensations `static` (F_c tanh(v / v_s) + B q̇) and `simulator`
  (the plant's own friction: MuJoCo's viscous damping plus its soft `frictionloss`
  constraint as inverse dynamics computes it, force = clip(−(q̈ + b q̇) / R, ±F_c) with
  b = 2 / (d_max · timeconst) and R = (1 − d₀) / d₀ · dof_invweight0).

Numbers are float64 throughout; vectors of one robot are 3-tuples.
"""

from __future__ import annotations

import math

import numpy as np
from numba import njit

from ..robot.kinematics import flange_position

__all__ = [
    "LAW_PDPLUS",
    "LAW_COMPUTED_TORQUE",
    "LAW_SLOTINE_LI",
    "LAW_PD",
    "REFERENCE_COLUMNS",
    "STATE_COLUMNS",
    "FRICTION_NONE",
    "FRICTION_STATIC",
    "FRICTION_SIMULATOR",
    "batch_torque",
    "project",
    "reference_at_theta",
    "path",
    "speed",
    "theta_at",
    "thetas_at",
    "time_at_theta",
    "velocity_at_time",
    "observe",
    "pack_dynamics",
    "inverse_dynamics",
    "friction",
]

LAW_PDPLUS = 0
LAW_COMPUTED_TORQUE = 1
LAW_SLOTINE_LI = 2
LAW_PD = 3
"""τ = −Kp e − Kd ė, no model terms: the feedback of a law whose feed-forward a law state
adds (the flexible-joint controllers, `control.flexible`)."""
REFERENCE_COLUMNS = 10
"""(q*, q̇*, q̈*, θ): what every caller of `batch_torque` gets per robot."""
STATE_COLUMNS = 22
"""A `reference_out` this wide also gets the predicted state the law used, q̂ (3), q̂̇ (3),
and the velocity and acceleration the model terms acted on, v (3), a (3) (q̇*, q̈* for
PD+, q̇r, q̈r for Slotine-Li): what a stateful law (integral action, adaptation) needs."""
FRICTION_NONE = 0
FRICTION_STATIC = 1
FRICTION_SIMULATOR = 2
_TWO_PI = 2.0 * math.pi


# ----------------------------------------------------------------------------- vectors
@njit(cache=True, inline="always")
def _cross(a, b):
    return (a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0])


@njit(cache=True, inline="always")
def _add(a, b):
    return (a[0] + b[0], a[1] + b[1], a[2] + b[2])


@njit(cache=True, inline="always")
def _scale(s, a):
    return (s * a[0], s * a[1], s * a[2])


@njit(cache=True, inline="always")
def _matvec(m, a):
    return (
        m[0, 0] * a[0] + m[0, 1] * a[1] + m[0, 2] * a[2],
        m[1, 0] * a[0] + m[1, 1] * a[1] + m[1, 2] * a[2],
        m[2, 0] * a[0] + m[2, 1] * a[1] + m[2, 2] * a[2],
    )


@njit(cache=True, inline="always")
def _rotate_in(axis, angle, a):
    """Rᵀ a for R the rotation by `angle` about body axis z (0) or y (1)."""
    c, s = math.cos(angle), math.sin(angle)
    if axis == 0:
        return (c * a[0] + s * a[1], -s * a[0] + c * a[1], a[2])
    return (c * a[0] - s * a[2], a[1], s * a[0] + c * a[2])


@njit(cache=True, inline="always")
def _rotate_out(axis, angle, a):
    """R a (child frame to parent frame)."""
    c, s = math.cos(angle), math.sin(angle)
    if axis == 0:
        return (c * a[0] - s * a[1], s * a[0] + c * a[1], a[2])
    return (c * a[0] + s * a[2], a[1], -s * a[0] + c * a[2])


# -------------------------------------------------------------------------- kinematics
@njit(cache=True)
def project(geometry, center, q0, q1, q2):
    """θ = Pr(q) [rad] in [−π, π]: the flange's angle about the circle's centre (eq. 6)."""
    x, y, _ = flange_position(geometry, q0, q1, q2)
    return math.atan2(y - center[1], x - center[0])


# ---------------------------------------------------------------------------- dynamics
@njit(cache=True)
def _rnea(dyn, q, qd, qdd):
    """M(q) q̈ + C(q, q̇) q̇ + G(q) + armature q̈ [N m] by recursive Newton-Euler in the
    body frames. dyn: packed (see `pack_dynamics`)."""
    # body i: mass dyn[i], com dyn[3 + 3i: 6 + 3i], inertia dyn[12 + 9i: 21 + 9i],
    # origin dyn[39 + 3i: 42 + 3i], armature dyn[48 + i], gravity dyn[51]
    w = (0.0, 0.0, 0.0)
    alpha = (0.0, 0.0, 0.0)
    acc = (0.0, 0.0, dyn[51])  # the base accelerates upwards: gravity for every body
    ws = [w, w, w]
    alphas = [w, w, w]
    forces = [w, w, w]
    moments = [w, w, w]
    for i in range(3):
        axis = 0 if i == 0 else 1
        p = (dyn[39 + 3 * i], dyn[40 + 3 * i], dyn[41 + 3 * i])
        acc = _add(acc, _add(_cross(alpha, p), _cross(w, _cross(w, p))))
        acc = _rotate_in(axis, q[i], acc)
        w_in = _rotate_in(axis, q[i], w)
        alpha_in = _rotate_in(axis, q[i], alpha)
        if axis == 0:
            spin, spin_rate = (0.0, 0.0, qd[i]), (0.0, 0.0, qdd[i])
        else:
            spin, spin_rate = (0.0, qd[i], 0.0), (0.0, qdd[i], 0.0)
        w = _add(w_in, spin)
        alpha = _add(_add(alpha_in, _cross(w_in, spin)), spin_rate)
        c = (dyn[3 + 3 * i], dyn[4 + 3 * i], dyn[5 + 3 * i])
        acc_com = _add(acc, _add(_cross(alpha, c), _cross(w, _cross(w, c))))
        inertia = dyn[12 + 9 * i : 21 + 9 * i].reshape(3, 3)
        ws[i], alphas[i] = w, alpha
        forces[i] = _scale(dyn[i], acc_com)
        moments[i] = _add(_matvec(inertia, alpha), _cross(w, _matvec(inertia, w)))
    tau = np.empty(3)
    force = (0.0, 0.0, 0.0)
    moment = (0.0, 0.0, 0.0)
    for i in range(2, -1, -1):
        c = (dyn[3 + 3 * i], dyn[4 + 3 * i], dyn[5 + 3 * i])
        if i < 2:
            child_axis = 1
            p = (dyn[42 + 3 * i], dyn[43 + 3 * i], dyn[44 + 3 * i])
            force_out = _rotate_out(child_axis, q[i + 1], force)
            moment_out = _rotate_out(child_axis, q[i + 1], moment)
            moment = _add(
                _add(_add(moments[i], _cross(c, forces[i])), moment_out), _cross(p, force_out)
            )
            force = _add(forces[i], force_out)
        else:
            moment = _add(moments[i], _cross(c, forces[i]))
            force = forces[i]
        tau[i] = (moment[2] if i == 0 else moment[1]) + dyn[48 + i] * qdd[i]
    return tau


@njit(cache=True)
def inverse_dynamics(dyn, q, qd, qdd):
    """M(q) q̈ + C(q, q̇) q̇ + G(q) (+ the packed armature's J q̈) [N m] of K states,
    q, q̇, q̈ (K, 3) [rad, rad/s, rad/s²] -> (K, 3), by the kernel's Newton-Euler pass.
    dyn: packed (`pack_dynamics`)."""
    out = np.empty(q.shape)
    for k in range(q.shape[0]):
        out[k] = _rnea(dyn, q[k], qd[k], qdd[k])
    return out


def pack_dynamics(params) -> np.ndarray:
    """The estimator's parameters (a `RobotParams`) packed for the kernels, (52,)."""
    bodies = params.body_inertials()
    packed = np.zeros(52)
    for i, body in enumerate(bodies):
        packed[i] = body.mass_kg
        packed[3 + 3 * i : 6 + 3 * i] = body.com_m
        packed[12 + 9 * i : 21 + 9 * i] = np.asarray(body.inertia_kg_m2).ravel()
        packed[39 + 3 * i : 42 + 3 * i] = params.link_origins_m[i]
    packed[48:51] = params.armature_kg_m2
    packed[51] = params.gravity_m_s2
    return packed


# --------------------------------------------------------------------------- reference
@njit(cache=True)
def _segment(knots, x, last):
    i = np.searchsorted(knots, x, side="right") - 1
    return min(max(i, 0), last)


@njit(cache=True)
def speed(prof_theta, prof_b, prof_accel, theta):
    """(h [rad/s], θ̈ [rad/s²]) at θ ∈ [−π, π) of a sampled profile."""
    i = _segment(prof_theta, theta, prof_accel.size - 1)
    a = prof_accel[i]
    return math.sqrt(max(prof_b[i] + 2.0 * a * (theta - prof_theta[i]), 0.0)), a


@njit(cache=True)
def theta_at(prof_theta, prof_speed, prof_accel, prof_times, time_s):
    """Unwrapped θ*(t) [rad] (θ*(0) = −π)."""
    period = prof_times[-1]
    laps = math.floor(time_s / period)
    tau = time_s - laps * period
    i = _segment(prof_times, tau, prof_accel.size - 1)
    tau -= prof_times[i]
    return prof_theta[i] + prof_speed[i] * tau + 0.5 * prof_accel[i] * tau * tau + _TWO_PI * laps


@njit(cache=True)
def thetas_at(prof_theta, prof_speed, prof_accel, prof_times, times_s):
    """`theta_at` of each time of times_s (K,) [s]: (K,) [rad]."""
    out = np.empty(times_s.shape[0])
    for k in range(times_s.shape[0]):
        out[k] = theta_at(prof_theta, prof_speed, prof_accel, prof_times, times_s[k])
    return out


@njit(cache=True)
def _time_in_lap(prof_theta, prof_speed, prof_b, prof_accel, prof_times, theta):
    theta = min(max(theta, -math.pi), math.pi)
    i = _segment(prof_theta, theta, prof_accel.size - 1)
    h, _ = speed(prof_theta, prof_b, prof_accel, theta)
    return prof_times[i] + 2.0 * (theta - prof_theta[i]) / (prof_speed[i] + h)


@njit(cache=True)
def time_at_theta(prof_theta, prof_speed, prof_b, prof_accel, prof_times, theta):
    """The time in the lap [s] at which the reference passes θ [rad] (any real θ)."""
    wrapped = (theta + math.pi) % _TWO_PI - math.pi
    return _time_in_lap(prof_theta, prof_speed, prof_b, prof_accel, prof_times, wrapped)


@njit(cache=True)
def path(coef, theta):
    """(Φ, Φ′, Φ″) at θ, each a 3-tuple, from the Hermite table coef (segments, 6, 3)."""
    segments = coef.shape[0]
    step = _TWO_PI / segments
    s = ((theta + math.pi) % _TWO_PI) / step
    i = min(int(s), segments - 1)
    u = s - i
    inv = 1.0 / step
    inv2 = inv * inv
    u2 = u * u
    u3 = u2 * u
    p0 = (1.0, u, u2, u3, u3 * u, u3 * u2)
    p1 = (0.0, inv, 2.0 * u * inv, 3.0 * u2 * inv, 4.0 * u3 * inv, 5.0 * u3 * u * inv)
    p2 = (0.0, 0.0, 2.0 * inv2, 6.0 * u * inv2, 12.0 * u2 * inv2, 20.0 * u3 * inv2)
    phi = [0.0, 0.0, 0.0]
    dphi = [0.0, 0.0, 0.0]
    ddphi = [0.0, 0.0, 0.0]
    for j in range(3):
        a = b = c = 0.0
        for k in range(6):
            value = coef[i, k, j]
            a += p0[k] * value
            b += p1[k] * value
            c += p2[k] * value
        phi[j], dphi[j], ddphi[j] = a, b, c
    return (phi[0], phi[1], phi[2]), (dphi[0], dphi[1], dphi[2]), (ddphi[0], ddphi[1], ddphi[2])


@njit(cache=True)
def reference_at_theta(coef, prof_theta, prof_b, prof_accel, theta):
    """(q*, q̇*, q̈*) at path position θ (any real θ), each a 3-tuple."""
    phi, dphi, ddphi = path(coef, theta)
    h, theta_dd = speed(prof_theta, prof_b, prof_accel, (theta + math.pi) % _TWO_PI - math.pi)
    qd = _scale(h, dphi)
    qdd = _add(_scale(h * h, ddphi), _scale(theta_dd, dphi))
    return phi, qd, qdd


@njit(cache=True)
def velocity_at_time(coef, prof_theta, prof_speed, prof_b, prof_accel, prof_times, time_s):
    theta = theta_at(prof_theta, prof_speed, prof_accel, prof_times, time_s)
    h, _ = speed(prof_theta, prof_b, prof_accel, (theta + math.pi) % _TWO_PI - math.pi)
    return _scale(h, path(coef, theta)[1])


# ---------------------------------------------------------------------------- friction
@njit(cache=True)
def _simulator_friction(fric, qd, qdd):
    """Viscous damping + MuJoCo's frictionloss force as inverse dynamics sees it [N m].
    fric = (damping (3), coulomb (3), R (3), b)."""
    out = np.empty(3)
    for j in range(3):
        force = -(qdd[j] + fric[9] * qd[j]) / fric[6 + j]
        force = min(max(force, -fric[3 + j]), fric[3 + j])
        out[j] = fric[j] * qd[j] - force
    return out


@njit(cache=True)
def friction(kind, fric, q, qd, ref_qd, qdd, hold_s, samples_per_ms):
    """Mean friction compensation [N m] over a hold of hold_s [s] from the measured
    (q, q̇), accelerating at qdd (the reference's mean acceleration)."""
    out = np.zeros(3)
    if kind == FRICTION_STATIC:
        # fric = (coulomb (3), viscous (3), smoothing, coulomb from reference (1) or not)
        for j in range(3):
            mid = qd[j] + 0.5 * hold_s * qdd[j]
            v = ref_qd[j] if fric[7] > 0.5 else mid
            out[j] = fric[j] * math.tanh(v / fric[6]) + fric[3 + j] * mid
        return out
    if kind == FRICTION_NONE:
        return out
    if hold_s == 0.0:
        return _simulator_friction(fric, qd, qdd)
    # Damping is linear along the hold and a saturated Coulomb force constant: when
    # both ends saturate alike the mean is the mean of the ends, exactly.
    end_qd = (qd[0] + hold_s * qdd[0], qd[1] + hold_s * qdd[1], qd[2] + hold_s * qdd[2])
    start = _simulator_friction(fric, qd, qdd)
    end = _simulator_friction(fric, end_qd, qdd)
    same = True
    for j in range(3):
        damping0, damping1 = fric[j] * qd[j], fric[j] * end_qd[j]
        coulomb0, coulomb1 = start[j] - damping0, end[j] - damping1
        if abs(coulomb1 - coulomb0) >= 1e-9:
            same = False
        out[j] = 0.5 * (damping0 + damping1) + coulomb0
    if same:
        return out
    n = max(1, math.ceil(hold_s * 1000.0 * samples_per_ms - 1e-9))
    out[:] = 0.0
    for k in range(n):
        tau = (k + 0.5) * hold_s / n
        mid_qd = (qd[0] + tau * qdd[0], qd[1] + tau * qdd[1], qd[2] + tau * qdd[2])
        out += _simulator_friction(fric, mid_qd, qdd)
    return out / n


# ------------------------------------------------------------------------------- laws
@njit(cache=True)
def _torque_one(
    law,
    orbital,
    hold_s,
    delay_s,
    friction_kind,
    samples_per_ms,
    dyn,
    fric,
    geometry,
    center,
    coef,
    prof_theta,
    prof_speed,
    prof_b,
    prof_accel,
    prof_times,
    q,
    qd,
    time_s,
    kp,
    kd,
    reference_out,
):
    """One robot's torque (3,) [N m]; reference_out (10,) gets (q*, q̇*, q̈*, θ) used
    (and, when it has `STATE_COLUMNS`, q̂, q̂̇, v, a, see there)."""
    if not (np.isfinite(q).all() and np.isfinite(qd).all()):
        return np.full(3, np.nan)  # the caller decides what a lost state means
    qh = (q[0], q[1], q[2])
    qdh = (qd[0], qd[1], qd[2])
    t = time_s
    mean_qdd = (0.0, 0.0, 0.0)
    if hold_s > 0.0:
        if orbital:
            theta = project(geometry, center, q[0], q[1], q[2])
            s = time_at_theta(prof_theta, prof_speed, prof_b, prof_accel, prof_times, theta)
            s += delay_s
        else:
            s = time_s + delay_s
        v1 = velocity_at_time(coef, prof_theta, prof_speed, prof_b, prof_accel, prof_times, s)
        v1b = velocity_at_time(
            coef, prof_theta, prof_speed, prof_b, prof_accel, prof_times, s + hold_s
        )
        mean_qdd = ((v1b[0] - v1[0]) / hold_s, (v1b[1] - v1[1]) / hold_s, (v1b[2] - v1[2]) / hold_s)
        ahead = delay_s + 0.5 * hold_s
        half = 0.5 * ahead * ahead
        qh = (
            q[0] + ahead * qd[0] + half * mean_qdd[0],
            q[1] + ahead * qd[1] + half * mean_qdd[1],
            q[2] + ahead * qd[2] + half * mean_qdd[2],
        )
        qdh = (
            qd[0] + ahead * mean_qdd[0],
            qd[1] + ahead * mean_qdd[1],
            qd[2] + ahead * mean_qdd[2],
        )
        t = time_s + ahead
    if orbital:
        theta = project(geometry, center, qh[0], qh[1], qh[2])
    else:
        theta = theta_at(prof_theta, prof_speed, prof_accel, prof_times, t)
    ref_q, ref_qd, ref_qdd = reference_at_theta(coef, prof_theta, prof_b, prof_accel, theta)
    if hold_s > 0.0:
        ref_qdd = mean_qdd
    reference_out[9] = theta
    for j in range(3):
        reference_out[j], reference_out[3 + j], reference_out[6 + j] = (
            ref_q[j],
            ref_qd[j],
            ref_qdd[j],
        )
    e = (qh[0] - ref_q[0], qh[1] - ref_q[1], qh[2] - ref_q[2])
    ed = (qdh[0] - ref_qd[0], qdh[1] - ref_qd[1], qdh[2] - ref_qd[2])
    zero = np.zeros(3)
    qh_a = np.array(qh)
    v, a = ref_qd, ref_qdd
    if law == LAW_SLOTINE_LI:
        # q̇r = q̇* − Λe, q̈r = q̈* − Λė with Λ = Kp / Kd, so that Kd s = Kp e + Kd ė
        # (s = ė + Λe); a joint with Kd = 0 has Λ = 0 (its PD+ row).
        lam = (
            kp[0] / kd[0] if kd[0] > 0.0 else 0.0,
            kp[1] / kd[1] if kd[1] > 0.0 else 0.0,
            kp[2] / kd[2] if kd[2] > 0.0 else 0.0,
        )
        v = (ref_qd[0] - lam[0] * e[0], ref_qd[1] - lam[1] * e[1], ref_qd[2] - lam[2] * e[2])
        a = (ref_qdd[0] - lam[0] * ed[0], ref_qdd[1] - lam[1] * ed[1], ref_qdd[2] - lam[2] * ed[2])
    if reference_out.size >= STATE_COLUMNS:
        for j in range(3):
            reference_out[10 + j], reference_out[13 + j] = qh[j], qdh[j]
            reference_out[16 + j], reference_out[19 + j] = v[j], a[j]
    if law == LAW_PDPLUS or law == LAW_SLOTINE_LI:
        # M a + G, and Ĉ(q, q̇) v = ¼ [c(q̇ + v) − c(q̇ − v)] (gravity cancels); v, a are
        # q̇*, q̈* for PD+ and q̇r, q̈r for Slotine-Li.
        feedforward = _rnea(dyn, qh_a, zero, np.array(a))
        plus = _rnea(dyn, qh_a, np.array((qdh[0] + v[0], qdh[1] + v[1], qdh[2] + v[2])), zero)
        minus = _rnea(dyn, qh_a, np.array((qdh[0] - v[0], qdh[1] - v[1], qdh[2] - v[2])), zero)
        tau = feedforward + 0.25 * (plus - minus)
        for j in range(3):
            tau[j] -= kp[j] * e[j] + kd[j] * ed[j]
    elif law == LAW_PD:
        tau = np.empty(3)
        for j in range(3):
            tau[j] = -(kp[j] * e[j] + kd[j] * ed[j])
    else:
        command = np.array(
            (
                ref_qdd[0] - kp[0] * e[0] - kd[0] * ed[0],
                ref_qdd[1] - kp[1] * e[1] - kd[1] * ed[1],
                ref_qdd[2] - kp[2] * e[2] - kd[2] * ed[2],
            )
        )
        tau = _rnea(dyn, qh_a, np.array(qdh), command)
    if friction_kind != FRICTION_NONE:
        tau += friction(friction_kind, fric, q, qd, ref_qd, ref_qdd, hold_s, samples_per_ms)
    return tau


@njit(cache=True)
def batch_torque(
    law,
    orbital,
    hold_s,
    delay_s,
    friction_kind,
    samples_per_ms,
    dyn,
    fric,
    geometry,
    center,
    coef,
    prof_theta,
    prof_speed,
    prof_b,
    prof_accel,
    prof_times,
    q,
    qd,
    time_s,
    kp,
    kd,
    delay_mask,
    out,
    reference_out,
):
    """Torques of N robots into out (N, 3) [N m]: measured q, q̇ (N, 3), times (N,) [s],
    gains kp, kd (N, 3); delay_mask (N,): robot i compensates delay_mask[i] x `delay_s`
    (a bool, or a number of delay samples when `delay_s` is one sample).
    reference_out (N, 10) gets each robot's (q*, q̇*, q̈*, θ); (N, `STATE_COLUMNS`) also
    the predicted state and the law's v, a."""
    for i in range(q.shape[0]):
        out[i] = _torque_one(
            law,
            orbital,
            hold_s,
            delay_s * delay_mask[i],
            friction_kind,
            samples_per_ms,
            dyn,
            fric,
            geometry,
            center,
            coef,
            prof_theta,
            prof_speed,
            prof_b,
            prof_accel,
            prof_times,
            q[i],
            qd[i],
            time_s[i],
            kp[i],
            kd[i],
            reference_out[i],
        )


@njit(cache=True)
def observe(geometry, center, coef, prof_theta, prof_b, prof_accel, q, out):
    """Per robot (N): θ = Pr(q), h(θ), Φ(θ), Φ′(θ) into out (N, 8):
    (θ, h, Φ (3), Φ′ (3)); q (N, 3) the (measured) joint angles."""
    for i in range(q.shape[0]):
        theta = project(geometry, center, q[i, 0], q[i, 1], q[i, 2])
        phi, dphi, _ = path(coef, theta)
        h, _ = speed(prof_theta, prof_b, prof_accel, theta)
        out[i, 0], out[i, 1] = theta, h
        for j in range(3):
            out[i, 2 + j], out[i, 5 + j] = phi[j], dphi[j]
