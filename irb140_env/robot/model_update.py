"""Another robot or state in a model compiled by `robot.model.build_model`, without
recompiling it: `apply_params` writes another `RobotParams`'s physical parameters into
it in place (the per-episode randomisation), `plant_state` gives the (qpos, qvel) of a
link state on either plant (the flexible plant's rotors at the static gear deflection)."""

from __future__ import annotations

import mujoco
import numpy as np

from .model import match_rotor_friction, principal_inertia
from .model_layout import JOINT_NAMES, plant_indices
from .params import RobotParams

__all__ = ["apply_params", "plant_state"]


def apply_params(
    model: mujoco.MjModel, params: RobotParams, data: mujoco.MjData | None = None
) -> None:
    """Write the physical parameters of `params` into a model compiled by `build_model`,
    in place: link inertials (payload included), joint limits, friction, damping,
    armature, torque limits, gravity and, on the flexible plant, the gear stiffness and
    damping. Kinematic dimensions are not changed: they are facts and must be the ones
    the model was built with.

    Args:
        model: model from `build_model` (either plant, any params with the same DH table).
        params: the parameters to write.
        data: optional MjData of the model, used to refresh derived constants.
    """
    if model.nv not in (3, 6) or model.nbody != 1 + model.nv:
        raise ValueError("apply_params needs a model built by irb140_env.robot.build_model")
    if not np.allclose(model.body_pos[1:4], params.link_origins_m, atol=1e-12):
        raise ValueError("params.link_origins_m differ from the model's: rebuild the model instead")
    index = plant_indices(model)
    for i, body in enumerate(params.body_inertials()):
        moments, iquat = principal_inertia(body)
        model.body_mass[i + 1] = body.mass_kg
        model.body_ipos[i + 1] = body.com_m
        model.body_iquat[i + 1] = iquat
        model.body_inertia[i + 1] = moments
    model.jnt_range[[model.joint(name).id for name in JOINT_NAMES]] = np.stack(
        [params.q_min_rad, params.q_max_rad], axis=1
    )
    model.dof_armature[index.drive_dof] = params.armature_kg_m2
    model.dof_damping[index.drive_dof] = params.viscous_nm_s_rad
    model.dof_frictionloss[index.drive_dof] = params.coulomb_nm
    if index.flexible:
        model.tendon_stiffness[index.gear_tendon] = params.gear_stiffness_nm_rad
        model.tendon_damping[index.gear_tendon] = params.gear_damping_nm_s_rad
    limits = np.stack([-params.tau_max_nm, params.tau_max_nm], axis=1)
    model.actuator_ctrlrange[:] = limits
    model.actuator_forcerange[:] = limits
    model.opt.gravity[:] = (0.0, 0.0, -params.gravity_m_s2)
    # Subtree masses, dof_invweight0 and friend depend on the inertials.
    scratch = data if data is not None else mujoco.MjData(model)
    qpos, qvel = scratch.qpos.copy(), scratch.qvel.copy()
    mujoco.mj_setConst(model, scratch)
    if index.flexible:
        match_rotor_friction(model, params, scratch)
    scratch.qpos[:], scratch.qvel[:] = qpos, qvel
    mujoco.mj_forward(model, scratch)


def plant_state(
    model: mujoco.MjModel,
    q: np.ndarray,
    qd: np.ndarray,
    qdd: np.ndarray | None = None,
    data: mujoco.MjData | None = None,
) -> tuple[np.ndarray, np.ndarray]:
    """(qpos (nq,), qvel (nv,)) of a model from `build_model` with the links at (q, q̇).

    Rigid plant: (q, q̇). Flexible plant: each rotor at its link angle plus the static gear
    deflection that carries the link's own inverse dynamics,
    θ_m = q + τ_link / K with τ_link = M_link(q) q̈ + C(q, q̇) q̇ + G(q) (MuJoCo's inverse
    dynamics of the links, no armature, no friction), and θ̇_m = q̇: a start on the
    orbit does not set the gear ringing (it rings by the neglected d/dt (τ / K) only).

    Args:
        q, qd: link angles [rad] and velocities [rad/s], (3,).
        qdd: link accelerations [rad/s²], (3,) (None: zero).
        data: scratch MjData of `model` (overwritten; a fresh one if None).
    """
    q = np.asarray(q, dtype=float)
    qd = np.asarray(qd, dtype=float)
    index = plant_indices(model)
    if not index.flexible:
        return q.copy(), qd.copy()
    scratch = data if data is not None else mujoco.MjData(model)
    mujoco.mj_resetData(model, scratch)
    pairs = ((index.link_qpos, index.link_dof), (index.drive_qpos, index.drive_dof))
    for qpos_at, qvel_at in pairs:
        scratch.qpos[qpos_at] = q
        scratch.qvel[qvel_at] = qd
        scratch.qacc[qvel_at] = 0.0 if qdd is None else np.asarray(qdd, dtype=float)
    # No deflection and no relative speed: the gear carries nothing yet, and the link
    # dofs' inverse-dynamics force is what the gear spring must supply.
    mujoco.mj_inverse(model, scratch)
    torque = scratch.qfrc_inverse[index.link_dof].copy()
    qpos, qvel = scratch.qpos.copy(), scratch.qvel.copy()
    qpos[index.drive_qpos] = q + torque / model.tendon_stiffness[index.gear_tendon]
    return qpos, qvel
