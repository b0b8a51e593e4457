"""The MuJoCo model against the kinematics, and the numpy dynamics against MuJoCo."""

import mujoco
import numpy as np
import pytest

from irb140_env.robot import Dynamics, RobotParams, apply_params, build_model, forward_kinematics


def states(n, seed):
    rng = np.random.default_rng(seed)
    q = np.column_stack([rng.uniform(-3, 3, n), rng.uniform(-1.5, 1.9, n), rng.uniform(-4, 0.8, n)])
    return q, rng.uniform(-4, 4, size=(n, 3))


def mujoco_terms(model, q, qd):
    data = mujoco.MjData(model)
    data.qpos[:], data.qvel[:] = q, qd
    mujoco.mj_forward(model, data)
    mass = np.zeros((3, 3))
    mujoco.mj_fullM(model, data, mass)
    return mass, data.qfrc_bias.copy(), data.site_xpos[0].copy()


def test_flange_site_equals_dh_flange():
    model = build_model()
    for q, qd in zip(*states(100, 0), strict=True):
        _, _, flange = mujoco_terms(model, q, qd)
        assert np.linalg.norm(flange - forward_kinematics(q)) < 1e-6


@pytest.mark.parametrize("payload_kg", [0.0, 6.0])
def test_mass_matrix_and_bias_equal_mujoco(payload_kg):
    params = RobotParams.nominal().with_payload(payload_kg, com_m=(0.01, -0.02, 0.05))
    model, dynamics = build_model(params), Dynamics(params)
    q, qd = states(30, 1)
    mass, bias = dynamics.mass_matrix(q), dynamics.bias(q, qd)
    for i in range(len(q)):
        mj_mass, mj_bias, _ = mujoco_terms(model, q[i], qd[i])
        # Both are exact rigid-body algorithms: agreement to rounding (~1e-12 of ~10 N m).
        np.testing.assert_allclose(mass[i], mj_mass, atol=1e-10)
        np.testing.assert_allclose(bias[i], mj_bias, atol=1e-9)
    np.testing.assert_allclose(mass, np.swapaxes(mass, -1, -2), atol=1e-14)
    assert np.all(np.linalg.eigvalsh(mass) > 0)


def test_mdot_minus_2c_is_skew_symmetric():
    dynamics = Dynamics()
    q, qd = states(50, 2)
    step = 1e-6
    mdot = (dynamics.mass_matrix(q + step * qd) - dynamics.mass_matrix(q - step * qd)) / (2 * step)
    skew = mdot - 2 * dynamics.coriolis_matrix(q, qd)
    # Finite-difference error of Mdot: ~ step^2 |M'''| |qd|^3 plus rounding 1e-16/step.
    np.testing.assert_allclose(skew, -np.swapaxes(skew, -1, -2), atol=1e-7)
    assert np.abs(skew).max() > 1e-3  # not trivially zero


def test_christoffel_symbols_match_their_definition():
    dynamics = Dynamics()
    q, _ = states(5, 3)
    step = 1e-6
    dm = np.stack(
        [
            (dynamics.mass_matrix(q + step * e) - dynamics.mass_matrix(q - step * e)) / (2 * step)
            for e in np.eye(3)
        ],
        axis=1,
    )  # [b, k, i, j]
    gamma = np.zeros((len(q), 3, 3, 3))
    for i in range(3):
        for j in range(3):
            for k in range(3):
                gamma[:, i, j, k] = 0.5 * (dm[:, k, i, j] + dm[:, j, i, k] - dm[:, i, j, k])
    np.testing.assert_allclose(dynamics.christoffel(q), gamma, atol=1e-7)


