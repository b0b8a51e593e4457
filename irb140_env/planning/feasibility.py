"""Feasibility report of a velocity profile, on a resampling finer than its own grid.

Joint velocities q̇ = Φ′h and accelerations q̈ = Φ″h² + Φ′h′h are evaluated at the
midpoints of a grid `refine` times finer than the profile's, together with the joint
torque by inverse dynamics (eq. 3 plus friction), for the nominal robot and with a payload.
"""

from __future__ import annotations

from dataclasses import asdict, dataclass

import numpy as np

from ..robot.dynamics import Dynamics
from ..robot.params import RobotParams
from .profiles import VelocityProfile

__all__ = ["FeasibilityReport", "feasibility_report"]


@dataclass(frozen=True)
class FeasibilityReport:
    """Worst cases over the lap. Ratios are |value| / limit, per joint (3,) and overall.

    Attributes:
        samples: number of θ samples checked.
        velocity_ratio: max |q̇_i| / q̇_i,max per joint.
        torque_ratio: max |τ_i| / τ_i,max per joint for the robot checked (with friction).
        torque_ratio_payload: the same with `payload_kg` added at the flange.
        payload_kg: payload of `torque_ratio_payload` [kg].
        max_acceleration_rad_s2: max |q̈_i| per joint [rad/s²].
    """

    samples: int
    velocity_ratio: np.ndarray
    torque_ratio: np.ndarray
    torque_ratio_payload: np.ndarray
    payload_kg: float
    max_acceleration_rad_s2: np.ndarray

    @property
    def max_velocity_ratio(self) -> float:
        return float(self.velocity_ratio.max())

    @property
    def max_torque_ratio(self) -> float:
        return float(self.torque_ratio.max())

    @property
    def max_torque_ratio_payload(self) -> float:
        return float(self.torque_ratio_payload.max())

    def feasible(self, tolerance: float = 1e-3, with_payload: bool = False) -> bool:
        """Speed and torque ratios ≤ 1 + tolerance for the robot checked (and, if
        `with_payload`, also with the payload)."""
        worst = max(self.max_velocity_ratio, self.max_torque_ratio)
        if with_payload:
            worst = max(worst, self.max_torque_ratio_payload)
        return worst <= 1 + tolerance

    def to_dict(self) -> dict:
        out = {k: (v.tolist() if isinstance(v, np.ndarray) else v) for k, v in asdict(self).items()}
        out.update(
            max_velocity_ratio=self.max_velocity_ratio,
            max_torque_ratio=self.max_torque_ratio,
            max_torque_ratio_payload=self.max_torque_ratio_payload,
        )
        return out


def feasibility_report(
    profile: VelocityProfile,
    params: RobotParams | None = None,
    payload_kg: float = 6.0,
    refine: int = 10,
) -> FeasibilityReport:
    """Check `profile` against `params`' limits (nominal if None).

    Args:
        profile: any velocity profile.
        params: robot whose speed and torque limits and dynamics are used (nominal if None;
            pass the robot the profile was planned for, payload included).
        payload_kg: payload added for the second torque check [kg] (ABB's rated 6 kg).
        refine: resampling factor over the profile's own grid (>= 1).
    """
    if refine < 1:
        raise ValueError(f"refine must be >= 1, got {refine}")
    params = params or RobotParams.nominal()
    grid = profile.grid_theta
    # Uniform subdivision of every grid segment, with the knots themselves included.
    fractions = np.arange(refine) / refine
    theta = (grid[:-1, None] + np.diff(grid)[:, None] * fractions).ravel()
    theta = np.concatenate([theta, (grid[:-1] + grid[1:]) / 2])
    q, qd, qdd = profile.reference(theta)
    velocity_ratio = np.abs(qd).max(axis=0) / params.qd_max_rad_s

    def torque_ratio(robot: RobotParams) -> np.ndarray:
        tau = Dynamics(robot).inverse_dynamics(q, qd, qdd, with_friction=True)
        return np.abs(tau).max(axis=0) / robot.tau_max_nm

    return FeasibilityReport(
        samples=theta.size,
        velocity_ratio=velocity_ratio,
        torque_ratio=torque_ratio(params),
        torque_ratio_payload=torque_ratio(
            params.with_payload(params.payload.mass_kg + payload_kg) if payload_kg else params
        ),
        payload_kg=payload_kg,
        max_acceleration_rad_s2=np.abs(qdd).max(axis=0),
    )
