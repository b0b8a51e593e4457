"""The dynamics of eq. (3) are linear in the inertial parameters of each body: the
regressor of link 3 (forearm, wrist and payload lumped), for adaptive control and
identification.

With π = (m, m cx, m cy, m cz, Ixx, Iyy, Izz, Ixy, Ixz, Iyz) the link-3 body's mass, first
moment and inertia about the link-3 frame origin (joint 3) in link-3 axes,

    M(q) a + C(q, q̇) v + G(q) = Y(q, q̇, v, a) π + (the same terms of links 1 and 2),

with C in Christoffel form (so that Slotine-Li's Y(q, q̇, q̇_r, q̈_r) uses the C whose
Ṁ − 2C is skew). Each column is built in closed form from the body's kinetic energy
½ m |v_o|² + v_o · (ω × R h) + ½ ωᵀ R I_o Rᵀ ω and potential energy −g · (m o + R h); the
Christoffel symbols need ∂M/∂q, taken by complex-step differentiation, which is exact
to rounding (no subtraction).
"""

from __future__ import annotations

import numpy as np

from .dynamics import Dynamics, _cross, _skew
from .inertials import LinkInertial
from .params import RobotParams

__all__ = ["LINK3_PARAMETER_NAMES", "link3_parameters", "link3_inertial", "Link3Regressor"]

LINK3_PARAMETER_NAMES = (
    "m_kg",
    "mcx_kg_m",
    "mcy_kg_m",
    "mcz_kg_m",
    "Ixx_kg_m2",
    "Iyy_kg_m2",
    "Izz_kg_m2",
    "Ixy_kg_m2",
    "Ixz_kg_m2",
    "Iyz_kg_m2",
)
_COMPLEX_STEP = 1e-30
_I3 = np.eye(3)
# Symmetric basis matrices of the six inertia parameters, in LINK3_PARAMETER_NAMES order.
_INERTIA_BASIS = np.zeros((6, 3, 3))
for _n, (_i, _j) in enumerate(((0, 0), (1, 1), (2, 2), (0, 1), (0, 2), (1, 2))):
    _INERTIA_BASIS[_n, _i, _j] = _INERTIA_BASIS[_n, _j, _i] = 1.0


def link3_parameters(params: RobotParams) -> np.ndarray:
    """π of the simulated link 3 (payload included), shape (10,) [kg, kg m, kg m^2]."""
    body = params.link3_with_payload()
    c = body.com_m
    inertia_origin = body.inertia_kg_m2 + body.mass_kg * (c @ c * _I3 - np.outer(c, c))
    i = inertia_origin
    return np.array(
        [body.mass_kg, *(body.mass_kg * c), i[0, 0], i[1, 1], i[2, 2], i[0, 1], i[0, 2], i[1, 2]]
    )


def link3_inertial(pi: np.ndarray) -> LinkInertial:
    """The rigid body of a parameter vector π, shape (10,) (ValueError if not physical)."""
    pi = np.asarray(pi, dtype=float)
    if pi.shape != (10,) or not np.isfinite(pi).all() or pi[0] <= 0:
        raise ValueError(f"pi must be 10 finite numbers with a positive mass, got {pi!r}")
    c = pi[1:4] / pi[0]
    inertia_origin = np.einsum("n,nij->ij", pi[4:], _INERTIA_BASIS)
    return LinkInertial(pi[0], c, inertia_origin - pi[0] * (c @ c * _I3 - np.outer(c, c)))


class Link3Regressor:
    """Y(q, q̇, v, a) of link 3 for the kinematics of `params` (nominal if None).

    Only the kinematic dimensions and gravity of `params` are used: the regressor does
    not depend on any inertial parameter.
    """

    def __init__(self, params: RobotParams | None = None) -> None:
        self._kinematics = Dynamics(params or RobotParams.nominal())
        self._gravity = self._kinematics._gravity

    def _terms(self, q: np.ndarray):
        """Per-parameter mass matrices (..., 10, 3, 3) and gravity torques (..., 10, 3)."""
        rotations, z, origins, _ = self._kinematics._bodies(q)
        rot3, o3 = rotations[..., 2, :, :], origins[..., 2, :]
        # Jacobians of the link-3 origin (joint 3 passes through it) and of its rotation.
        jo = np.stack(
            [_cross(z[..., j, :], o3 - origins[..., j, :]) for j in range(3)], axis=-1
        )  # (..., 3 xyz, 3 joints)
        jw = np.swapaxes(z, -1, -2)  # (..., 3 xyz, 3 joints)
        jot, jwt = np.swapaxes(jo, -1, -2), np.swapaxes(jw, -1, -2)
        batch = z.shape[:-2]
        mass = np.empty(batch + (10, 3, 3), dtype=np.result_type(z, float))
        gravity = np.empty(batch + (10, 3), dtype=mass.dtype)
        mass[..., 0, :, :] = jot @ jo
        gravity[..., 0, :] = -jot @ self._gravity
        for axis in range(3):
            moment = rot3[..., :, axis]  # R e_axis: a unit first moment in world axes
            skew = _skew(moment)
            mass[..., 1 + axis, :, :] = jwt @ skew @ jo - jot @ skew @ jw
            gravity[..., 1 + axis, :] = -(
                np.stack([_cross(z[..., j, :], moment) for j in range(3)], axis=-2) @ self._gravity
            )
        world_basis = (
            rot3[..., None, :, :] @ _INERTIA_BASIS @ np.swapaxes(rot3, -1, -2)[..., None, :, :]
        )
        mass[..., 4:, :, :] = jwt[..., None, :, :] @ world_basis @ jw[..., None, :, :]
        gravity[..., 4:, :] = 0.0
        return mass, gravity

    def __call__(self, q: np.ndarray, qd: np.ndarray, v: np.ndarray, a: np.ndarray) -> np.ndarray:
        """Y with Y π = M(q) a + C(q, q̇) v + G(q) of link 3, shape (..., 3, 10).

        Args:
            q, qd: joint positions [rad] and velocities [rad/s], (..., 3).
            v, a: the velocity [rad/s] and acceleration [rad/s^2] the terms act on, (..., 3)
                (v = q̇, a = q̈ gives the inverse dynamics).
        """
        q = np.asarray(q, dtype=float)
        qd, v, a = (np.asarray(x, dtype=float) for x in (qd, v, a))
        # One call on q and its three complex steps; dM[..., l, n, i, j] = ∂M^(n)_ij / ∂q_l.
        steps = np.concatenate([np.zeros((1, 3)), _I3]) * (1j * _COMPLEX_STEP)
        mass_all, gravity_all = self._terms(q[..., None, :] + steps)
        mass, gravity = mass_all[..., 0, :, :, :].real, gravity_all[..., 0, :, :].real
        dm = mass_all[..., 1:, :, :, :].imag / _COMPLEX_STEP
        # (C v)_i = Σ_jk Γ_ijk v_j q̇_k, Γ_ijk = ½ (∂_k M_ij + ∂_j M_ik − ∂_i M_jk).
        coriolis = 0.5 * (
            np.einsum("...knij,...j,...k->...ni", dm, v, qd)
            + np.einsum("...jnik,...j,...k->...ni", dm, v, qd)
            - np.einsum("...injk,...j,...k->...ni", dm, v, qd)
        )
        inertial = np.einsum("...nij,...j->...ni", mass, a)
        return np.swapaxes(inertial + coriolis + gravity, -1, -2)
