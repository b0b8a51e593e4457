"""The law-based torque of N robots, compiled: the one implementation that every
law-based controller, the closed loop of `irb140 simulate`, the env and the batched env
run (see `tracking` for the maths).

A controller is one call of `batch_torque` for N robots at once: measured states (N, 3)
in, torques (N, 3) out, the loop over robots compiled by Numba (a Python loop over
robots, or numpy on (1, 3) arrays, costs ~20x more per robot at the sizes here,
measured by `scripts/benchmark_env.py`). Its data are named: the controller's constants
one `LAW_SETTINGS` record, its reference a `ReferenceTable`, and what it used per robot
one `LAW_OUTPUT` record, the layout a law state reads (`control.law_state`). The pieces:

- the reference at θ = θ*(t) (time-based, eq. 12) or θ = Pr(q) (orbital, eq. 16):
  `control.reference_table`;
- M̂ v, Ĉ(q, q̇) w and Ĝ from the Newton-Euler pass on the estimator's bodies
  (`robot.rnea`; Ĉ in Christoffel form by Ĉ(q, q̇) w = ¼ [c(q, q̇ + w) − c(q, q̇ − w)],
  the form PD+ needs);
- the laws (`Law`): PD (no model terms: the feedback of `control.flexible`), PD+
  (eq. 11), Slotine-Li (PD+ on the reference velocity q̇r = q̇* − Λe, Λ = Kd⁻¹Kp, which
  is PD+ with q̇*, q̈* replaced by q̇r, q̈r) and computed torque;
- the zero-order-hold compensation (mean reference acceleration over the hold) and the
  known delay's;
- the friction compensation (`control.friction.friction_torque`).

Numbers are float64 throughout; vectors of one robot are 3-tuples.
"""

from __future__ import annotations

from enum import IntEnum

import numpy as np
from numba import njit

from ..planning.profile_table import theta_at, time_at_theta
from ..robot.rnea import BODIES, rnea
from .friction import FRICTION, FrictionKind, friction_torque
from .reference_table import (
    ReferenceTable,
    project,
    reference_at_theta,
    velocity_at_time,
)

__all__ = ["LAW_OUTPUT", "LAW_SETTINGS", "Law", "batch_torque", "law_settings"]


class Law(IntEnum):
    """The tracking laws `batch_torque` computes."""

    PDPLUS = 0
    COMPUTED_TORQUE = 1
    SLOTINE_LI = 2
    PD = 3
    """τ = −Kp e − Kd ė, no model terms: the feedback of a law whose feed-forward a law
    state adds (the flexible-joint controllers, `control.flexible`)."""


LAW_SETTINGS = np.dtype(
    [
        ("law", np.int64),
        ("orbital", np.bool_),
        ("hold_s", np.float64),
        ("delay_s", np.float64),
        ("bodies", BODIES),
        ("friction", FRICTION),
        ("geometry_m", np.float64, (4,)),
        ("center_m", np.float64, (3,)),
    ]
)
"""A law-based controller's constants: the law (`Law`); orbital (θ = Pr(q)) or
time-based; the hold T [s] to compensate (0: none) and the known delay [s] before it;
the estimator's bodies (`robot.rnea.BODIES`) and friction compensation
(`control.friction.FRICTION`); the arm's dimensions (`robot.kinematics.arm_geometry`)
and the circle's centre [m] the projection needs."""

LAW_OUTPUT = np.dtype(
    [
        ("q_ref", np.float64, (3,)),
        ("qd_ref", np.float64, (3,)),
        ("qdd_ref", np.float64, (3,)),
        ("theta", np.float64),
        ("q_hat", np.float64, (3,)),
        ("qd_hat", np.float64, (3,)),
        ("v", np.float64, (3,)),
        ("a", np.float64, (3,)),
    ]
)
"""What the law used for one robot: the reference q* [rad], q̇* [rad/s], q̈* [rad/s²]
(the mean over the hold when compensating one) at θ [rad]; the delay- and
hold-predicted state q̂ [rad], q̂̇ [rad/s]; the velocity and acceleration the model terms
acted on, v [rad/s], a [rad/s²] (q̇*, q̈* for PD+, q̇r, q̈r for Slotine-Li)."""


def law_settings(
    law: Law,
    *,
    orbital: bool,
    hold_s: float,
    delay_s: float,
    bodies: np.void,
    friction: np.void,
    geometry_m: np.ndarray,
    center_m: np.ndarray,
) -> np.ndarray:
    """A `LAW_SETTINGS` record (0-d array: it is handed to the compiled call by
    reference) of the fields' values."""
    settings = np.zeros((), LAW_SETTINGS)
    settings["law"] = law
    settings["orbital"] = orbital
    settings["hold_s"] = hold_s
    settings["delay_s"] = delay_s
    settings["bodies"] = bodies
    settings["friction"] = friction
    settings["geometry_m"] = geometry_m
    settings["center_m"] = center_m
    return settings


