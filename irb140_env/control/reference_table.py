"""The tabulated reference as compiled code reads it (`ReferenceTable`), and the lookups
every controller and env step runs on it: Φ, Φ′, Φ″ at θ (`path_at`), the reference
(q*, q̇*, q̈*) at θ (`reference_at_theta`) and q̇*(t) (`velocity_at_time`), the
projection θ = Pr(q) onto the circle (`project`, eq. 6) and the path coordinates of N
states (`observe`).

`PathReference` (`control.reference`) builds the table: Φ on a uniform θ grid joined by
quintic Hermite polynomials, h from the profile's knots (`planning.profile_table`).
References (eq. 8 and its derivative): q* = Φ(θ), q̇* = Φ′h, q̈* = Φ″h² + Φ′ h′h.
"""

from __future__ import annotations

import math
from typing import NamedTuple

import numpy as np
from numba import njit

from ..planning.profile_table import ProfileTable, speed_at, theta_at
from ..robot.kinematics import flange_position
from ..robot.vector3 import add, scale

__all__ = [
    "ReferenceTable",
    "observe",
    "path_at",
    "project",
    "reference_at_theta",
    "velocity_at_time",
]

_TWO_PI = 2.0 * math.pi


class ReferenceTable(NamedTuple):
    """A joint path and its velocity profile, tabulated (S segments over the lap).

    Attributes:
        hermite: monomial coefficients of each segment's quintic in u ∈ [0, 1),
            (S, 6 powers u⁰..u⁵, 3 joints) [rad]; segment s covers
            θ ∈ [−π + s Δ, −π + (s + 1) Δ), Δ = 2π / S.
        profile: the velocity profile's knots.
    """

    hermite: np.ndarray
    profile: ProfileTable


@njit(cache=True)
def path_at(table: ReferenceTable, theta: float):
    """(Φ [rad], Φ′ [rad/rad], Φ″ [rad/rad²]) at θ [rad] (any real θ; the lap is
    periodic), each a 3-tuple."""
    coef = table.hermite
    segments = coef.shape[0]
    step = _TWO_PI / segments
    s = ((theta + math.pi) % _TWO_PI) / step
    i = min(int(s), segments - 1)
    u = s - i
    inv = 1.0 / step
    inv2 = inv * inv
    u2 = u * u
    u3 = u2 * u
    p0 = (1.0, u, u2, u3, u3 * u, u3 * u2)
    p1 = (0.0, inv, 2.0 * u * inv, 3.0 * u2 * inv, 4.0 * u3 * inv, 5.0 * u3 * u * inv)
    p2 = (0.0, 0.0, 2.0 * inv2, 6.0 * u * inv2, 12.0 * u2 * inv2, 20.0 * u3 * inv2)
    phi = [0.0, 0.0, 0.0]
    dphi = [0.0, 0.0, 0.0]
    ddphi = [0.0, 0.0, 0.0]
    for j in range(3):
        a = b = c = 0.0
        for k in range(6):
            value = coef[i, k, j]
            a += p0[k] * value
            b += p1[k] * value
            c += p2[k] * value
        phi[j], dphi[j], ddphi[j] = a, b, c
    return (phi[0], phi[1], phi[2]), (dphi[0], dphi[1], dphi[2]), (ddphi[0], ddphi[1], ddphi[2])


@njit(cache=True)
def reference_at_theta(table: ReferenceTable, theta: float):
    """(q* [rad], q̇* [rad/s], q̈* [rad/s²]) at path position θ [rad] (any real θ), each a
    3-tuple."""
    phi, dphi, ddphi = path_at(table, theta)
    h, theta_dd = speed_at(table.profile, (theta + math.pi) % _TWO_PI - math.pi)
    qd = scale(h, dphi)
    qdd = add(scale(h * h, ddphi), scale(theta_dd, dphi))
    return phi, qd, qdd


@njit(cache=True)
def velocity_at_time(table: ReferenceTable, time_s: float):
    """q̇*(t) = Φ′(θ*(t)) h(θ*(t)) [rad/s] at t [s], a 3-tuple."""
    theta = theta_at(table.profile, time_s)
    h, _ = speed_at(table.profile, (theta + math.pi) % _TWO_PI - math.pi)
    return scale(h, path_at(table, theta)[1])


@njit(cache=True)
def project(geometry: np.ndarray, center_m: np.ndarray, q0: float, q1: float, q2: float):
    """θ = Pr(q) [rad] in [−π, π]: the flange's angle about the circle's centre (eq. 6).

    Args:
        geometry: the arm's dimensions, `robot.kinematics.arm_geometry` (4,) [m].
        center_m: the circle's centre (3,) [m].
        q0, q1, q2: the joint angles [rad].
    """
    x, y, _ = flange_position(geometry, q0, q1, q2)
    return math.atan2(y - center_m[1], x - center_m[0])


@njit(cache=True)
def _observe(table, geometry, center_m, q, out):
    for i in range(q.shape[0]):
        theta = project(geometry, center_m, q[i, 0], q[i, 1], q[i, 2])
        phi, dphi, _ = path_at(table, theta)
        h, _ = speed_at(table.profile, theta)
        out[i, 0], out[i, 1] = theta, h
        for j in range(3):
            out[i, 2 + j], out[i, 5 + j] = phi[j], dphi[j]


def observe(
    table: ReferenceTable,
    q: np.ndarray,
    *,
    geometry: np.ndarray,
    center_m: np.ndarray,
    out: np.ndarray,
) -> np.ndarray:
    """Where N states are along the path: their projection and the path there.

    Args:
        table: the reference.
        q: joint angles [rad], (N, 3).
        geometry: `robot.kinematics.arm_geometry` (4,) [m].
        center_m: the circle's centre (3,) [m].
        out: output, (N, 8): per robot θ = Pr(q) [rad], h(θ) [rad/s], Φ(θ) (3) [rad],
            Φ′(θ) (3) [rad/rad].

    Returns:
        out.
    """
    _observe(table, geometry, center_m, q, out)
    return out
