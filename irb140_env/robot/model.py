"""MuJoCo model of the IRB 140 axes 1-3, built from `RobotParams` with `mujoco.MjSpec`.

The model is generated, never kept as XML, so it cannot drift from the parameters.
Bodies `link1..link3` carry the link inertials (the payload lumped into link 3), hinge
joints `q1..q3` use ABB's signs and zero pose, motors `tau1..tau3` apply joint torque
limited to `tau_max_nm`, and the site `flange` marks the flange. Geometry is visual only
(no contacts). `apply_params` writes another `RobotParams` into a compiled model in
place, which is how per-episode randomisation avoids recompiling.
"""

from __future__ import annotations

import mujoco
import numpy as np

from .params import LinkInertial, RobotParams

__all__ = ["build_model", "apply_params", "principal_inertia", "JOINT_NAMES", "DEFAULT_TIMESTEP_S"]

JOINT_NAMES = ("q1", "q2", "q3")
BODY_NAMES = ("link1", "link2", "link3")
DEFAULT_TIMESTEP_S = 0.001
_AXES = ((0.0, 0.0, 1.0), (0.0, 1.0, 0.0), (0.0, 1.0, 0.0))
_ORANGE = (0.95, 0.45, 0.1, 1.0)
_GREY = (0.35, 0.35, 0.38, 1.0)


def principal_inertia(body: LinkInertial) -> tuple[np.ndarray, np.ndarray]:
    """Principal moments (3,) [kg m^2] and the quaternion (w, x, y, z) of the principal
    axes in the body frame, as MuJoCo stores them (`body_inertia`, `body_iquat`)."""
    moments, axes = np.linalg.eigh(body.inertia_kg_m2)
    if np.linalg.det(axes) < 0:
        axes[:, 0] *= -1
    quat = np.empty(4)
    mujoco.mju_mat2Quat(quat, axes.flatten())
    return moments, quat


def _validate_timestep(timestep_s: float) -> None:
    if not (np.isfinite(timestep_s) and 0 < timestep_s <= 0.001):
        raise ValueError(f"timestep_s must be in (0, 0.001] s, got {timestep_s}")


def build_model(
    params: RobotParams | None = None,
    timestep_s: float = DEFAULT_TIMESTEP_S,
    integrator: str = "implicitfast",
) -> mujoco.MjModel:
    """Compile the arm for `params` (nominal if None).

    Args:
        params: robot parameters.
        timestep_s: physics step [s], in (0, 0.001].
        integrator: "implicitfast" (default: implicit in the joint damping, stable at
            1 ms), "rk4" or "euler".

    Returns:
        The compiled `mujoco.MjModel` (3 dof, 3 actuators, site "flange").
    """
    params = params or RobotParams.nominal()
    _validate_timestep(timestep_s)
    integrators = {
        "implicitfast": mujoco.mjtIntegrator.mjINT_IMPLICITFAST,
        "rk4": mujoco.mjtIntegrator.mjINT_RK4,
        "euler": mujoco.mjtIntegrator.mjINT_EULER,
    }
    if integrator not in integrators:
        raise ValueError(f"unknown integrator {integrator!r}; choose from {sorted(integrators)}")

    spec = mujoco.MjSpec()
    spec.modelname = "irb140_axes123"
    spec.compiler.degree = False  # every angle here is in radians
    spec.compiler.inertiafromgeom = mujoco.mjtInertiaFromGeom.mjINERTIAFROMGEOM_FALSE
    spec.option.timestep = timestep_s
    spec.option.integrator = integrators[integrator]
    spec.option.gravity = (0.0, 0.0, -params.gravity_m_s2)

    world = spec.worldbody
    world.add_light(pos=(0.5, -1.5, 2.5), dir=(0.0, 0.6, -1.0))
    world.add_geom(
        type=mujoco.mjtGeom.mjGEOM_PLANE,
        size=(1.5, 1.5, 0.05),
        rgba=(0.85, 0.85, 0.8, 1),
        contype=0,
        conaffinity=0,
    )
    world.add_geom(  # the fixed base
        type=mujoco.mjtGeom.mjGEOM_CYLINDER,
        pos=(0, 0, 0.08),
        size=(0.15, 0.08, 0),
        rgba=_GREY,
        contype=0,
        conaffinity=0,
    )

    parent = world
    bodies = params.body_inertials()
    for i in range(3):
        moments, iquat = principal_inertia(bodies[i])
        body = parent.add_body(
            name=BODY_NAMES[i],
            pos=params.link_origins_m[i],
            mass=bodies[i].mass_kg,
            ipos=bodies[i].com_m,
            iquat=iquat,
            inertia=moments,
        )
        body.explicitinertial = True
        body.add_joint(
            name=JOINT_NAMES[i],
            type=mujoco.mjtJoint.mjJNT_HINGE,
            axis=_AXES[i],
            range=(params.q_min_rad[i], params.q_max_rad[i]),
            limited=mujoco.mjtLimited.mjLIMITED_TRUE,
            armature=params.armature_kg_m2[i],
            damping=params.viscous_nm_s_rad[i],
            frictionloss=params.coulomb_nm[i],
        )
        parent = body

    link1, link2, link3 = (spec.body(name) for name in BODY_NAMES)
    shoulder = params.link_origins_m[1]
    _capsule(link1, (0, 0, 0.16), (0, 0, shoulder[2] - 0.06), 0.11, _ORANGE)
    _capsule(link1, (0, 0, shoulder[2]), shoulder + (0, -0.03, 0), 0.09, _ORANGE)
    elbow = params.link_origins_m[2]
    _capsule(link2, (0, 0, 0), elbow, 0.07, _ORANGE)
    flange = params.flange_m
    wrist = flange - (params.dh[5, 1], 0.0, 0.0)
    _capsule(link3, (0, 0.0, 0), (wrist[0], flange[1], 0), 0.06, _ORANGE)
    _capsule(link3, (wrist[0], flange[1], 0), flange, 0.035, _GREY)
    link3.add_site(name="flange", pos=flange, size=(0.01, 0, 0), rgba=(0.1, 0.6, 0.9, 1))

    for i in range(3):
        actuator = spec.add_actuator(
            name=f"tau{i + 1}",
            target=JOINT_NAMES[i],
            trntype=mujoco.mjtTrn.mjTRN_JOINT,
        )
        actuator.set_to_motor()
        actuator.ctrllimited = mujoco.mjtLimited.mjLIMITED_TRUE
        actuator.ctrlrange = (-params.tau_max_nm[i], params.tau_max_nm[i])
        actuator.forcelimited = mujoco.mjtLimited.mjLIMITED_TRUE
        actuator.forcerange = (-params.tau_max_nm[i], params.tau_max_nm[i])
    return spec.compile()


