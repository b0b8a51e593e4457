"""MuJoCo model of the IRB 140 axes 1-3, built from `RobotParams` with `mujoco.MjSpec`.

The model is generated, never kept as XML, so it cannot drift from the parameters.
Bodies `link1..link3` carry the link inertials (the payload lumped into link 3), hinge
joints `q1..q3` use ABB's signs and zero pose, motors `tau1..tau3` apply joint torque
limited to `tau_max_nm`, and the site `flange` marks the flange. Geometry is visual only
(no contacts). `robot.model_update.apply_params` writes another `RobotParams` into a
compiled model in place, which is how per-episode randomisation avoids recompiling.

Two plants share the links and their joints `q1..q3`:

- `plant="rigid"` (the paper's reproduction): the motor drives the link joint directly;
  armature (reflected rotor inertia) and friction sit on the link joint.
- `plant="flexible"`: each axis is motor + gearbox + link, the two-mass (Spong) model.
  A rotor hinge `m1..m3` (angle in link units, theta_m = q_motor / N) carries the
  armature, the friction and the motor `tau1..tau3`; a fixed tendon `gear1..gear3` of
  length q_link - theta_m with the gear stiffness and damping couples it to the link.
  MuJoCo integrates the spring and damper as part of the multibody dynamics, so the RK4
  plant stays one consistent ODE. The rotor bodies are massless apart from the armature
  (the gyroscopic coupling of the rotors is neglected, as in Spong's model), so with
  infinite stiffness the flexible plant is the rigid one.

`robot.model_layout.plant_indices(model)` gives where the link and rotor angles sit in
`qpos` / `qvel`.
"""

from __future__ import annotations

import mujoco
import numpy as np

from .inertials import LinkInertial
from .model_layout import BODY_NAMES, GEAR_NAMES, JOINT_NAMES, ROTOR_NAMES, plant_indices
from .params import RobotParams

__all__ = [
    "DEFAULT_TIMESTEP_S",
    "INTEGRATORS",
    "MAX_TIMESTEP_S",
    "PLANTS",
    "build_model",
    "check_integrator",
    "match_rotor_friction",
    "principal_inertia",
]

PLANTS = ("rigid", "flexible")
# The rotors are point-like: their inertia about the axis is the armature (in link units);
# MuJoCo needs a positive body mass and inertia, negligible against the links'.
_ROTOR_MASS_KG = 1e-6
_ROTOR_INERTIA_KG_M2 = 1e-9
DEFAULT_TIMESTEP_S = 0.001
MAX_TIMESTEP_S = 0.004
"""Longest physics step a plant may take [s]: one default control period."""
INTEGRATORS = {
    "rk4": mujoco.mjtIntegrator.mjINT_RK4,
    "implicitfast": mujoco.mjtIntegrator.mjINT_IMPLICITFAST,
    "implicit": mujoco.mjtIntegrator.mjINT_IMPLICIT,
    "euler": mujoco.mjtIntegrator.mjINT_EULER,
}
"""The MuJoCo integrators a plant may use, by name (`mjModel.opt.integrator`)."""
SOLVER_TOLERANCE = 1e-12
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
    if not (np.isfinite(timestep_s) and 0 < timestep_s <= MAX_TIMESTEP_S):
        raise ValueError(f"timestep_s must be in (0, {MAX_TIMESTEP_S}] s, got {timestep_s}")


def check_integrator(integrator: str) -> str:
    """`integrator` if it names one of `INTEGRATORS`; else a ValueError naming it and the
    allowed ones."""
    if not isinstance(integrator, str) or integrator not in INTEGRATORS:
        raise ValueError(f"unknown integrator {integrator!r}; choose from {sorted(INTEGRATORS)}")
    return integrator


