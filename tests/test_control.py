"""Control layer: the MuJoCo estimator, the reference table, the laws and the orbital
re-design, each against an independent computation."""

import mujoco
import numpy as np
import pytest

from irb140_env.control import (
    CoulombViscous,
    ModelEstimator,
    PathReference,
    SimulatorFriction,
    TorqueLimiter,
    check_gains,
    computed_torque,
    make_friction,
    orbital,
    pd_plus,
)
from irb140_env.control.saturation import clip_torque
from irb140_env.planning import Circle, JointPath, SampledProfile, velocity_bound
from irb140_env.robot import Dynamics, RobotParams, build_model


def stand_in_profile(joint_path: JointPath, fraction: float = 0.7) -> SampledProfile:
    """A smooth, periodic profile: h = fraction × the bound, smoothed by a periodic
    moving average and sampled on 2001 knots (planner-independent)."""
    theta = np.linspace(-np.pi, np.pi, 2001)
    bound = velocity_bound(joint_path, theta[:-1])
    kernel = np.ones(101) / 101
    smooth = np.convolve(np.concatenate([bound[-50:], bound, bound[:50]]), kernel, "valid")
    speed = fraction * np.minimum(smooth, bound)
    return SampledProfile(joint_path, theta, np.append(speed, speed[0]), name="stand-in")


@pytest.fixture(scope="module")
def circle():
    return Circle()


@pytest.fixture(scope="module")
def profile(circle):
    return stand_in_profile(JointPath(circle))


@pytest.fixture(scope="module")
def reference(profile):
    return PathReference(profile)


def random_states(n, seed):
    rng = np.random.default_rng(seed)
    q = np.column_stack([rng.uniform(-3, 3, n), rng.uniform(-1.5, 1.9, n), rng.uniform(-4, 0.8, n)])
    return q, rng.uniform(-4, 4, (n, 3)), rng.uniform(-4, 4, (n, 3)), rng.uniform(-50, 50, (n, 3))


# ------------------------------------------------------------------------------ estimator
@pytest.mark.parametrize("payload_kg", [0.0, 6.0])
def test_estimator_equals_numpy_dynamics(payload_kg):
    params = RobotParams.nominal().with_payload(payload_kg, com_m=(0.01, -0.02, 0.05))
    estimator, dynamics = ModelEstimator(params), Dynamics(params)
    q, qd, w, qdd = random_states(25, 3)
    mass, coriolis = dynamics.mass_matrix(q), dynamics.coriolis_matrix(q, qd)
    gravity = dynamics.gravity(q)
    for i in range(len(q)):
        estimator.set_position(q[i])
        # Both sides are exact rigid-body algorithms: they agree to rounding. Torques are
        # ~1e2 N m, so 1e-10 leaves a 1e-12 relative margin above float64's 1e-16.
        np.testing.assert_allclose(estimator.mass_matrix(), mass[i], rtol=0, atol=1e-10)
        np.testing.assert_allclose(estimator.gravity(), gravity[i], rtol=0, atol=1e-10)
        np.testing.assert_allclose(
            estimator.mass_times(qdd[i]), mass[i] @ qdd[i], rtol=0, atol=1e-10
        )
        # Ĉ(q, q̇) w from the polarisation identity equals the Christoffel-form C times w.
        np.testing.assert_allclose(
            estimator.coriolis_times(qd[i], w[i]), coriolis[i] @ w[i], rtol=0, atol=1e-10
        )
        np.testing.assert_allclose(
            estimator.coriolis_matrix(qd[i]), coriolis[i], rtol=0, atol=1e-10
        )
        np.testing.assert_allclose(
            estimator.bias(qd[i]), coriolis[i] @ qd[i] + gravity[i], rtol=0, atol=1e-10
        )


def test_estimated_coriolis_makes_mdot_minus_2c_skew():
    dynamics, estimator = Dynamics(), ModelEstimator()
    q, qd, *_ = random_states(10, 4)
    for i in range(len(q)):
        mdot = np.einsum("kij,k->ij", dynamics.mass_matrix_derivatives(q[i]), qd[i])
        estimator.set_position(q[i])
        n = mdot - 2 * estimator.coriolis_matrix(qd[i])
        np.testing.assert_allclose(n + n.T, 0.0, atol=1e-10)


