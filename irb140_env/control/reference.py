"""Fast references along the path: Φ(θ), Φ′(θ), Φ″(θ) from a table, h(θ) from the profile.

`JointPath.derivatives` solves the inverse kinematics and two Jacobian systems on every
call (~80 µs for one θ), too slow for a controller that runs thousands of times per
simulated second. `PathReference` samples (Φ, Φ′, Φ″) once on a uniform θ grid and joins
the samples with quintic Hermite polynomials, which match Φ, Φ′ and Φ″ at both ends of
each segment, so Φ, Φ′ and Φ″ are continuous and their interpolation errors are
O(Δ⁶), O(Δ⁵) and O(Δ⁴) for a grid step Δ (4096 segments: Δ = 1.5e-3 rad, Φ″ exact to
~1e-9 rad/rad², measured in the tests). The speed h(θ) and the path acceleration
θ̈ = h′h come from the profile itself: a time-optimal profile has corners that a table
would round off. A profile that is not a `SampledProfile` (the Bezier one) is sampled
on `RESAMPLE_KNOTS` knots first (h² linear between them; its lap time changes by < 1e-9
relative). The table is a `ReferenceTable`; its lookups (`control.reference_table`)
are the code the controllers run.

`make_reference` builds (and caches) the reference of the paper's circle for a named
planner and robot: the one every controller, scenario and env of that robot tracks.

References (eq. 8 and its derivative): q* = Φ(θ), q̇* = Φ′h, q̈* = Φ″h² + Φ′ h′h.
"""

from __future__ import annotations

import math
import pickle
from typing import NamedTuple

import numpy as np

from ..planning.joint_path import JointPath
from ..planning.paths import Circle
from ..planning.planners import plan
from ..planning.profile_table import speed_at, theta_at, time_at_theta
from ..planning.profiles import SampledProfile, VelocityProfile
from ..robot.params import RobotParams
from .reference_table import ReferenceTable, path_at, reference_at_theta, velocity_at_time

__all__ = ["PathReference", "ReferenceState", "RESAMPLE_KNOTS", "make_reference"]

RESAMPLE_KNOTS = 1 << 16

_TWO_PI = 2.0 * math.pi

# Monomial coefficients (rows: powers u^0..u^5) of the quintic Hermite basis on u ∈ [0, 1]
# for the data (f0, Δ f0′, Δ² f0″, Δ² f1″, Δ f1′, f1) (columns).
_HERMITE = np.array(
    [
        [1, 0, 0, 0, 0, 0],
        [0, 1, 0, 0, 0, 0],
        [0, 0, 0.5, 0, 0, 0],
        [-10, -6, -1.5, 0.5, -4, 10],
        [15, 8, 1.5, -1, 7, -15],
        [-6, -3, -0.5, 0.5, -3, 6],
    ],
    dtype=float,
)


class ReferenceState(NamedTuple):
    """The reference at one path position.

    Attributes:
        theta: path position θ [rad] (wrapped to [−π, π) unless made by a time-based
            source, whose θ*(t) is unwrapped).
        q: q* = Φ(θ) [rad], shape (3,).
        qd: q̇* = Φ′(θ) h(θ) [rad/s], shape (3,).
        qdd: q̈* = Φ″h² + Φ′h′h [rad/s²], shape (3,).
    """

    theta: float
    q: np.ndarray
    qd: np.ndarray
    qdd: np.ndarray


