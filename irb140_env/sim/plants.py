"""N robots' plants with their drives and sensors, a control period at a time: what
happens to a torque command and what the controller sees after it.

`Plants.apply` takes each robot's commanded torque (N, 3) [N m] and runs, for every
running robot: the computational delay line (0-2 samples, filled with the first
torque), the torque limit ±τ_max (counted as saturation), `substeps` physics steps of
its own MjModel with the drives' speed clamp before each (`physics.Physics`, MuJoCo's
public `mj_step`), the divergence checks (non-finite state, MuJoCo's bad-acceleration
reset, a joint faster than `max_speed_rad_s`, a flange further than `max_path_error_m`
from the path: each stops that robot with a reason) and a sample of its sensors
(`measurement.SensorBank`).

Everything of a closed loop but the controller: `ClosedLoop` (one robot, any
controller) and `BatchedLoop` (N robots, one compiled law) both run this code.

On the flexible plant the encoders see the rotors (motor angle / N) and the links are
what the path error and the checks use; on the rigid plant both are the links.
"""

from __future__ import annotations

import math

import mujoco
import numpy as np

from ..planning.paths import Circle, ClosedPath
from ..robot.kinematics import arm_geometry, forward_kinematics
from ..robot.model import build_model
from ..robot.model_layout import plant_indices
from ..robot.model_update import apply_params, plant_state
from ..robot.params import RobotParams
from ..robot.rnea import BODIES
from .drive import DRIVES, drive_params
from .loop_config import LoopConfig
from .measurement import MeasurementConfig, SensorBank
from .period_kernels import JointIndex, RobotState, SettleChecks, Status, command, settle
from .physics import Physics, usable_cores

__all__ = ["Plants"]

# The per-period checks in Python compare with these ints: Python 3.11 looks an IntEnum
# member up in ~1.5 µs, and numpy compares an array with one ~3 µs slower than with an int.
_RUNNING, _BAD_TORQUE, _NOT_FINITE = (
    int(Status.RUNNING),
    int(Status.BAD_TORQUE),
    int(Status.NOT_FINITE),
)


class Plants:
    """The plants, drives and sensors of `n` robots on one path and loop configuration.

    Args:
        path: the flange path (path error and divergence check).
        n: number of robots, >= 1.
        config: timing and safety limits (its `measurement` and `seed` are per robot, see
            `set_plant`).
        nthread: physics threads (None: `physics.usable_cores()` when n >= 8, else 0 = this
            thread).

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
            cores = usable_cores()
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
        self._drives = np.zeros(n, DRIVES)
        self._bodies = np.zeros(n, BODIES)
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
        self._status = np.zeros(n, dtype=np.int64)
        self._flange = np.zeros((n, 3))
        self._command_nm = np.zeros((n, 3))
        self._geometry = arm_geometry(nominal)  # kinematic dimensions are facts: shared
        circle = path if isinstance(path, Circle) else None
        self._circle = np.array([*circle.center_m, circle.radius_m]) if circle else np.zeros(4)
        # The compiled settle's arguments: the same arrays for the plants' life, so built
        # once (they are updated in place).
        self._joint_index = JointIndex(
            *(np.asarray(a, dtype=np.int64) for a in (
                index.link_qpos, index.link_dof, index.drive_qpos, index.drive_dof,
            ))
        )  # fmt: skip
        error_limit = config.max_path_error_m if self._circle[3] > 0 else math.inf
        self._checks = SettleChecks(
            self._geometry,
            self._circle,
            float(self.period_s),
            float(config.max_speed_rad_s),
            float(error_limit),
        )
        self._sensor_arrays = self.sensor_bank.kernel_arrays
        self._state = RobotState(
            self.qpos, self.qvel, self.q, self.qd, self.time_s, self._flange,
            self.path_error_m, self._status, self.measured_q, self.measured_qd,
        )  # fmt: skip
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
        self._drives[i], self._bodies[i] = drive_params(plant_params, flexible)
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
        (q0, q̇0, q̈0) (`robot.model_update.plant_state`; q̈0 = 0 if None); restart its sensors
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
        non-finite torque stops; the others are delayed and clipped (one compiled call),
        stepped (`physics.Physics`, its robots split over the physics threads), then
        checked and sampled (one compiled call). Stopped robots stay where they stopped
        until their `reset`."""
        rows = self._rows[running]
        physics, config = self.physics, self.config
        self.sensor_bank.refill(rows)
        command(
            rows, tau, self.delay_steps, self._line, self._line_filled, self.tau_max_nm,
            self._command_nm, self.last_saturated, self._status,
        )  # fmt: skip
        stepped = rows[self._status[rows] != _BAD_TORQUE]
        physics.step(self._command_nm, stepped, self._drives, self._bodies)
        self.last_speed_saturated[stepped] = physics.clamped[stepped]
        settle(
            stepped, physics.bad_acceleration, self._joint_index, self._checks,
            self._sensor_arrays, self._state,
        )  # fmt: skip
        self.last_torque_nm[stepped] = physics.applied_nm[stepped]
        if self._circle[3] <= 0:  # a path the kernel cannot measure: its error here
            # (a robot stopped here was sampled by the kernel, unlike one the kernel
            # stops: its last sensor sample is one period newer)
            error = self.path.distance(self._flange[rows])
            finite = self._status[rows] != _NOT_FINITE
            self.path_error_m[rows] = np.where(finite, error, math.nan)
            far = finite & (self._status[rows] == _RUNNING) & (error > config.max_path_error_m)
            self._status[rows[far]] = Status.TOO_FAR
        for i in rows[self._status[rows] != _RUNNING]:
            self._stop(i, self._reason(i))

    def _reason(self, i: int) -> str:
        """Why robot i stopped in its last period (its `_status`)."""
        status, t, config = Status(self._status[i]), self.time_s[i], self.config
        if status == Status.BAD_TORQUE:
            return f"non-finite controller torque at t = {t:.4f} s"
        if status == Status.NOT_FINITE:
            return f"non-finite state at t = {t:.4f} s"
        if status == Status.BAD_ACCELERATION:  # MuJoCo resets the state to the zero pose
            return (
                "MuJoCo reset the simulation (bad position, velocity or acceleration) "
                f"at t = {t:.4f} s"
            )
        if status == Status.TOO_FAST:
            speed = float(np.abs(self.qvel[i]).max())
            limit = config.max_speed_rad_s
            return f"joint speed {speed:.1f} rad/s above {limit} rad/s at t = {t:.4f} s"
        error_mm, limit_mm = 1e3 * self.path_error_m[i], 1e3 * config.max_path_error_m
        return f"path error {error_mm:.0f} mm above {limit_mm:.0f} mm at t = {t:.4f} s"

    def _stop(self, i: int, reason: str) -> None:
        self.stopped[i] = True
        self.stopped_reason[i] = reason

    def close(self) -> None:
        self.physics.close()
