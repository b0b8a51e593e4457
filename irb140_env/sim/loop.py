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

Everything after the controller (delay line, torque limit, drives, physics, checks,
sensors) is `sim.plants.Plants` with one robot: the code the batched loop runs for N.
A step never raises on a divergent simulation: it stops, sets `stopped_reason` and returns
False (non-finite state or torque, MuJoCo's bad-acceleration reset, a joint faster than
`max_speed_rad_s`, or a flange further than `max_path_error_m` from the path).
"""

from __future__ import annotations

from dataclasses import replace

import numpy as np

from ..control.base import DEFAULT_CONTROL_PERIOD_S, Controller
from ..control.saturation import TorqueLimiter
from ..planning.paths import ClosedPath
from ..robot.kinematics import forward_kinematics
from ..robot.params import RobotParams
from .loop_config import LoopConfig, Push
from .measurement import MeasurementConfig
from .plants import Plants

__all__ = ["Push", "LoopConfig", "ClosedLoop", "DEFAULT_CONTROL_PERIOD_S"]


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
        self.config = config or LoopConfig()
        self.plants = plants = Plants(path, 1, self.config, nthread=0)
        self.model = plants.models[0]
        self.data = plants.physics.datas[0]
        self.index = plants.index
        self.period_s = self.config.control_period_s
        self._site = self.model.site("flange").id
        self._link3 = self.model.body("link3").id
        self._command = np.zeros((1, 3))
        self._running = np.ones(1, dtype=bool)
        self.set_plant(plant_params or RobotParams.nominal())
        self.time_s = 0.0
        self.stopped_reason: str | None = None
        self.measured = (np.zeros(3), np.zeros(3))
        self.last_torque_nm = np.zeros(3)
        self.last_saturated = False
        self.last_speed_saturated = False
        self.speed_saturated_steps = 0
        self.path_error_m = 0.0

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
        changes = {}
        if measurement is not None:
            changes["measurement"] = measurement
        if seed is not None:
            changes["seed"] = int(seed)
        if changes:
            self.config = replace(self.config, **changes)
        self.plants.set_plant(0, plant_params, self.config.measurement, self.config.seed)
        self.plant_params = plant_params
        self.limiter = TorqueLimiter(plant_params.tau_max_nm)

    def reset(
        self,
        q0: np.ndarray,
        qd0: np.ndarray,
        time_s: float = 0.0,
        qdd0: np.ndarray | None = None,
    ) -> None:
        """Put the links at (q0, q̇0) at time t and reset controller, sensors and counters.
        On the flexible plant the rotors start at the static gear deflection that carries
        the links' inverse dynamics at (q0, q̇0, q̈0) (`robot.model_update.plant_state`; q̈0 = 0
        if None)."""
        plants = self.plants
        plants.reset(0, q0, qd0, time_s, qdd0)
        self.time_s = float(time_s)
        self.stopped_reason = None
        self.limiter.reset()
        self.controller.reset()
        state = getattr(self.controller, "state", None)
        if getattr(state, "knows_plant", False):  # an oracle: the law gets the true model
            state.set_robot_params(0, plants.plant_params[0])
        self.measured = (plants.measured_q[0].copy(), plants.measured_qd[0].copy())
        self.path_error_m = float(plants.path_error_m[0])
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
        push = self.config.push
        if push is not None:
            self._apply_push(push)
        plants = self.plants
        self._command[0] = tau
        plants.apply(self._command, self._running)
        self.time_s = float(plants.time_s[0])
        self.path_error_m = float(plants.path_error_m[0])
        if plants.stopped[0]:
            self.stopped_reason = plants.stopped_reason[0]
            if not np.isfinite(tau).all():
                return False  # the torque never reached the drives
        saturated = bool(plants.last_saturated[0])
        self.limiter.count(saturated)
        self.last_saturated = saturated
        self.last_torque_nm = plants.last_torque_nm[0].copy()
        clamped = bool(plants.last_speed_saturated[0])
        self.last_speed_saturated = clamped
        self.speed_saturated_steps += clamped
        if self.stopped_reason is not None:
            return False
        self.measured = (plants.measured_q[0].copy(), plants.measured_qd[0].copy())
        return True

    def _apply_push(self, push: Push) -> None:
        data = self.data
        if push.active(self.time_s):
            force = np.asarray(push.force_n, dtype=float)
            lever = data.site_xpos[self._site] - data.xipos[self._link3]
            data.xfrc_applied[self._link3, :3] = force
            data.xfrc_applied[self._link3, 3:] = np.cross(lever, force)
        else:
            data.xfrc_applied[self._link3] = 0.0
