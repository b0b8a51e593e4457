"""The flexible-joint plant of the robot layer: two-mass physics, the rigid limit, energy,
in-place parameter updates and bad parameters."""

import mujoco
import numpy as np
import pytest

from irb140_env.robot import Dynamics, RobotParams, apply_params, build_model
from irb140_env.robot.model_layout import plant_indices
from irb140_env.robot.model_update import plant_state

POSE = np.array([0.1, 0.4249, 0.5985])  # on the paper's circle at theta = -pi (elbow up)


def _frictionless(params: RobotParams) -> RobotParams:
    return params.replace(
        coulomb_nm=np.zeros(3), viscous_nm_s_rad=np.zeros(3), gear_damping_nm_s_rad=np.zeros(3)
    )


def _oscillation_hz(signal: np.ndarray, dt_s: float) -> float:
    """Mean frequency from the upward zero crossings (linear interpolation between samples)."""
    s = signal - signal.mean()
    up = np.flatnonzero((s[:-1] < 0) & (s[1:] >= 0))
    times = (up + s[up] / (s[up] - s[up + 1])) * dt_s
    return (len(times) - 1) / (times[-1] - times[0])


@pytest.mark.parametrize("axis", [0, 1, 2])
def test_locked_small_oscillation_matches_the_two_mass_formula(axis):
    params = _frictionless(RobotParams.nominal()).replace(gravity_m_s2=0.0)
    model = build_model(params, integrator="rk4", plant="flexible")
    index = plant_indices(model)
    # Lock every other link and rotor: an inertia 1e9 times the arm's does not move.
    others = [d for d in range(6) if d not in (index.link_dof[axis], index.drive_dof[axis])]
    model.dof_armature[others] = 1e9
    data = mujoco.MjData(model)
    data.qpos[index.link_qpos] = POSE
    data.qpos[index.drive_qpos] = POSE
    data.qpos[index.drive_qpos[axis]] += 1e-4  # a small gear deflection [rad]
    steps = 1000
    deflection = np.empty(steps)
    for k in range(steps):  # 1 s at 1 ms: 15-70 periods
        mujoco.mj_step(model, data)
        deflection[k] = data.qpos[index.link_qpos[axis]] - data.qpos[index.drive_qpos[axis]]
    link_inertia = Dynamics(params.replace(armature_kg_m2=np.zeros(3))).mass_matrix(POSE)
    j_link, j_rotor = link_inertia[axis, axis], params.armature_kg_m2[axis]
    stiffness = params.gear_stiffness_nm_rad[axis]
    expected_hz = np.sqrt(stiffness * (1 / j_rotor + 1 / j_link)) / (2 * np.pi)
    assert _oscillation_hz(deflection, model.opt.timestep) == pytest.approx(expected_hz, rel=0.02)


def test_free_flexible_motion_conserves_energy():
    params = _frictionless(RobotParams.nominal())
    model = build_model(params, integrator="rk4", plant="flexible")
    model.opt.disableflags |= mujoco.mjtDisableBit.mjDSBL_LIMIT  # a limit stop is a collision
    index = plant_indices(model)
    data = mujoco.MjData(model)
    data.qpos[index.link_qpos] = [0.2, 0.3, -0.4]
    data.qpos[index.drive_qpos] = [0.2, 0.3, -0.4] + np.array([2e-3, -1e-3, 3e-3])
    data.qvel[index.link_dof] = [1.5, -1.0, 2.0]
    data.qvel[index.drive_dof] = [1.4, -0.9, 2.2]
    links = Dynamics(params.replace(armature_kg_m2=np.zeros(3)))

    def energy():
        q, qd = data.qpos[index.link_qpos], data.qvel[index.link_dof]
        rotor_qd = data.qvel[index.drive_dof]
        deflection = q - data.qpos[index.drive_qpos]
        kinetic = links.kinetic_energy(q, qd) + 0.5 * params.armature_kg_m2 @ rotor_qd**2
        spring = 0.5 * params.gear_stiffness_nm_rad @ deflection**2
        return kinetic + links.potential_energy(q) + spring

    start = energy()
    mujoco.mj_forward(model, data)
    mujoco.mj_step(model, data, nstep=2000)  # 2 s at 1 ms
    swing = 2 * links._mass.sum() * 9.81 * 0.8  # scale of energy exchanged with gravity
    assert abs(energy() - start) < 1e-3 * swing
    assert abs(energy() - start) < 1e-3 * abs(start)


