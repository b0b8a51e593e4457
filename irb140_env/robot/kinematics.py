"""Position kinematics of the IRB 140 axes 1-3 with the wrist locked at zero.

All functions take joint angles q of shape (..., 3) [rad] (any leading batch shape) and
return metres. The closed forms follow from the DH table: in the vertical plane of the
arm, the upper arm (length a2) leans forward by q2 from vertical and the forearm
(length d4 to the wrist centre, d4 + d6 to the flange) points q2 + q3 below horizontal.
`dh_frames` is the plain DH chain product, kept as the reference they are tested against.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from functools import lru_cache

import numpy as np
from numba import njit

from .dh import chain_frames
from .params import RobotParams

__all__ = [
    "ArmGeometry",
    "dh_frames",
    "forward_kinematics",
    "flange_position",
    "arm_geometry",
    "wrist_center",
    "jacobian",
    "jacobian_derivative",
    "inverse_kinematics",
]

# The DH structure (alpha, offset) that the closed forms below assume.
_ALPHA = np.array([-np.pi / 2, 0.0, -np.pi / 2, np.pi / 2, -np.pi / 2, 0.0])
_OFFSET = np.array([0.0, -np.pi / 2, 0.0, 0.0, 0.0, np.pi])


@dataclass(frozen=True)
class ArmGeometry:
    """Lengths of the arm in its vertical plane [m], read off a DH table."""

    shoulder_offset_m: float  # a1: axis 2 in front of axis 1
    shoulder_height_m: float  # d1: axis 2 above the base
    upper_arm_m: float  # a2: axis 2 to axis 3
    forearm_to_wrist_m: float  # d4: axis 3 to the wrist centre
    forearm_to_flange_m: float  # d4 + d6: axis 3 to the flange

    @classmethod
    def from_dh(cls, dh: np.ndarray) -> ArmGeometry:
        dh = np.asarray(dh, dtype=float)
        a, d = dh[:, 0], dh[:, 1]
        structural = [(2, 0), (3, 0), (4, 0), (5, 0), (1, 1), (2, 1), (4, 1)]  # (row, a|d)
        if (
            not np.allclose(dh[:, 2], _ALPHA)
            or not np.allclose(dh[:, 3], _OFFSET)
            or any(abs(dh[i, j]) > 1e-12 for i, j in structural)
        ):
            raise ValueError(
                "the closed-form kinematics need the IRB 140's DH structure "
                f"(alpha {_ALPHA.round(4).tolist()}, offsets {_OFFSET.round(4).tolist()}, "
                "a3 = a4 = a5 = a6 = d2 = d3 = d5 = 0)"
            )
        return cls(a[0], d[0], a[1], d[3], d[3] + d[5])


@lru_cache(maxsize=32)
def _geometry_cached(dh_bytes: bytes) -> ArmGeometry:
    return ArmGeometry.from_dh(np.frombuffer(dh_bytes).reshape(6, 4))


def _geometry(params: RobotParams | None) -> ArmGeometry:
    dh = (params or _nominal()).dh
    return _geometry_cached(dh.tobytes())


@lru_cache(maxsize=1)
def _nominal() -> RobotParams:
    return RobotParams.nominal()


def dh_frames(q: np.ndarray, dh: np.ndarray | None = None) -> np.ndarray:
    """Homogeneous transforms T_0^i of the DH frames 0..6 for axes 1-3 at q and the wrist
    at zero, by the plain chain product A_1 ... A_i (eq. 1). Shape (..., 7, 4, 4); `dh`
    (6, 4) the DH table (None: the nominal robot's)."""
    return chain_frames(q, _nominal().dh if dh is None else dh)


def _planar(q: np.ndarray, geometry: ArmGeometry, forearm_m: float):
    q = np.asarray(q, dtype=float)
    if q.shape[-1:] != (3,):
        raise ValueError(f"q must have shape (..., 3), got {q.shape}")
    q1, q2, q3 = q[..., 0], q[..., 1], q[..., 2]
    s2, c2 = np.sin(q2), np.cos(q2)
    s23, c23 = np.sin(q2 + q3), np.cos(q2 + q3)
    radial = geometry.shoulder_offset_m + geometry.upper_arm_m * s2 + forearm_m * c23
    height = geometry.shoulder_height_m + geometry.upper_arm_m * c2 - forearm_m * s23
    return q1, s2, c2, s23, c23, radial, height


def forward_kinematics(q: np.ndarray, params: RobotParams | None = None) -> np.ndarray:
    """Flange position [m] in the base frame, shape (..., 3), for joint angles q (..., 3)."""
    geometry = _geometry(params)
    q1, *_, radial, height = _planar(q, geometry, geometry.forearm_to_flange_m)
    return np.stack([np.cos(q1) * radial, np.sin(q1) * radial, height], axis=-1)


@njit(cache=True)
def flange_position(geometry: np.ndarray, q0: float, q1: float, q2: float):
    """`forward_kinematics` of one q in compiled scalar math (the per-step hot paths:
    the projection θ = Pr(q) at every control step); geometry = `arm_geometry(params)`.
    Returns (x, y, z) [m]."""
    radial = geometry[0] + geometry[2] * math.sin(q1) + geometry[3] * math.cos(q1 + q2)
    height = geometry[1] + geometry[2] * math.cos(q1) - geometry[3] * math.sin(q1 + q2)
    return math.cos(q0) * radial, math.sin(q0) * radial, height


def arm_geometry(params: RobotParams | None = None) -> np.ndarray:
    """(a1, d1, a2, d4 + d6) [m] of `ArmGeometry`, as the array `flange_position` takes."""
    g = _geometry(params)
    return np.array(
        [g.shoulder_offset_m, g.shoulder_height_m, g.upper_arm_m, g.forearm_to_flange_m]
    )


def wrist_center(q: np.ndarray, params: RobotParams | None = None) -> np.ndarray:
    """Wrist-centre position (intersection of axes 4-6) [m], shape (..., 3)."""
    geometry = _geometry(params)
    q1, *_, radial, height = _planar(q, geometry, geometry.forearm_to_wrist_m)
    return np.stack([np.cos(q1) * radial, np.sin(q1) * radial, height], axis=-1)


def jacobian(q: np.ndarray, params: RobotParams | None = None) -> np.ndarray:
    """Flange Jacobian d p / d q [m/rad], shape (..., 3, 3); J[..., i, j] = dp_i/dq_j."""
    geometry = _geometry(params)
    lf, a2 = geometry.forearm_to_flange_m, geometry.upper_arm_m
    q1, s2, c2, s23, c23, radial, _ = _planar(q, geometry, lf)
    c1, s1 = np.cos(q1), np.sin(q1)
    dr2, dr3 = a2 * c2 - lf * s23, -lf * s23
    dz2, dz3 = -a2 * s2 - lf * c23, -lf * c23
    jac = np.empty(np.shape(q)[:-1] + (3, 3))
    jac[..., 0, 0], jac[..., 0, 1], jac[..., 0, 2] = -s1 * radial, c1 * dr2, c1 * dr3
    jac[..., 1, 0], jac[..., 1, 1], jac[..., 1, 2] = c1 * radial, s1 * dr2, s1 * dr3
    jac[..., 2, 0], jac[..., 2, 1], jac[..., 2, 2] = 0.0, dz2, dz3
    return jac


def jacobian_derivative(
    q: np.ndarray, qd: np.ndarray, params: RobotParams | None = None
) -> np.ndarray:
    """Time derivative of the flange Jacobian, dJ/dt = sum_k dJ/dq_k qd_k, shape (..., 3, 3),
    for q (..., 3) [rad] and qd (..., 3) [rad/s]; units m/(rad s)."""
    geometry = _geometry(params)
    lf, a2 = geometry.forearm_to_flange_m, geometry.upper_arm_m
    q1, s2, c2, s23, c23, radial, _ = _planar(q, geometry, lf)
    qd = np.asarray(qd, dtype=float)
    w1, w2, w23 = qd[..., 0], qd[..., 1], qd[..., 1] + qd[..., 2]
    c1, s1 = np.cos(q1), np.sin(q1)
    dr2, dr3 = a2 * c2 - lf * s23, -lf * s23
    radial_dot = dr2 * qd[..., 1] + dr3 * qd[..., 2]
    dr2_dot = -a2 * s2 * w2 - lf * c23 * w23
    dr3_dot = -lf * c23 * w23
    dz2_dot = -a2 * c2 * w2 + lf * s23 * w23
    dz3_dot = lf * s23 * w23
    jd = np.zeros(np.shape(q)[:-1] + (3, 3))
    jd[..., 0, 0] = -c1 * w1 * radial - s1 * radial_dot
    jd[..., 1, 0] = -s1 * w1 * radial + c1 * radial_dot
    jd[..., 0, 1] = -s1 * w1 * dr2 + c1 * dr2_dot
    jd[..., 1, 1] = c1 * w1 * dr2 + s1 * dr2_dot
    jd[..., 0, 2] = -s1 * w1 * dr3 + c1 * dr3_dot
    jd[..., 1, 2] = c1 * w1 * dr3 + s1 * dr3_dot
    jd[..., 2, 1] = dz2_dot
    jd[..., 2, 2] = dz3_dot
    return jd


def inverse_kinematics(p: np.ndarray, params: RobotParams | None = None) -> np.ndarray:
    """Joint angles [rad], shape (..., 3), that put the flange at p (..., 3) [m].

    Returns the branch the paper's circle uses: arm facing the point (|q1| <= pi/2 for
    points in front of axis 1) and elbow up (q3 in [-pi/2, pi/2]).

    Raises:
        ValueError: naming the first point that is out of reach or whose solution lies
            outside the joint limits.
    """
    params = params or _nominal()
    geometry = _geometry(params)
    p = np.asarray(p, dtype=float)
    if p.shape[-1:] != (3,):
        raise ValueError(f"p must have shape (..., 3), got {p.shape}")
    x, y, z = p[..., 0], p[..., 1], p[..., 2]
    a2, lf = geometry.upper_arm_m, geometry.forearm_to_flange_m
    q1 = np.arctan2(y, x)
    radial = np.hypot(x, y) - geometry.shoulder_offset_m
    height = z - geometry.shoulder_height_m
    # cos of the elbow's interior angle; |cos| > 1 means out of reach.
    cos_elbow = (radial**2 + height**2 - a2**2 - lf**2) / (2 * a2 * lf)
    unreachable = np.abs(cos_elbow) > 1 + 1e-12
    if np.any(unreachable):
        bad = p.reshape(-1, 3)[np.flatnonzero(unreachable)[0]]
        raise ValueError(
            f"point {np.round(bad, 6).tolist()} m is out of reach of the flange "
            f"(distance to axis 2 must be in [{abs(a2 - lf):.4f}, {a2 + lf:.4f}] m)"
        )
    q3 = np.arcsin(np.clip(-cos_elbow, -1.0, 1.0))
    along = a2 - lf * np.sin(q3)
    across = lf * np.cos(q3)
    q2 = np.arctan2(radial, height) - np.arctan2(across, along)
    q2 = (q2 + np.pi) % (2 * np.pi) - np.pi
    q = np.stack([q1, q2, q3], axis=-1)
    outside = np.any((q < params.q_min_rad) | (q > params.q_max_rad), axis=-1)
    if np.any(outside):
        first = np.flatnonzero(outside)[0]
        bad_p, bad_q = p.reshape(-1, 3)[first], q.reshape(-1, 3)[first]
        raise ValueError(
            f"point {np.round(bad_p, 6).tolist()} m needs q = {np.round(bad_q, 4).tolist()} rad, "
            f"outside the joint limits [{params.q_min_rad.tolist()}, {params.q_max_rad.tolist()}]"
        )
    return q
