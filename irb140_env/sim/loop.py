"""The closed loop: the MuJoCo plant with the true parameters, a controller at the control
period with zero-order hold, physics at a finer step.

One `step` is one control period T: measure (sensor model), compute the torque, add an
optional residual torque, delay it by 0-2 samples, clip it at the plant's torque limits
(counted), hold it for T / dt physics steps (RK4 at dt <= 1 ms by default), with an
optional external push on the flange. With the drives' speed limits on, the drive's
speed clamp (`drive.clamp_one`) acts at every physics step (counted as speed
saturation). The physics of a period is `sim.physics.Physics`, the same compiled call
the batched loop makes for N robots. A gym environment drives the same object.

Plants (`LoopConfig.plant`): "rigid" (the paper's) or "flexible" (motor + gear spring +
link per axis, see `robot.model`). On the flexible plant the encoders measure the motor
angles / N (quantised by default) and the drive the rotors; `q`, `qd`, the flange, the
path error and the divergence checks are the true links'.

A step never raises on a divergent simulation: it stops, sets `stopped_reason` and returns
False (non-finite state, a joint faster than `max_speed_rad_s`, or a flange further than
`max_path_error_m` from the path).
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field, replace

import mujoco
import numpy as np

from ..control.base import DEFAULT_CONTROL_PERIOD_S, Controller
from ..control.saturation import TorqueLimiter
from ..planning.paths import ClosedPath
from ..robot.kinematics import forward_kinematics
from ..robot.model import (
    DEFAULT_TIMESTEP_S,
    PLANTS,
    apply_params,
    build_model,
    plant_indices,
    plant_state,
)
from ..robot.params import RobotParams
from .drive import drive_params
from .measurement import Measurement, MeasurementConfig
from .physics import Physics

__all__ = ["Push", "LoopConfig", "ClosedLoop", "DEFAULT_CONTROL_PERIOD_S"]


@dataclass(frozen=True)
class Push:
    """An external force on the flange point during [start_s, start_s + duration_s).

    Attributes:
        start_s: start time [s], >= 0.
        duration_s: length of the push [s], > 0.
        force_n: force in world axes [N], shape (3,).
    """

    start_s: float
    duration_s: float
    force_n: tuple[float, float, float]

    def __post_init__(self) -> None:
        if not (math.isfinite(self.start_s) and self.start_s >= 0):
            raise ValueError(f"push start_s must be >= 0, got {self.start_s}")
        if not (math.isfinite(self.duration_s) and self.duration_s > 0):
            raise ValueError(f"push duration_s must be > 0, got {self.duration_s}")
        force = np.asarray(self.force_n, dtype=float)
        if force.shape != (3,) or not np.isfinite(force).all():
            raise ValueError(f"push force_n must be 3 finite numbers, got {self.force_n!r}")

    @property
    def end_s(self) -> float:
        return self.start_s + self.duration_s

    def active(self, time_s: float) -> bool:
        return self.start_s <= time_s < self.end_s


@dataclass(frozen=True)
class LoopConfig:
    """Timing, sensors and safety limits of the closed loop.

    Attributes:
        control_period_s: T [s]; an integer multiple of the physics step.
        physics_timestep_s: dt [s], in (0, 0.001].
        integrator: MuJoCo integrator of the plant ("rk4", "implicitfast", "euler").
            RK4 by default: at 1 ms the first-order `implicitfast` (semi-implicit Euler)
            puts ~1 mm of integration error on this lap (measured: 0.95 mm steady-state
            max with exact models, against 0.004 mm with RK4), as large as the effect the
            paper measures.
        measurement: sensor model (noise, velocity estimation, delay).
        push: optional external push on the flange.
        seed: seed of the sensor noise.
        max_speed_rad_s: a joint faster than this ends the run as divergent [rad/s].
        max_path_error_m: a flange further than this from the path ends the run [m].
        plant: "rigid" (default, the paper's) or "flexible" (see the module docstring).
        speed_limits: the drives' speed clamp at the joint speed limits (motor limit / N);
            None: on for the flexible plant, off for the rigid one (the paper's
            reproduction).
    """

    control_period_s: float = DEFAULT_CONTROL_PERIOD_S
    physics_timestep_s: float = DEFAULT_TIMESTEP_S
    integrator: str = "rk4"
    measurement: MeasurementConfig = field(default_factory=MeasurementConfig)
    push: Push | None = None
    seed: int = 0
    max_speed_rad_s: float = 30.0
    max_path_error_m: float = 0.3
    plant: str = "rigid"
    speed_limits: bool | None = None

    def __post_init__(self) -> None:
        if self.plant not in PLANTS:
            raise ValueError(f"unknown plant {self.plant!r}; choose from {list(PLANTS)}")
        if self.speed_limits not in (None, True, False):
            raise ValueError(f"speed_limits must be True, False or None, got {self.speed_limits!r}")
        dt, period = self.physics_timestep_s, self.control_period_s
        if not (math.isfinite(dt) and 0 < dt <= 0.001):
            raise ValueError(f"physics_timestep_s must be in (0, 0.001] s, got {dt}")
        if not (math.isfinite(period) and period > 0):
            raise ValueError(f"control_period_s must be > 0, got {period}")
        ratio = period / dt
        if round(ratio) < 1 or abs(ratio - round(ratio)) > 1e-6:
            raise ValueError(
                f"control_period_s = {period} must be an integer multiple of "
                f"physics_timestep_s = {dt}"
            )

    @property
    def substeps(self) -> int:
        """Physics steps per control period."""
        return int(round(self.control_period_s / self.physics_timestep_s))

    @property
    def flexible(self) -> bool:
        return self.plant == "flexible"

    @property
    def limits_speed(self) -> bool:
        """Whether the drives clamp the speed (resolves the None default)."""
        return self.flexible if self.speed_limits is None else bool(self.speed_limits)


class ClosedLoop:
    """Plant + sensors + controller, stepped one control period at a time.

    Args:
        controller: any `Controller`.
        path: the flange path (for the path error and the divergence check).
        plant_params: the true robot (nominal if None).
        config: loop configuration.

    Attributes (after `reset`): time_s, q, qd (true link state), drive_q, drive_qd (the
    angles the encoders see: the rotors' on the flexible plant, the links' on the rigid),
    flange_m, last_torque_nm (the drive's torque, mean over the period),
    last_saturated (torque limit), last_speed_saturated (speed clamp), path_error_m (true
    flange to path after the last step [m], NaN for a non-finite state), measured
    ((q_m, q̇_m): the sensors' sample of the current state, which the next step's
    controller uses), limiter (saturation counts), speed_saturated_steps,
    stopped_reason (None while running).
    """

    def __init__(
        self,
        controller: Controller,
        path: ClosedPath,
        plant_params: RobotParams | None = None,
        config: LoopConfig | None = None,
    ) -> None:
        self.controller = controller
        self.path = path
        self.plant_params = plant_params or RobotParams.nominal()
        self.config = config or LoopConfig()
        self.model = build_model(
            self.plant_params,
            self.config.physics_timestep_s,
            self.config.integrator,
            plant=self.config.plant,
        )
        self.index = plant_indices(self.model)
        self.physics = Physics(
            [self.model], self.index, self.config.substeps, self.config.limits_speed
        )
        self.data = self.physics.datas[0]
        self._scratch = mujoco.MjData(self.model)
        self._robot = np.zeros(1, dtype=np.int64)
        self.limiter = TorqueLimiter(self.plant_params.tau_max_nm)
        self._set_drive(self.plant_params)
        self._site = self.model.site("flange").id
        self._link3 = self.model.body("link3").id
        self._substeps = self.config.substeps
        self.period_s = self.config.control_period_s
        self.stopped_reason: str | None = None
        self.time_s = 0.0
        self._pending: list[np.ndarray] = []
        self.measured = (np.zeros(3), np.zeros(3))
        self.last_torque_nm = np.zeros(3)
        self.last_saturated = False
        self.last_speed_saturated = False
        self.speed_saturated_steps = 0

    def _set_drive(self, params: RobotParams) -> None:
        row, packed = drive_params(params, self.index.flexible)
        self._drive, self._dyn = row[None], packed[None]
        self._command = np.zeros((1, 3))
        self._step_rad = params.encoder_step_rad

    # ------------------------------------------------------------------------- state
    @property
    def q(self) -> np.ndarray:
        """True link angles [rad], (3,) (a copy)."""
        return self.data.qpos[self.index.link_qpos]

    @property
    def qd(self) -> np.ndarray:
        """True link velocities [rad/s], (3,) (a copy)."""
        return self.data.qvel[self.index.link_dof]

    @property
    def drive_q(self) -> np.ndarray:
        """Angles the encoders see (rotor angle / N, or the link angle when rigid) [rad], (3,)."""
        return self.data.qpos[self.index.drive_qpos]

    @property
    def drive_qd(self) -> np.ndarray:
        """Speeds of the driven joints [rad/s, link units], (3,)."""
        return self.data.qvel[self.index.drive_dof]

    @property
    def flange_m(self) -> np.ndarray:
        """True flange position [m], (3,) (a copy)."""
        return self.data.site_xpos[self._site].copy()

    @property
    def running(self) -> bool:
        return self.stopped_reason is None

    def measured_flange(self, q: np.ndarray) -> np.ndarray:
        """Flange position [m], (3,), of a (measured) q by the forward kinematics (the
        kinematic dimensions are facts, shared by plant and controller)."""
        return forward_kinematics(np.asarray(q, dtype=float), self.plant_params)

    def set_plant(
        self,
        plant_params: RobotParams,
        measurement: MeasurementConfig | None = None,
        seed: int | None = None,
    ) -> None:
        """Swap the true robot (written into the compiled model in place, no recompile),
        and optionally the sensor model and its seed; takes effect at the next `reset`."""
        apply_params(self.model, plant_params, self.data)
        self.plant_params = plant_params
        self.limiter = TorqueLimiter(plant_params.tau_max_nm)
        self._set_drive(plant_params)
        changes = {}
        if measurement is not None:
            changes["measurement"] = measurement
        if seed is not None:
            changes["seed"] = int(seed)
        if changes:
            self.config = replace(self.config, **changes)

    def reset(
        self,
        q0: np.ndarray,
        qd0: np.ndarray,
        time_s: float = 0.0,
        qdd0: np.ndarray | None = None,
    ) -> None:
        """Put the links at (q0, q̇0) at time t and reset controller, sensors and counters.
        On the flexible plant the rotors start at the static gear deflection that carries
        the links' inverse dynamics at (q0, q̇0, q̈0) (`robot.model.plant_state`; q̈0 = 0
        if None)."""
        q0 = np.asarray(q0, dtype=float)
        qd0 = np.asarray(qd0, dtype=float)
        if q0.shape != (3,) or qd0.shape != (3,):
            raise ValueError(f"q0 and qd0 must have shape (3,), got {q0.shape}, {qd0.shape}")
        qpos, qvel = plant_state(self.model, q0, qd0, qdd0, self._scratch)
        self.physics.set_state(0, qpos, qvel)
        self.time_s = float(time_s)
        self.stopped_reason = None
        self.limiter.reset()
        self.controller.reset()
        sensors = self.config.measurement
        step = self._step_rad if sensors.quantizes(self.index.flexible) else None
        self.measurement = Measurement(
            sensors, self.period_s, np.random.default_rng(self.config.seed), step
        )
        self.measured = self.measurement.reset(self.drive_q, self.drive_qd)
        self.path_error_m = float(self.path.distance(self.data.site_xpos[self._site]))
        self._pending = []
        self.last_torque_nm = np.zeros(3)
        self.last_saturated = False
        self.last_speed_saturated = False
        self.speed_saturated_steps = 0

    # -------------------------------------------------------------------------- step
    def step(
        self,
        kp: float | np.ndarray,
        kd: float | np.ndarray,
        residual_nm: np.ndarray | None = None,
    ) -> bool:
        """Advance one control period with gains (Kp, Kd) and an optional residual torque
        added to the controller's [N m]. Returns False once the run has stopped.

        Raises:
            ValueError: for bad gains (from the controller) or a malformed residual.
        """
        if self.stopped_reason is not None:
            return False
        q_m, qd_m = self.measured
        tau = self.controller.compute(q_m, qd_m, self.time_s, kp, kd)
        if residual_nm is not None:
            residual = np.asarray(residual_nm, dtype=float)
            if residual.shape != (3,):
                raise ValueError(f"residual_nm must have shape (3,), got {residual.shape}")
            tau = tau + residual
        if not np.isfinite(tau).all():
            return self._stop(f"non-finite controller torque at t = {self.time_s:.4f} s")
        delay = self.config.measurement.delay_steps
        if delay:  # a line of `delay` torques, filled with the first one
            pending = self._pending
            if not pending:
                pending.extend([tau] * delay)
            pending.append(tau)
            tau = pending.pop(0)
        tau, self.last_saturated = self.limiter(tau)
        push = self.config.push
        if push is not None:
            self._apply_push(push)
        physics = self.physics
        self._command[0] = tau
        physics.step(self._command, self._robot, self._drive, self._dyn)
        clamped = bool(physics.clamped[0])
        self.last_speed_saturated = clamped
        self.speed_saturated_steps += clamped
        self.last_torque_nm = physics.applied_nm[0].copy()
        self.time_s += self.period_s
        running = self._check()
        if running:  # sample the new state now: the next step and an observer share it
            self.measured = self.measurement(self.drive_q, self.drive_qd)
        return running

    def _apply_push(self, push: Push) -> None:
        data = self.data
        if push.active(self.time_s):
            force = np.asarray(push.force_n, dtype=float)
            lever = data.site_xpos[self._site] - data.xipos[self._link3]
            data.xfrc_applied[self._link3, :3] = force
            data.xfrc_applied[self._link3, 3:] = np.cross(lever, force)
        else:
            data.xfrc_applied[self._link3] = 0.0

    def _check(self) -> bool:
        data = self.data
        if not (np.isfinite(data.qpos).all() and np.isfinite(data.qvel).all()):
            self.path_error_m = math.nan
            return self._stop(f"non-finite state at t = {self.time_s:.4f} s")
        # The flange of the state after the step: MuJoCo's site_xpos after mj_step is
        # still the one of the last substep's start, 1 ms earlier.
        flange = forward_kinematics(self.q, self.plant_params)
        error = self.path_error_m = float(self.path.distance(flange))
        if self.physics.bad_acceleration[0]:
            # MuJoCo resets the state to the zero pose when the acceleration blows up.
            return self._stop(f"MuJoCo reported a bad acceleration at t = {self.time_s:.4f} s")
        speed = float(np.abs(data.qvel).max())
        if speed > self.config.max_speed_rad_s:
            return self._stop(
                f"joint speed {speed:.1f} rad/s above {self.config.max_speed_rad_s} rad/s "
                f"at t = {self.time_s:.4f} s"
            )
        if error > self.config.max_path_error_m:
            return self._stop(
                f"path error {error * 1e3:.0f} mm above {self.config.max_path_error_m * 1e3:.0f}"
                f" mm at t = {self.time_s:.4f} s"
            )
        return True

    def _stop(self, reason: str) -> bool:
        self.stopped_reason = reason
        return False