def test_stiff_flexible_plant_is_the_rigid_plant():
    """With the gear stiffness x 1e4 the links follow the rigid plant's trajectory to the
    static gear deflection tau / K (below 1e-6 rad here) plus a fast ripple, Coulomb
    friction included from rest: the rotors' soft friction constraint has the rigid
    plant's regulariser (`build_model`), so its stick-slip law is the same (measured
    1.2e-7 rad apart; 1.1e-3 rad with MuJoCo's default impedance on the rotors)."""
    nominal = RobotParams.nominal()
    stiff = nominal.replace(gear_stiffness_nm_rad=nominal.gear_stiffness_nm_rad * 1e4)
    timestep_s = 2e-5  # the stiff gear mode is at ~7 kHz: RK4 needs omega dt < 2.8
    rigid = build_model(nominal, timestep_s=timestep_s, integrator="rk4")
    flexible = build_model(stiff, timestep_s=timestep_s, integrator="rk4", plant="flexible")
    index = plant_indices(flexible)
    rigid_data, flexible_data = mujoco.MjData(rigid), mujoco.MjData(flexible)
    rigid_data.qpos[:] = POSE
    flexible_data.qpos[:] = plant_state(flexible, POSE, np.zeros(3))[0]
    hold = Dynamics(nominal).gravity(POSE)
    worst = 0.0
    for k in range(int(0.25 / timestep_s)):  # stays clear of the joint limits
        torque = hold + np.array([30.0, -40.0, 8.0]) * np.sin(2 * np.pi * 3 * k * timestep_s)
        rigid_data.ctrl[:] = flexible_data.ctrl[:] = torque
        mujoco.mj_step(rigid, rigid_data)
        mujoco.mj_step(flexible, flexible_data)
        gap = np.abs(flexible_data.qpos[index.link_qpos] - rigid_data.qpos).max()
        worst = max(worst, gap)
    moved = np.abs(rigid_data.qpos - POSE).max()
    assert moved > 0.01  # the test drives the arm for real
    assert worst < 1e-5


def test_apply_params_on_the_flexible_plant_equals_a_fresh_build():
    nominal = RobotParams.nominal()
    other = nominal.with_link_scaled(3, 1.1, 0.9).replace(
        coulomb_nm=np.array([1.0, 2.0, 3.0]),
        viscous_nm_s_rad=np.array([0.5, 1.0, 1.5]),
        armature_kg_m2=np.array([0.1, 0.2, 0.3]),
        gear_stiffness_nm_rad=np.array([3e4, 4e4, 1e4]),
        gear_damping_nm_s_rad=np.array([10.0, 20.0, 5.0]),
    )
    model = build_model(nominal, plant="flexible")
    fresh = build_model(other, plant="flexible")
    apply_params(model, other)
    for name in (
        "body_mass",
        "body_inertia",
        "dof_armature",
        "dof_damping",
        "dof_frictionloss",
        "tendon_stiffness",
        "tendon_damping",
        "jnt_range",
        "actuator_forcerange",
        "dof_invweight0",
    ):
        np.testing.assert_allclose(
            getattr(model, name), getattr(fresh, name), rtol=1e-12, atol=1e-14, err_msg=name
        )


def test_flexible_plant_layout():
    params = RobotParams.nominal()
    model = build_model(params, plant="flexible")
    index = plant_indices(model)
    assert model.nq == model.nv == 6 and model.nu == 3 and index.flexible
    # The motors drive the rotors, which carry the armature and the friction.
    np.testing.assert_array_equal(model.actuator_trnid[:, 0], index.drive_dof)
    np.testing.assert_array_equal(model.dof_armature[index.drive_dof], params.armature_kg_m2)
    np.testing.assert_array_equal(model.dof_frictionloss[index.link_dof], 0.0)
    np.testing.assert_array_equal(model.tendon_stiffness, params.gear_stiffness_nm_rad)
    np.testing.assert_allclose(
        params.rotor_inertia_kg_m2 * params.gear_ratio**2, params.armature_kg_m2
    )
    np.testing.assert_allclose(params.motor_speed_limit_rad_s, params.qd_max_rad_s * 100)
    rigid = plant_indices(build_model(params))
    assert not rigid.flexible and list(rigid.drive_dof) == [0, 1, 2]


@pytest.mark.parametrize(
    ("changes", "name"),
    [
        ({"gear_stiffness_nm_rad": np.array([-1.0, 1e4, 1e4])}, "gear_stiffness_nm_rad"),
        ({"gear_ratio": np.array([0.0, 100.0, 100.0])}, "gear_ratio"),
        ({"gear_damping_nm_s_rad": np.array([1.0, -1.0, 1.0])}, "gear_damping_nm_s_rad"),
        ({"encoder_resolution_bits": 7}, "encoder_resolution_bits"),
        ({"encoder_resolution_bits": 16.5}, "encoder_resolution_bits"),
    ],
)
def test_bad_flexible_parameters_are_refused(changes, name):
    with pytest.raises(ValueError, match=name):
        RobotParams.nominal().replace(**changes)


def test_unknown_plant_is_refused():
    with pytest.raises(ValueError, match="plant"):
        build_model(plant="soft")
