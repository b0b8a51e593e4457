"""The closed loop on the MuJoCo plant: the acceptance figures of the control layer
(nominal accuracy, feed-forward alone, initial error, push), sensors, divergence and
metrics."""

import math

import numpy as np
import pytest

from irb140_env.control import make_controller, make_reference
from irb140_env.experiments import Experiment, make_scenario, run_experiment, simulate
from irb140_env.experiments.metrics import time_to_stay_below
from irb140_env.planning.paths import ClosedPath
from irb140_env.robot import RobotParams
from irb140_env.sim import ClosedLoop, LoopConfig, MeasurementConfig, Push


@pytest.fixture(scope="module")
def reference():
    return make_reference("topp")  # the time-optimal profile (~0.3 s to plan)


def frictionless() -> RobotParams:
    return RobotParams.nominal().replace(coulomb_nm=np.zeros(3), viscous_nm_s_rad=np.zeros(3))


# ----------------------------------------------------------------------- acceptance
@pytest.mark.parametrize("controller", ["pdplus", "orbital"])
def test_nominal_accuracy_with_control_at_the_physics_step(reference, controller):
    # Exact models (the simulator's own friction included), control period = physics
    # step = 1 ms, RK4 plant: what is left is the O(T²) error of the hold compensation
    # at the TOPP profile's acceleration jumps (measured 0.011 mm PD+, 0.008 mm orbital).
    loop = LoopConfig(control_period_s=0.001)
    metrics = run_experiment(Experiment(controller, "nominal", 2, loop=loop), reference).metrics
    assert metrics.stopped_reason is None
    assert metrics.path_error_max_mm < 0.05


@pytest.mark.parametrize("controller", ["pdplus", "orbital"])
def test_nominal_accuracy_at_the_4ms_hold(reference, controller):
    # Measured: 0.068 mm PD+, 0.076 mm orbital (the issue asks < 0.5 mm). Without the
    # hold compensation the same loop gives 7-10 mm (test below).
    metrics = run_experiment(Experiment(controller, "nominal", 2), reference).metrics
    assert metrics.path_error_max_mm < 0.5
    assert metrics.convergence_time_s == 0.0
    assert metrics.lap_period_s == pytest.approx(reference.period_s, rel=1e-3)
    assert metrics.torque_saturation == 0.0


def test_hold_compensation_is_what_makes_4ms_accurate(reference):
    plain = Experiment("pdplus", "nominal", 2, hold_compensation=False)
    assert run_experiment(plain, reference).metrics.path_error_max_mm > 2.0


@pytest.mark.parametrize(
    "plant, friction", [(RobotParams.nominal(), "simulator"), (frictionless(), "none")]
)
@pytest.mark.parametrize("controller", ["pdplus", "orbital"])
def test_feedforward_alone_stays_within_1mm_for_a_lap(reference, plant, friction, controller):
    # "Perfect estimates": the estimator has the plant's parameters, and its friction
    # compensation is the plant's own friction model (or the plant has none). With zero
    # gains nothing pulls the arm back, so the error is the integral of the feed-forward's
    # error: the O(T²) hold error, measured 0.06 mm (nominal) and 0.02 mm (frictionless).
    # A static Coulomb model of the same friction misses by 4-13 mm (module friction).
    ctrl = make_controller(controller, reference, 0.001, friction, estimator_params=plant)
    loop = ClosedLoop(ctrl, reference.joint_path.path, plant, LoopConfig(control_period_s=0.001))
    start = reference.at_time(0.0)
    result = simulate(loop, reference, start.q, start.qd, 1.0, 0.0, 0.0)
    assert result.stopped_reason is None
    assert result.log.path_error_mm.max() < 1.0


def test_initial_error_both_converge_orbital_faster(reference):
    # Paper gains, q(0) = q*(0) + ε₁, q̇(0) = 0. Measured: PD+ 1.14 s, orbital 1.01 s.
    times = {
        c: run_experiment(Experiment(c, "initial-error", 3), reference).metrics.convergence_time_s
        for c in ("pdplus", "orbital")
    }
    assert all(t is not None for t in times.values()), times
    assert times["orbital"] < times["pdplus"]


