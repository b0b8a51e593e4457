"""N robots' plants with their drives and sensors, a control period at a time: what
happens to a torque command and what the controller sees after it.

`Plants.apply` takes each robot's commanded torque (N, 3) [N m] and runs, for every
running robot: the computational delay line (0-2 samples, filled with the first
torque), the torque limit ±τ_max (counted as saturation), `substeps` physics steps of
its own MjModel with the drives' speed clamp before each (`physics.Physics`), the
divergence checks (non-finite state, MuJoCo's bad-acceleration reset, a joint faster
than `max_speed_rad_s`, a flange further than `max_path_error_m` from the path: each
stops that robot with a reason) and a sample of its sensors (`measurement.SensorBank`).

Everything of a closed loop but the controller: `ClosedLoop` (one robot, any
controller) and `BatchedLoop` (N robots, one compiled law) both run this code.

On the flexible plant the encoders see the rotors (motor angle / N) and the links are
what the path error and the checks use; on the rigid plant both are the links.
"""

from __future__ import annotations

import math
import os

import mujoco
import numpy as np

from ..control.saturation import saturate
from ..planning.paths import ClosedPath
from ..robot.kinematics import forward_kinematics
from ..robot.model import apply_params, build_model, plant_indices, plant_state
from ..robot.params import RobotParams
from .drive import drive_params
from .loop_config import LoopConfig
from .measurement import MeasurementConfig, SensorBank
from .physics import Physics

__all__ = ["Plants"]


