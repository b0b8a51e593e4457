"""Metrics of a closed-loop run: the paper's path error, convergence, ‖Y‖, lap period,
torque use.

Definitions (all over the sampled control instants):

- steady state: the samples with t ≥ one planned lap (all laps after the first);
- path error: distance from the flange to the circle [mm], RMS and max over steady state;
- convergence time: the first t after which the path error stays below 1 mm to the end
  of the run (0 if it never exceeds it, None if it does not end below it);
- sync error ‖Y‖ (eq. 17) [rad]: RMS and max over steady state, and max over the run;
- achieved lap period: 2π / mean θ̇ over steady state, θ = Pr(q) [s];
- torque: RMS per joint over steady state, peak |τ| per joint over the run [N m], and the
  fraction of control steps in which a joint saturated (`torque_saturation`) or the
  drive's speed clamp acted (`speed_saturation`);
- push recovery: the time from the end of a push until the path error stays below 1 mm;
- joint speed ratio: max over the run of |q̇_i| / q̇_i,max (> 1: a speed limit exceeded;
  the orbital re-design does not hold the clock, so model errors change its lap time);
  `drive_speed_ratio_max` the same for the driven joints (the rotors, in link units, on
  the flexible plant; the links on the rigid one).

A metric that cannot be computed (no steady-state sample, a run that stopped early) is
None, never NaN.
"""

from __future__ import annotations

import math
from dataclasses import asdict, dataclass

import numpy as np

from ..sim.loop import Push
from .log import SimulationLog

__all__ = ["Metrics", "compute_metrics", "time_to_stay_below", "CONVERGENCE_THRESHOLD_MM"]

CONVERGENCE_THRESHOLD_MM = 1.0


@dataclass(frozen=True)
class Metrics:
    """See the module docstring; lengths in mm, angles in rad, times in s, torque in N m."""

    path_error_rms_mm: float | None
    path_error_max_mm: float | None
    convergence_time_s: float | None
    sync_error_rms: float | None
    sync_error_max: float | None
    sync_error_max_run: float | None
    lap_period_s: float | None
    planned_lap_period_s: float
    torque_rms_nm: list[float] | None
    torque_peak_nm: list[float] | None
    torque_saturation: float
    push_recovery_s: float | None
    path_error_max_run_mm: float | None
    joint_speed_ratio_max: float | None
    simulated_s: float
    laps_completed: float
    stopped_reason: str | None
    speed_saturation: float = 0.0
    drive_speed_ratio_max: float | None = None

    def to_dict(self) -> dict:
        return asdict(self)


def time_to_stay_below(
    time_s: np.ndarray, values: np.ndarray, threshold: float, after_s: float = 0.0
) -> float | None:
    """The first t ≥ after_s from which `values` stay below `threshold` to the end; None
    if the last value is not below it or there is no sample after `after_s`."""
    mask = time_s >= after_s
    t, v = time_s[mask], values[mask]
    if t.size == 0 or not v[-1] < threshold:
        return None
    above = np.flatnonzero(~(v < threshold))
    return float(t[0]) if above.size == 0 else float(t[above[-1] + 1])


def _none_if_bad(value: float) -> float | None:
    return float(value) if math.isfinite(value) else None


def compute_metrics(
    log: SimulationLog,
    planned_lap_period_s: float,
    push: Push | None = None,
    stopped_reason: str | None = None,
    qd_max_rad_s: np.ndarray | None = None,
) -> Metrics:
    """The metrics of `log` for a profile whose lap takes `planned_lap_period_s`
    (`qd_max_rad_s`, (3,): the speed limits of the joint speed ratio; None leaves it out)."""
    t = log.time_s
    error_mm = log.path_error_mm
    sync = log.sync_error_norm
    steady = t >= planned_lap_period_s - 1e-9
    steady_torque = steady[:-1]
    has_steady = bool(steady.any())

    def over(values: np.ndarray, mask: np.ndarray, fn) -> float | None:
        return _none_if_bad(fn(values[mask])) if mask.any() else None

    lap_period = None
    if steady.sum() >= 2:
        dtheta = log.theta[steady][-1] - log.theta[steady][0]
        dt = t[steady][-1] - t[steady][0]
        lap_period = _none_if_bad(2 * math.pi * dt / dtheta) if dtheta > 0 else None
    recovery = None
    if push is not None:
        after = push.end_s
        if after <= t[-1]:
            stay = time_to_stay_below(t, error_mm, CONVERGENCE_THRESHOLD_MM, after)
            recovery = None if stay is None else stay - after
    steps = log.steps
    limits = None if qd_max_rad_s is None else np.asarray(qd_max_rad_s)
    drive_ratio = None
    if limits is not None and log.drive_qd is not None:
        drive_ratio = _none_if_bad(np.max(np.abs(log.drive_qd) / limits))
    speed_saturation = 0.0
    if steps and log.speed_saturated is not None:
        speed_saturation = float(log.speed_saturated.mean())
    return Metrics(
        path_error_rms_mm=over(error_mm, steady, lambda v: np.sqrt(np.mean(v**2))),
        path_error_max_mm=over(error_mm, steady, np.max),
        convergence_time_s=time_to_stay_below(t, error_mm, CONVERGENCE_THRESHOLD_MM),
        sync_error_rms=over(sync, steady, lambda v: np.sqrt(np.mean(v**2))),
        sync_error_max=over(sync, steady, np.max),
        sync_error_max_run=_none_if_bad(sync.max()),
        lap_period_s=lap_period,
        planned_lap_period_s=float(planned_lap_period_s),
        torque_rms_nm=(
            np.sqrt(np.mean(log.torque_nm[steady_torque] ** 2, axis=0)).tolist()
            if has_steady and steady_torque.any()
            else None
        ),
        torque_peak_nm=np.abs(log.torque_nm).max(axis=0).tolist() if steps else None,
        torque_saturation=float(log.saturated.mean()) if steps else 0.0,
        push_recovery_s=recovery,
        path_error_max_run_mm=_none_if_bad(error_mm.max()),
        joint_speed_ratio_max=(
            None
            if qd_max_rad_s is None
            else _none_if_bad(np.max(np.abs(log.qd) / np.asarray(qd_max_rad_s)))
        ),
        simulated_s=float(t[-1]),
        laps_completed=float(t[-1] / planned_lap_period_s),
        stopped_reason=stopped_reason,
        speed_saturation=speed_saturation,
        drive_speed_ratio_max=drive_ratio,
    )
