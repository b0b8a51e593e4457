"""The task's arithmetic over arrays of N robots: the episode's start, the action's gains
and residual, the observation, the progress against the plan and the history frames.

`envs.task.Episodes` calls these for both drivers (the single env at N = 1); the reward
is each version's (`envs.version.EnvVersion.rewards`).
"""

from __future__ import annotations

import dataclasses
from typing import TYPE_CHECKING, Any

import numpy as np

from ..control.reference_table import observe
from ..planning.profile_table import theta_at, thetas_at, time_at_theta
from .randomization import RandomizationMixture

if TYPE_CHECKING:
    from .task import CircleTask

__all__ = [
    "draw_start",
    "actions_to_commands",
    "observations",
    "path_state",
    "Progress",
    "History",
    "HISTORY_FRAME_SIZE",
    "Y_SCALE_RAD",
    "LAG_SCALE_MM",
]

Y_SCALE_RAD = 5e-3
YD_SCALE_RAD_S = 5e-2
LAG_SCALE_MM = 100.0
"""Observation scale of v1's lag behind the plan [mm]: the zero-action lag after 3 laps on
the flexible plant (~150 mm) is of this order."""
_TWO_PI = 2.0 * np.pi


def draw_start(task: CircleTask, rng: np.random.Generator) -> dict[str, Any]:
    """One episode's robot and start from `rng`, in a fixed order of draws: (a mixture)
    the preset, plant and sensors, the sensor-noise seed, θ0, then (init="perturbed")
    the joint and velocity errors. `preset`: the preset's name (None: dict ranges)."""
    randomization, preset = task.randomization, task.randomization_name
    if isinstance(randomization, RandomizationMixture):
        preset, randomization = randomization.draw(rng)
    plant_params, sensors = randomization.sample(
        rng, task.nominal, extended=task.version.extended_sampling
    )
    if task.delay_steps is not None:
        sensors = dataclasses.replace(sensors, delay_steps=task.delay_steps)
    sensor_seed = int(rng.integers(2**31))
    theta0 = float(rng.uniform(-np.pi, np.pi))
    time0 = float(task.profile.time_in_lap(np.array(theta0)))
    reference = task.reference.at_theta(theta0)
    q0, qd0, qdd0 = reference.q.copy(), reference.qd.copy(), reference.qdd.copy()
    if task.init == "perturbed":
        q0 += rng.uniform(-1, 1, 3) * task.init_error_rad
        qd0 += rng.uniform(-1, 1, 3) * 10 * task.init_error_rad
    return {
        "preset": preset,
        "plant_params": plant_params,
        "sensors": sensors,
        "sensor_seed": sensor_seed,
        "theta0": theta0,
        "time0_s": time0,
        "q0": q0,
        "qd0": qd0,
        "qdd0": qdd0,
    }


def actions_to_commands(
    task: CircleTask, actions: np.ndarray, previous: np.ndarray, tau_max_nm: np.ndarray
) -> tuple[np.ndarray, np.ndarray, np.ndarray | None, np.ndarray]:
    """Clipped actions (N, n) -> (Kp (N, 3), Kd (N, 3), residual torque (N, 3) [N m] or
    None, mean squared gain change (N,)); `previous` (N, n) the previous actions,
    `tau_max_nm` (N, 3) the plants' torque limits."""
    n = actions.shape[0]
    gain_change = np.zeros(n)
    if task.uses_gains:
        scale = task.gain_multipliers(actions[:, :6])
        kp, kd = task.kp * scale[:, :3], task.kd * scale[:, 3:]
        change = actions[:, :6] - previous[:, :6]
        gain_change = np.einsum("ij,ij->i", change, change) / 6
    else:
        kp, kd = np.tile(task.kp, (n, 1)), np.tile(task.kd, (n, 1))
    residual = None
    if task.uses_residual:
        residual = (actions[:, -3:] * task.residual_fraction) * tau_max_nm
    return kp, kd, residual, gain_change


def observations(
    task: CircleTask,
    q_m: np.ndarray,
    qd_m: np.ndarray,
    previous: np.ndarray,
    lag_mm: np.ndarray | None = None,
) -> np.ndarray:
    """The observations (N, 15 + n) float32 (v1: (N, 16 + n), with the lag behind the
    plan `lag_mm` (N,) [mm] at index 15) of the measured states q_m, q̇_m (N, 3) and the
    previous actions (N, n) (see the env's docstring); never NaN."""
    n = q_m.shape[0]
    path = np.empty((n, 8))
    observe(task.reference.table, q_m, geometry=task.geometry, center_m=task.center_m, out=path)
    theta, h = path[:, 0], path[:, 1:2]
    obs = np.empty((n, task.base_observation_size))
    obs[:, 0], obs[:, 1] = np.sin(theta), np.cos(theta)
    obs[:, 2] = path[:, 1] / task.plan_speed_max
    obs[:, 3:6] = (q_m - path[:, 2:5]) / Y_SCALE_RAD
    obs[:, 6:9] = (qd_m - path[:, 5:8] * h) / YD_SCALE_RAD_S
    obs[:, 9:12] = (q_m - task.q_centre_rad) / task.q_half_range_rad
    obs[:, 12:15] = qd_m / task.nominal.qd_max_rad_s
    if lag_mm is None:
        obs[:, 15:] = previous
    else:
        obs[:, 15] = lag_mm / LAG_SCALE_MM
        obs[:, 16:] = previous
    obs = obs.astype(np.float32)
    if not np.isfinite(obs).all():  # diverged state: report, never return NaN
        obs = np.nan_to_num(obs, nan=0.0, posinf=1e3, neginf=-1e3)
    return obs