class PathReference:
    """Tabulated joint path plus a velocity profile: references at any θ, fast.

    Args:
        profile: the velocity profile θ̇ = h(θ) (its `joint_path` is tabulated).
        segments: number of table segments over the lap (>= 64).
    """

    def __init__(self, profile: VelocityProfile, segments: int = 4096) -> None:
        if int(segments) != segments or segments < 64:
            raise ValueError(f"segments must be an integer >= 64, got {segments!r}")
        self.profile = profile
        sampled = profile if isinstance(profile, SampledProfile) else _resample(profile)
        profile_table = sampled.table
        self.period_s = float(profile_table.time_s[-1])
        self.joint_path: JointPath = profile.joint_path
        self.segments = int(segments)
        self.step_rad = _TWO_PI / self.segments
        theta = np.linspace(-math.pi, math.pi, self.segments + 1)
        phi, dphi, ddphi = self.joint_path.derivatives(theta)
        # The lap is closed: the last knot is the first one (removes IK rounding).
        phi[-1], dphi[-1], ddphi[-1] = phi[0], dphi[0], ddphi[0]
        step = self.step_rad
        data = np.stack(
            [
                phi[:-1],
                step * dphi[:-1],
                step**2 * ddphi[:-1],
                step**2 * ddphi[1:],
                step * dphi[1:],
                phi[1:],
            ],
            axis=1,
        )  # (segments, 6 data, 3 joints)
        coef = np.ascontiguousarray(np.einsum("pd,sdj->spj", _HERMITE, data))
        self.table = ReferenceTable(coef, profile_table)
        """The Hermite table and the profile's knots, as the compiled lookups read them."""

    # --------------------------------------------------------------------------- path
    def path(self, theta: float) -> np.ndarray:
        """(Φ, Φ′, Φ″) at one θ [rad], as the rows of a (3, 3) array (row r, joint j)."""
        return np.array(path_at(self.table, float(theta)))

    def path_array(self, theta: np.ndarray) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """Vectorised (Φ, Φ′, Φ″) at θ of any shape; each result (..., 3)."""
        theta = np.asarray(theta, dtype=float)
        s = np.mod(theta + math.pi, _TWO_PI) / self.step_rad
        i = np.minimum(s.astype(int), self.segments - 1)
        u = (s - i)[..., None]
        coef = self.table.hermite[i]  # (..., 6, 3)
        k = np.arange(6)
        pw = u**k
        dpw = np.where(k >= 1, k * u ** np.maximum(k - 1, 0), 0.0) / self.step_rad
        ddpw = np.where(k >= 2, k * (k - 1) * u ** np.maximum(k - 2, 0), 0.0) / self.step_rad**2
        phi = np.einsum("...p,...pj->...j", pw, coef)
        dphi = np.einsum("...p,...pj->...j", dpw, coef)
        ddphi = np.einsum("...p,...pj->...j", ddpw, coef)
        return phi, dphi, ddphi

    # ---------------------------------------------------------------------- references
    def at_theta(self, theta: float) -> ReferenceState:
        """(q*, q̇*, q̈*) at path position θ [rad] (any real θ; the lap is periodic)."""
        theta = float(theta)
        q, qd, qdd = reference_at_theta(self.table, theta)
        return ReferenceState(theta, np.array(q), np.array(qd), np.array(qdd))

    def at_time(self, time_s: float) -> ReferenceState:
        """The time-based reference Q*(t) at θ = θ*(t) (θ*(0) = −π), θ unwrapped."""
        return self.at_theta(self.theta_at(time_s))

    def theta_at(self, time_s: float) -> float:
        """θ*(t) [rad], unwrapped."""
        return theta_at(self.table.profile, float(time_s))

    def velocity_at_time(self, time_s: float) -> np.ndarray:
        """q̇*(t) = Φ′(θ*(t)) h(θ*(t)) [rad/s], (3,)."""
        return np.array(velocity_at_time(self.table, float(time_s)))

    def speed_and_acceleration(self, theta: float) -> tuple[float, float]:
        """(h [rad/s], θ̈ [rad/s²]) at θ ∈ [−π, π)."""
        return speed_at(self.table.profile, float(theta))

    def time_at_theta(self, theta: float) -> float:
        """The time in the lap [s], in [0, T), at which the reference passes θ [rad]."""
        return time_at_theta(self.table.profile, float(theta))

    def sync_error(self, q: np.ndarray, theta: np.ndarray) -> np.ndarray:
        """y = q − Φ(θ) of eq. (14)/(17) [rad], vectorised: q (..., 3), θ (...)."""
        return np.asarray(q, dtype=float) - self.path_array(theta)[0]


def _resample(profile: VelocityProfile) -> SampledProfile:
    theta = np.linspace(-math.pi, math.pi, RESAMPLE_KNOTS + 1)
    speed = np.asarray(profile.speed(theta), dtype=float)
    speed[-1] = speed[0]
    return SampledProfile(profile.joint_path, theta, speed, name=profile.name)


def make_reference(
    planner: str = "topp", params: RobotParams | None = None, segments: int = 4096
) -> PathReference:
    """The paper's circle, its joint path and the named planner's profile, tabulated.

    Planning takes 0.5-2 s, so the result is cached by (planner, robot, segments): every
    env, controller and tuner candidate of one robot shares one reference, which nothing
    modifies."""
    key = (planner, pickle.dumps(params or RobotParams.nominal()), segments)
    if key not in _REFERENCES:
        if len(_REFERENCES) >= _MAX_CACHED_REFERENCES:
            _REFERENCES.pop(next(iter(_REFERENCES)))
        joint_path = JointPath(Circle(), params)
        _REFERENCES[key] = PathReference(plan(planner, joint_path), segments)
    return _REFERENCES[key]


_REFERENCES: dict[tuple, PathReference] = {}
_MAX_CACHED_REFERENCES = 16