@pytest.mark.parametrize("controller", ["pdplus", "orbital"])
def test_push_returns_to_the_orbit(reference, controller):
    metrics = run_experiment(Experiment(controller, "push", 3), reference).metrics
    assert metrics.path_error_max_run_mm > 10.0  # the push did move the flange
    assert metrics.push_recovery_s is not None and metrics.push_recovery_s < 1.5


# --------------------------------------------------------------------- loop behaviour
def test_divergence_ends_with_a_reason_not_an_exception(reference):
    # Kp = 1e5 N m/rad without damping is unstable at a 4 ms hold.
    result = run_experiment(Experiment("orbital", "nominal", 3, kp=1e5, kd=0.0), reference)
    assert result.stopped_reason is not None and "path error" in result.stopped_reason
    assert result.metrics.stopped_reason == result.stopped_reason
    for value in result.metrics.to_dict().values():
        assert not (isinstance(value, float) and math.isnan(value))
    assert np.isfinite(result.log.q).all()


@pytest.mark.parametrize(
    "measurement",
    [
        MeasurementConfig(encoder_noise_rad=1e-5, velocity_filter_hz=200.0),
        MeasurementConfig(delay_steps=1),
    ],
)
def test_sensor_models_run_and_stay_close(reference, measurement):
    # Measured: ~3-5 mm with noise and a differentiated, filtered velocity (its lag of
    # T/2 + 1/(2π f_c) ≈ 2.8 ms costs Kd × q̈ × lag), ~1 mm with a compensated delay.
    result = run_experiment(
        Experiment("orbital", "nominal", 2, loop=LoopConfig(measurement=measurement)), reference
    )
    assert result.stopped_reason is None
    assert result.metrics.path_error_max_mm < 10.0


def test_residual_zero_is_no_residual_and_set_plant_equals_a_new_loop(reference):
    plant = RobotParams.nominal().with_link_scaled(3, mass_factor=1.1)
    start = reference.at_time(0.0)
    logs = []
    for variant in range(3):
        ctrl = make_controller("orbital", reference, 0.004)
        if variant == 2:
            loop = ClosedLoop(ctrl, reference.joint_path.path)
            loop.set_plant(plant)
        else:
            loop = ClosedLoop(ctrl, reference.joint_path.path, plant)
        loop.reset(start.q, start.qd)
        for _ in range(50):
            loop.step(250.0, 50.0, np.zeros(3) if variant == 1 else None)
        logs.append(loop.q)
    np.testing.assert_array_equal(logs[0], logs[1])
    np.testing.assert_allclose(logs[0], logs[2], atol=1e-12)


def test_log_shapes_and_theta(reference):
    result = run_experiment(Experiment("pdplus", "nominal", 1.5), reference)
    log = result.log
    n = log.steps
    assert log.q.shape == (n + 1, 3) and log.torque_nm.shape == (n, 3)
    assert log.time_s[-1] == pytest.approx(n * 0.004)
    assert log.theta[0] == pytest.approx(-np.pi, abs=1e-6)
    assert np.all(np.diff(log.theta) > 0)  # the flange keeps going round
    assert log.theta[-1] - log.theta[0] == pytest.approx(1.5 * 2 * np.pi, abs=0.05)


def test_push_force_is_applied_at_the_flange(reference):
    # A constant vertical force on a held arm, applied as xfrc_applied on link 3 with the
    # lever to the flange: the generalised force equals Jᵀ F at the flange.
    import mujoco

    from irb140_env.robot import jacobian

    push = Push(0.0, 1.0, (10.0, -20.0, 30.0))
    ctrl = make_controller("pdplus", reference)
    loop = ClosedLoop(ctrl, reference.joint_path.path, config=LoopConfig(push=push))
    q = np.array([0.1, 0.4, 0.5])
    loop.reset(q, np.zeros(3))
    loop._apply_push(push)
    mujoco.mj_forward(loop.model, loop.data)
    expected = jacobian(q).T @ np.array(push.force_n)
    np.testing.assert_allclose(
        loop.data.qfrc_applied + _xfrc_generalised(loop), expected, atol=1e-9
    )


