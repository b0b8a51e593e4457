"""Planners on the paper's circle and on two others: periods, feasibility, optimality."""

import numpy as np
import pytest
import toppra

from irb140_env.planning import (
    Circle,
    JointPath,
    SampledProfile,
    bezier_profile,
    feasibility_report,
    plan,
    topp_on_grid,
    transcription_profile,
    velocity_bound,
)
from irb140_env.planning.toppra_problem import _ToppraPath

PAPER = JointPath(Circle())
OTHERS = [JointPath(Circle(0.15, (0.6, 0.1, 0.45))), JointPath(Circle(0.1, (0.5, -0.2, 0.6)))]


@pytest.fixture(scope="module")
def profiles():
    return {
        "velocity-bound": plan("velocity-bound", PAPER),
        "bezier": plan("bezier", PAPER),
        "topp-velocity": plan("topp", PAPER, "velocity"),
        "topp": plan("topp", PAPER),
        "topp-6kg": plan("topp", PAPER, payload_kg=6.0),
    }


def test_velocity_bound_period_is_the_physical_limit(profiles):
    # docs/facts.md, "Task facts": integrating 1/bound over the lap gives 0.8265 s.
    assert profiles["velocity-bound"].period_s == pytest.approx(0.8265, rel=2e-3)


def test_bezier_is_periodic_fast_and_below_the_bound(profiles):
    bezier = profiles["bezier"]
    assert 0.83 <= bezier.period_s <= 0.95
    report = feasibility_report(bezier)
    assert report.max_velocity_ratio <= 1.0  # below the bound on the 10x resampling
    c = bezier.control_points
    assert (
        c.size == 11
        and c[0] == pytest.approx(c[-1])
        and c[1] - c[0] == pytest.approx(c[-1] - c[-2])
    )
    assert bezier.speed_derivative(-np.pi) == pytest.approx(bezier.speed_derivative(np.pi))


def test_topp_with_speed_limits_reproduces_the_bound(profiles):
    assert profiles["topp-velocity"].period_s == pytest.approx(
        profiles["velocity-bound"].period_s, rel=5e-3
    )


def test_topp_with_torque_limits_is_feasible_and_between_bound_and_bezier(profiles):
    topp, bezier = profiles["topp"], profiles["bezier"]
    report = feasibility_report(topp)
    assert report.max_velocity_ratio <= 1.001
    assert report.max_torque_ratio <= 1.001
    # The planner keeps the 0.9 margin: the torque reaches 90 % of a limit, not more.
    assert report.max_torque_ratio <= 0.9 * 1.001
    assert topp.period_s >= profiles["velocity-bound"].period_s
    # The Bezier lap is feasible under the same limits and margin, so topp must be faster.
    assert feasibility_report(bezier).max_torque_ratio <= 0.9
    assert topp.period_s <= bezier.period_s


def test_a_payload_lengthens_the_lap_and_stays_feasible(profiles):
    loaded = profiles["topp-6kg"]
    assert loaded.period_s >= profiles["topp"].period_s
    from irb140_env.robot import RobotParams

    report = feasibility_report(loaded, RobotParams.nominal().with_payload(6.0), payload_kg=0.0)
    assert report.max_velocity_ratio <= 1.001 and report.max_torque_ratio <= 1.001


def test_default_torque_limits_make_the_papers_lap_feasible_with_6kg(profiles):
    # The paper's 0.915 s Bezier lap did not meet acceleration limits: with the assumed
    # torque limits our (slightly faster, 0.911 s) Bezier lap is feasible with 6 kg.
    report = feasibility_report(profiles["bezier"], payload_kg=6.0)
    assert report.max_torque_ratio_payload <= 1.0


def test_topp_grid_was_refined_until_the_period_settled(profiles):
    assert profiles["topp"].grid_change < 1e-3


@pytest.mark.parametrize("joint_path", [PAPER, *OTHERS], ids=["paper", "circle2", "circle3"])
def test_topp_optimum_is_confirmed_by_direct_transcription(joint_path):
    grid = 200
    reference = transcription_profile(joint_path, grid)
    topp = topp_on_grid(joint_path, grid)
    assert topp.period_s == pytest.approx(reference.period_s, rel=5e-3)


@pytest.mark.parametrize("joint_path", OTHERS, ids=["circle2", "circle3"])
def test_planners_work_on_other_circles(joint_path):
    bound = plan("velocity-bound", joint_path)
    topp = plan("topp", joint_path)
    report = feasibility_report(topp)
    assert report.max_velocity_ratio <= 1.001 and report.max_torque_ratio <= 1.001
    assert topp.period_s >= bound.period_s
    bezier = bezier_profile(joint_path)
    assert feasibility_report(bezier).max_velocity_ratio <= 1.0
    assert bezier.period_s >= bound.period_s


def test_sampled_profile_matches_toppras_const_accel_parametrizer():
    # toppra's own ParametrizeConstAccel on the same grid and speeds gives the same lap time.
    profile = topp_on_grid(PAPER, 250, "velocity")
    trajectory = toppra.parametrizer.ParametrizeConstAccel(
        _ToppraPath(PAPER), profile.grid_theta, profile.speed_knots
    )
    assert trajectory.duration == pytest.approx(profile.period_s, rel=1e-9)
    t = np.linspace(0, profile.period_s, 37)
    np.testing.assert_allclose(trajectory(t), profile.trajectory(t)[0], atol=1e-9)


def test_trajectory_is_consistent_in_time():
    profile = plan("topp", PAPER)
    t = np.linspace(0.01, 1.6, 50)
    step = 1e-6
    q, qd, qdd = profile.trajectory(t)
    qp, qm = profile.trajectory(t + step)[0], profile.trajectory(t - step)[0]
    np.testing.assert_allclose(qd, (qp - qm) / (2 * step), atol=1e-5)
    theta = profile.theta_at(t)
    assert np.all(np.diff(theta) > 0)
    np.testing.assert_allclose(
        profile.time_in_lap(profile.theta_at(t[t < profile.period_s])),
        t[t < profile.period_s],
        atol=1e-12,
    )
    assert profile.theta_at(profile.period_s) == pytest.approx(np.pi)


@pytest.mark.parametrize(
    ("call", "words"),
    [
        (lambda: plan("fastest", PAPER), "unknown planner 'fastest'"),
        (lambda: plan("topp", PAPER, "torque"), "unknown constraints"),
        (lambda: plan("bezier", PAPER, "velocity+torque"), "speed limits only"),
        (lambda: plan("topp", PAPER, torque_margin=1.5), "torque_margin"),
        (lambda: plan("topp", PAPER, payload_kg=-1.0), "payload_kg"),
        (
            lambda: SampledProfile(
                PAPER, np.linspace(-np.pi, np.pi, 5), np.array([1, 2, 3, 4, 5.0])
            ),
            "periodic",
        ),
    ],
)
def test_bad_planning_input_raises(call, words):
    with pytest.raises(ValueError, match=words):
        call()


def test_velocity_bound_is_eq_10():
    theta = np.linspace(-np.pi, np.pi, 11)
    dq = np.abs(PAPER.phi_prime(theta))
    with np.errstate(divide="ignore"):  # Φ'_1 = 0 at θ = ±π: that joint does not bound
        expected = np.min(PAPER.params.qd_max_rad_s / dq, axis=1)
    np.testing.assert_allclose(velocity_bound(PAPER, theta), expected)
