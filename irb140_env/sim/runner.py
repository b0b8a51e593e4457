"""Run a closed loop for N laps and record it: `simulate` -> `SimulationResult`."""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from ..control.reference import PathReference
from ..robot.kinematics import forward_kinematics
from .log import SimulationLog
from .loop import ClosedLoop
from .metrics import Metrics, compute_metrics

__all__ = ["SimulationResult", "simulate"]


@dataclass
class SimulationResult:
    """A run's log, its metrics and why it stopped (None: it ran all its laps)."""

    log: SimulationLog
    metrics: Metrics
    stopped_reason: str | None


def simulate(
    loop: ClosedLoop,
    reference: PathReference,
    q0: np.ndarray,
    qd0: np.ndarray,
    laps: float,
    kp: float | np.ndarray,
    kd: float | np.ndarray,
    start_time_s: float = 0.0,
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
    """
    if not (math.isfinite(laps) and laps > 0):
        raise ValueError(f"laps must be > 0, got {laps}")
    period = loop.period_s
    steps = int(math.ceil(laps * reference.period_s / period - 1e-9))
    q = np.empty((steps + 1, 3))
    qd = np.empty((steps + 1, 3))
    flange = np.empty((steps + 1, 3))
    torque = np.empty((steps, 3))
    saturated = np.zeros(steps, dtype=bool)
    loop.reset(q0, qd0, start_time_s)
    data = loop.data
    site = loop._site
    q[0], qd[0], flange[0] = data.qpos, data.qvel, data.site_xpos[site]
    taken = 0
    step = loop.step
    for k in range(steps):
        running = step(kp, kd)
        torque[k] = loop.last_torque_nm
        saturated[k] = loop.last_saturated
        q[k + 1], qd[k + 1], flange[k + 1] = data.qpos, data.qvel, data.site_xpos[site]
        taken = k + 1
        if not running:
            break
    n = taken + 1
    time_s = np.arange(n) * period
    q, qd, flange = q[:n], qd[:n], flange[:n]
    finite = np.isfinite(q).all(axis=1) & np.isfinite(flange).all(axis=1)
    if not finite.all():  # keep the log usable: drop the non-finite tail sample(s)
        n = int(np.argmin(finite)) if not finite[0] else 1
        n = max(n, 1)
        time_s, q, qd, flange = time_s[:n], q[:n], qd[:n], flange[:n]
        taken = n - 1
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
    )
    reason = loop.stopped_reason
    metrics = compute_metrics(
        log, reference.period_s, loop.config.push, reason, loop.plant_params.qd_max_rad_s
    )
    return SimulationResult(log, metrics, reason)
