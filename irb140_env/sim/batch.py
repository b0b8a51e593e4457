"""N closed loops of one law-based controller stepped at once: one compiled controller
call for all robots (`control.law_kernel.batch_torque`),
then `sim.plants.Plants` for everything after it (delay line, torque limit, the drives'
speed clamp and MuJoCo's `mj_step` on each robot's own MjData (`sim.physics`), the
checks, the sensors).

Each robot has its own compiled MjModel (its own randomised plant, written in place by
`apply_params`), its own sensor model and noise stream, its own clock. One `step` is
one control period for every robot, exactly what `ClosedLoop.step` does for one (the
same controller kernel and the same `Plants` code): measure, compute the torque, add the
residual, delay, clip at the plant's limits, hold it for `substeps` physics steps, on
either plant (`LoopConfig.plant`) and with the drives' speed clamp when it is on. A
controller with a law state (`pid`, `adaptive`: `control.law_state`) gets one row of
that state per robot, advanced for all running robots at once, reset with the robot.
"""

from __future__ import annotations

import numpy as np

from ..control.law_kernel import LAW_OUTPUT, batch_torque
from ..control.tracking import LawController
from ..planning.paths import ClosedPath
from .loop_config import LoopConfig
from .plants import Plants

__all__ = ["BatchedLoop"]


class BatchedLoop(Plants):
    """`n` closed loops of one controller, path and loop configuration.

    Args:
        controller: a law-based controller (its settings and reference serve all robots).
        path: the flange path (path error and divergence check).
        n: number of robots, >= 1.
        config: timing and safety limits (its `measurement` and `seed` are per robot, see
            `set_plant`).
        nthread: physics threads (None: the usable cores when n >= 8, else 0 = this thread).

    Attributes: those of `Plants`, and `state` (the law state over robots, or None).
    """

    def __init__(
        self,
        controller: LawController,
        path: ClosedPath,
        n: int,
        config: LoopConfig | None = None,
        nthread: int | None = None,
    ) -> None:
        super().__init__(path, n, config, nthread)
        n = self.n
        self.controller = controller
        self._torque = np.zeros((n, 3))
        state = getattr(controller, "state", None)
        self.state = None if state is None else state.resized(n)
        self._reference = np.zeros(n, LAW_OUTPUT)
        # Robot i compensates its own delay, delay_steps[i] x T, as the controller
        # `make_loop_controller` builds for it alone would: the kernel scales the
        # controller's known delay (one sample, or none for a delay-unaware controller).
        known_s = float(getattr(controller, "delay_s", 0.0))
        self._delay_per_step = self.period_s / known_s if known_s > 0 else 0.0
        self._delay_scale = np.zeros(n)

    def reset(
        self,
        i: int,
        q0: np.ndarray,
        qd0: np.ndarray,
        time_s: float = 0.0,
        qdd0: np.ndarray | None = None,
    ) -> None:
        """`Plants.reset` of robot i, and its row of the law state (which, for a law that
        knows the plant, gets robot i's true parameters)."""
        super().reset(i, q0, qd0, time_s, qdd0)
        if self.state is not None:
            self.state.reset(i)
            if getattr(self.state, "knows_plant", False):  # an oracle: the true model
                self.state.set_robot_params(i, self.plant_params[i])

    def state_info(self) -> dict[str, np.ndarray]:
        """The controller state's quantities over robots (`LawState.info`; empty for a
        memoryless law), e.g. link3_mass_estimate_kg (N,) for `adaptive`."""
        return {} if self.state is None else self.state.info()

    def step(
        self, kp: np.ndarray, kd: np.ndarray, residual_nm: np.ndarray | None = None
    ) -> np.ndarray:
        """Advance every running robot one control period with gains kp, kd (N, 3) and an
        optional residual torque (N, 3) [N m]. Returns the running mask (N,) after it;
        stopped robots stay where they stopped until their `reset`."""
        running = ~self.stopped
        tau = self._torque
        np.multiply(self.delay_steps, self._delay_per_step, out=self._delay_scale)
        # One thread: the law costs ~1.5 µs a robot, less than handing a block to the pool.
        batch_torque(
            self.controller.settings,
            self.controller.path_reference.table,
            self.measured_q,
            self.measured_qd,
            self.time_s,
            kp=kp,
            kd=kd,
            delay_scale=self._delay_scale,
            torque_out=tau,
            reference_out=self._reference,
        )
        if self.state is not None:
            self.state.apply(self._reference, tau, kp, kd, running)
        if residual_nm is not None:
            tau += residual_nm
        self.apply(tau, running)
        return ~self.stopped
