"""The paper's planner: θ̇ = h(θ) a Bezier polynomial of order 10 in θ (Sec. II-C).

h(θ) = Σ_k c_k B_k,10(s), s = (θ + π) / 2π. Periodicity (equal value and slope at −π and
π) and h ≤ the eq. (10) bound on a grid are linear in the control points c; the lap time
T(c) = ∫ dθ / h(θ) is convex in c where h > 0. So the best Bezier profile is the
solution of a small convex program, solved here with SLSQP from a feasible start.
"""

from __future__ import annotations

import numpy as np

from .joint_path import JointPath
from .profiles import VelocityProfile, _wrap, velocity_bound

__all__ = ["BezierProfile", "bezier_profile", "BEZIER_ORDER"]

BEZIER_ORDER = 10


def _bernstein(s: np.ndarray, order: int) -> np.ndarray:
    """Bernstein basis B_k,order(s), shape (..., order + 1)."""
    from scipy.special import comb  # scipy loads only when a Bezier profile is used

    s = np.asarray(s, dtype=float)[..., None]
    k = np.arange(order + 1)
    return comb(order, k) * s**k * (1 - s) ** (order - k)


class BezierProfile(VelocityProfile):
    """h(θ) = Σ c_k B_k(s), s = (θ + π)/2π, with lap time and θ*(t) by quadrature.

    Args:
        joint_path: the path.
        control_points: c_k [rad/s], shape (order + 1,), with c_0 = c_n and
            c_1 − c_0 = c_n − c_{n−1} (periodic value and slope).
        grid_theta: the θ grid the bound was imposed on [rad] (the planner's own grid).
        quadrature_points: points of the cumulative-time table used for θ*(t).
    """

    name = "bezier"

    def __init__(
        self,
        joint_path: JointPath,
        control_points: np.ndarray,
        grid_theta: np.ndarray,
        quadrature_points: int = 20001,
    ) -> None:
        c = np.asarray(control_points, dtype=float)
        if c.ndim != 1 or c.size < 3:
            raise ValueError("control_points must be a 1-D array of at least 3 values")
        self.joint_path = joint_path
        self.control_points = c
        self.order = c.size - 1
        self.grid_theta = np.asarray(grid_theta, dtype=float)
        self._derivative_points = self.order * np.diff(c)  # control points of dh/ds
        theta = np.linspace(-np.pi, np.pi, quadrature_points)
        speed = self.speed(theta)
        if np.any(speed <= 0):
            raise ValueError("a Bezier velocity profile must stay positive over the lap")
        # Cumulative ∫ dθ/h by the trapezoid rule on a smooth integrand: error ~ 1e-9 s.
        inverse = 1.0 / speed
        self._table_theta = theta
        self._table_time = np.concatenate(
            [[0.0], np.cumsum(0.5 * (inverse[1:] + inverse[:-1]) * np.diff(theta))]
        )

    def speed(self, theta: np.ndarray) -> np.ndarray:
        s = (_wrap(theta) + np.pi) / (2 * np.pi)
        return _bernstein(s, self.order) @ self.control_points

    def speed_derivative(self, theta: np.ndarray) -> np.ndarray:
        s = (_wrap(theta) + np.pi) / (2 * np.pi)
        return _bernstein(s, self.order - 1) @ self._derivative_points / (2 * np.pi)

    @property
    def period_s(self) -> float:
        return float(self._table_time[-1])

    def time_in_lap(self, theta: np.ndarray) -> np.ndarray:
        return np.interp(theta, self._table_theta, self._table_time)

    def _theta_in_lap(self, time_s: np.ndarray) -> np.ndarray:
        # Linear inversion of the table, then one Newton step on t(θ) = t (dt/dθ = 1/h).
        theta = np.interp(time_s, self._table_time, self._table_theta)
        return np.clip(
            theta + (time_s - self.time_in_lap(theta)) * self.speed(theta), -np.pi, np.pi
        )


def bezier_profile(
    joint_path: JointPath,
    grid_points: int = 2000,
    order: int = BEZIER_ORDER,
    bound_margin: float = 1e-4,
) -> BezierProfile:
    """The fastest periodic Bezier profile of `order` below the eq. (10) bound.

    Args:
        joint_path: the path.
        grid_points: θ grid on which h ≤ (1 − bound_margin) · bound is imposed.
        order: polynomial order (the paper's is 10).
        bound_margin: relative gap kept below the bound on the grid, so that the profile
            also stays below it between grid points.

    Returns:
        The optimal `BezierProfile`.
    """
    from scipy.optimize import minimize  # ~1.5 s to import: only when planning

    if order < 3:
        raise ValueError(f"order must be >= 3, got {order}")
    if grid_points < 10 * order:
        raise ValueError(f"grid_points must be >= {10 * order}, got {grid_points}")
    theta = np.linspace(-np.pi, np.pi, grid_points + 1)
    bound = (1 - bound_margin) * velocity_bound(joint_path, theta)
    basis = _bernstein((theta + np.pi) / (2 * np.pi), order)
    weights = np.full(theta.size, theta[1] - theta[0])  # trapezoid weights
    weights[[0, -1]] *= 0.5

    def lap_time(c):
        return weights @ (1.0 / (basis @ c))

    def lap_time_gradient(c):
        return -(weights / (basis @ c) ** 2) @ basis

    periodic = np.zeros((2, order + 1))
    periodic[0, [0, -1]] = 1, -1  # c_0 = c_n
    periodic[1, [0, 1, -2, -1]] = -1, 1, 1, -1  # c_1 - c_0 = c_n - c_{n-1}
    start = np.full(order + 1, 0.9 * bound.min())  # feasible: a constant below the bound
    result = minimize(
        lap_time,
        start,
        jac=lap_time_gradient,
        method="SLSQP",
        constraints=[
            {"type": "eq", "fun": lambda c: periodic @ c, "jac": lambda c: periodic},
            {"type": "ineq", "fun": lambda c: bound - basis @ c, "jac": lambda c: -basis},
        ],
        options={"maxiter": 500, "ftol": 1e-12},
    )
    if not result.success:
        raise RuntimeError(f"the Bezier planner did not converge: {result.message}")
    return BezierProfile(joint_path, result.x, theta)
