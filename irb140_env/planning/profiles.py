"""Velocity profiles θ̇ = h(θ) along a joint path (eq. 9), behind one interface.

A profile turns the geometric path q = Φ(θ) into a periodic trajectory: θ*(t) starts at
θ = −π at t = 0 and advances one lap per `period_s`. References follow eq. (8) and its
derivative: q̇* = Φ′h, q̈* = Φ″h² + Φ′h′h.

- `SampledProfile`: h² linear in θ between knots, i.e. constant path acceleration θ̈ on
  each segment (the representation of TOPP solutions); times and θ*(t) are exact.
- `velocity_bound_profile`: the bound of eq. (10) sampled on a fine grid.
- The Bezier and time-optimal planners live in `bezier.py` and `topp.py`.
"""

from __future__ import annotations

from abc import ABC, abstractmethod

import numpy as np

from .joint_path import JointPath
from .profile_table import ProfileTable

__all__ = ["VelocityProfile", "SampledProfile", "velocity_bound", "velocity_bound_profile"]


def _wrap(theta: np.ndarray) -> np.ndarray:
    """θ into [−π, π)."""
    return (np.asarray(theta, dtype=float) + np.pi) % (2 * np.pi) - np.pi


class VelocityProfile(ABC):
    """θ̇ = h(θ) > 0 over the lap θ ∈ [−π, π), periodic (h(−π) = h(π)).

    Attributes:
        name: planner name ("velocity-bound", "bezier", "topp", ...).
        joint_path: the path Φ the profile runs along.
        grid_theta: the planner's own θ grid [rad], shape (N + 1,), from −π to π; the
            feasibility report resamples 10× finer than this.
    """

    name: str
    joint_path: JointPath
    grid_theta: np.ndarray

    @abstractmethod
    def speed(self, theta: np.ndarray) -> np.ndarray:
        """h(θ) [rad/s], same shape as θ (θ taken modulo 2π)."""

    @abstractmethod
    def speed_derivative(self, theta: np.ndarray) -> np.ndarray:
        """h′(θ) = dh/dθ [1/s], same shape as θ."""

    @abstractmethod
    def time_in_lap(self, theta: np.ndarray) -> np.ndarray:
        """Time [s] to go from θ = −π to θ ∈ [−π, π]."""

    @abstractmethod
    def _theta_in_lap(self, time_s: np.ndarray) -> np.ndarray:
        """θ ∈ [−π, π) reached a time t ∈ [0, period) after θ = −π."""

    @property
    @abstractmethod
    def period_s(self) -> float:
        """Lap time T = ∫ dθ / h(θ) [s]."""

    # ------------------------------------------------------------------ derived quantities
    def theta_at(self, time_s: np.ndarray) -> np.ndarray:
        """θ*(t) [rad], unwrapped (θ*(0) = −π, θ*(kT) = −π + 2πk), same shape as t."""
        time_s = np.asarray(time_s, dtype=float)
        laps = np.floor(time_s / self.period_s)
        return self._theta_in_lap(time_s - laps * self.period_s) + 2 * np.pi * laps

    def acceleration(self, theta: np.ndarray) -> np.ndarray:
        """θ̈ = h′ h [rad/s²] at θ."""
        return self.speed_derivative(theta) * self.speed(theta)

    def reference(self, theta: np.ndarray) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """(q*, q̇*, q̈*) at path positions θ, each (..., 3) [rad, rad/s, rad/s²]."""
        theta = _wrap(theta)
        q, dq, ddq = self.joint_path.derivatives(theta)
        h = self.speed(theta)[..., None]
        hp = self.speed_derivative(theta)[..., None]
        return q, dq * h, ddq * h**2 + dq * hp * h

    def trajectory(self, time_s: np.ndarray) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """(q*(t), q̇*(t), q̈*(t)), each (..., 3), with θ*(0) = −π."""
        return self.reference(self.theta_at(time_s))

    def __repr__(self) -> str:
        return f"<{type(self).__name__} {self.name!r} period_s={self.period_s:.5f}>"


