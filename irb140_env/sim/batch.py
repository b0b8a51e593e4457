"""N closed loops stepped at once: one compiled controller call for all robots, the
physics of all robots in one compiled call (`sim.physics.Physics`: MuJoCo's `mj_step` on
each robot's own MjData, the drives' speed clamp before every physics step, threads
over robots).

Each robot has its own compiled MjModel (its own randomised plant, written in place by
`apply_params`), its own sensor model and noise stream, its own clock. One `step` is
one control period for every robot, exactly what `ClosedLoop.step` does for one (same
controller kernel, same clipping, same delay, same sensor arithmetic, the same physics
call): measure, compute the torque, add the residual, delay, clip at the plant's
limits, hold it for `substeps` physics steps, on either plant (`LoopConfig.plant`) and
with the drives' speed clamp when it is on. A controller with a law state (`pid`,
`adaptive`: `control.law_state`) gets one row of that state per robot, advanced for all
running robots at once, reset with the robot.

The sensor noise of robot i is its own `default_rng(seed_i)` stream, drawn in blocks
(the same numbers, in the same order, as `Measurement` draws them one sample at a time).
"""

from __future__ import annotations

import math
import os

import mujoco
import numpy as np

from ..control import kernel
from ..control.tracking import LawController
from ..planning.paths import ClosedPath
from ..robot.kinematics import forward_kinematics
from ..robot.model import apply_params, build_model, plant_indices, plant_state
from ..robot.params import RobotParams
from .drive import DRIVE_PARAMS, drive_params
from .loop import LoopConfig
from .measurement import MeasurementConfig, quantize
from .physics import Physics

__all__ = ["BatchedLoop"]

_NOISE_BLOCK = 1024


