"""The joint torque along a path q = Φ(θ), affine in (u, x) = (θ̈, θ̇²) (eq. 3 with
eq. 8): τ(θ) = a(θ) u + b(θ) x + c(θ) + f(θ), with the friction f in an interval (see
`topp`'s module docstring). The time-optimal planner (`topp`, through toppra) and the
independent direct-transcription check (`transcription`) both constrain it."""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from ..robot.dynamics import Dynamics
from ..robot.params import RobotParams
from .joint_path import JointPath
from .profiles import velocity_bound

__all__ = ["PathTorqueCoefficients", "path_torque_coefficients"]


@dataclass(frozen=True)
class PathTorqueCoefficients:
    """τ = a u + b x + c + f with f ∈ [friction_low, friction_high]; all (N + 1, 3) [N m]
    (a in N m s², b in N m s²/rad... per unit of u = θ̈ and x = θ̇²)."""

    a: np.ndarray
    b: np.ndarray
    c: np.ndarray
    friction_low: np.ndarray
    friction_high: np.ndarray


def path_torque_coefficients(
    joint_path: JointPath, theta: np.ndarray, params: RobotParams, speed_margin: float = 0.0
) -> PathTorqueCoefficients:
    """Coefficients of the joint torque along the path at the grid θ (N + 1,); the viscous
    friction interval ends at the speed bound × (1 − `speed_margin`)."""
    dynamics = Dynamics(params)
    q, dq, ddq = joint_path.derivatives(theta)
    mass = dynamics.mass_matrix(q)
    a = np.einsum("nij,nj->ni", mass, dq)
    b = np.einsum("nij,nj->ni", mass, ddq) + np.einsum(
        "nij,nj->ni", dynamics.coriolis_matrix(q, dq), dq
    )
    c = dynamics.gravity(q)
    direction = np.sign(dq)
    # Where Φ′_i changes sign between neighbours the joint reverses: Coulomb friction can
    # take any value in [−F, F] there.
    reverses = np.zeros_like(direction, dtype=bool)
    flips = direction[1:] != direction[:-1]
    reverses[1:] |= flips
    reverses[:-1] |= flips
    coulomb = params.coulomb_nm * direction
    bound = (1.0 - speed_margin) * velocity_bound(joint_path, theta)
    viscous_max = params.viscous_nm_s_rad * dq * bound[:, None]
    low = np.minimum(coulomb, coulomb + viscous_max)
    high = np.maximum(coulomb, coulomb + viscous_max)
    widest = params.coulomb_nm + np.abs(viscous_max)
    low = np.where(reverses, -widest, low)
    high = np.where(reverses, widest, high)
    return PathTorqueCoefficients(a, b, c, low, high)
