"""Fast references along the path: Φ(θ), Φ′(θ), Φ″(θ) from a table, h(θ) from the profile.

`JointPath.derivatives` solves the inverse kinematics and two Jacobian systems on every
call (~80 µs for one θ), too slow for a controller that runs thousands of times per
simulated second. `PathReference` samples (Φ, Φ′, Φ″) once on a uniform θ grid and joins
the samples with quintic Hermite polynomials, which match Φ, Φ′ and Φ″ at both ends of
each segment, so Φ, Φ′ and Φ″ are continuous and their interpolation errors are
O(Δ⁶), O(Δ⁵) and O(Δ⁴) for a grid step Δ (4096 segments: Δ = 1.5e-3 rad, Φ″ exact to
~1e-9 rad/rad², measured in the tests). The speed h(θ) and the path acceleration
θ̈ = h′h come from the profile itself: a time-optimal profile has corners that a table
would round off.

References (eq. 8 and its derivative): q* = Φ(θ), q̇* = Φ′h, q̈* = Φ″h² + Φ′ h′h.
"""

from __future__ import annotations

import bisect
import math
from typing import NamedTuple

import numpy as np

from ..planning.joint_path import JointPath
from ..planning.profiles import SampledProfile, VelocityProfile

__all__ = ["PathReference", "ReferenceState"]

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


class _ScalarProfile:
    """h(θ), θ̈(θ), θ*(t) and t(θ) of a profile at one float, through its own methods."""

    def __init__(self, profile: VelocityProfile) -> None:
        self.profile = profile
        self.period_s = float(profile.period_s)

    def speed_and_acceleration(self, theta: float) -> tuple[float, float]:
        """(h [rad/s], θ̈ = h′h [rad/s²]) at θ ∈ [−π, π)."""
        theta = np.array(theta)
        return float(self.profile.speed(theta)), float(self.profile.acceleration(theta))

    def theta_at(self, time_s: float) -> float:
        """Unwrapped θ*(t) [rad]."""
        return float(self.profile.theta_at(np.array(time_s)))

    def time_in_lap(self, theta: float) -> float:
        """Time [s] from θ = −π to θ ∈ [−π, π]."""
        return float(self.profile.time_in_lap(np.array(theta)))


class _ScalarSampledProfile(_ScalarProfile):
    """The same for a `SampledProfile`, in plain floats (h² linear between the knots, so
    θ̈ is constant on each segment), ~20 times faster than its array methods. Exact: it
    repeats the profile's formulas on its public knots (tested against it)."""

    def __init__(self, profile: SampledProfile) -> None:
        super().__init__(profile)
        theta = np.asarray(profile.grid_theta, dtype=float)
        speed = np.asarray(profile.speed_knots, dtype=float)
        width = np.diff(theta)
        accel = np.diff(speed**2) / (2 * width)
        times = np.concatenate([[0.0], np.cumsum(2 * width / (speed[:-1] + speed[1:]))])
        self._theta = theta.tolist()
        self._speed = speed.tolist()
        self._b = (speed**2).tolist()
        self._accel = accel.tolist()
        self._times = times.tolist()
        self._last = len(self._accel) - 1
        self.period_s = float(times[-1])

    def _segment(self, values: list[float], x: float) -> int:
        return min(max(bisect.bisect_right(values, x) - 1, 0), self._last)

    def speed_and_acceleration(self, theta: float) -> tuple[float, float]:
        i = self._segment(self._theta, theta)
        a = self._accel[i]
        return math.sqrt(max(self._b[i] + 2.0 * a * (theta - self._theta[i]), 0.0)), a

    def theta_at(self, time_s: float) -> float:
        laps = math.floor(time_s / self.period_s)
        tau = time_s - laps * self.period_s
        i = self._segment(self._times, tau)
        tau -= self._times[i]
        in_lap = self._theta[i] + self._speed[i] * tau + 0.5 * self._accel[i] * tau * tau
        return in_lap + _TWO_PI * laps

    def time_in_lap(self, theta: float) -> float:
        theta = min(max(theta, -math.pi), math.pi)
        i = self._segment(self._theta, theta)
        h, _ = self.speed_and_acceleration(theta)
        return self._times[i] + 2.0 * (theta - self._theta[i]) / (self._speed[i] + h)


