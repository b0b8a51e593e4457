"""Planning time of each planner on a 1000-segment grid, against a plain toppra call.

The reference is toppra used the ordinary way on the same path and grid: a cubic
spline through Φ at the grid, toppra's own JointVelocityConstraint and
JointTorqueConstraint (inverse dynamics called per point), one solve with given boundary
speeds. Ratios > 1 mean slower than that reference. Run: python scripts/benchmark_planning.py
"""

from __future__ import annotations

import time

import numpy as np
import toppra
from toppra.constraint import JointTorqueConstraint, JointVelocityConstraint

from irb140_env.planning import (
    Circle,
    JointPath,
    bezier_profile,
    topp_on_grid,
    transcription_profile,
    velocity_bound_profile,
)
from irb140_env.robot import Dynamics, RobotParams

GRID = 1000


def timed(function, repeats: int = 3) -> tuple[float, object]:
    best, result = np.inf, None
    for _ in range(repeats):
        start = time.perf_counter()
        result = function()
        best = min(best, time.perf_counter() - start)
    return best, result


def plain_toppra(joint_path: JointPath, params: RobotParams) -> float:
    theta = np.linspace(-np.pi, np.pi, GRID + 1)
    path = toppra.SplineInterpolator(theta, joint_path.phi(theta), bc_type="periodic")
    dynamics = Dynamics(params)
    qd_max = params.qd_max_rad_s
    constraints = [
        JointVelocityConstraint(np.column_stack([-qd_max, qd_max])),
        JointTorqueConstraint(
            lambda q, qd, qdd: dynamics.inverse_dynamics(q, qd, qdd),
            np.column_stack([-0.9 * params.tau_max_nm, 0.9 * params.tau_max_nm]),
            params.coulomb_nm,
        ),
    ]
    algorithm = toppra.algorithm.TOPPRA(
        constraints,
        path,
        gridpoints=theta,
        solver_wrapper="seidel",
        parametrizer="ParametrizeConstAccel",
    )
    trajectory = algorithm.compute_trajectory(5.0, 5.0)
    return trajectory.duration


def main() -> None:
    toppra.setup_logging("ERROR")
    params = RobotParams.nominal()
    joint_path = JointPath(Circle(), params)
    reference_s, reference_period = timed(lambda: plain_toppra(joint_path, params))
    rows = [("plain toppra (per-point dynamics, fixed ends)", reference_s, reference_period)]
    for label, function in [
        ("velocity-bound", lambda: velocity_bound_profile(joint_path, GRID)),
        ("bezier", lambda: bezier_profile(joint_path, GRID)),
        ("topp, velocity", lambda: topp_on_grid(joint_path, GRID, "velocity")),
        ("topp, velocity+torque (periodic)", lambda: topp_on_grid(joint_path, GRID)),
        ("transcription check (scipy)", lambda: transcription_profile(joint_path, GRID)),
    ]:
        seconds, profile = timed(function, repeats=1 if "transcription" in label else 3)
        rows.append((label, seconds, profile.period_s))
    print(f"planning on a {GRID}-segment grid of the paper's circle (best of 3)")
    print(f"{'planner':<48} {'time [s]':>9} {'vs toppra':>10} {'lap [s]':>9}")
    for label, seconds, period in rows:
        print(f"{label:<48} {seconds:9.3f} {seconds / reference_s:9.2f}x {period:9.4f}")


if __name__ == "__main__":
    main()
