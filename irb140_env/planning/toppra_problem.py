"""The periodic TOPP problem in toppra's own types: the joint path as a toppra geometric
path, the torque limits as a vectorised linear constraint, and the TOPP-RA algorithm over
both. Imported only when a lap is planned (`topp.topp_on_grid`): importing toppra takes
~2 s (it imports matplotlib's pyplot), which no env built from a planned lap, no command
line parse and no `import irb140_env` should pay."""

from __future__ import annotations

import numpy as np
import toppra
from toppra.constraint import DiscretizationType, JointVelocityConstraint, LinearConstraint
from toppra.interpolator import AbstractGeometricPath

from ..robot.params import RobotParams
from .joint_path import JointPath
from .path_torque import path_torque_coefficients

__all__ = ["toppra_algorithm"]

toppra.setup_logging("ERROR")  # toppra warns on every infeasible bisection probe


def toppra_algorithm(
    joint_path: JointPath,
    theta: np.ndarray,
    params: RobotParams,
    qd_max: np.ndarray,
    torque_margin: float | None,
    speed_margin: float,
) -> toppra.algorithm.TOPPRA:
    """TOPP-RA on the knots `theta` (N + 1,) [rad] under the joint speed limits `qd_max`
    (3,) [rad/s] and, unless `torque_margin` is None, `torque_margin` x the torque limits
    of `params` (with the friction interval up to the speed bound x (1 - speed_margin))."""
    constraints = [JointVelocityConstraint(np.column_stack([-qd_max, qd_max]))]
    if torque_margin is not None:
        constraints.append(_PathTorqueConstraint(joint_path, params, torque_margin, speed_margin))
    return toppra.algorithm.TOPPRA(
        constraints,
        _ToppraPath(joint_path),
        gridpoints=theta,
        solver_wrapper="seidel",
        parametrizer="ParametrizeConstAccel",
    )


class _ToppraPath(AbstractGeometricPath):
    """Φ(θ) as a toppra geometric path over θ ∈ [−π, π]."""

    def __init__(self, joint_path: JointPath) -> None:
        self._joint_path = joint_path

    def __call__(self, path_positions, order: int = 0):
        return self._joint_path.derivatives(np.asarray(path_positions, dtype=float))[order]

    @property
    def dof(self) -> int:
        return 3

    @property
    def path_interval(self):
        return np.array([-np.pi, np.pi])


class _PathTorqueConstraint(LinearConstraint):
    """−margin τ_max ≤ a u + b x + c + f ≤ margin τ_max for every f in the friction interval,
    vectorised over the grid (toppra's JointTorqueConstraint calls the dynamics per point)."""

    def __init__(
        self,
        joint_path: JointPath,
        params: RobotParams,
        torque_margin: float,
        speed_margin: float = 0.0,
    ) -> None:
        super().__init__()
        self._joint_path, self._params, self._margin = joint_path, params, torque_margin
        self._speed_margin = speed_margin
        self.dof = 3
        self.identical = False
        self.set_discretization_type(DiscretizationType.Interpolation)

    def compute_constraint_params(self, path, gridpoints, *args, **kwargs):
        k = path_torque_coefficients(
            self._joint_path, np.asarray(gridpoints), self._params, self._speed_margin
        )
        limit = self._margin * self._params.tau_max_nm
        n = len(gridpoints)
        f_matrix = np.broadcast_to(np.vstack([np.eye(3), -np.eye(3)]), (n, 6, 3)).copy()
        g = np.hstack([limit - k.friction_high, limit + k.friction_low])
        if self.discretization_type == DiscretizationType.Collocation:
            return k.a, k.b, k.c, f_matrix, g, None, None
        return toppra.constraint.canlinear_colloc_to_interpolate(
            k.a, k.b, k.c, f_matrix, g, None, None, np.asarray(gridpoints), identical=False
        )
