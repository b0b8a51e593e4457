"""The drives: torque limit and the drive's own speed clamp, per physics step.

A drive applies the commanded torque clipped to ±τ_max (counted as torque saturation by
the loop) and does not drive its motor past the motor speed limit (Table I's joint
speed limit × N, in link units the joint speed limit q̇_max). The clamp is a deadbeat
speed limiter evaluated at every physics step dt from the state at the step's start:

    ω_pred = the drive speed after one step of dt under τ_cmd  (predicted, see below)
    if |ω_pred| > ω_lim:  τ = the torque whose predicted end speed is ±ω_lim,

clipped to ±τ_max, with a(τ) the drive's acceleration from its load model:

- flexible plant: the rotor alone, J θ̈_m = τ + K (q − θ_m) + D (q̇ − θ̇_m) − B θ̇_m − F_c sign θ̇_m
  (gear spring and damper, viscous and Coulomb friction; the soft Coulomb friction is
  saturated at F_c at any speed near the limit), the load averaged over the step with
  the rotor speed going linearly to its end value (trapezoidal: the spring and dampers
  see the rotor's own speed change, which is ~1 rad/s in a clamped step);
- rigid plant: the whole arm, q̈ = M(q)⁻¹ (τ − C(q, q̇) q̇ − G(q) − B q̇ − F_c sign q̇) by
  Newton-Euler on the true parameters, the torques of the joints at their limit solved
  together (the arm couples them).

Why deadbeat and per physics step (see README, "Drive limits"): the rotor alone
(0.3 kg m² in link units) changes speed by τ_max dt / J ≈ 1.3 rad/s (38 % of the limit)
in one 1 ms step, so a clamp evaluated once per 4 ms control period cannot hold 0.5 %,
and a proportional speed limiter (a MuJoCo velocity actuator) is bounded by RK4's
stability, k_v dt / J < 2.8, which leaves a droop / overshoot of |load| / k_v (≈ 5 % of
the limit for a 100 N m gravity load). The deadbeat clamp is exact up to the load's
change within one step (the spring's, ~K q̇_defl dt).
"""

from __future__ import annotations

import numpy as np
from numba import njit

from ..robot.params import RobotParams
from ..robot.rnea import rigid_bodies, rnea

__all__ = ["DRIVES", "clamp_one", "drive_params"]

DRIVES = np.dtype(
    [
        ("stiffness_nm_rad", np.float64, (3,)),
        ("damping_nm_s_rad", np.float64, (3,)),
        ("viscous_nm_s_rad", np.float64, (3,)),
        ("coulomb_nm", np.float64, (3,)),
        ("inertia_kg_m2", np.float64, (3,)),
        ("speed_limit_rad_s", np.float64, (3,)),
        ("torque_limit_nm", np.float64, (3,)),
    ]
)
"""A robot's three drives, per joint: gear stiffness K [N m/rad] and damping D
[N m s/rad] (zero on the rigid plant), viscous B [N m s/rad] and Coulomb F_c [N m]
friction, reflected rotor inertia J [kg m²], speed limit ω_lim [rad/s, link units] and
torque limit τ_max [N m]."""


def drive_params(params: RobotParams, flexible: bool) -> tuple[np.void, np.void]:
    """(`DRIVES` record, `robot.rnea.BODIES` record of the true dynamics) of a robot for
    `clamp_one`; the bodies are used by the rigid plant."""
    drives = np.zeros((), DRIVES)
    if flexible:
        drives["stiffness_nm_rad"] = params.gear_stiffness_nm_rad
        drives["damping_nm_s_rad"] = params.gear_damping_nm_s_rad
    drives["viscous_nm_s_rad"] = params.viscous_nm_s_rad
    drives["coulomb_nm"] = params.coulomb_nm
    drives["inertia_kg_m2"] = params.armature_kg_m2
    drives["speed_limit_rad_s"] = params.motor_speed_limit_rad_s / params.gear_ratio
    drives["torque_limit_nm"] = params.tau_max_nm
    return drives[()], rigid_bodies(params)