class SampledProfile(VelocityProfile):
    """h² piecewise linear in θ between knots (constant θ̈ on each segment).

    Args:
        joint_path: the path.
        theta_knots: strictly increasing knots from −π to π [rad], shape (N + 1,).
        speed_knots: h at the knots [rad/s], > 0, shape (N + 1,); h(−π) must equal h(π).
        name: planner name.
    """

    def __init__(
        self,
        joint_path: JointPath,
        theta_knots: np.ndarray,
        speed_knots: np.ndarray,
        name: str = "sampled",
    ) -> None:
        theta = np.asarray(theta_knots, dtype=float)
        speed = np.asarray(speed_knots, dtype=float)
        if theta.ndim != 1 or theta.shape != speed.shape or theta.size < 3:
            raise ValueError("theta_knots and speed_knots must be 1-D arrays of equal length >= 3")
        if not (np.isclose(theta[0], -np.pi) and np.isclose(theta[-1], np.pi)):
            raise ValueError(f"knots must run from -pi to pi, got {theta[0]} .. {theta[-1]}")
        if np.any(np.diff(theta) <= 0):
            raise ValueError("theta_knots must be strictly increasing")
        if not np.all(np.isfinite(speed)) or np.any(speed <= 0):
            raise ValueError(f"speed_knots must be finite and positive (min {speed.min()})")
        if not np.isclose(speed[0], speed[-1], rtol=1e-9):
            raise ValueError(
                f"profile must be periodic: h(-pi) = {speed[0]} != h(pi) = {speed[-1]}"
            )
        self.name = name
        self.joint_path = joint_path
        self.grid_theta = theta
        self.speed_knots = speed
        self._b = speed**2
        self._width = np.diff(theta)
        self._accel = np.diff(self._b) / (2 * self._width)  # θ̈ on each segment
        segment_time = 2 * self._width / (speed[:-1] + speed[1:])
        self._t_knots = np.concatenate([[0.0], np.cumsum(segment_time)])

    @property
    def period_s(self) -> float:
        return float(self._t_knots[-1])

    @property
    def table(self) -> ProfileTable:
        """The knots as the compiled lookups read them (`planning.profile_table`)."""
        return ProfileTable(
            np.ascontiguousarray(self.grid_theta),
            np.ascontiguousarray(self.speed_knots),
            self._b,
            self._accel,
            self._t_knots,
        )

    def _segment(self, theta: np.ndarray) -> np.ndarray:
        index = np.searchsorted(self.grid_theta, theta, side="right") - 1
        return np.clip(index, 0, self._width.size - 1)

    def speed(self, theta: np.ndarray) -> np.ndarray:
        theta = _wrap(theta)
        i = self._segment(theta)
        b = self._b[i] + 2 * self._accel[i] * (theta - self.grid_theta[i])
        return np.sqrt(np.maximum(b, 0.0))

    def speed_derivative(self, theta: np.ndarray) -> np.ndarray:
        theta = _wrap(theta)
        return self._accel[self._segment(theta)] / self.speed(theta)

    def acceleration(self, theta: np.ndarray) -> np.ndarray:
        return self._accel[self._segment(_wrap(theta))]

    def time_in_lap(self, theta: np.ndarray) -> np.ndarray:
        theta = np.clip(np.asarray(theta, dtype=float), -np.pi, np.pi)
        i = self._segment(theta)
        h0, h = self.speed_knots[i], self.speed(np.where(theta >= np.pi, np.pi - 1e-15, theta))
        return self._t_knots[i] + 2 * (theta - self.grid_theta[i]) / (h0 + h)

    def _theta_in_lap(self, time_s: np.ndarray) -> np.ndarray:
        i = np.clip(
            np.searchsorted(self._t_knots, time_s, side="right") - 1, 0, self._width.size - 1
        )
        tau = time_s - self._t_knots[i]
        return self.grid_theta[i] + self.speed_knots[i] * tau + 0.5 * self._accel[i] * tau**2


def velocity_bound(joint_path: JointPath, theta: np.ndarray) -> np.ndarray:
    """Eq. (10): the largest θ̇ [rad/s] at θ with |Φ′_i(θ) θ̇| ≤ q̇_i,max for every joint."""
    dq = np.abs(joint_path.phi_prime(theta))
    qd_max = joint_path.params.qd_max_rad_s
    with np.errstate(divide="ignore"):
        return np.min(qd_max / dq, axis=-1)


def velocity_bound_profile(joint_path: JointPath, samples: int = 20000) -> SampledProfile:
    """The time-optimal profile under joint speed limits alone: h = the bound of eq. (10),
    sampled at `samples` + 1 knots (its lap time converges to ∫ dθ / bound quadratically)."""
    if samples < 10:
        raise ValueError(f"samples must be >= 10, got {samples}")
    theta = np.linspace(-np.pi, np.pi, samples + 1)
    speed = velocity_bound(joint_path, theta)
    speed[-1] = speed[0]  # the same point of the path, up to rounding
    return SampledProfile(joint_path, theta, speed, name="velocity-bound")