class BatchedLoop:
    """`n` closed loops of one controller, path and loop configuration.

    Args:
        controller: a law-based controller (its kernel arguments are used for all robots).
        path: the flange path (path error and divergence check).
        n: number of robots, >= 1.
        config: timing and safety limits (its `measurement` and `seed` are per robot, see
            `set_plant`).
        nthread: physics threads (None: the usable cores when n >= 8, else 0 = this thread).

    Attributes (after `reset`, arrays over robots): q, qd (N, 3) true link state, qpos,
    qvel (N, nq), (N, nv) the full plant state, time_s (N,), measured_q, measured_qd
    (N, 3), last_torque_nm (N, 3), last_saturated (N,), last_speed_saturated (N,),
    path_error_m (N,), stopped (N,) bool, stopped_reason (list of str | None).
    """

    def __init__(
        self,
        controller: LawController,
        path: ClosedPath,
        n: int,
        config: LoopConfig | None = None,
        nthread: int | None = None,
    ) -> None:
        if int(n) != n or n < 1:
            raise ValueError(f"n must be a positive integer, got {n!r}")
        self.n = n = int(n)
        self.controller = controller
        self.path = path
        self.config = config or LoopConfig()
        self.period_s = self.config.control_period_s
        self.substeps = self.config.substeps
        nominal = RobotParams.nominal()
        self.models = [
            build_model(
                nominal,
                self.config.physics_timestep_s,
                self.config.integrator,
                plant=self.config.plant,
            )
            for _ in range(n)
        ]
        self.index = index = plant_indices(self.models[0])
        self.nq, self.nv = self.models[0].nq, self.models[0].nv
        self.limits_speed = self.config.limits_speed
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
        self.sensors: list[MeasurementConfig] = [MeasurementConfig()] * n
        self._sigma = np.zeros(n)
        self._alpha = np.zeros(n)
        self._filtered = np.zeros(n, dtype=bool)
        self._quantized = np.full(n, MeasurementConfig().quantizes(index.flexible))
        self._step_rad = np.tile(nominal.encoder_step_rad, (n, 1))
        self.delay_steps = np.zeros(n, dtype=np.int64)
        self.delay = np.zeros(n, dtype=bool)
        row, packed = drive_params(nominal, index.flexible)
        self._drive = np.tile(row, (n, 1))
        self._dyn = np.tile(packed, (n, 1))
        assert self._drive.shape[1] == DRIVE_PARAMS
        self._seeds = np.zeros(n, dtype=np.int64)
        self._rngs: list[np.random.Generator | None] = [None] * n
        self._noise = np.zeros((n, _NOISE_BLOCK, 3))
        self._noise_at = np.zeros(n, dtype=np.int64)
        self.qpos, self.qvel = self.physics.qpos, self.physics.qvel
        self.q = np.zeros((n, 3))
        self.qd = np.zeros((n, 3))
        self.time_s = np.zeros(n)
        self.measured_q = np.zeros((n, 3))
        self.measured_qd = np.zeros((n, 3))
        self._q_prev = np.zeros((n, 3))
        self._line = np.zeros((n, 2, 3))
        self._line_filled = np.zeros(n, dtype=bool)
        self.last_torque_nm = np.zeros((n, 3))
        self.last_saturated = np.zeros(n, dtype=bool)
        self.last_speed_saturated = np.zeros(n, dtype=bool)
        self.path_error_m = np.zeros(n)
        self.stopped = np.zeros(n, dtype=bool)
        self.stopped_reason: list[str | None] = [None] * n
        self._torque = np.zeros((n, 3))
        state = getattr(controller, "state", None)
        self.state = None if state is None else state.resized(n)
        columns = kernel.REFERENCE_COLUMNS if state is None else kernel.STATE_COLUMNS
        self._reference = np.zeros((n, columns))
        # Robot i compensates its own delay, delay_steps[i] x T, as the controller
        # `make_loop_controller` builds for it alone would: the kernel scales the
        # controller's known delay (one sample, or none for a delay-unaware controller).
        known_s = float(getattr(controller, "delay_s", 0.0))
        self._delay_per_step = self.period_s / known_s if known_s > 0 else 0.0
        self._delay_mask = np.zeros(n)
        self._rows = np.arange(n)

    # ------------------------------------------------------------------------ robots
    def set_plant(
        self, i: int, plant_params: RobotParams, measurement: MeasurementConfig, seed: int
    ) -> None:
        """Robot i's true plant (written into its model in place), sensor model and
        noise seed; takes effect at its next `reset`."""
        apply_params(self.models[i], plant_params, self._scratch[i])
        self.plant_params[i] = plant_params
        self._drive[i], self._dyn[i] = drive_params(plant_params, self.index.flexible)
        self._step_rad[i] = plant_params.encoder_step_rad
        self._quantized[i] = measurement.quantizes(self.index.flexible)
        self.tau_max_nm[i] = plant_params.tau_max_nm
        self.q_min_rad[i] = plant_params.q_min_rad
        self.q_max_rad[i] = plant_params.q_max_rad
        self.sensors[i] = measurement
        self._sigma[i] = measurement.encoder_noise_rad
        f_c = measurement.velocity_filter_hz
        self._filtered[i] = f_c is not None
        self._alpha[i] = 0.0 if f_c is None else 1.0 - math.exp(-2 * math.pi * f_c * self.period_s)
        self.delay_steps[i] = measurement.delay_steps
        self.delay[i] = measurement.delay_steps > 0
        self._seeds[i] = int(seed)

    def reset(
        self,
        i: int,
        q0: np.ndarray,
        qd0: np.ndarray,
        time_s: float = 0.0,
        qdd0: np.ndarray | None = None,
    ) -> None:
        """Put robot i's links at (q0, q̇0) at time t (the flexible plant's rotors at the
        static gear deflection of q̈0, as `ClosedLoop.reset`); restart its sensors (noise
        stream from its seed) and its delay line."""
        q0 = np.asarray(q0, dtype=float)
        qd0 = np.asarray(qd0, dtype=float)
        if q0.shape != (3,) or qd0.shape != (3,):
            raise ValueError(f"q0 and qd0 must have shape (3,), got {q0.shape}, {qd0.shape}")
        index = self.index
        qpos, qvel = plant_state(self.models[i], q0, qd0, qdd0, self._scratch[i])
        self.physics.set_state(i, qpos, qvel)
        self.q[i], self.qd[i], self.time_s[i] = q0, qd0, float(time_s)
        self._rngs[i] = np.random.default_rng(int(self._seeds[i]))
        self._noise_at[i] = _NOISE_BLOCK
        seen = self.qpos[i, index.drive_qpos]
        q_m = seen + self._draw_noise(np.array([i]))[0] if self._sigma[i] > 0 else seen.copy()
        if self._quantized[i]:
            q_m = quantize(q_m, self._step_rad[i])
        self.measured_q[i], self._q_prev[i] = q_m, q_m
        self.measured_qd[i] = self.qvel[i, index.drive_dof]
        self._line_filled[i] = False
        if self.state is not None:
            self.state.reset(i)
        self.last_torque_nm[i] = 0.0
        self.last_saturated[i] = False
        self.last_speed_saturated[i] = False
        self.stopped[i] = False
        self.stopped_reason[i] = None
        self.path_error_m[i] = float(self.path.distance(forward_kinematics(q0)))

    def state_info(self) -> dict[str, np.ndarray]:
        """The controller state's quantities over robots (`LawState.info`; empty for a
        memoryless law), e.g. link3_mass_estimate_kg (N,) for `adaptive`."""
        return {} if self.state is None else self.state.info()

    def _draw_noise(self, rows: np.ndarray) -> np.ndarray:
        """The next noise sample (len(rows), 3) [rad] of each listed robot (all with
        σ > 0; robots with σ = 0 draw nothing, as `Measurement`)."""
        at = self._noise_at[rows]
        for i in rows[at >= _NOISE_BLOCK]:  # a fresh block every 1024 samples
            self._noise[i] = self._rngs[i].normal(0.0, self._sigma[i], (_NOISE_BLOCK, 3))
            self._noise_at[i] = 0
        at = self._noise_at[rows]
        self._noise_at[rows] = at + 1
        return self._noise[rows, at]

    # -------------------------------------------------------------------------- step
    def step(
        self, kp: np.ndarray, kd: np.ndarray, residual_nm: np.ndarray | None = None
    ) -> np.ndarray:
        """Advance every running robot one control period with gains kp, kd (N, 3) and an
        optional residual torque (N, 3) [N m]. Returns the running mask (N,) after it;
        stopped robots stay where they stopped until their `reset`."""
        running = ~self.stopped
        tau = self._torque
        np.multiply(self.delay_steps, self._delay_per_step, out=self._delay_mask)
        self.physics.split(
            kernel.batch_torque,
            self.controller.kernel_args,
            (
                self.measured_q,
                self.measured_qd,
                self.time_s,
                np.ascontiguousarray(kp),
                np.ascontiguousarray(kd),
                self._delay_mask,
                tau,
                self._reference,
            ),
        )
        if self.state is not None:
            self.state.apply(self._reference, tau, kp, kd, running)
        if residual_nm is not None:
            tau += residual_nm
        bad = running & ~np.isfinite(tau).all(axis=1)
        if bad.any():
            for i in np.flatnonzero(bad):
                self._stop(i, f"non-finite controller torque at t = {self.time_s[i]:.4f} s")
            running &= ~bad
        self._delay_line(tau, running)
        clipped = np.minimum(np.maximum(tau, -self.tau_max_nm), self.tau_max_nm)
        saturated = (clipped != tau).any(axis=1)
        rows = self._rows[running]
        physics = self.physics
        physics.step(clipped, rows, self._drive, self._dyn)
        self.last_saturated[running] = saturated[running]
        self.last_torque_nm[running] = physics.applied_nm[running]
        self.last_speed_saturated[running] = physics.clamped[running]
        index = self.index
        self.q[running] = self.qpos[running][:, index.link_qpos]
        self.qd[running] = self.qvel[running][:, index.link_dof]
        self.time_s[running] += self.period_s
        self._check(running)
        running &= ~self.stopped
        self._measure(running)
        return ~self.stopped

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

    def _measure(self, running: np.ndarray) -> None:
        rows = self._rows[running]
        if rows.size == 0:
            return
        index = self.index
        noisy = running & (self._sigma > 0)
        q_m = self.qpos[rows][:, index.drive_qpos]
        if noisy.any():
            q_m[noisy[rows]] += self._draw_noise(self._rows[noisy])
        quantized = self._quantized[rows]
        if quantized.any():
            q_m[quantized] = quantize(q_m[quantized], self._step_rad[rows[quantized]])
        filtered = self._filtered[rows]
        qd_m = self.qvel[rows][:, index.drive_dof]
        if filtered.any():
            f_rows = rows[filtered]
            difference = (q_m[filtered] - self._q_prev[f_rows]) / self.period_s
            v = self.measured_qd[f_rows]
            qd_m[filtered] = v + self._alpha[f_rows, None] * (difference - v)
        self._q_prev[rows] = q_m
        self.measured_q[rows] = q_m
        self.measured_qd[rows] = qd_m

    def _stop(self, i: int, reason: str) -> None:
        self.stopped[i] = True
        self.stopped_reason[i] = reason

    def close(self) -> None:
        self.physics.close()