class Progress:
    """How far N robots have come along the path since their episodes began, against
    the plan: the lag behind the planned (unscaled) progress, as an arc length [mm].

    The actual progress is the unwrapped change of θ = Pr(q) of the true links (a step
    moves θ by < 0.03 rad, far below π, so unwrapping is exact); the planned progress
    is θ*(t0 + k dt) − θ*(t0) of the plan's profile, t0 the plan's time at the start θ0,
    k the steps taken. lag = radius x (planned − actual): positive behind the plan.
    """

    def __init__(self, task: CircleTask, n: int) -> None:
        self._task = task
        self._profile = task.plan.table.profile
        self._radius_mm = 1e3 * task.circle.radius_m
        self.theta = np.zeros(n)  # Pr(q) after the last step, wrapped
        self.progress_rad = np.zeros(n)  # actual, since θ0
        self._theta0 = np.zeros(n)
        self._time0_s = np.zeros(n)
        self._planned0 = np.zeros(n)  # θ*(t0), unwrapped
        self.lag_mm = np.zeros(n)

    def reset(self, i: int, theta0: float, q: np.ndarray) -> None:
        """Robot i starts an episode at plan position θ0 [rad] with links at q (3,)."""
        theta = self._positions(q[None])[0]
        self._theta0[i] = theta0
        self._time0_s[i] = time_at_theta(self._profile, float(theta0))
        self._planned0[i] = theta_at(self._profile, self._time0_s[i])
        self.theta[i] = theta
        self.progress_rad[i] = _wrap(theta - theta0)
        self.lag_mm[i] = -self._radius_mm * self.progress_rad[i]

    def update(self, theta: np.ndarray, steps: np.ndarray, rows: np.ndarray) -> np.ndarray:
        """After a step of the robots `rows` (bool (N,)) whose links are now at path
        positions theta = Pr(q) (N,) [rad] (`path_state`'s first output), with `steps` (N,)
        steps taken in their episodes: the lag (N,) [mm]."""
        live = np.flatnonzero(rows & np.isfinite(theta))  # a diverged state keeps its lag
        self.progress_rad[live] += _wrap(theta[live] - self.theta[live])
        self.theta[live] = theta[live]
        times_s = self._time0_s[live] + steps[live] * self._task.dt
        planned = thetas_at(self._profile, times_s) - self._planned0[live]
        self.lag_mm[live] = self._radius_mm * (planned - self.progress_rad[live])
        return self.lag_mm.copy()

    def _positions(self, q: np.ndarray) -> np.ndarray:
        return path_state(self._task, q)[0]


def path_state(task: CircleTask, q: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """(θ = Pr(q) (N,) [rad], the sync error |q − Φ(θ)| (N,) [rad]) of links at q (N, 3):
    where each robot is along the path and how far its joints are from the path's."""
    out = np.empty((q.shape[0], 8))
    observe(task.reference.table, q, geometry=task.geometry, center_m=task.center_m, out=out)
    sync = q - out[:, 2:5]
    return out[:, 0], np.sqrt(np.einsum("ij,ij->i", sync, sync))


HISTORY_FRAME_SIZE = 9
"""Entries of one history frame: sync error y and its rate ẏ as observed (scaled as in
the observation, 6), and the applied torque over the torque limit (3)."""


class History:
    """The last k frames of N robots, newest first, appended to v1's observation with
    `history_steps` = k: what a memoryless policy needs to infer the plant (how the
    sync error answers the torque over the last k control periods).

    A frame is (y / 5e-3 rad, ẏ / 5e-2 rad/s, τ / τ_max) after a step; the newest is
    the current one. At an episode's start every frame is the first state's, with zero
    torque (Gymnasium's `FrameStackObservation` pads with the first observation too).
    """

    def __init__(self, n: int, steps: int) -> None:
        self.frames = np.zeros((n, steps, HISTORY_FRAME_SIZE), dtype=np.float32)
        self._restart = np.ones(n, dtype=bool)

    def restart(self, i: int) -> None:
        """Robot i starts an episode: its next observation fills every frame."""
        self._restart[i] = True

    def observe(self, base: np.ndarray, torque_ratio: np.ndarray, pushed: np.ndarray) -> np.ndarray:
        """The observations (N, base + 9 k) float32 of the base observations (N, base)
        and the applied torques over their limits (N, 3); the rows `pushed` (bool (N,))
        have stepped since their last observation and enter it as their newest frame."""
        frame = np.concatenate([base[:, 3:9], torque_ratio], axis=1).astype(np.float32)
        frames = self.frames
        shift = pushed & ~self._restart
        frames[shift, 1:] = frames[shift, :-1]
        frames[shift, 0] = frame[shift]
        restart = self._restart
        frames[restart] = frame[restart, None, :]
        restart[:] = False
        out = np.concatenate([base, frames.reshape(len(base), -1)], axis=1)
        return np.nan_to_num(out, nan=0.0, posinf=1e3, neginf=-1e3)


def _wrap(angle: np.ndarray | float) -> np.ndarray | float:
    """An angle difference into [−π, π)."""
    return (angle + np.pi) % _TWO_PI - np.pi
