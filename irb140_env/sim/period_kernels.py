"""The compiled steps of a control period around the physics, for N robots at once:
`command` (the delay line and the torque limit before it) and `settle` (the link state,
the clock, the divergence checks and a sensor sample after it), with their argument
records and the `Status` codes they write. `plants.Plants` runs them."""

from __future__ import annotations

import math
from enum import IntEnum
from typing import NamedTuple

import numpy as np
from numba import njit

from ..control.saturation import clip_torque
from ..robot.kinematics import flange_position
from .measurement import sample_one

__all__ = ["Status", "JointIndex", "SettleChecks", "RobotState", "command", "settle"]


class Status(IntEnum):
    """The outcome of a robot's period (`command`'s and `settle`'s), checked in this
    order."""

    RUNNING = 0
    BAD_TORQUE = 1
    NOT_FINITE = 2
    BAD_ACCELERATION = 3
    TOO_FAST = 4
    TOO_FAR = 5


@njit(cache=True, nogil=True)
def command(rows, tau, delay_steps, line, filled, tau_max, command, saturated, status):
    """The drives' input of each robot of rows (over arrays of all N robots; other rows
    untouched): tau (N, 3) [N m] becomes the delayed torque, command (N, 3) [N m] that
    torque within the torque limits; a robot with a non-finite torque gets status
    BAD_TORQUE (and no command), the others RUNNING."""
    for r in range(rows.shape[0]):
        i = rows[r]
        finite = True
        for j in range(3):
            finite &= math.isfinite(tau[i, j])
        if not finite:
            status[i] = Status.BAD_TORQUE
            continue
        status[i] = Status.RUNNING
        k = delay_steps[i]
        if k > 0:  # a line of k torques, filled with the first one
            if not filled[i]:
                for m in range(k):
                    line[i, m] = tau[i]
                filled[i] = True
            computed = tau[i].copy()
            tau[i] = line[i, 0]
            if k == 2:
                line[i, 0] = line[i, 1]
            line[i, k - 1] = computed
        saturated[i] = clip_torque(tau[i], tau_max[i], command[i])


class JointIndex(NamedTuple):
    """Where the axes live in every robot's qpos / qvel (`PlantIndices`, as arrays).

    Attributes:
        link_q, link_d: (3,) int64, the links q1..q3 in qpos / qvel.
        drive_q, drive_d: (3,) int64, the driven joints (rotors, or the links when rigid).
    """

    link_q: np.ndarray
    link_d: np.ndarray
    drive_q: np.ndarray
    drive_d: np.ndarray


class SettleChecks(NamedTuple):
    """What a settled period is checked against.

    Attributes:
        geometry: the arm's kinematic dimensions (`arm_geometry`).
        circle: (4,) the path's circle (cx, cy, cz, radius) [m]; radius <= 0: not a
            circle (the path error is then the caller's).
        period_s: the control period [s].
        max_speed_rad_s: a joint faster than this stops the robot [rad/s].
        max_error_m: a flange further than this from the circle stops it [m].
    """

    geometry: np.ndarray
    circle: np.ndarray
    period_s: float
    max_speed_rad_s: float
    max_error_m: float


class RobotState(NamedTuple):
    """N robots' state a period settles into, updated in place.

    Attributes:
        qpos, qvel: (N, nq), (N, nv) the plants' MuJoCo state (read).
        q, qd: (N, 3) the true links [rad], [rad/s].
        time_s: (N,) the robots' clocks [s].
        flange: (N, 3) the flange position [m].
        path_error_m: (N,) distance to the circle [m] (NaN for a non-finite state).
        status: (N,) int64 `Status` codes.
        measured_q, measured_qd: (N, 3) the latest sensor sample [rad], [rad/s].
    """

    qpos: np.ndarray
    qvel: np.ndarray
    q: np.ndarray
    qd: np.ndarray
    time_s: np.ndarray
    flange: np.ndarray
    path_error_m: np.ndarray
    status: np.ndarray
    measured_q: np.ndarray
    measured_qd: np.ndarray


@njit(cache=True, nogil=True)
def settle(rows, bad_acceleration, index, checks, sensors, state):
    """After the physics of a period, for each robot of rows (int64 (R,), over arrays of
    all N robots; other rows untouched): the link state, the clock, the divergence checks
    (`state.status` gets RUNNING or why the robot stopped) and, for a running robot, a
    sensor sample. `bad_acceleration` (N,) bool: MuJoCo reset the robot's state;
    `index` a `JointIndex`, `checks` a `SettleChecks`, `sensors` a
    `measurement.SensorArrays`, `state` a `RobotState`."""
    qpos, qvel, q, qd = state.qpos, state.qvel, state.q, state.qd
    circle, period_s = checks.circle, checks.period_s
    for r in range(rows.shape[0]):
        i = rows[r]
        for j in range(3):
            q[i, j], qd[i, j] = qpos[i, index.link_q[j]], qvel[i, index.link_d[j]]
        state.time_s[i] += period_s
        finite, speed = True, 0.0
        for value in qpos[i]:
            finite &= math.isfinite(value)
        for value in qvel[i]:
            finite &= math.isfinite(value)
            speed = max(speed, abs(value))
        error = math.nan
        if finite:
            x, y, z = flange_position(checks.geometry, q[i, 0], q[i, 1], q[i, 2])
            state.flange[i, 0], state.flange[i, 1], state.flange[i, 2] = x, y, z
            error = 0.0
            if circle[3] > 0.0:
                rho = math.hypot(x - circle[0], y - circle[1])
                error = math.hypot(rho - circle[3], z - circle[2])
        state.path_error_m[i] = error
        if not finite:
            state.status[i] = Status.NOT_FINITE
        elif bad_acceleration[i]:
            state.status[i] = Status.BAD_ACCELERATION
        elif speed > checks.max_speed_rad_s:
            state.status[i] = Status.TOO_FAST
        elif error > checks.max_error_m:
            state.status[i] = Status.TOO_FAR
        else:
            state.status[i] = Status.RUNNING
            drive_position = np.empty(3)
            drive_velocity = np.empty(3)
            for j in range(3):
                drive_position[j] = qpos[i, index.drive_q[j]]
                drive_velocity[j] = qvel[i, index.drive_d[j]]
            at = sensors.noise_at[i]
            noisy = sensors.sigma_rad[i] > 0.0
            if noisy:
                sensors.noise_at[i] = at + 1
            noise = sensors.noise_rad
            sample_one(
                drive_position, drive_velocity, noise[i, min(at, noise.shape[1] - 1)], noisy,
                sensors.quantized[i], sensors.step_rad[i], sensors.filtered[i],
                sensors.alpha[i], period_s, sensors.q_prev_rad[i], state.measured_q[i],
                state.measured_qd[i],
            )  # fmt: skip
