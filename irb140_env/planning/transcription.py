"""An independent time-optimal planner: direct transcription of the convex TOPP problem.

Variables x_i = θ̇² at N uniform knots of the lap (periodic: x_N = x_0); on each segment
the path acceleration u_i = (x_{i+1} − x_i) / 2Δ is constant. The torque of eq. (3) is
affine in (u, x), so the speed and torque limits at both ends of every segment are linear
inequalities in x, and the lap time Σ 2Δ / (√x_i + √x_{i+1}) is convex (Verscheure et al.,
2009). Solved with scipy (HiGHS for a feasible start, then trust-constr). It shares only
the torque coefficients with `topp.py`, not the algorithm, so agreement of the two periods
confirms the toppra optimum.
"""

from __future__ import annotations

import numpy as np

from ..robot.params import RobotParams
from .joint_path import JointPath
from .path_torque import path_torque_coefficients
from .profiles import SampledProfile, velocity_bound
from .topp import DEFAULT_TORQUE_MARGIN, _validate

__all__ = ["transcription_profile"]


def transcription_profile(
    joint_path: JointPath,
    grid_points: int = 400,
    constraints: str = "velocity+torque",
    params: RobotParams | None = None,
    payload_kg: float = 0.0,
    torque_margin: float = DEFAULT_TORQUE_MARGIN,
) -> SampledProfile:
    """Periodic minimum-time profile by direct transcription (arguments as `topp_on_grid`)."""
    from scipy import sparse  # ~1.5 s to import: only when this check runs
    from scipy.optimize import LinearConstraint, linprog, minimize

    _validate(constraints, torque_margin, payload_kg)
    params = params or joint_path.params
    if payload_kg:
        params = params.with_payload(payload_kg)
    n = grid_points
    theta = np.linspace(-np.pi, np.pi, n + 1)
    width = theta[1] - theta[0]
    x_max = velocity_bound(joint_path, theta[:-1]) ** 2
    rows, lows, highs = [], [], []
    if constraints == "velocity+torque":
        k = path_torque_coefficients(joint_path, theta, params)
        limit = torque_margin * params.tau_max_nm
        index = np.arange(n)
        after = (index + 1) % n
        for end in (0, 1):  # torque at the start and at the end of segment i
            knot = index + end
            for j in range(3):
                a, b = k.a[knot, j], k.b[knot, j]
                # τ = a (x_{i+1} − x_i)/2Δ + b x_knot + c ;  x_knot = x_i or x_{i+1}
                coef_i = -a / (2 * width) + (b if end == 0 else 0.0)
                coef_next = a / (2 * width) + (b if end == 1 else 0.0)
                matrix = sparse.coo_matrix(
                    (
                        np.concatenate([coef_i, coef_next]),
                        (np.concatenate([index, index]), np.concatenate([index, after])),
                    ),
                    shape=(n, n),
                )
                rows.append(matrix)
                lows.append(-limit[j] - k.c[knot, j] - k.friction_low[knot, j])
                highs.append(limit[j] - k.c[knot, j] - k.friction_high[knot, j])
    bounds = np.column_stack([np.zeros(n), x_max])

    def lap_time(x):
        s = np.sqrt(np.maximum(x, 1e-12))
        return np.sum(2 * width / (s + np.roll(s, -1)))

    def lap_time_gradient(x):
        s = np.sqrt(np.maximum(x, 1e-12))
        pair = (s + np.roll(s, -1)) ** 2
        d = -2 * width / pair  # ∂T_i/∂s_i = ∂T_i/∂s_{i+1}
        return (d + np.roll(d, 1)) / (2 * s)

    if rows:
        matrix = sparse.vstack(rows).tocsr()
        low, high = np.concatenate(lows), np.concatenate(highs)
        # Feasible, near-optimal start: the largest profile (max Σ x) under the same limits.
        start = linprog(
            -np.ones(n),
            A_ub=sparse.vstack([matrix, -matrix]),
            b_ub=np.concatenate([high, -low]),
            bounds=bounds,
            method="highs",
        )
        if start.status != 0:
            raise RuntimeError(f"no periodic feasible profile: {start.message}")
        result = minimize(
            lap_time,
            start.x,
            jac=lap_time_gradient,
            method="trust-constr",
            constraints=[LinearConstraint(matrix, low, high)],
            bounds=list(map(tuple, bounds)),
            options={"gtol": 1e-10, "maxiter": 2000},
        )
        x = result.x if lap_time(result.x) <= lap_time(start.x) else start.x
    else:
        x = x_max  # speed limits alone: the bound itself is optimal
    speed = np.sqrt(np.maximum(np.append(x, x[0]), 1e-12))
    return SampledProfile(joint_path, theta, speed, name="transcription")
