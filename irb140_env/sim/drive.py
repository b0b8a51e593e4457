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

from ..control.kernel import _rnea, pack_dynamics
from ..robot.params import RobotParams

__all__ = ["drive_params", "clamp_torque", "clamp_one", "DRIVE_PARAMS"]

DRIVE_PARAMS = 21
"""Length of a robot's drive parameter row: K, D, B, F_c, J, ω_lim, τ_max (3 each)."""


def drive_params(params: RobotParams, flexible: bool) -> tuple[np.ndarray, np.ndarray]:
    """(drive row (21,), packed true dynamics (52,)) of a robot for `clamp_torque`:
    gear stiffness K [N m/rad] and damping D (zero on the rigid plant), viscous B,
    Coulomb F_c, reflected rotor inertia J [kg m²], speed limit ω_lim [rad/s, link
    units] and torque limit τ_max [N m]; the dynamics are used by the rigid plant."""
    zero = np.zeros(3)
    row = np.concatenate(
        [
            params.gear_stiffness_nm_rad if flexible else zero,
            params.gear_damping_nm_s_rad if flexible else zero,
            params.viscous_nm_s_rad,
            params.coulomb_nm,
            params.armature_kg_m2,
            params.motor_speed_limit_rad_s / params.gear_ratio,
            params.tau_max_nm,
        ]
    )
    return row, pack_dynamics(params)


@njit(cache=True)
def _sign(x):
    return 1.0 if x > 0.0 else (-1.0 if x < 0.0 else 0.0)


@njit(cache=True)
def clamp_torque(
    flexible, drive, dyn, qpos, qvel, link_q, drive_q, link_d, drive_d, command, dt_s, out
):
    """Apply the speed clamp to the (torque-clipped) commands of N robots.

    Args:
        flexible: the plant (bool).
        drive: (N, 21) rows of `drive_params`; dyn: (N, 52) packed true dynamics.
        qpos, qvel: (N, nq), (N, nv) states at the start of the physics step.
        link_q, drive_q, link_d, drive_d: `PlantIndices` arrays (3,).
        command: (N, 3) torques [N m], within ±τ_max.
        dt_s: physics step [s].
        out: (N, 3) the torques to apply [N m].

    Returns:
        (N,) bool: the clamp changed robot i's torque.
    """
    n = command.shape[0]
    active = np.zeros(n, dtype=np.bool_)
    for i in range(n):
        active[i] = clamp_one(
            flexible,
            drive[i],
            dyn[i],
            qpos[i],
            qvel[i],
            link_q,
            drive_q,
            link_d,
            drive_d,
            command[i],
            dt_s,
            out[i],
        )
    return active


@njit(cache=True)
def clamp_one(flexible, row, dyn, qpos, qvel, link_q, drive_q, link_d, drive_d, command, dt_s, out):
    """`clamp_torque` for one robot: its drive row (21,), dynamics (52,), state
    qpos (nq,), qvel (nv,), command (3,) [N m] into out (3,) [N m]; True if the clamp
    changed the torque."""
    active = False
    tau = command.copy()
    if flexible:
        for j in range(3):
            theta, omega = qpos[drive_q[j]], qvel[drive_d[j]]
            # The step's mean load, with the rotor speed going linearly from ω to ω_e:
            # L0 − a (ω_e − ω), the spring at mid-step (the deflection moves at
            # q̇ − θ̇_m) and the rotor's own speed change in the spring and dampers.
            relative = qvel[link_d[j]] - omega
            load = (
                row[j] * (qpos[link_q[j]] - theta + 0.5 * dt_s * relative)
                + row[3 + j] * relative
                - row[6 + j] * omega
                - row[9 + j] * _sign(omega)
            )
            limit = row[15 + j]
            gain = row[12 + j] / dt_s + row[j] * dt_s / 6.0 + 0.5 * (row[3 + j] + row[6 + j])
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
        gravity = _rnea(dyn, q, zero, zero)
        bias = _rnea(dyn, q, qd, zero)
        mass = np.empty((3, 3))
        for j in range(3):
            unit = np.zeros(3)
            unit[j] = 1.0
            mass[:, j] = _rnea(dyn, q, zero, unit) - gravity
        inverse = np.linalg.inv(mass)
        force = tau - bias
        for j in range(3):
            force[j] -= row[6 + j] * qd[j] + row[9 + j] * _sign(qd[j])
        predicted = qd + dt_s * (inverse @ force)
        over = np.zeros(3, dtype=np.bool_)
        count = 0
        for j in range(3):
            if abs(predicted[j]) > row[15 + j]:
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
                target = row[15 + j] if predicted[j] > 0.0 else -row[15 + j]
                miss[a] = target - predicted[j]
                for b in range(count):
                    block[a, b] = dt_s * inverse[j, rows[b]]
            change = np.linalg.solve(block, miss)
            for a in range(count):
                tau[rows[a]] += change[a]
    for j in range(3):
        limit = row[18 + j]
        value = min(max(tau[j], -limit), limit)
        if value != command[j]:
            active = True
        out[j] = value
    return active
