"""Can the arm drive the planned lap at all? A per-robot check of the benchmark's robots.

A robot is *feasible* when the motion the score asks for exists within its drives'
limits: along the planned lap at the slowest speed the score's speed rule leaves
unpenalised (`score.MIN_SPEED_RATIO` = 0.99 of the plan), the true robot's flexible-joint
inverse dynamics (`control.flexible.flexible_trajectory`, full order: link inverse
dynamics, gear deflection and its dynamics, rotor inertia) plus its rotor friction need

- motor torques within `TORQUE_MARGIN` (90 %) of τ_max, the rest left to feedback, and
- motor speeds within the drives' speed limits (the clamp sits at q̇_max in link units).

The reference is the plan with its timing rounded by the feed-forward's default 3 ms
Gaussian (a time-optimal profile's acceleration jumps would ask for impulsive motor
torques of any robot). A robot that fails can still be driven around the circle, but
not at the plan's speed: no controller can meet the benchmark's bar on it, so an
evaluation preset should hold (almost) only feasible robots. `preset_feasibility`
gives the share of a preset's draws that pass, with the env's own sampler.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from ..control.flexible import DEFAULT_SMOOTHING_S, flexible_trajectory
from ..control.reference import PathReference
from ..robot.params import RobotParams
from .randomization import Randomization
from .score import MIN_SPEED_RATIO
from .speed import scaled_profile

__all__ = [
    "TORQUE_MARGIN",
    "RobotFeasibility",
    "robot_feasibility",
    "slowest_reference",
    "preset_feasibility",
]

TORQUE_MARGIN = 0.9
"""The share of τ_max the lap's feed-forward may take; the rest is the feedback's."""


@dataclass(frozen=True)
class RobotFeasibility:
    """One robot's worst cases over the lap, per joint (3,).

    Attributes:
        torque_ratio: max |u_ff + friction| / τ_max.
        speed_ratio: max |θ̇_motor| / q̇_max (link units).
        feasible: torque_ratio <= TORQUE_MARGIN and speed_ratio <= 1 on every joint.
    """

    torque_ratio: np.ndarray
    speed_ratio: np.ndarray
    feasible: bool


def slowest_reference(plan: PathReference, speed_ratio: float = MIN_SPEED_RATIO) -> PathReference:
    """The plan at `speed_ratio` x its path speed (the slowest lap the score allows)."""
    return PathReference(scaled_profile(plan.profile, speed_ratio), plan.segments)


def robot_feasibility(
    params: RobotParams,
    reference: PathReference,
    *,
    smoothing_s: float = DEFAULT_SMOOTHING_S,
    torque_margin: float = TORQUE_MARGIN,
) -> RobotFeasibility:
    """The check of the module docstring for the true robot `params` along `reference`
    (`slowest_reference(plan)` for the benchmark's rule)."""
    trajectory = flexible_trajectory(reference, params, order="full", smoothing_s=smoothing_s)
    motor_qd = trajectory.motor_qd
    friction = params.coulomb_nm * np.sign(motor_qd) + params.viscous_nm_s_rad * motor_qd
    torque = np.abs(trajectory.motor_torque_nm + friction).max(axis=0) / params.tau_max_nm
    speed = np.abs(motor_qd).max(axis=0) / params.qd_max_rad_s
    feasible = bool((torque <= torque_margin).all() and (speed <= 1.0).all())
    return RobotFeasibility(torque, speed, feasible)


def preset_feasibility(
    randomization: Randomization,
    plan: PathReference,
    robots: int = 200,
    seed: int = 0,
    nominal: RobotParams | None = None,
) -> dict[str, object]:
    """The share of `robots` draws of `randomization` (the v1 sampler, `extended`) that
    are feasible along the slowest admissible lap, with the worst joint ratios.

    Returns:
        {"robots", "feasible_share", "torque_infeasible_share", "speed_infeasible_share",
        "torque_ratio_max" (3,), "speed_ratio_max" (3,)}.
    """
    nominal = nominal or RobotParams.nominal()
    reference = slowest_reference(plan)
    rng = np.random.default_rng(seed)
    results = []
    for _ in range(int(robots)):
        params, _ = randomization.sample(rng, nominal, extended=True)
        results.append(robot_feasibility(params, reference))
    torque = np.array([r.torque_ratio for r in results])
    speed = np.array([r.speed_ratio for r in results])
    return {
        "robots": int(robots),
        "feasible_share": float(np.mean([r.feasible for r in results])),
        "torque_infeasible_share": float(np.mean((torque > TORQUE_MARGIN).any(axis=1))),
        "speed_infeasible_share": float(np.mean((speed > 1.0).any(axis=1))),
        "torque_ratio_max": torque.max(axis=0).round(4).tolist(),
        "speed_ratio_max": speed.max(axis=0).round(4).tolist(),
    }