def build_model(
    params: RobotParams | None = None,
    timestep_s: float = DEFAULT_TIMESTEP_S,
    integrator: str = "implicitfast",
    plant: str = "rigid",
) -> mujoco.MjModel:
    """Compile the arm for `params` (nominal if None).

    Args:
        params: robot parameters.
        timestep_s: physics step [s], in (0, MAX_TIMESTEP_S].
        integrator: one of `INTEGRATORS`: "implicitfast" (default: implicit in the
            joint and tendon damping, stable at 1 ms), "implicit" (also implicit in the
            Coriolis and centrifugal forces), "rk4" or "euler".
        plant: "rigid" (3 dof) or "flexible" (6 dof: links and rotors, see the module
            docstring).

    Returns:
        The compiled `mujoco.MjModel` (3 actuators, site "flange").
    """
    params = params or RobotParams.nominal()
    _validate_timestep(timestep_s)
    if plant not in PLANTS:
        raise ValueError(f"unknown plant {plant!r}; choose from {list(PLANTS)}")
    flexible = plant == "flexible"
    check_integrator(integrator)

    spec = mujoco.MjSpec()
    spec.modelname = "irb140_axes123"
    spec.compiler.degree = False  # every angle here is in radians
    spec.compiler.inertiafromgeom = mujoco.mjtInertiaFromGeom.mjINERTIAFROMGEOM_FALSE
    spec.option.timestep = timestep_s
    spec.option.integrator = INTEGRATORS[integrator]
    spec.option.gravity = (0.0, 0.0, -params.gravity_m_s2)
    # No geom collides (contype 0), so collision detection is skipped outright. The
    # constraint solver (the joints' frictionloss) runs to rounding from a cold start:
    # a step then depends on the state and torque alone, not on the warm start a
    # previous step left in MjData (a period is reproducible from the state, whichever
    # MjData ran it). At the default tolerance (1e-8) the warm start moved a 300-step
    # trajectory by up to 1.5e-6 rad.
    spec.option.disableflags |= (
        mujoco.mjtDisableBit.mjDSBL_CONTACT | mujoco.mjtDisableBit.mjDSBL_WARMSTART
    )
    spec.option.tolerance = SOLVER_TOLERANCE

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
            **({} if flexible else _drive_side(params, i)),
        )
        if flexible:
            # The motor sits in the previous link (the base for axis 1), on the joint axis.
            rotor = parent.add_body(
                name=f"rotor{i + 1}",
                pos=params.link_origins_m[i],
                mass=_ROTOR_MASS_KG,
                inertia=(_ROTOR_INERTIA_KG_M2,) * 3,
            )
            rotor.explicitinertial = True
            rotor.add_joint(
                name=ROTOR_NAMES[i],
                type=mujoco.mjtJoint.mjJNT_HINGE,
                axis=_AXES[i],
                **_drive_side(params, i),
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
        if flexible:
            gear = spec.add_tendon(
                name=GEAR_NAMES[i],
                stiffness=params.gear_stiffness_nm_rad[i],
                damping=params.gear_damping_nm_s_rad[i],
                springlength=(0.0, 0.0),
            )
            gear.wrap_joint(JOINT_NAMES[i], 1.0)
            gear.wrap_joint(ROTOR_NAMES[i], -1.0)
        actuator = spec.add_actuator(
            name=f"tau{i + 1}",
            target=ROTOR_NAMES[i] if flexible else JOINT_NAMES[i],
            trntype=mujoco.mjtTrn.mjTRN_JOINT,
        )
        actuator.set_to_motor()
        actuator.ctrllimited = mujoco.mjtLimited.mjLIMITED_TRUE
        actuator.ctrlrange = (-params.tau_max_nm[i], params.tau_max_nm[i])
        actuator.forcelimited = mujoco.mjtLimited.mjLIMITED_TRUE
        actuator.forcerange = (-params.tau_max_nm[i], params.tau_max_nm[i])
    model = spec.compile()
    if flexible:
        match_rotor_friction(model, params, mujoco.MjData(model))
    return model


def _drive_side(params: RobotParams, i: int) -> dict:
    """Armature and friction of axis i, on whichever joint the motor drives."""
    return {
        "armature": params.armature_kg_m2[i],
        "damping": params.viscous_nm_s_rad[i],
        "frictionloss": params.coulomb_nm[i],
    }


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


def match_rotor_friction(model: mujoco.MjModel, params: RobotParams, data: mujoco.MjData) -> None:
    """Give the rotors' Coulomb friction the rigid plant's soft-constraint law.

    MuJoCo's `frictionloss` is a soft constraint whose force, as inverse dynamics
    computes it, is clip(−(q̈ + b q̇) / R, ±F_c) with b = 2 / (d_max timeconst) and
    R = (1 − d₀) / d₀ · dof_invweight0: R scales with the inverse inertia of the dof it
    sits on at qpos0. On the light rotor (0.3 kg m²) that regulariser is ~10× the rigid
    plant's (whole arm + armature), so the same F_c sticks and slips differently (1 mrad
    apart after 0.25 s with K × 1e4). Choosing the rotor's impedance d₀ so that its R
    equals the rigid plant's makes the friction law identical, function of the rotor's
    own q̈ and q̇, and the K -> inf limit the rigid plant friction included (measured:
    1.1e-3 -> 1.2e-7 rad). The rigid plant's dof_invweight0 = diag(M⁻¹) at qpos0 of the
    links plus armature, taken from this model's link block.
    """
    index = plant_indices(model)
    data.qpos[:] = model.qpos0
    mujoco.mj_forward(model, data)
    full = np.zeros((model.nv, model.nv))
    mujoco.mj_fullM(model, data, full)
    links = full[np.ix_(index.link_dof, index.link_dof)] + np.diag(params.armature_kg_m2)
    rigid_invweight = np.diag(np.linalg.inv(links))
    d0 = model.dof_solimp[index.link_dof, 0]  # the default impedance, as the rigid plant's
    ratio = (1 - d0) / d0 * rigid_invweight / model.dof_invweight0[index.drive_dof]
    model.dof_solimp[index.drive_dof, 0] = 1.0 / (1.0 + ratio)
