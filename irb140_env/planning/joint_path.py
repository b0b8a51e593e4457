"""The joint path q = Φ(θ) of a flange path (eq. 7), with Φ′(θ) and Φ″(θ).

Φ comes from the elbow-up inverse kinematics; its derivatives from differentiating
p(θ) = FK(Φ(θ)) twice: Φ′ = J⁻¹ p′ and Φ″ = J⁻¹ (p″ − J̇ Φ′) with J̇ = dJ/dq · Φ′.
"""

from __future__ import annotations

import numpy as np

from ..robot.kinematics import inverse_kinematics, jacobian, jacobian_derivative
from ..robot.params import RobotParams
from .paths import ClosedPath

__all__ = ["JointPath"]


class JointPath:
    """q = Φ(θ) for a closed flange path, with the nominal (or given) robot's kinematics.

    Args:
        path: the flange path (e.g. `Circle()`).
        params: robot parameters (kinematics and joint limits); nominal if None.
    """

    def __init__(self, path: ClosedPath, params: RobotParams | None = None) -> None:
        self.path = path
        self.params = params or RobotParams.nominal()

    def phi(self, theta: np.ndarray) -> np.ndarray:
        """Φ(θ) [rad], shape (..., 3)."""
        return inverse_kinematics(self.path.position(theta), self.params)

    def derivatives(self, theta: np.ndarray) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """(Φ, Φ′, Φ″) at θ, each of shape (..., 3) [rad, rad/rad, rad/rad²]."""
        theta = np.asarray(theta, dtype=float)
        q = self.phi(theta)
        jac = jacobian(q, self.params)
        dq = np.linalg.solve(jac, self.path.derivative(theta)[..., None])[..., 0]
        jac_dot = jacobian_derivative(q, dq, self.params)
        rhs = self.path.second_derivative(theta) - np.einsum("...ij,...j->...i", jac_dot, dq)
        ddq = np.linalg.solve(jac, rhs[..., None])[..., 0]
        return q, dq, ddq

    def phi_prime(self, theta: np.ndarray) -> np.ndarray:
        """Φ′(θ) [rad/rad], shape (..., 3)."""
        return self.derivatives(theta)[1]

    def phi_second(self, theta: np.ndarray) -> np.ndarray:
        """Φ″(θ) [rad/rad²], shape (..., 3)."""
        return self.derivatives(theta)[2]
