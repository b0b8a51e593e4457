"""A sampled velocity profile as compiled code reads it: its knots (`ProfileTable`) and
the lookups along it, h(θ) and θ̈ (`speed_at`), θ*(t) (`theta_at`, `thetas_at`) and
t(θ) (`time_at_theta`), exact for h² linear between knots (`SampledProfile`).

The controllers' reference (`control.reference_table`), the flexible-joint feed-forward
and the envs' progress against the plan all look the profile up here.
"""

from __future__ import annotations

import math
from typing import NamedTuple

import numpy as np
from numba import njit

__all__ = ["ProfileTable", "speed_at", "theta_at", "thetas_at", "time_at_theta"]

_TWO_PI = 2.0 * math.pi


class ProfileTable(NamedTuple):
    """The knots of a profile with h² linear in θ between them (K knots).

    Attributes:
        theta_rad: the knots θ_k from −π to π [rad], (K,), increasing.
        speed_rad_s: h(θ_k) [rad/s], (K,).
        speed_squared: h(θ_k)² [rad²/s²], (K,).
        accel_rad_s2: θ̈ on each segment [rad/s²], (K − 1,).
        time_s: the time θ*(t) passes each knot [s], (K,), from 0 (θ = −π) to the lap
            period (θ = π).
    """

    theta_rad: np.ndarray
    speed_rad_s: np.ndarray
    speed_squared: np.ndarray
    accel_rad_s2: np.ndarray
    time_s: np.ndarray


@njit(cache=True)
def _segment(knots, x, last):
    i = np.searchsorted(knots, x, side="right") - 1
    return min(max(i, 0), last)


@njit(cache=True)
def speed_at(table: ProfileTable, theta: float) -> tuple[float, float]:
    """(h [rad/s], θ̈ [rad/s²]) at θ ∈ [−π, π) [rad]."""
    i = _segment(table.theta_rad, theta, table.accel_rad_s2.size - 1)
    a = table.accel_rad_s2[i]
    h2 = table.speed_squared[i] + 2.0 * a * (theta - table.theta_rad[i])
    return math.sqrt(max(h2, 0.0)), a


@njit(cache=True)
def theta_at(table: ProfileTable, time_s: float) -> float:
    """θ*(t) [rad] at t [s], unwrapped (θ*(0) = −π, one lap per period)."""
    times = table.time_s
    period = times[-1]
    laps = math.floor(time_s / period)
    tau = time_s - laps * period
    i = _segment(times, tau, table.accel_rad_s2.size - 1)
    tau -= times[i]
    return (
        table.theta_rad[i]
        + table.speed_rad_s[i] * tau
        + 0.5 * table.accel_rad_s2[i] * tau * tau
        + _TWO_PI * laps
    )


@njit(cache=True)
def _thetas_at(table, times_s):
    out = np.empty(times_s.shape[0])
    for k in range(times_s.shape[0]):
        out[k] = theta_at(table, times_s[k])
    return out


def thetas_at(table: ProfileTable, times_s: np.ndarray) -> np.ndarray:
    """`theta_at` of many times.

    Args:
        table: the profile.
        times_s: times [s], (K,).

    Returns:
        θ*(t) [rad], (K,), unwrapped.
    """
    return _thetas_at(table, times_s)


@njit(cache=True)
def time_at_theta(table: ProfileTable, theta: float) -> float:
    """The time in the lap [s], in [0, period], at which θ*(t) passes θ [rad] (any real
    θ, taken modulo 2π)."""
    theta = (theta + math.pi) % _TWO_PI - math.pi
    theta = min(max(theta, -math.pi), math.pi)
    i = _segment(table.theta_rad, theta, table.accel_rad_s2.size - 1)
    h, _ = speed_at(table, theta)
    return table.time_s[i] + 2.0 * (theta - table.theta_rad[i]) / (table.speed_rad_s[i] + h)
