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

import dataclasses
import hashlib
from pathlib import Path
from typing import Any

import numpy as np

from ..robot.params import RobotParams
from .joint_path import JointPath
from .path_torque import PathTorqueCoefficients, path_torque_coefficients
from .profiles import SampledProfile, velocity_bound

__all__ = [
    "CONSTRAINTS",
    "DEFAULT_TORQUE_MARGIN",
    "MAX_SPEED_MARGIN",
    "PathTorqueCoefficients",
    "SHIPPED_LAPS",
    "lap_key",
    "path_torque_coefficients",
    "topp_profile",
    "topp_on_grid",
]

CONSTRAINTS = ("velocity", "velocity+torque")
# Plan against 90 % of the torque limits: the feedback keeps 10 % headroom for model
# errors (randomised links, payload) and disturbances. See the README.
DEFAULT_TORQUE_MARGIN = 0.9
DEFAULT_TOLERANCE, DEFAULT_MAX_GRID_POINTS = 1e-3, 8000
"""`topp_profile`'s grid refinement: until the period changes by < 0.1 %, or 8 000 segments."""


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
    from .toppra_problem import toppra_algorithm  # toppra imports matplotlib: ~2 s

    theta = np.linspace(-np.pi, np.pi, grid_points + 1)
    qd_max = (1.0 - speed_margin) * params.qd_max_rad_s
    torque_margin_or_none = torque_margin if constraints == "velocity+torque" else None
    algorithm = toppra_algorithm(
        joint_path, theta, params, qd_max, torque_margin_or_none, speed_margin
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
    return _profile(joint_path, speed, constraints, payload_kg, torque_margin, speed_margin)


def _profile(
    joint_path: JointPath,
    speed: np.ndarray,
    constraints: str,
    payload_kg: float,
    torque_margin: float,
    speed_margin: float,
) -> SampledProfile:
    """The planned profile: `speed` (N + 1,) [rad/s] on the uniform grid of N segments."""
    theta = np.linspace(-np.pi, np.pi, len(speed))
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
    tolerance: float = DEFAULT_TOLERANCE,
    max_grid_points: int = DEFAULT_MAX_GRID_POINTS,
    speed_margin: float = 0.0,
    shipped: bool = True,
) -> SampledProfile:
    """The periodic time-optimal profile, refining the grid (doubling from 250 segments)
    until the period changes by less than `tolerance` (relative), unless `grid_points`
    fixes the grid. Other arguments as in `topp_on_grid`.

    `shipped`: take the profile from the package's planned laps (`SHIPPED_LAPS`: the
    envs' own laps, planned by `scripts/ship_laps.py`) when one was planned from exactly
    these arguments, the same numbers bit for bit without importing toppra (~1 s) and
    planning (~0.5 s) in every new process; any other lap is planned here."""
    args = (constraints, params, payload_kg, torque_margin, speed_margin)
    if grid_points is not None:
        return topp_on_grid(joint_path, grid_points, *args)
    if not 0 < tolerance < 0.1:
        raise ValueError(f"tolerance must be in (0, 0.1), got {tolerance}")
    if shipped:
        path = SHIPPED_LAPS / f"{lap_key(joint_path, *args, tolerance, max_grid_points)}.npz"
        if path.is_file():
            with np.load(path) as lap:
                profile = _profile(
                    joint_path, lap["speed"], constraints, payload_kg, torque_margin, speed_margin
                )
                profile.grid_change = float(lap["grid_change"])
            return profile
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


SHIPPED_LAPS = Path(__file__).with_name("laps")
"""The planned laps shipped with the package: `<lap_key>.npz`, each holding the profile's
`speed` (N + 1,) [rad/s] on its uniform grid and its `grid_change`."""


def lap_key(
    joint_path: JointPath,
    constraints: str,
    params: RobotParams | None,
    payload_kg: float,
    torque_margin: float,
    speed_margin: float,
    tolerance: float = DEFAULT_TOLERANCE,
    max_grid_points: int = DEFAULT_MAX_GRID_POINTS,
) -> str:
    """The name of the shipped lap that `topp_profile` plans from these arguments (the
    same names and defaults): a digest of all of them (the path's class and fields, both
    robots' parameters)."""
    inputs = (
        type(joint_path.path).__qualname__,
        vars(joint_path.path),
        joint_path.params,
        constraints,
        params,
        float(payload_kg),
        float(torque_margin),
        float(speed_margin),
        float(tolerance),
        int(max_grid_points),
    )
    digest = hashlib.sha256()
    _digest(inputs, digest)
    return digest.hexdigest()[:24]


def _digest(value: Any, digest: Any) -> None:
    """Feed `value`'s content into `digest`, the same for equal values however they were
    built (pickle's bytes are not: they record which arrays an object shares)."""
    if isinstance(value, np.ndarray):
        array = np.ascontiguousarray(value)
        digest.update(f"array {array.dtype.str} {array.shape};".encode())
        digest.update(array.tobytes())
    elif isinstance(value, np.generic):
        # by value, not repr: NumPy 2 writes np.float64(0.1) where NumPy 1 wrote 0.1
        digest.update(f"{value.dtype.str} {value.item()!r};".encode())
    elif value is None or isinstance(value, bool | int | float | str):
        digest.update(f"{type(value).__name__} {value!r};".encode())
    elif isinstance(value, tuple | list):
        digest.update(f"{type(value).__name__} {len(value)};".encode())
        for item in value:
            _digest(item, digest)
    elif isinstance(value, dict):
        digest.update(f"dict {len(value)};".encode())
        for item_key in sorted(value):
            _digest(item_key, digest)
            _digest(value[item_key], digest)
    elif dataclasses.is_dataclass(value):
        digest.update(f"{type(value).__qualname__};".encode())
        _digest({f.name: getattr(value, f.name) for f in dataclasses.fields(value)}, digest)
    elif hasattr(value, "__dict__"):
        digest.update(f"{type(value).__qualname__};".encode())
        _digest(vars(value), digest)
    else:
        raise TypeError(f"cannot digest a {type(value).__name__}")
