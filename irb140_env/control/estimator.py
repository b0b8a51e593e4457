"""The controller's model of the arm: M̂, Ĉ, Ĝ (and the flange position) from MuJoCo.

The estimates are evaluated on a private MuJoCo model of the *estimator's* parameters
(the nominal robot unless told otherwise), never on the plant. MuJoCo's recursive
algorithms are exact rigid-body dynamics (the same as `robot.Dynamics`, to rounding) and
about a hundred times faster than the numpy implementation on one state, which is what
the 4 ms control loop needs.

Method, for a position q set by `set_position`:

- M̂(q) v: `mj_mulM` on the composite-rigid-body inertia (armature included).
- Ĝ(q): the bias force `mj_rne` at zero velocity.
- c(q, v) = C(q, v) v: the bias at velocity v minus Ĝ.
- Ĉ(q, q̇) w in Christoffel form: C_ij(q, q̇) = Σ_k Γ_ijk q̇_k with Γ symmetric in (j, k),
  so c(q, a + b) − c(q, a − b) = 4 Σ_jk Γ_ijk a_k b_j = 4 C(q, a) b. Hence
  Ĉ(q, q̇) w = ¼ [bias(q, q̇ + w) − bias(q, q̇ − w)] (gravity cancels). This is the form
  PD+ needs (Ṁ − 2C skew-symmetric), obtained without ever forming C.
"""

from __future__ import annotations

import mujoco
import numpy as np

from ..robot.model import build_model
from ..robot.params import RobotParams

__all__ = ["ModelEstimator"]


class ModelEstimator:
    """M̂, Ĉ, Ĝ of eq. (3) for one parameter set, on a private MuJoCo model.

    Usage: `set_position(q)` once per control step, then any of the products below at
    that q. All vectors are (3,) float arrays [rad, rad/s, rad/s², N m]; results are
    fresh arrays unless an `out` array is given.

    Args:
        params: the parameters the controller believes in (nominal if None).
    """

    def __init__(self, params: RobotParams | None = None) -> None:
        self.params = params or RobotParams.nominal()
        self.model = build_model(self.params)
        self.data = mujoco.MjData(self.model)
        self._flange_site = self.model.site("flange").id
        self._gravity = np.zeros(3)
        self._scratch = np.zeros(3)
        self._plus = np.zeros(3)
        self._minus = np.zeros(3)

    # ------------------------------------------------------------------------ position
    def set_position(self, q: np.ndarray) -> None:
        """Evaluate everything that depends on q alone (kinematics, inertia, Ĝ)."""
        data = self.data
        data.qpos[:] = q
        data.qvel[:] = 0.0
        mujoco.mj_kinematics(self.model, data)
        mujoco.mj_comPos(self.model, data)
        mujoco.mj_crb(self.model, data)
        mujoco.mj_comVel(self.model, data)
        mujoco.mj_rne(self.model, data, 0, self._gravity)

    @property
    def flange_position(self) -> np.ndarray:
        """Flange position at the current q [m], shape (3,) (a view: copy to keep it)."""
        return self.data.site_xpos[self._flange_site]

    # ------------------------------------------------------------------------ products
    def gravity(self) -> np.ndarray:
        """Ĝ(q) [N m], shape (3,) (a copy)."""
        return self._gravity.copy()

    @property
    def gravity_nm(self) -> np.ndarray:
        """Ĝ(q) [N m], shape (3,), without a copy (do not modify)."""
        return self._gravity

    def mass_times(self, vector: np.ndarray, out: np.ndarray | None = None) -> np.ndarray:
        """M̂(q) v [N m] for v [rad/s²], shape (3,)."""
        out = np.empty(3) if out is None else out
        mujoco.mj_mulM(self.model, self.data, out, np.ascontiguousarray(vector, dtype=float))
        return out

    def bias(self, qd: np.ndarray, out: np.ndarray | None = None) -> np.ndarray:
        """Ĉ(q, q̇) q̇ + Ĝ(q) [N m], shape (3,)."""
        out = np.empty(3) if out is None else out
        self.data.qvel[:] = qd
        mujoco.mj_comVel(self.model, self.data)
        mujoco.mj_rne(self.model, self.data, 0, out)
        return out

    def coriolis_times(
        self, qd: np.ndarray, vector: np.ndarray, out: np.ndarray | None = None
    ) -> np.ndarray:
        """Ĉ(q, q̇) w [N m] in Christoffel form, for q̇ [rad/s] and w [rad/s], shape (3,)."""
        out = np.empty(3) if out is None else out
        qd = np.asarray(qd, dtype=float)
        vector = np.asarray(vector, dtype=float)
        self.bias(qd + vector, self._plus)
        self.bias(qd - vector, self._minus)
        np.subtract(self._plus, self._minus, out=out)
        out *= 0.25
        return out

    def friction(self, q: np.ndarray, qd: np.ndarray, qdd: np.ndarray) -> np.ndarray:
        """The joint friction torque the model's joints need overcoming [N m], (3,): the
        force that MuJoCo's inverse dynamics adds to M q̈ + C q̇ + G to move at (q, q̇, q̈),
        i.e. −(passive damping + frictionloss constraint force). Moves the estimator to
        q: call `set_position` again before using the other products."""
        damping, constraint = self.friction_parts(q, qd, qdd)
        return damping + constraint

    def friction_parts(
        self, q: np.ndarray, qd: np.ndarray, qdd: np.ndarray
    ) -> tuple[np.ndarray, np.ndarray]:
        """`friction` split into (viscous damping, Coulomb frictionloss) [N m], each (3,)
        (the second also holds joint-limit forces, if a limit is reached)."""
        data = self.data
        data.qpos[:] = q
        data.qvel[:] = qd
        data.qacc[:] = qdd
        mujoco.mj_inverse(self.model, data)
        return -data.qfrc_passive, -data.qfrc_constraint

    def mass_matrix(self) -> np.ndarray:
        """M̂(q) [kg m²], shape (3, 3), armature included."""
        full = np.zeros((3, 3))
        mujoco.mj_fullM(self.model, self.data, full)
        return full

    def coriolis_matrix(self, qd: np.ndarray) -> np.ndarray:
        """Ĉ(q, q̇) [kg m²/s], shape (3, 3), column by column from `coriolis_times`."""
        return np.column_stack([self.coriolis_times(qd, e) for e in np.eye(3)])