def _capsule(body, start, end, radius: float, rgba) -> None:
    body.add_geom(
        type=mujoco.mjtGeom.mjGEOM_CAPSULE,
        fromto=(*start, *end),
        size=(radius, 0, 0),
        rgba=rgba,
        contype=0,
        conaffinity=0,
        mass=0,
    )


def apply_params(
    model: mujoco.MjModel, params: RobotParams, data: mujoco.MjData | None = None
) -> None:
    """Write the physical parameters of `params` into a model compiled by `build_model`,
    in place: link inertials (payload included), joint limits, friction, damping,
    armature, torque limits and gravity. Kinematic dimensions are not changed: they are
    facts and must be the ones the model was built with.

    Args:
        model: model from `build_model` (any params with the same DH table).
        params: the parameters to write.
        data: optional MjData of the model, used to refresh derived constants.
    """
    if model.nv != 3 or model.nbody != 4:
        raise ValueError("apply_params needs a model built by irb140_env.robot.build_model")
    if not np.allclose(model.body_pos[1:4], params.link_origins_m, atol=1e-12):
        raise ValueError("params.link_origins_m differ from the model's: rebuild the model instead")
    for i, body in enumerate(params.body_inertials()):
        moments, iquat = principal_inertia(body)
        model.body_mass[i + 1] = body.mass_kg
        model.body_ipos[i + 1] = body.com_m
        model.body_iquat[i + 1] = iquat
        model.body_inertia[i + 1] = moments
    model.jnt_range[:] = np.stack([params.q_min_rad, params.q_max_rad], axis=1)
    model.dof_armature[:] = params.armature_kg_m2
    model.dof_damping[:] = params.viscous_nm_s_rad
    model.dof_frictionloss[:] = params.coulomb_nm
    limits = np.stack([-params.tau_max_nm, params.tau_max_nm], axis=1)
    model.actuator_ctrlrange[:] = limits
    model.actuator_forcerange[:] = limits
    model.opt.gravity[:] = (0.0, 0.0, -params.gravity_m_s2)
    # Subtree masses, dof_invweight0 and friend depend on the inertials.
    scratch = data if data is not None else mujoco.MjData(model)
    qpos, qvel = scratch.qpos.copy(), scratch.qvel.copy()
    mujoco.mj_setConst(model, scratch)
    scratch.qpos[:], scratch.qvel[:] = qpos, qvel
    mujoco.mj_forward(model, scratch)