@njit(cache=True)
def _torque_one(s, table, q, qd, time_s, delay_s, kp, kd, out):
    """One robot's torque (3,) [N m] under settings s with delay delay_s [s]; out (a
    `LAW_OUTPUT` record) gets what the law used."""
    if not (np.isfinite(q).all() and np.isfinite(qd).all()):
        return np.full(3, np.nan)  # the caller decides what a lost state means
    hold_s = s.hold_s
    qh = (q[0], q[1], q[2])
    qdh = (qd[0], qd[1], qd[2])
    t = time_s
    mean_qdd = (0.0, 0.0, 0.0)
    if hold_s > 0.0:
        if s.orbital:
            theta = project(s.geometry_m, s.center_m, q[0], q[1], q[2])
            start = time_at_theta(table.profile, theta)
            start += delay_s
        else:
            start = time_s + delay_s
        v1 = velocity_at_time(table, start)
        v1b = velocity_at_time(table, start + hold_s)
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
    if s.orbital:
        theta = project(s.geometry_m, s.center_m, qh[0], qh[1], qh[2])
    else:
        theta = theta_at(table.profile, t)
    ref_q, ref_qd, ref_qdd = reference_at_theta(table, theta)
    if hold_s > 0.0:
        ref_qdd = mean_qdd
    e = (qh[0] - ref_q[0], qh[1] - ref_q[1], qh[2] - ref_q[2])
    ed = (qdh[0] - ref_qd[0], qdh[1] - ref_qd[1], qdh[2] - ref_qd[2])
    zero = np.zeros(3)
    qh_a = np.array(qh)
    law = s.law
    v, a = ref_qd, ref_qdd
    if law == Law.SLOTINE_LI:
        # q̇r = q̇* − Λe, q̈r = q̈* − Λė with Λ = Kp / Kd, so that Kd s = Kp e + Kd ė
        # (s = ė + Λe); a joint with Kd = 0 has Λ = 0 (its PD+ row).
        lam = (
            kp[0] / kd[0] if kd[0] > 0.0 else 0.0,
            kp[1] / kd[1] if kd[1] > 0.0 else 0.0,
            kp[2] / kd[2] if kd[2] > 0.0 else 0.0,
        )
        v = (ref_qd[0] - lam[0] * e[0], ref_qd[1] - lam[1] * e[1], ref_qd[2] - lam[2] * e[2])
        a = (ref_qdd[0] - lam[0] * ed[0], ref_qdd[1] - lam[1] * ed[1], ref_qdd[2] - lam[2] * ed[2])
    out.theta = theta
    for j in range(3):
        out.q_ref[j], out.qd_ref[j], out.qdd_ref[j] = ref_q[j], ref_qd[j], ref_qdd[j]
        out.q_hat[j], out.qd_hat[j], out.v[j], out.a[j] = qh[j], qdh[j], v[j], a[j]
    bodies = s.bodies
    if law == Law.PDPLUS or law == Law.SLOTINE_LI:
        # M a + G, and Ĉ(q, q̇) v = ¼ [c(q̇ + v) − c(q̇ − v)] (gravity cancels); v, a are
        # q̇*, q̈* for PD+ and q̇r, q̈r for Slotine-Li.
        feedforward = rnea(bodies, qh_a, zero, np.array(a))
        plus = rnea(bodies, qh_a, np.array((qdh[0] + v[0], qdh[1] + v[1], qdh[2] + v[2])), zero)
        minus = rnea(bodies, qh_a, np.array((qdh[0] - v[0], qdh[1] - v[1], qdh[2] - v[2])), zero)
        tau = feedforward + 0.25 * (plus - minus)
        for j in range(3):
            tau[j] -= kp[j] * e[j] + kd[j] * ed[j]
    elif law == Law.PD:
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
        tau = rnea(bodies, qh_a, np.array(qdh), command)
    if s.friction.kind != FrictionKind.NONE:
        tau += friction_torque(s.friction, qd, ref_qd, ref_qdd, hold_s)
    return tau


@njit(cache=True)
def _batch_torque(settings, table, q, qd, time_s, kp, kd, delay_scale, torque_out, reference_out):
    s = settings[()]
    for i in range(q.shape[0]):
        torque_out[i] = _torque_one(
            s, table, q[i], qd[i], time_s[i], s.delay_s * delay_scale[i], kp[i], kd[i],
            reference_out[i],
        )  # fmt: skip


def batch_torque(
    settings: np.ndarray,
    table: ReferenceTable,
    q: np.ndarray,
    qd: np.ndarray,
    time_s: np.ndarray,
    *,
    kp: np.ndarray,
    kd: np.ndarray,
    delay_scale: np.ndarray,
    torque_out: np.ndarray,
    reference_out: np.ndarray,
) -> None:
    """The torques of N robots under one law-based controller.

    Args:
        settings: the controller's `LAW_SETTINGS` record, a 0-d array (`law_settings`).
        table: the reference the robots track.
        q: measured joint angles [rad], (N, 3).
        qd: measured joint velocities [rad/s], (N, 3).
        time_s: each robot's time [s], (N,).
        kp: position gains [N m/rad; 1/s² for computed torque], (N, 3).
        kd: velocity gains [N m s/rad; 1/s for computed torque], (N, 3).
        delay_scale: robot i compensates delay_scale[i] x the settings' `delay_s`
            (a number of delay samples when `delay_s` is one sample), (N,) float.
        torque_out: output, the torques [N m], (N, 3); a robot with a non-finite
            measured state gets NaN.
        reference_out: output, what each robot's law used, (N,) `LAW_OUTPUT`.
    """
    _batch_torque(settings, table, q, qd, time_s, kp, kd, delay_scale, torque_out, reference_out)
