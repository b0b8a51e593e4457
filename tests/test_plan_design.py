"""The lap plans as values (`planning.design`) and the planner's drive speed margin."""

import numpy as np
import pytest

from irb140_env.planning import (
    PLAN_V1,
    PLAN_V2,
    Circle,
    JointPath,
    PlanSpec,
    feasibility_report,
    plan,
    topp_on_grid,
)
from irb140_env.robot.params import RobotParams

PAPER = JointPath(Circle())


@pytest.fixture(scope="module")
def v2_profile():
    return PLAN_V2.profile(PAPER)


def test_plan_v1_is_the_v1_lap_bit_for_bit():
    # The v1 env plans with plan("topp", ...): its spec must give the same knots exactly,
    # so that v1 stays reproducible whatever the v2 options add.
    v1 = PLAN_V1.profile(PAPER)
    reference = plan("topp", PAPER)
    assert np.array_equal(v1.speed_knots, reference.speed_knots)
    assert v1.period_s == pytest.approx(0.8508, abs=5e-5)


def test_speed_margin_scales_the_velocity_only_lap_exactly():
    # Under speed limits alone the periodic optimum is the bound of eq. (10), linear in
    # the limits: limits x (1 - m) give exactly period / (1 - m); the bisection's 1e-10
    # relative tolerance leaves ~1e-8 (measured 6e-9).
    base = topp_on_grid(PAPER, 250, "velocity")
    slower = topp_on_grid(PAPER, 250, "velocity", speed_margin=0.05)
    assert slower.period_s * 0.95 == pytest.approx(base.period_s, rel=1e-7)


def test_plan_v2_keeps_its_margins_and_uses_them(v2_profile):
    # Resampled 10x finer than the plan's grid: joints 1 and 3 ride 0.97 of their speed
    # limit and the design robot (6 kg at 0.1 m) 0.78 of tau_max on every joint, to
    # within the report's 1e-3 interpolation tolerance (measured 1e-4 over); binding from
    # below too, so a margin the planner ignored would fail here.
    robot = PLAN_V2.design_robot()
    report = feasibility_report(v2_profile, params=robot, payload_kg=0.0)
    speed = report.velocity_ratio[[0, 2]]
    assert np.all(speed <= 0.97 * (1 + 1e-3)) and np.all(speed >= 0.97 * (1 - 1e-3))
    assert report.max_torque_ratio <= 0.78 * (1 + 1e-3)
    assert report.max_torque_ratio >= 0.78 * (1 - 1e-2)
    assert robot.payload.mass_kg == 6.0
    assert np.array_equal(robot.payload.com_m, [0.0, 0.0, 0.10])


def test_plan_v2_period(v2_profile):
    # +6.1 % over v1's 0.8508 s and still faster than the paper's 0.915 s Bezier lap.
    assert v2_profile.period_s == pytest.approx(0.9030, abs=5e-4)
    assert v2_profile.joint_path is PAPER
    assert v2_profile.plan_spec is PLAN_V2 and v2_profile.payload_kg == 6.0


@pytest.mark.parametrize(
    "changes, message",
    [
        ({"speed_margin": 0.5}, r"speed_margin must be a number in \[0, 0.5\), got 0.5"),
        ({"speed_margin": -0.01}, "speed_margin"),
        ({"speed_margin": True}, "speed_margin"),
        ({"torque_margin": 0.0}, r"torque_margin must be a number in \(0, 1\]"),
        ({"torque_margin": float("nan")}, "torque_margin"),
        ({"payload_kg": -1.0}, "payload_kg"),
        ({"payload_com_m": (0.0, 0.0)}, "payload_com_m must be 3 numbers"),
        ({"payload_com_m": (0.0, 0.0, 2.0)}, r"payload_com_m z must be a number in \[-1, 1\]"),
    ],
)
def test_plan_spec_rejects_bad_values(changes, message):
    with pytest.raises(ValueError, match=message):
        PlanSpec(**changes)


def test_planner_speed_margin_arguments():
    with pytest.raises(ValueError, match=r"speed_margin must be in \[0, 0.5\)"):
        topp_on_grid(PAPER, 250, speed_margin=0.6)
    with pytest.raises(ValueError, match="takes no speed_margin"):
        plan("bezier", PAPER, speed_margin=0.03)
    with pytest.raises(ValueError, match="already carries"):
        PLAN_V2.design_robot(RobotParams.nominal().with_payload(1.0))
