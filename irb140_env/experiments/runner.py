"""Run a closed loop for N laps and record it: `simulate` -> `SimulationResult`."""

from __future__ import annotations

import math
from dataclasses import dataclass, field

import numpy as np

from ..control.reference import PathReference
from ..robot.kinematics import forward_kinematics
from ..sim.loop import ClosedLoop
from .log import SimulationLog
from .metrics import Metrics, compute_metrics

__all__ = ["SimulationResult", "simulate"]


@dataclass
class SimulationResult:
    """A run's log, its metrics and why it stopped (None: it ran all its laps)."""

    log: SimulationLog
    metrics: Metrics
    stopped_reason: str | None
    controller_state: dict = field(default_factory=dict)
    """The controller's `info()` at the end (an integral, a parameter estimate)."""


def simulate(
    loop: ClosedLoop,
    reference: PathReference,
    q0: np.ndarray,
    qd0: np.ndarray,
    laps: float,
    kp: float | np.ndarray,
    kd: float | np.ndarray,
    start_time_s: float = 0.0,
    qdd0: np.ndarray | None = None,
) -> SimulationResult:
    """Reset `loop` to (q0, q̇0) at t = 0 and run it for `laps` planned laps with constant
    gains. A divergent run ends early with its reason in the result; it never raises
    for that (bad arguments still raise ValueError).

    Args:
        loop: the closed loop (controller, plant, sensors).
        reference: the path and profile the controller follows (for the log's θ, y, q*).
        q0, qd0: initial state [rad, rad/s], (3,).
        laps: number of planned laps to simulate, > 0.
        kp, kd: gains passed to the controller at every step.
        start_time_s: the clock at the start [s]: a time-based controller's reference
            starts at θ*(start_time_s) (log times stay relative to the start).
        qdd0: the links' initial acceleration [rad/s²], (3,), which sets the flexible
            plant's initial gear deflection (None: zero, an arm at rest).
    """
    if not (math.isfinite(laps) and laps > 0):
        raise ValueError(f"laps must be > 0, got {laps}")
    for name, value in (("q0", q0), ("qd0", qd0)):
        state = np.asarray(value, dtype=float)
        if state.shape != (3,) or not np.isfinite(state).all():
            raise ValueError(f"{name} must be 3 finite numbers, got {value!r}")
    period = loop.period_s
    steps = int(math.ceil(laps * reference.period_s / period - 1e-9))
    q = np.empty((steps + 1, 3))
    qd = np.empty((steps + 1, 3))
    torque = np.empty((steps, 3))
    saturated = np.zeros(steps, dtype=bool)
    speed_saturated = np.zeros(steps, dtype=bool)
    drive_qd = np.empty((steps + 1, 3))
    loop.reset(q0, qd0, start_time_s, qdd0)
    data = loop.data
    link_q, link_d, drive_d = loop.index.link_qpos, loop.index.link_dof, loop.index.drive_dof
    q[0], qd[0] = data.qpos[link_q], data.qvel[link_d]
    drive_qd[0] = data.qvel[drive_d]
    taken = 0
    step = loop.step
    for k in range(steps):
        running = step(kp, kd)
        torque[k] = loop.last_torque_nm
        saturated[k] = loop.last_saturated
        speed_saturated[k] = loop.last_speed_saturated
        q[k + 1], qd[k + 1] = data.qpos[link_q], data.qvel[link_d]
        drive_qd[k + 1] = data.qvel[drive_d]
        taken = k + 1
        if not running:
            break
    n = taken + 1
    time_s = np.arange(n) * period
    q, qd, drive_qd = q[:n], qd[:n], drive_qd[:n]
    finite = np.isfinite(q).all(axis=1) & np.isfinite(qd).all(axis=1)
    if not finite.all():  # keep the log usable: keep the samples before the first bad one
        n = max(int(np.argmin(finite)), 1)  # (the start is finite: checked above)
        time_s, q, qd, drive_qd = time_s[:n], q[:n], qd[:n], drive_qd[:n]
        taken = n - 1
    # The flange of each logged state, as the loop's path error takes it: MuJoCo's
    # site_xpos after mj_step is still the one of the last substep's start.
    flange = forward_kinematics(q, loop.plant_params)
    path = loop.path
    theta = np.unwrap(path.project(flange))
    ref_q = reference.profile.trajectory(time_s + start_time_s)[0]
    log = SimulationLog(
        time_s=time_s,
        q=q,
        qd=qd,
        torque_nm=torque[:taken],
        saturated=saturated[:taken],
        flange_m=flange,
        theta=theta,
        sync_error=reference.sync_error(q, theta),
        path_error_m=path.distance(flange),
        reference_q=ref_q,
        reference_flange_m=forward_kinematics(ref_q, reference.joint_path.params),
        drive_qd=drive_qd,
        speed_saturated=speed_saturated[:taken],
    )
    reason = loop.stopped_reason
    metrics = compute_metrics(
        log, reference.period_s, loop.config.push, reason, loop.plant_params.qd_max_rad_s
    )
    return SimulationResult(log, metrics, reason, loop.controller.info())