def _scalar(profile: VelocityProfile) -> _ScalarProfile:
    if isinstance(profile, SampledProfile):
        return _ScalarSampledProfile(profile)
    return _ScalarProfile(profile)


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
        self.scalar_profile = _scalar(profile)
        self.period_s = self.scalar_profile.period_s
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
        self._coef = np.einsum("pd,sdj->spj", _HERMITE, data)  # (segments, 6 powers, 3)
        self._powers = np.zeros((3, 6))  # rows: d^0, d^1, d^2 of (1, u, ..., u^5)

    # --------------------------------------------------------------------------- path
    def _locate(self, theta: float) -> tuple[int, float]:
        s = ((theta + math.pi) % _TWO_PI) / self.step_rad
        i = min(int(s), self.segments - 1)
        return i, s - i

    def path(self, theta: float) -> np.ndarray:
        """(Φ, Φ′, Φ″) at one θ [rad], as the rows of a (3, 3) array (row r, joint j)."""
        i, u = self._locate(float(theta))
        u2 = u * u
        u3 = u2 * u
        inv = 1.0 / self.step_rad
        p = self._powers
        p[0, :] = (1.0, u, u2, u3, u3 * u, u3 * u2)
        p[1, 1:] = (inv, 2.0 * u * inv, 3.0 * u2 * inv, 4.0 * u3 * inv, 5.0 * u3 * u * inv)
        inv2 = inv * inv
        p[2, 2:] = (2.0 * inv2, 6.0 * u * inv2, 12.0 * u2 * inv2, 20.0 * u3 * inv2)
        return p @ self._coef[i]

    def path_array(self, theta: np.ndarray) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """Vectorised (Φ, Φ′, Φ″) at θ of any shape; each result (..., 3)."""
        theta = np.asarray(theta, dtype=float)
        s = np.mod(theta + math.pi, _TWO_PI) / self.step_rad
        i = np.minimum(s.astype(int), self.segments - 1)
        u = (s - i)[..., None]
        coef = self._coef[i]  # (..., 6, 3)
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
        phi, dphi, ddphi = self.path(theta)
        h, theta_dd = self.scalar_profile.speed_and_acceleration(
            (theta + math.pi) % _TWO_PI - math.pi
        )
        return ReferenceState(theta, phi, dphi * h, ddphi * (h * h) + dphi * theta_dd)

    def at_time(self, time_s: float) -> ReferenceState:
        """The time-based reference Q*(t) at θ = θ*(t) (θ*(0) = −π), θ unwrapped."""
        return self.at_theta(self.scalar_profile.theta_at(float(time_s)))

    def velocity_at_time(self, time_s: float) -> np.ndarray:
        """q̇*(t) = Φ′(θ*(t)) h(θ*(t)) [rad/s], (3,)."""
        theta = self.scalar_profile.theta_at(float(time_s))
        h, _ = self.scalar_profile.speed_and_acceleration((theta + math.pi) % _TWO_PI - math.pi)
        return self.path(theta)[1] * h

    def time_at_theta(self, theta: float) -> float:
        """The time in the lap [s], in [0, T), at which the reference passes θ [rad]."""
        return self.scalar_profile.time_in_lap((float(theta) + math.pi) % _TWO_PI - math.pi)

    def sync_error(self, q: np.ndarray, theta: np.ndarray) -> np.ndarray:
        """y = q − Φ(θ) of eq. (14)/(17) [rad], vectorised: q (..., 3), θ (...)."""
        return np.asarray(q, dtype=float) - self.path_array(theta)[0]
