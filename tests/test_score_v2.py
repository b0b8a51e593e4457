"""The v2 score rule: chatter charged (`score.SCORE_V2`), v1's rule untouched."""

import math

import numpy as np
import pytest

from irb140_env.control.flexible_trajectory import flexible_trajectory
from irb140_env.envs.feasibility import plan_reference
from irb140_env.envs.score import (
    CHATTER_LIMIT,
    SCORE_RULE,
    SCORE_V1,
    SCORE_V2,
    ScoreRule,
    episode_scores,
    torque_increment,
)
from irb140_env.planning import PLAN_V2
from irb140_env.robot.params import RobotParams

NOMINAL = RobotParams.nominal()
PERIOD_S = 0.004  # the control period the increment is taken over
CYCLE_HZ, CYCLE_NM = 54.0, 200.0  # the limit cycle a path-error-only tuning produced


@pytest.fixture(scope="module")
def smooth_torque():
    """The nominal robot's full-order feed-forward motor torque along the v2 lap, sampled
    at the control period over 3 laps, (steps, 3) [N m]: what a smooth tracker applies."""
    reference = plan_reference(PLAN_V2)
    trajectory = flexible_trajectory(reference, NOMINAL, samples=4096)
    lap = reference.period_s
    times = lap * np.arange(4097) / 4096
    torque = np.vstack([trajectory.motor_torque_nm, trajectory.motor_torque_nm[:1]])
    steps = np.arange(0.0, 3 * lap, PERIOD_S)
    return steps, np.column_stack([np.interp(steps % lap, times, torque[:, j]) for j in range(3)])


def with_cycle(steps, torque, axis):
    chattering = torque.copy()
    chattering[:, axis] += CYCLE_NM * np.sin(2 * math.pi * CYCLE_HZ * steps)
    return chattering


def cycle_increment(axis):
    """The cycle's own share of the measure: a sine of amplitude A sampled at T changes by
    √2 A sin(π f T) RMS a step; one joint of three, relative to its τ_max."""
    change = math.sqrt(2) * CYCLE_NM * math.sin(math.pi * CYCLE_HZ * PERIOD_S)
    return change / NOMINAL.tau_max_nm[axis] / math.sqrt(3)


def test_a_smooth_torque_is_not_charged(smooth_torque):
    _, torque = smooth_torque
    increment = torque_increment(torque, NOMINAL.tau_max_nm)
    # Measured 0.023: a tenth of the limit.
    assert increment < 0.1 * CHATTER_LIMIT
    rms = np.array([0.8, 3.0])
    v2 = episode_scores(
        rms, [False, False], penalty_mm=100.0, torque_increments=[increment] * 2, rule=SCORE_V2
    )
    assert np.array_equal(v2, episode_scores(rms, [False, False], penalty_mm=100.0))


@pytest.mark.parametrize("axis", [0, 1])
def test_a_limit_cycle_is_charged(smooth_torque, axis):
    steps, torque = smooth_torque
    increment = torque_increment(with_cycle(steps, torque, axis), NOMINAL.tau_max_nm)
    smooth = torque_increment(torque, NOMINAL.tau_max_nm)
    # The cycle and the lap's torque are uncorrelated over 3 laps: they add in quadrature,
    # to ~1 % (the finite-sample cross term).
    assert increment == pytest.approx(math.hypot(cycle_increment(axis), smooth), rel=1e-2)
    (v1,) = episode_scores([1.0], [False], penalty_mm=100.0)
    (v2,) = episode_scores(
        [1.0], [False], penalty_mm=100.0, torque_increments=[increment], rule=SCORE_V2
    )
    assert v1 == 1.0  # v1 does not see it
    if axis == 0:  # axis 1 (tau_max 250 N m): 0.41, beyond limit + width: a lost robot
        assert v2 == 100.0
    else:  # axis 2 (400 N m): 0.257, 10 mm per 0.01 above 0.25 -> ~7 mm (> 5 with the 1 %)
        assert v2 == pytest.approx(1.0 + 100.0 * (increment - 0.25) / 0.10)
        assert v2 > 1.0 + 5.0


def test_the_charge_is_linear_capped_and_lost_on_nan():
    increments = [0.25, 0.26, 0.30, 0.34, 0.50, float("nan")]
    scores = episode_scores(
        [2.0] * 6, [False] * 6, penalty_mm=100.0, torque_increments=increments, rule=SCORE_V2
    )
    np.testing.assert_allclose(scores, [2.0, 12.0, 52.0, 92.0, 100.0, 100.0], rtol=1e-12)
    terminated = episode_scores(
        [2.0], [True], penalty_mm=100.0, torque_increments=[0.0], rule=SCORE_V2
    )
    assert terminated[0] == 100.0


def test_v1_rule_ignores_increments_and_v2_needs_them():
    rms, ended, speed = [1.0, 5.0], [False, False], [0.985, 1.0]
    plain = episode_scores(rms, ended, speed, penalty_mm=100.0)
    ignored = episode_scores(
        rms, ended, speed, penalty_mm=100.0, torque_increments=[0.9, 0.9], rule=SCORE_V1
    )
    assert np.array_equal(plain, ignored)
    with pytest.raises(ValueError, match="charges chatter: give torque_increments"):
        episode_scores(rms, ended, speed, penalty_mm=100.0, rule=SCORE_V2)
    with pytest.raises(ValueError, match="2 RMS values and 1 torque increments"):
        episode_scores(rms, ended, penalty_mm=100.0, torque_increments=[0.1], rule=SCORE_V2)
    with pytest.raises(ValueError, match="rule must be a ScoreRule"):
        episode_scores(rms, ended, penalty_mm=100.0, rule="v2")
    with pytest.raises(ValueError, match="chatter_width must be a finite number > 0"):
        ScoreRule(chatter_limit=0.25, chatter_width=0.0)
    assert "10 mm for every 0.01" in SCORE_V2.statement(100.0)
    assert SCORE_V1.statement(100.0) == SCORE_RULE.format(penalty_mm=100.0, min_speed_ratio=0.99)