def test_estimator_friction_is_what_the_plant_feels():
    # Forward dynamics of the plant's own model with torque τ, then the estimator's
    # friction at the resulting (q, q̇, q̈): τ = M q̈ + C q̇ + G + friction, to rounding.
    model = build_model()
    data = mujoco.MjData(model)
    estimator = ModelEstimator()
    q, qd, _, _ = random_states(10, 5)
    rng = np.random.default_rng(6)
    for i in range(len(q)):
        data.qpos[:], data.qvel[:] = q[i], qd[i] * rng.choice([1.0, 1e-3])
        data.ctrl[:] = rng.uniform(-60, 60, 3)
        mujoco.mj_forward(model, data)
        friction = estimator.friction(data.qpos, data.qvel, data.qacc)
        estimator.set_position(data.qpos)
        rigid = estimator.mass_times(data.qacc) + estimator.bias(data.qvel)
        np.testing.assert_allclose(rigid + friction, data.actuator_force, atol=1e-8)


# ------------------------------------------------------------------------------ reference
def test_reference_table_matches_joint_path_and_profile(profile, reference):
    theta = np.random.default_rng(7).uniform(-np.pi, np.pi, 500)
    phi, dphi, ddphi = profile.joint_path.derivatives(theta)
    table = np.array([reference.path(t) for t in theta])
    # Quintic Hermite on Δ = 2π/4096: errors O(Δ⁶ Φ⁽⁶⁾), O(Δ⁵), O(Δ⁴) ≈ 1e-14, 1e-11,
    # 1e-8 for derivatives of order 10²-10³ (measured: 7e-15, 1.5e-11, 3e-8).
    np.testing.assert_allclose(table[:, 0], phi, rtol=0, atol=1e-12)
    np.testing.assert_allclose(table[:, 1], dphi, rtol=0, atol=1e-9)
    np.testing.assert_allclose(table[:, 2], ddphi, rtol=0, atol=1e-6)
    vectorised = reference.path_array(theta)
    for k in range(3):
        np.testing.assert_allclose(vectorised[k], table[:, k], rtol=0, atol=1e-12)
    for t in np.random.default_rng(8).uniform(0, 3 * profile.period_s, 50):
        state = reference.at_time(t)
        q, qd, qdd = profile.trajectory(np.array(t))
        assert state.theta == pytest.approx(float(profile.theta_at(np.array(t))), abs=1e-12)
        np.testing.assert_allclose(state.q, q, atol=1e-12)
        np.testing.assert_allclose(state.qd, qd, atol=1e-8)
        np.testing.assert_allclose(state.qdd, qdd, atol=1e-4)  # Φ″ error × h² ≈ 1e-6
        np.testing.assert_allclose(reference.velocity_at_time(t), state.qd, atol=1e-14)
        wrapped = (state.theta + np.pi) % (2 * np.pi) - np.pi
        assert reference.time_at_theta(wrapped) == pytest.approx(t % profile.period_s, abs=1e-9)


# ---------------------------------------------------------------------------- controllers
def test_pd_plus_on_the_trajectory_is_inverse_dynamics(reference):
    dynamics = Dynamics()
    for make in (pd_plus, computed_torque):
        controller = make(reference)
        for t in (0.0, 0.31, 0.77):
            r = reference.at_time(t)
            tau = controller.compute(r.q, r.qd, t, 250.0, 50.0)
            expected = dynamics.inverse_dynamics(r.q, r.qd, r.qdd)
            np.testing.assert_allclose(tau, expected, atol=1e-9)


@pytest.mark.parametrize("hold_s", [0.0, 0.004])
def test_orbital_equals_time_based_on_the_orbit(reference, hold_s):
    for make in (pd_plus, computed_torque):
        tracking = make(reference, friction=SimulatorFriction(), hold_s=hold_s)
        redesigned = orbital(tracking)
        assert redesigned.law is tracking.law and redesigned.estimator is tracking.estimator
        for t in (0.05, 0.4, 0.8):
            r = reference.at_time(t)
            # Without a hold: θ = Pr(FK(q*)) = θ*(t) to ~1e-12 rad, times ∂τ/∂θ ~ 1e3.
            # With one, both evaluate at the predicted mid-interval state, which leaves
            # the orbit by the extrapolation error (T/2)³/6 |q⃛| ~ 1e-6 rad; PD+ sees all
            # of it, the orbital law only its part across the path: ~Kp × 1e-6 N m.
            np.testing.assert_allclose(
                redesigned.compute(r.q, r.qd, t, 250.0, 50.0),
                tracking.compute(r.q, r.qd, t, 250.0, 50.0),
                atol=1e-6 if hold_s == 0 else 2e-3,
            )


