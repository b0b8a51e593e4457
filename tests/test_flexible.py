"""The flexible-joint controllers (`control.flexible`): the feed-forward solves Spong's
model exactly, and on the nominal flexible robot each controller shows its textbook
property against PD+ (whose rigid model ignores the gear's deflection)."""

from __future__ import annotations

import math

import numpy as np
import pytest

from irb140_env.control.factory import CONTROLLER_OPTIONS, make_controller
from irb140_env.control.flexible_trajectory import flexible_trajectory
from irb140_env.control.reference import PathReference, make_reference
from irb140_env.envs.feasibility import TORQUE_MARGIN, robot_feasibility, slowest_reference
from irb140_env.envs.speed import scaled_profile
from irb140_env.experiments.scenarios import Experiment, run_experiment
from irb140_env.planning.paths import Circle
from irb140_env.robot.dynamics import Dynamics
from irb140_env.robot.kinematics import forward_kinematics, jacobian
from irb140_env.robot.params import RobotParams
from irb140_env.sim.loop_config import LoopConfig
from irb140_env.sim.measurement import MeasurementConfig

NOMINAL = RobotParams.nominal()


@pytest.fixture(scope="module")
def reference():
    return make_reference("topp", NOMINAL)


def test_the_full_feed_forward_solves_the_link_and_motor_equations(reference):
    traj = flexible_trajectory(reference, NOMINAL, order="full")
    # Link equation: the gear transmits the torque the link's inverse dynamics needs.
    links = NOMINAL.replace(armature_kg_m2=np.zeros(3))
    needed = Dynamics(links).inverse_dynamics(traj.link_q, traj.link_qd, traj.link_qdd)
    deflection = traj.motor_q - traj.link_q
    gear = NOMINAL.gear_stiffness_nm_rad * deflection + NOMINAL.gear_damping_nm_s_rad * (
        traj.motor_qd - traj.link_qd
    )
    # Spectral derivatives of a band-limited periodic signal are exact to rounding; the
    # gear torques are ~100 N m, so 1e-6 N m is ~1e-8 relative.
    np.testing.assert_allclose(gear, needed, atol=1e-6)
    # The motor's derivatives are those of its angle: central differences of θ̇_d approach
    # the spectral θ̈_d at second order (error dt² θ⁗ / 6, θ⁗ ~ Δθ̈ / σ² ~ 1e7 rad/s⁴ at
    # the profile's switches): halving dt divides the gap by ~4.
    gaps = []
    for samples in (4096, 8192):
        fine = flexible_trajectory(reference, NOMINAL, order="full", samples=samples)
        dt = fine.time_s[1]
        central = (np.roll(fine.motor_qd, -1, 0) - np.roll(fine.motor_qd, 1, 0)) / (2 * dt)
        gaps.append(np.abs(central - fine.motor_qdd).max())
    assert gaps[1] < 0.3 * gaps[0]
    assert gaps[1] < 1e-3 * np.abs(traj.motor_qdd).max()
    # Motor equation: u_ff = J θ̈_d + τ_L (friction is compensated separately).
    np.testing.assert_allclose(
        traj.motor_torque_nm, NOMINAL.armature_kg_m2 * traj.motor_qdd + needed, atol=1e-6
    )


def test_the_smoothed_reference_stays_on_the_circle_and_keeps_the_lap(reference):
    traj = flexible_trajectory(reference, NOMINAL, order="full", smoothing_s=0.003)
    circle = Circle()
    flange = forward_kinematics(traj.link_q, NOMINAL)
    radius = np.hypot(flange[:, 0] - circle.center_m[0], flange[:, 1] - circle.center_m[1])
    # Only the timing is rounded: q_d = Φ(θ_s) is on the path to the IK's rounding.
    assert np.abs(radius - circle.radius_m).max() < 1e-9
    assert np.abs(flange[:, 2] - circle.center_m[2]).max() < 1e-9
    # The rounded timing law keeps the period and never runs backwards.
    assert traj.time_s.size * traj.time_s[1] == pytest.approx(reference.period_s, rel=1e-12)
    assert (np.diff(traj.theta_plan) > 0).all()


def test_the_static_order_is_the_deflection_of_the_link_torque(reference):
    traj = flexible_trajectory(reference, NOMINAL, order="static", smoothing_s=0.0)
    np.testing.assert_allclose(
        (traj.motor_q - traj.link_q) * NOMINAL.gear_stiffness_nm_rad, traj.gear_torque_nm
    )
    np.testing.assert_array_equal(traj.motor_qd, traj.link_qd)


def _flexible_run(controller, reference, kp, kd, *, speed_scale=1.0, laps=2.0):
    ref = reference
    if speed_scale != 1.0:
        ref = PathReference(scaled_profile(reference.profile, speed_scale), reference.segments)
    loop = LoopConfig(
        plant="flexible",
        speed_limits=False,
        measurement=MeasurementConfig(encoder_quantization=False),
    )
    experiment = Experiment(controller=controller, laps=laps, kp=kp, kd=kd, loop=loop)
    return run_experiment(experiment, ref).metrics.path_error_rms_mm


