"""Time-optimal, periodic velocity profile along the joint path under joint speed and
torque limits, with toppra (TOPP-RA).

Along q = Φ(θ) the torque is affine in (u, x) = (θ̈, θ̇²) (eq. 3 with eq. 8):

    τ(θ) = a(θ) u + b(θ) x + c(θ) + f(θ),   a = M Φ′,  b = M Φ″ + C(Φ, Φ′) Φ′,  c = G,

with f the joint friction. Coulomb friction has the sign of q̇ = Φ′θ̇ (θ̇ > 0), so it is a
known offset; viscous friction B Φ′ θ̇ is not affine in x, but since θ̇ never exceeds the
speed bound of eq. (10) it lies between 0 and B Φ′ · bound(θ), an interval that is tight
when the joint drives at its speed limit. The planner keeps the torque within
`torque_margin` × the limits for every friction value in that interval. The same
coefficients feed the independent direct-transcription check in `transcription.py`.

Drive speed margin: `speed_margin` m plans against the joint speed limits × (1 − m), so
that the drives' speed clamp (at the full limit) leaves the motor room to outrun the link
when the gear deflection grows, and the feedback room to correct; the viscous-friction
interval then ends at the reduced bound.

Periodicity: the time-optimal profile is the pointwise largest feasible one, so the
periodic optimum starts (and ends) at the largest speed v for which v is controllable
back to itself over one lap; v is found by bisection on toppra's controllable sets.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
import toppra
from toppra.constraint import DiscretizationType, JointVelocityConstraint, LinearConstraint
from toppra.interpolator import AbstractGeometricPath

from ..robot.dynamics import Dynamics
from ..robot.params import RobotParams
from .joint_path import JointPath
from .profiles import SampledProfile, velocity_bound

__all__ = [
    "CONSTRAINTS",
    "DEFAULT_TORQUE_MARGIN",
    "MAX_SPEED_MARGIN",
    "PathTorqueCoefficients",
    "path_torque_coefficients",
    "topp_profile",
    "topp_on_grid",
]

CONSTRAINTS = ("velocity", "velocity+torque")
# Plan against 90 % of the torque limits: the feedback keeps 10 % headroom for model
# errors (randomised links, payload) and disturbances. See the README.
DEFAULT_TORQUE_MARGIN = 0.9

toppra.setup_logging("ERROR")  # toppra warns on every infeasible bisection probe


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


MAX_SPEED_MARGIN = 0.5
"""Bound on the drive speed margin: planning at less than half the joint speed limits is no
time-optimal lap any more (and a margin of 1 would stop the arm)."""


def _validate(
    constraints: str, torque_margin: float, payload_kg: float, speed_margin: float = 0.0
) -> None:
    if constraints not in CONSTRAINTS:
        raise ValueError(f"unknown constraints {constraints!r}; choose from {list(CONSTRAINTS)}")
    if not (np.isfinite(torque_margin) and 0 < torque_margin <= 1):
        raise ValueError(f"torque_margin must be in (0, 1], got {torque_margin}")
    if not (np.isfinite(payload_kg) and payload_kg >= 0):
        raise ValueError(f"payload_kg must be >= 0, got {payload_kg}")
    if isinstance(speed_margin, bool) or not (
        isinstance(speed_margin, int | float)
        and np.isfinite(speed_margin)
        and 0 <= speed_margin < MAX_SPEED_MARGIN
    ):
        raise ValueError(f"speed_margin must be in [0, {MAX_SPEED_MARGIN:g}), got {speed_margin!r}")


def topp_on_grid(
    joint_path: JointPath,
    grid_points: int,
    constraints: str = "velocity+torque",
    params: RobotParams | None = None,
    payload_kg: float = 0.0,
    torque_margin: float = DEFAULT_TORQUE_MARGIN,
    speed_margin: float = 0.0,
) -> SampledProfile:
    """The periodic time-optimal profile on a uniform grid of `grid_points` segments.

    Args:
        joint_path: the path.
        grid_points: number of grid segments N (N + 1 knots from −π to π).
        constraints: "velocity" (joint speed limits) or "velocity+torque".
        params: the planner's robot model (nominal if None); its limits are used.
        payload_kg: payload at the flange assumed by the planner [kg].
        torque_margin: plan against this fraction of the torque limits, in (0, 1].
        speed_margin: plan against the joint speed limits × (1 − speed_margin), in
            [0, 0.5) (the drive speed margin of the module docstring).

    Raises:
        ValueError: bad arguments; RuntimeError: no periodic feasible profile exists.
    """
    _validate(constraints, torque_margin, payload_kg, speed_margin)
    params = params or joint_path.params
    if payload_kg:
        params = params.with_payload(payload_kg)
    theta = np.linspace(-np.pi, np.pi, grid_points + 1)
    path = _ToppraPath(joint_path)
    qd_max = (1.0 - speed_margin) * params.qd_max_rad_s
    velocity = JointVelocityConstraint(np.column_stack([-qd_max, qd_max]))
    constraint_list = [velocity]
    if constraints == "velocity+torque":
        constraint_list.append(
            _PathTorqueConstraint(joint_path, params, torque_margin, speed_margin)
        )
    algorithm = toppra.algorithm.TOPPRA(
        constraint_list,
        path,
        gridpoints=theta,
        solver_wrapper="seidel",
        parametrizer="ParametrizeConstAccel",
    )

    def returns_to_itself(speed: float) -> bool:
        controllable = algorithm.compute_controllable_sets(speed, speed)
        if np.isnan(controllable).any():
            return False
        lowest, highest = controllable[0]
        return lowest <= speed**2 * (1 + 1e-9) and speed**2 * (1 - 1e-9) <= highest

    # Speeds v that return to themselves over a lap form an interval: scan down from the
    # speed bound for one, then bisect its upper end (the periodic optimum).
    top = (1.0 - speed_margin) * float(velocity_bound(joint_path, np.array([-np.pi]))[0])
    candidates = top * np.linspace(1.0, 0.0, 65)[:-1]
    low = next((v for v in candidates if returns_to_itself(v)), None)
    if low is None:
        raise RuntimeError("no periodic profile satisfies the limits along this path")
    high = min(top, low + top / 64) if low < top else top
    while high - low > 1e-10 * high:
        middle = 0.5 * (low + high)
        low, high = (middle, high) if returns_to_itself(middle) else (low, middle)
    # At the very edge of the controllable interval toppra's forward pass can fail on
    # rounding; back off by at most ~0.7 % (each try quadruples the step from 1e-7).
    for attempt in range(7):
        start = low * (1 - (1e-7 * 4**attempt if attempt else 0.0))
        _, speed, _ = algorithm.compute_parameterization(start, start)
        if speed is not None and not np.isnan(speed).any():
            break
    else:
        raise RuntimeError("toppra failed to parameterise the path")
    speed = np.asarray(speed, dtype=float)
    speed[-1] = speed[0]
    profile = SampledProfile(joint_path, theta, speed, name="topp")
    profile.constraints = constraints
    profile.torque_margin = torque_margin if constraints == "velocity+torque" else None
    profile.payload_kg = payload_kg
    profile.speed_margin = speed_margin
    return profile


def topp_profile(
    joint_path: JointPath,
    constraints: str = "velocity+torque",
    params: RobotParams | None = None,
    payload_kg: float = 0.0,
    torque_margin: float = DEFAULT_TORQUE_MARGIN,
    grid_points: int | None = None,
    tolerance: float = 1e-3,
    max_grid_points: int = 8000,
    speed_margin: float = 0.0,
) -> SampledProfile:
    """The periodic time-optimal profile, refining the grid (doubling from 250 segments)
    until the period changes by less than `tolerance` (relative), unless `grid_points`
    fixes the grid. Other arguments as in `topp_on_grid`."""
    args = (constraints, params, payload_kg, torque_margin, speed_margin)
    if grid_points is not None:
        return topp_on_grid(joint_path, grid_points, *args)
    if not 0 < tolerance < 0.1:
        raise ValueError(f"tolerance must be in (0, 0.1), got {tolerance}")
    points = 250
    previous = topp_on_grid(joint_path, points, *args)
    while True:
        points *= 2
        current = topp_on_grid(joint_path, points, *args)
        change = abs(current.period_s - previous.period_s) / current.period_s
        if change < tolerance or points >= max_grid_points:
            current.grid_change = change
            return current
        previous = current