def test_orbital_ignores_a_shift_along_the_orbit(reference):
    # A state that is on the orbit but 50 ms ahead of the clock: y = 0, ẏ = 0, so orbital
    # PD+ applies the pure feedforward of where it is; PD+ brakes it towards q*(t).
    tracking = pd_plus(reference)
    redesigned = orbital(tracking)
    t, ahead = 0.3, reference.at_time(0.35)
    feedforward = Dynamics().inverse_dynamics(ahead.q, ahead.qd, ahead.qdd)
    np.testing.assert_allclose(
        redesigned.compute(ahead.q, ahead.qd, t, 250.0, 50.0), feedforward, atol=1e-6
    )
    assert np.abs(redesigned.last_reference.q - ahead.q).max() < 1e-9
    difference = tracking.compute(ahead.q, ahead.qd, t, 250.0, 50.0) - feedforward
    assert np.abs(difference).max() > 10.0


def test_hold_compensation_returns_the_interval_mean(reference):
    # With hold T the inertial feed-forward uses the mean reference acceleration over
    # [t, t + T]: (q̇*(t + T) − q̇*(t)) / T.
    controller = pd_plus(reference, hold_s=0.004)
    r = reference.at_time(0.2)
    controller.compute(r.q, r.qd, 0.2, 0.0, 0.0)
    mean = (reference.at_time(0.204).qd - r.qd) / 0.004
    np.testing.assert_allclose(controller.last_reference.qdd, mean, atol=1e-9)
    np.testing.assert_allclose(controller.last_reference.q, reference.at_time(0.202).q, atol=1e-9)


def test_friction_models():
    static = CoulombViscous()
    params = RobotParams.nominal()
    estimator = ModelEstimator()
    r = type("R", (), {"qd": np.array([1.0, -1.0, 0.0]), "qdd": np.zeros(3)})()
    tau = static.torque(estimator, np.zeros(3), np.array([1.0, -1.0, 0.0]), r, 0.0)
    np.testing.assert_allclose(
        tau, params.coulomb_nm * [1, -1, 0] + params.viscous_nm_s_rad * [1, -1, 0]
    )
    assert make_friction("none") is None
    with pytest.raises(ValueError, match="unknown friction"):
        make_friction("magic")


# --------------------------------------------------------------------------- bad input
@pytest.mark.parametrize(
    "kp, kd, match",
    [(-1.0, 50.0, "kp"), (250.0, [1, -2, 3], "kd"), ([1, 2], 1.0, "kp"), (np.nan, 1.0, "kp")],
)
def test_bad_gains_raise(reference, kp, kd, match):
    r = reference.at_time(0.0)
    with pytest.raises(ValueError, match=match):
        pd_plus(reference).compute(r.q, r.qd, 0.0, kp, kd)
    with pytest.raises(ValueError, match=match):
        check_gains(kp, kd)


def test_gains_broadcast():
    kp, kd = check_gains(2.0, [1.0, 2.0, 3.0])
    np.testing.assert_array_equal(kp, [2, 2, 2])
    np.testing.assert_array_equal(kd, [1, 2, 3])


def test_torque_limiter_counts():
    limits = np.array([10.0, 20.0, 30.0])
    limiter = TorqueLimiter(limits)
    clipped = np.empty(3)
    saturated = bool(clip_torque(np.array([11.0, 0.0, -31.0]), limits, clipped))
    np.testing.assert_array_equal(clipped, [10.0, 0.0, -30.0])
    assert saturated and not clip_torque(np.zeros(3), limits, clipped)
    limiter.count(saturated)
    limiter.count(False)
    assert limiter.saturation_fraction == 0.5
    with pytest.raises(ValueError, match="tau_max_nm"):
        TorqueLimiter(np.array([1.0, -1.0, 1.0]))


def test_orbital_wraps_only_tracking_controllers(reference):
    with pytest.raises(ValueError, match="TrackingController"):
        orbital(orbital(pd_plus(reference)))