def test_gravity_torque_at_stretched_pose_by_hand():
    # q = (0, pi/2, -pi/2): upper arm and forearm horizontal, pointing forward (+x).
    # Torque about axis 2 = g * sum(m * horizontal lever from axis 2); negative because
    # the motor must lift the arm backwards (positive q2 tilts forward).
    g = 9.81
    m2, lever2 = 15.99, 0.1983  # link 2: its COM lies 0.1983 m up the upper arm
    # Links 3..6 (masses) with COM levers along the forearm from axis 3 (x in link-3 frame):
    m36 = np.array([16.9793, 3.7398, 0.3039, 0.0549])
    x36 = np.array([0.0196, 0.239 + 0.0726, 0.380 - 0.0014, 0.445 - 0.013])
    upper_arm = 0.360
    g2 = -g * (m2 * lever2 + np.sum(m36 * (upper_arm + x36)))
    g3 = -g * np.sum(m36 * x36)
    torque = Dynamics().gravity(np.array([0.0, np.pi / 2, -np.pi / 2]))
    np.testing.assert_allclose(torque, [0.0, g2, g3], atol=1e-9)
    assert g2 == pytest.approx(-121.6, abs=0.1)
    # A 6 kg payload at the flange, 0.805 m in front of axis 2: about 170 N m (docs/facts.md).
    loaded = Dynamics(RobotParams.nominal().with_payload(6.0)).gravity(
        np.array([0, np.pi / 2, -np.pi / 2])
    )
    assert loaded[1] == pytest.approx(g2 - g * 6.0 * (upper_arm + 0.445), abs=1e-9)


def test_free_motion_conserves_energy():
    params = RobotParams.nominal().replace(
        coulomb_nm=np.zeros(3), viscous_nm_s_rad=np.zeros(3), armature_kg_m2=np.zeros(3)
    )
    model = build_model(params, integrator="rk4")
    model.opt.disableflags |= mujoco.mjtDisableBit.mjDSBL_LIMIT  # a limit stop is a collision
    data = mujoco.MjData(model)
    data.qpos[:] = [0.2, 0.3, -0.4]
    data.qvel[:] = [1.5, -1.0, 2.0]
    dynamics = Dynamics(params)

    def energy():
        return dynamics.kinetic_energy(data.qpos, data.qvel) + dynamics.potential_energy(data.qpos)

    start = energy()
    mujoco.mj_forward(model, data)
    mujoco.mj_step(model, data, nstep=2000)  # 2 s at 1 ms
    swing = 2 * dynamics._mass.sum() * 9.81 * 0.8  # scale of energy exchanged with gravity
    assert abs(energy() - start) < 1e-3 * swing
    assert abs(energy() - start) < 1e-3 * abs(start)


def test_apply_params_equals_a_fresh_build():
    nominal = RobotParams.nominal()
    other = (
        nominal.with_link_scaled(3, 1.1, 0.9)
        .with_link_scaled(2, 0.8, 1.2)
        .with_payload(4.0, (0.0, 0.01, 0.08))
        .replace(
            coulomb_nm=np.array([1.0, 2.0, 3.0]),
            armature_kg_m2=np.array([0.1, 0.2, 0.3]),
            tau_max_nm=np.array([200.0, 300.0, 100.0]),
        )
    )
    model, fresh = build_model(nominal), build_model(other)
    apply_params(model, other)
    for name in (
        "body_mass",
        "body_ipos",
        "body_iquat",
        "body_inertia",
        "body_subtreemass",
        "dof_armature",
        "dof_damping",
        "dof_frictionloss",
        "actuator_ctrlrange",
        "actuator_forcerange",
        "jnt_range",
        "dof_invweight0",
        "body_invweight0",
    ):
        np.testing.assert_allclose(
            getattr(model, name), getattr(fresh, name), rtol=1e-12, atol=1e-14, err_msg=name
        )
    for q, qd in zip(*states(10, 5), strict=True):
        for a, b in zip(mujoco_terms(model, q, qd), mujoco_terms(fresh, q, qd), strict=True):
            np.testing.assert_allclose(a, b, atol=1e-12)


def test_model_limits_and_step():
    params = RobotParams.nominal()
    model = build_model(params)
    assert model.opt.timestep <= 1e-3 and model.nu == 3 and model.nv == 3
    np.testing.assert_array_equal(model.actuator_forcerange[:, 1], params.tau_max_nm)
    np.testing.assert_array_equal(model.dof_frictionloss, params.coulomb_nm)
    # Radians, not MjSpec's default degrees.
    np.testing.assert_allclose(
        model.jnt_range, np.column_stack([params.q_min_rad, params.q_max_rad])
    )
    with pytest.raises(ValueError, match="timestep_s"):
        build_model(timestep_s=0.005)  # above MAX_TIMESTEP_S (4 ms)
    with pytest.raises(ValueError, match="integrator"):
        build_model(integrator="verlet")