def _xfrc_generalised(loop):
    import mujoco

    body = loop._link3
    result = np.zeros(3)
    data = loop.data
    mujoco.mj_applyFT(
        loop.model,
        data,
        data.xfrc_applied[body, :3].copy(),
        data.xfrc_applied[body, 3:].copy(),
        data.xipos[body].copy(),
        body,
        result,
    )
    return result


# ---------------------------------------------------------------------------- metrics
def test_time_to_stay_below():
    t = np.arange(6.0)
    assert time_to_stay_below(t, np.array([5, 0, 2, 0, 0, 0.0]), 1.0) == 3.0
    assert time_to_stay_below(t, np.zeros(6), 1.0) == 0.0
    assert time_to_stay_below(t, np.array([0, 0, 0, 0, 0, 2.0]), 1.0) is None
    assert time_to_stay_below(t, np.array([5, 0, 2, 0, 0, 0.0]), 1.0, after_s=4.0) == 4.0


# -------------------------------------------------------------------------- bad input
def test_bad_input_raises_value_error(reference):
    with pytest.raises(ValueError, match="controller"):
        make_controller("lqr", reference)
    with pytest.raises(ValueError, match="scenario"):
        make_scenario("earthquake", reference)
    with pytest.raises(ValueError, match="integer multiple"):
        LoopConfig(control_period_s=0.0025)
    with pytest.raises(ValueError, match="kp"):
        run_experiment(Experiment("orbital", "nominal", 1, kp=-1.0), reference)
    with pytest.raises(ValueError, match="delay_steps"):
        MeasurementConfig(delay_steps=3)


def test_non_finite_torque_stops_the_loop(reference):
    ctrl = make_controller("orbital", reference, 0.004)
    assert np.isnan(ctrl.compute(np.full(3, np.nan), np.zeros(3), 0.0, 250.0, 50.0)).all()
    loop = ClosedLoop(ctrl, reference.joint_path.path)
    start = reference.at_time(0.0)
    loop.reset(start.q, start.qd)
    assert loop.step(250.0, 50.0)
    assert not loop.step(250.0, 50.0, np.array([np.nan, 0.0, 0.0]))
    assert "non-finite controller torque" in loop.stopped_reason
    assert not loop.step(250.0, 50.0)  # stays stopped


class _NotACircle(ClosedPath):
    """The paper's circle behind the generic ClosedPath interface (not a `Circle`), so
    that the loop measures its path error in Python, not in the compiled period."""

    def __init__(self, circle):
        self.circle = circle

    def position(self, theta):
        return self.circle.position(theta)

    def derivative(self, theta):
        return self.circle.derivative(theta)

    def second_derivative(self, theta):
        return self.circle.second_derivative(theta)

    def project(self, p):
        return self.circle.project(p)

    def distance(self, p):
        return self.circle.distance(p)


def test_a_path_that_is_not_a_circle_gets_the_same_error_and_stop(reference):
    """The generic path's distance (numpy) against the compiled circle distance: the
    same path error to 1e-12 m on a lap, and the same path-error stop when it diverges."""
    start = reference.at_time(0.0)
    circle = reference.joint_path.path
    for kp, kd in ((250.0, 50.0), (1e5, 0.0)):  # the second is unstable (see above)
        errors, reasons = [], []
        for path in (circle, _NotACircle(circle)):
            loop = ClosedLoop(make_controller("orbital", reference, 0.004), path)
            loop.reset(start.q, start.qd)
            trace = []
            for _ in range(int(3 * reference.period_s / 0.004)):  # 3 laps
                if not loop.step(kp, kd):
                    break
                trace.append(loop.path_error_m)
            errors.append(np.array(trace))
            reasons.append(loop.stopped_reason)
        np.testing.assert_allclose(errors[0], errors[1], rtol=0, atol=1e-12)
        assert reasons[0] == reasons[1]
    assert reasons[0] is not None and "path error" in reasons[0]
