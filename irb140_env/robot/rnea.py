"""Inverse dynamics by recursive Newton-Euler, compiled: the one implementation of
M(q) q̈ + C(q, q̇) q̇ + G(q) (+ the armature's J q̈) that the controllers' model terms
(`control.law_kernel`, on the estimator's bodies) and the rigid plant's drive clamp
(`sim.drive`, on the true bodies) run.

The bodies are one record per robot (`BODIES`, from `rigid_bodies`): for each moving
body i (links 1, 2 and 3, the payload lumped into link 3) its mass, COM and inertia
about the COM in its own frame, the origin of its frame in its parent's at the zero
pose and the armature of its joint; and gravity along −z. Joint 1 turns about z, joints
2 and 3 about y, every frame parallel to the base at the zero pose (`robot.params`).
`robot.dynamics` is the same model in closed form (numpy, vectorised).
"""

from __future__ import annotations

import math

import numpy as np
from numba import njit

from .params import RobotParams
from .vector3 import add, cross, matvec, scale

__all__ = ["BODIES", "inverse_dynamics", "rigid_bodies", "rnea"]

BODIES = np.dtype(
    [
        ("mass_kg", np.float64, (3,)),
        ("com_m", np.float64, (3, 3)),
        ("inertia_kg_m2", np.float64, (3, 3, 3)),
        ("origin_m", np.float64, (3, 3)),
        ("armature_kg_m2", np.float64, (3,)),
        ("gravity_m_s2", np.float64),
    ]
)
"""The three moving bodies of one robot, per body i (row i): mass_kg, com_m (its COM in
its frame [m]), inertia_kg_m2 (3, 3) about the COM in its frame's axes, origin_m (its
frame's origin in the parent frame at the zero pose [m]), armature_kg_m2 of joint i; and
gravity_m_s2, its magnitude along −z."""


def rigid_bodies(params: RobotParams) -> np.void:
    """The `BODIES` record of `params` (the payload lumped into link 3)."""
    record = np.zeros((), BODIES)
    for i, body in enumerate(params.body_inertials()):
        record["mass_kg"][i] = body.mass_kg
        record["com_m"][i] = body.com_m
        record["inertia_kg_m2"][i] = body.inertia_kg_m2
        record["origin_m"][i] = params.link_origins_m[i]
    record["armature_kg_m2"] = params.armature_kg_m2
    record["gravity_m_s2"] = params.gravity_m_s2
    return record[()]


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


@njit(cache=True)
def rnea(bodies, q, qd, qdd):
    """M(q) q̈ + C(q, q̇) q̇ + G(q) + armature q̈ [N m], (3,), of one state by recursive
    Newton-Euler in the body frames.

    Args:
        bodies: a `BODIES` record.
        q, qd, qdd: joint angles [rad], velocities [rad/s], accelerations [rad/s²], (3,).
    """
    w = (0.0, 0.0, 0.0)
    alpha = (0.0, 0.0, 0.0)
    acc = (0.0, 0.0, bodies.gravity_m_s2)  # the base accelerates upwards: gravity for all
    ws = [w, w, w]
    alphas = [w, w, w]
    forces = [w, w, w]
    moments = [w, w, w]
    for i in range(3):
        axis = 0 if i == 0 else 1
        origin = bodies.origin_m[i]
        p = (origin[0], origin[1], origin[2])
        acc = add(acc, add(cross(alpha, p), cross(w, cross(w, p))))
        acc = _rotate_in(axis, q[i], acc)
        w_in = _rotate_in(axis, q[i], w)
        alpha_in = _rotate_in(axis, q[i], alpha)
        if axis == 0:
            spin, spin_rate = (0.0, 0.0, qd[i]), (0.0, 0.0, qdd[i])
        else:
            spin, spin_rate = (0.0, qd[i], 0.0), (0.0, qdd[i], 0.0)
        w = add(w_in, spin)
        alpha = add(add(alpha_in, cross(w_in, spin)), spin_rate)
        com = bodies.com_m[i]
        c = (com[0], com[1], com[2])
        acc_com = add(acc, add(cross(alpha, c), cross(w, cross(w, c))))
        inertia = bodies.inertia_kg_m2[i]
        ws[i], alphas[i] = w, alpha
        forces[i] = scale(bodies.mass_kg[i], acc_com)
        moments[i] = add(matvec(inertia, alpha), cross(w, matvec(inertia, w)))
    tau = np.empty(3)
    force = (0.0, 0.0, 0.0)
    moment = (0.0, 0.0, 0.0)
    for i in range(2, -1, -1):
        com = bodies.com_m[i]
        c = (com[0], com[1], com[2])
        if i < 2:
            child_axis = 1
            origin = bodies.origin_m[i + 1]
            p = (origin[0], origin[1], origin[2])
            force_out = _rotate_out(child_axis, q[i + 1], force)
            moment_out = _rotate_out(child_axis, q[i + 1], moment)
            moment = add(add(add(moments[i], cross(c, forces[i])), moment_out), cross(p, force_out))
            force = add(forces[i], force_out)
        else:
            moment = add(moments[i], cross(c, forces[i]))
            force = forces[i]
        tau[i] = (moment[2] if i == 0 else moment[1]) + bodies.armature_kg_m2[i] * qdd[i]
    return tau


@njit(cache=True)
def _inverse_dynamics(bodies, q, qd, qdd):
    out = np.empty(q.shape)
    for k in range(q.shape[0]):
        out[k] = rnea(bodies, q[k], qd[k], qdd[k])
    return out


def inverse_dynamics(bodies: np.void, q: np.ndarray, qd: np.ndarray, qdd: np.ndarray) -> np.ndarray:
    """Joint torques of K states by `rnea`, compiled.

    Args:
        bodies: a `BODIES` record (`rigid_bodies`; zero armature for the links alone).
        q: joint angles [rad], (K, 3).
        qd: joint velocities [rad/s], (K, 3).
        qdd: joint accelerations [rad/s²], (K, 3).

    Returns:
        M(q) q̈ + C(q, q̇) q̇ + G(q) + armature q̈ [N m], (K, 3).
    """
    return _inverse_dynamics(bodies, q, qd, qdd)