@njit(cache=True)
def _sign(x):
    return 1.0 if x > 0.0 else (-1.0 if x < 0.0 else 0.0)


@njit(cache=True)
def clamp_one(
    flexible: bool,
    drives: np.void,
    bodies: np.void,
    qpos: np.ndarray,
    qvel: np.ndarray,
    link_q: np.ndarray,
    drive_q: np.ndarray,
    link_d: np.ndarray,
    drive_d: np.ndarray,
    command: np.ndarray,
    dt_s: float,
    out: np.ndarray,
) -> bool:
    """The speed clamp of one robot's drives for one physics step.

    Args:
        flexible: the plant.
        drives: the robot's `DRIVES` record; bodies: its true `BODIES` record.
        qpos, qvel: the state at the start of the physics step, (nq,), (nv,).
        link_q, drive_q, link_d, drive_d: `PlantIndices` arrays (3,).
        command: the torques [N m], (3,), within ±τ_max.
        dt_s: the physics step [s].
        out: output, the torques to apply [N m], (3,).

    Returns:
        True if the clamp changed the torque.
    """
    active = False
    tau = command.copy()
    stiffness, damping = drives.stiffness_nm_rad, drives.damping_nm_s_rad
    viscous, coulomb = drives.viscous_nm_s_rad, drives.coulomb_nm
    speed_limit = drives.speed_limit_rad_s
    if flexible:
        for j in range(3):
            theta, omega = qpos[drive_q[j]], qvel[drive_d[j]]
            # The step's mean load, with the rotor speed going linearly from ω to ω_e:
            # L0 − a (ω_e − ω), the spring at mid-step (the deflection moves at
            # q̇ − θ̇_m) and the rotor's own speed change in the spring and dampers.
            relative = qvel[link_d[j]] - omega
            load = (
                stiffness[j] * (qpos[link_q[j]] - theta + 0.5 * dt_s * relative)
                + damping[j] * relative
                - viscous[j] * omega
                - coulomb[j] * _sign(omega)
            )
            limit = speed_limit[j]
            gain = (
                drives.inertia_kg_m2[j] / dt_s
                + stiffness[j] * dt_s / 6.0
                + 0.5 * (damping[j] + viscous[j])
            )
            predicted = omega + (tau[j] + load) / gain
            if abs(predicted) > limit:
                target = limit if predicted > 0.0 else -limit
                tau[j] = gain * (target - omega) - load
    else:
        q = np.empty(3)
        qd = np.empty(3)
        for j in range(3):
            q[j], qd[j] = qpos[link_q[j]], qvel[link_d[j]]
        zero = np.zeros(3)
        gravity = rnea(bodies, q, zero, zero)
        bias = rnea(bodies, q, qd, zero)
        mass = np.empty((3, 3))
        for j in range(3):
            unit = np.zeros(3)
            unit[j] = 1.0
            mass[:, j] = rnea(bodies, q, zero, unit) - gravity
        inverse = np.linalg.inv(mass)
        force = tau - bias
        for j in range(3):
            force[j] -= viscous[j] * qd[j] + coulomb[j] * _sign(qd[j])
        predicted = qd + dt_s * (inverse @ force)
        over = np.zeros(3, dtype=np.bool_)
        count = 0
        for j in range(3):
            if abs(predicted[j]) > speed_limit[j]:
                over[j] = True
                count += 1
        if count > 0:
            rows = np.empty(count, dtype=np.int64)
            k = 0
            for j in range(3):
                if over[j]:
                    rows[k] = j
                    k += 1
            block = np.empty((count, count))
            miss = np.empty(count)
            for a in range(count):
                j = rows[a]
                target = speed_limit[j] if predicted[j] > 0.0 else -speed_limit[j]
                miss[a] = target - predicted[j]
                for b in range(count):
                    block[a, b] = dt_s * inverse[j, rows[b]]
            change = np.linalg.solve(block, miss)
            for a in range(count):
                tau[rows[a]] += change[a]
    for j in range(3):
        limit = drives.torque_limit_nm[j]
        value = min(max(tau[j], -limit), limit)
        if value != command[j]:
            active = True
        out[j] = value
    return active