def test_deflection_compensation_removes_the_static_link_error_under_gravity(reference):
    # At 5 % of the planned speed the motion is quasi-static: PD+ on the motor (rigid
    # model: its gravity feed-forward holds the motor, not the link) leaves the link
    # short by the gear's deflection G / K; the deflection-compensated reference makes
    # the link itself settle on the path.
    start = reference.at_theta(-math.pi).q
    sag_m = np.linalg.norm(
        jacobian(start, NOMINAL)
        @ (Dynamics(NOMINAL).gravity(start) / NOMINAL.gear_stiffness_nm_rad)
    )
    assert sag_m > 4e-4  # ~0.6 mm at the flange: what is to be removed
    pdplus = _flexible_run("pdplus", reference, 1000.0, 10.0, speed_scale=0.05, laps=1.05)
    deflection = _flexible_run("deflection", reference, 1000.0, 10.0, speed_scale=0.05, laps=1.05)
    assert pdplus > 0.5 * 1e3 * sag_m
    # What remains is friction against a soft PD and the dynamic terms at 0.25 % of the
    # full-speed inertial torques: two orders of magnitude below the sag (0.007 mm measured).
    assert deflection < 0.05


def test_spong_feed_forward_tracks_the_nominal_robot_at_full_speed(reference):
    # Soft feedback (Kp 100 N m/rad, Kd 2 N m s/rad) leaves the feed-forward to do the
    # work. Measured over the second lap: PD+ 1.42 mm, deflection compensation 0.74 mm (it
    # misses the deflection's own dynamics, δ̈ ≈ τ̈_L / K), Spong 0.24 mm. The bound is
    # half of ABB's ISO path accuracy (0.67 mm).
    errors = {
        name: _flexible_run(name, reference, 100.0, 2.0)
        for name in ("pdplus", "deflection", "spong")
    }
    assert errors["spong"] < 0.35
    assert errors["spong"] < 0.5 * errors["deflection"]
    assert errors["deflection"] < 0.75 * errors["pdplus"]


def test_the_flexible_controllers_check_their_options(reference):
    assert "smoothing_s" in CONTROLLER_OPTIONS["spong"] and "ki" in CONTROLLER_OPTIONS["spong"]
    with pytest.raises(ValueError, match="smoothing_s must be in"):
        make_controller("spong", reference, options={"smoothing_s": 1.0})
    with pytest.raises(ValueError, match="needs a smooth reference"):
        make_controller("spong", reference, options={"smoothing_s": 0.0})
    with pytest.raises(ValueError, match="unknown controller_options"):
        make_controller("deflection", reference, options={"gamma": 1.0})
    # ki 0 (the default) is PD: no integral state; ki > 0 adds one on q̂ − θ_d.
    assert make_controller("spong", reference).state.integral is None
    assert make_controller("orbital-spong", reference, options={"ki": 5.0}).state.integral


def test_the_oracle_row_uses_its_own_model(reference):
    controller = make_controller("spong", reference)
    state = controller.state.resized(2)
    heavy = NOMINAL.with_link_scaled(3, mass_factor=1.1)
    state.set_robot_params(1, heavy)
    theta = np.array([0.3, 0.3])
    rows = state.lookup(theta)
    nominal_row = controller.state.lookup(theta[:1])[0]
    np.testing.assert_array_equal(rows[0], nominal_row)
    assert np.abs(rows[1, 6:9] - nominal_row[6:9]).max() > 0.5  # a heavier forearm: more torque


def test_the_time_optimal_lap_leaves_the_drives_no_speed_margin(reference):
    # The plan runs joints 1 and 3 at their speed limits; the motors must also carry the
    # gear's deflection rate, so at the plan's own speed the nominal robot's motor needs
    # more than the drive's limit, and at the slowest lap the score allows (0.99) it
    # fits, with its feed-forward torque inside 90 % of τ_max (~0.89 on joint 2).
    at_plan = robot_feasibility(NOMINAL, reference)
    assert not at_plan.feasible and at_plan.speed_ratio.max() > 1.0
    slowest = robot_feasibility(NOMINAL, slowest_reference(reference))
    assert slowest.feasible
    assert 0.8 < slowest.torque_ratio.max() <= TORQUE_MARGIN
    # A 6 kg payload (ABB's rating) needs more than τ_max on this lap, planned unloaded.
    loaded = NOMINAL.with_payload(6.0, np.array([0.0, 0.0, 0.05]))
    assert robot_feasibility(loaded, slowest_reference(reference)).torque_ratio.max() > 1.0


def test_the_adaptive_feed_forward_learns_an_unknown_forearm_mass(reference):
    # Link 3 is 10 % heavier than the model: Spong's feed-forward misses its torques
    # and excites the gear modes (8.7 mm measured over laps 2-6); estimating the payload
    # and link masses online from the feedback torque removes most of it (2.2 mm). The
    # five directions are not separately identifiable along one path (the estimate
    # spreads over link 2, link 3 and the payload), so the test asks for the torque
    # model, not the parameters: the error must fall below 0.4 of the non-adaptive.
    loop = LoopConfig(
        plant="flexible",
        speed_limits=False,
        measurement=MeasurementConfig(encoder_quantization=False),
    )
    errors, estimates = {}, {}
    for name in ("spong", "spong-adaptive"):
        experiment = Experiment(
            controller=name,
            scenario="link3-mass",
            variation=0.1,
            laps=6,
            kp=1000.0,
            kd=10.0,
            loop=loop,
        )
        result = run_experiment(experiment, reference)
        errors[name] = result.metrics.path_error_rms_mm
        estimates[name] = result.controller_state
    assert errors["spong-adaptive"] < 0.4 * errors["spong"]
    assert estimates["spong-adaptive"]["link3_mass_estimate"] > 0.2  # heavier, in 10 % units
    assert not estimates["spong"]  # no estimate without adaptation