class Plants:
    """The plants, drives and sensors of `n` robots on one path and loop configuration.

    Args:
        path: the flange path (path error and divergence check).
        n: number of robots, >= 1.
        config: timing and safety limits (its `measurement` and `seed` are per robot, see
            `set_plant`).
        nthread: physics threads (None: the usable cores when n >= 8, else 0 = this thread).

    Attributes (after `reset`, arrays over robots): q, qd (N, 3) true link state, qpos,
    qvel (N, nq), (N, nv) the full plant state, time_s (N,), measured_q, measured_qd
    (N, 3) the latest sensor sample, last_torque_nm (N, 3) the drives' mean torque over
    the last period, last_saturated (N,) torque limit hit, last_speed_saturated (N,)
    speed clamp acted, path_error_m (N,) [m] (NaN for a non-finite state), stopped (N,)
    bool, stopped_reason (list of str | None); per robot plant_params, tau_max_nm,
    q_min_rad, q_max_rad (N, 3), sensors (its MeasurementConfig), delay_steps (N,).
    """

    def __init__(
        self,
        path: ClosedPath,
        n: int,
        config: LoopConfig | None = None,
        nthread: int | None = None,
    ) -> None:
        if int(n) != n or n < 1:
            raise ValueError(f"n must be a positive integer, got {n!r}")
        self.n = n = int(n)
        self.path = path
        self.config = config = config or LoopConfig()
        self.period_s = config.control_period_s
        self.substeps = config.substeps
        nominal = RobotParams.nominal()
        self.models = [
            build_model(nominal, config.physics_timestep_s, config.integrator, plant=config.plant)
            for _ in range(n)
        ]
        self.index = index = plant_indices(self.models[0])
        self.nq, self.nv = self.models[0].nq, self.models[0].nv
        self.limits_speed = config.limits_speed
        if nthread is None:
            cores = len(os.sched_getaffinity(0)) if hasattr(os, "sched_getaffinity") else 1
            nthread = cores if n >= 8 and cores > 1 else 0
        self.nthread = int(nthread)
        self.physics = Physics(self.models, index, self.substeps, self.limits_speed, self.nthread)
        self._scratch = [mujoco.MjData(m) for m in self.models]
        self.plant_params: list[RobotParams] = [nominal] * n
        self.tau_max_nm = np.tile(nominal.tau_max_nm, (n, 1))
        self.q_min_rad = np.tile(nominal.q_min_rad, (n, 1))
        self.q_max_rad = np.tile(nominal.q_max_rad, (n, 1))
        self.sensor_bank = SensorBank(n, self.period_s)
        self.measured_q, self.measured_qd = (
            self.sensor_bank.measured_q,
            self.sensor_bank.measured_qd,
        )
        self.sensors: list[MeasurementConfig] = self.sensor_bank.configs
        self.delay_steps = np.zeros(n, dtype=np.int64)
        row, packed = drive_params(nominal, index.flexible)
        self._drive = np.tile(row, (n, 1))
        self._dyn = np.tile(packed, (n, 1))
        self.qpos, self.qvel = self.physics.qpos, self.physics.qvel
        self.q = np.zeros((n, 3))
        self.qd = np.zeros((n, 3))
        self.time_s = np.zeros(n)
        self._line = np.zeros((n, 2, 3))
        self._line_filled = np.zeros(n, dtype=bool)
        self.last_torque_nm = np.zeros((n, 3))
        self.last_saturated = np.zeros(n, dtype=bool)
        self.last_speed_saturated = np.zeros(n, dtype=bool)
        self.path_error_m = np.zeros(n)
        self.stopped = np.zeros(n, dtype=bool)
        self.stopped_reason: list[str | None] = [None] * n
        self._rows = np.arange(n)
        for i in range(n):
            self.set_plant(i, nominal, config.measurement, config.seed)

    # ------------------------------------------------------------------------ robots
    def set_plant(
        self, i: int, plant_params: RobotParams, measurement: MeasurementConfig, seed: int
    ) -> None:
        """Robot i's true plant (written into its model in place), sensor model and
        noise seed; takes effect at its next `reset`."""
        flexible = self.index.flexible
        apply_params(self.models[i], plant_params, self._scratch[i])
        self.plant_params[i] = plant_params
        self._drive[i], self._dyn[i] = drive_params(plant_params, flexible)
        self.tau_max_nm[i] = plant_params.tau_max_nm
        self.q_min_rad[i] = plant_params.q_min_rad
        self.q_max_rad[i] = plant_params.q_max_rad
        step = plant_params.encoder_step_rad if measurement.quantizes(flexible) else None
        self.sensor_bank.configure(i, measurement, step, seed)
        self.delay_steps[i] = measurement.delay_steps

    def reset(
        self,
        i: int,
        q0: np.ndarray,
        qd0: np.ndarray,
        time_s: float = 0.0,
        qdd0: np.ndarray | None = None,
    ) -> None:
        """Put robot i's links at (q0, q̇0) at time t, on the flexible plant its rotors at
        the static gear deflection that carries the links' inverse dynamics at
        (q0, q̇0, q̈0) (`robot.model.plant_state`; q̈0 = 0 if None); restart its sensors
        (noise stream from its seed) and its delay line."""
        q0 = np.asarray(q0, dtype=float)
        qd0 = np.asarray(qd0, dtype=float)
        if q0.shape != (3,) or qd0.shape != (3,):
            raise ValueError(f"q0 and qd0 must have shape (3,), got {q0.shape}, {qd0.shape}")
        index = self.index
        qpos, qvel = plant_state(self.models[i], q0, qd0, qdd0, self._scratch[i])
        self.physics.set_state(i, qpos, qvel)
        self.q[i], self.qd[i], self.time_s[i] = q0, qd0, float(time_s)
        self.sensor_bank.reset(i, self.qpos[i, index.drive_qpos], self.qvel[i, index.drive_dof])
        self._line_filled[i] = False
        self.last_torque_nm[i] = 0.0
        self.last_saturated[i] = False
        self.last_speed_saturated[i] = False
        self.stopped[i] = False
        self.stopped_reason[i] = None
        self.path_error_m[i] = float(self.path.distance(forward_kinematics(q0)))

    # -------------------------------------------------------------------------- step
    def apply(self, tau: np.ndarray, running: np.ndarray) -> None:
        """One control period of the robots `running` (bool (N,)) under the commanded
        torques tau (N, 3) [N m] (changed in place by the delay line): a robot with a
        non-finite torque stops; the others are delayed, clipped, stepped, checked and
        sampled. Stopped robots stay where they stopped until their `reset`."""
        bad = running & ~np.isfinite(tau).all(axis=1)
        if bad.any():
            for i in np.flatnonzero(bad):
                self._stop(i, f"non-finite controller torque at t = {self.time_s[i]:.4f} s")
            running = running & ~bad
        self._delay_line(tau, running)
        clipped, saturated = saturate(tau, self.tau_max_nm)
        physics = self.physics
        physics.step(clipped, self._rows[running], self._drive, self._dyn)
        self.last_saturated[running] = saturated[running]
        self.last_torque_nm[running] = physics.applied_nm[running]
        self.last_speed_saturated[running] = physics.clamped[running]
        index = self.index
        self.q[running] = self.qpos[running][:, index.link_qpos]
        self.qd[running] = self.qvel[running][:, index.link_dof]
        self.time_s[running] += self.period_s
        self._check(running)
        running = running & ~self.stopped
        rows = self._rows[running]
        self.sensor_bank.sample(
            rows, self.qpos[rows][:, index.drive_qpos], self.qvel[rows][:, index.drive_dof]
        )

    def _delay_line(self, tau: np.ndarray, running: np.ndarray) -> None:
        """Replace each delayed robot's torque (N, 3) in place by the one computed
        `delay_steps` periods ago (the first one until its line has filled)."""
        line, filled = self._line, self._line_filled
        for k in (1, 2):
            rows = running & (self.delay_steps == k)
            if not rows.any():
                continue
            new = rows & ~filled
            line[new, :k] = tau[new][:, None, :]
            filled |= rows
            computed = tau[rows]
            tau[rows] = line[rows, 0]
            if k == 2:
                line[rows, 0] = line[rows, 1]
            line[rows, k - 1] = computed

    def _check(self, running: np.ndarray) -> None:
        q = self.q
        finite = np.isfinite(self.qpos).all(axis=1) & np.isfinite(self.qvel).all(axis=1)
        error = self.path.distance(forward_kinematics(np.where(finite[:, None], q, 0.0)))
        error = np.where(finite, error, math.nan)
        self.path_error_m[running] = error[running]
        speed = np.abs(np.where(finite[:, None], self.qvel, 0.0)).max(axis=1)
        limit_speed, limit_error = self.config.max_speed_rad_s, self.config.max_path_error_m
        bad = self.physics.bad_acceleration
        failing = running & (~finite | bad | (speed > limit_speed) | (error > limit_error))
        for i in np.flatnonzero(failing):
            t = self.time_s[i]
            if not finite[i]:
                self._stop(i, f"non-finite state at t = {t:.4f} s")
            elif bad[i]:
                # MuJoCo resets the state to the zero pose when the acceleration blows up.
                self._stop(i, f"MuJoCo reported a bad acceleration at t = {t:.4f} s")
            elif speed[i] > limit_speed:
                self._stop(
                    i,
                    f"joint speed {speed[i]:.1f} rad/s above {limit_speed} rad/s at t = {t:.4f} s",
                )
            else:
                self._stop(
                    i,
                    f"path error {error[i] * 1e3:.0f} mm above {limit_error * 1e3:.0f} mm at "
                    f"t = {t:.4f} s",
                )

    def _stop(self, i: int, reason: str) -> None:
        self.stopped[i] = True
        self.stopped_reason[i] = reason

    def close(self) -> None:
        self.physics.close()
