"""`IRB140/CircleTracking-v2`: with no arguments it is the benchmark's configuration, on
the lap planned for the rated payload, with encoder-derived velocity and the v2 presets;
its single and batched faces agree to the bit; v1 is untouched."""

import gymnasium as gym
import numpy as np
import pytest

import irb140_env
from irb140_agents.env_versions import latest_env_id, newest_env_id, score_rule_for
from irb140_agents.evaluation.demo import default_demo_env_id
from irb140_agents.policies import pretrained_agents
from irb140_env.envs import PRESETS_V1, PRESETS_V2, CircleTrackingEnvV1, CircleTrackingEnvV2
from irb140_env.envs.circle_tracking_v2 import KD_V2, KP_V2, OPTIONS_V2, RANDOMIZATION_V2
from irb140_env.envs.randomization import RandomizationMixture
from irb140_env.envs.score import SCORE_V1, SCORE_V2
from irb140_env.envs.vector import CircleTrackingVectorEnvV2

V2 = "IRB140/CircleTracking-v2"


def test_the_defaults_are_the_benchmark_configuration():
    env = gym.make(V2).unwrapped
    assert env.base_controller == "spong-adaptive"
    np.testing.assert_array_equal(env.kp, KP_V2)
    np.testing.assert_array_equal(env.kd, KD_V2)
    assert env.controller_options == OPTIONS_V2
    assert env.history_steps == 8 and env.path_error_scale_mm == 5.0
    assert env.gain_range == (0.25, 4.0)
    assert isinstance(env.randomization, RandomizationMixture)
    names = [name for name, _ in env.randomization.components]
    weights = dict(zip(names, env.randomization.weights, strict=True))
    assert weights == {name: w / 4.0 for name, w in RANDOMIZATION_V2["mixture"].items()}
    assert env.observation_space.shape == (22 + 9 * 8,)
    assert env.loop.config.plant == "flexible" and env.loop.config.limits_speed


def test_the_lap_is_planned_for_the_rated_payload_with_a_speed_margin():
    v2 = CircleTrackingEnvV2(laps=1)
    v1 = CircleTrackingEnvV1(laps=1)
    # PLAN_V2: 6 kg at 0.1 m along the tool, 78 % of tau_max, 97 % of the speed limits
    assert v2.plan.profile.period_s == pytest.approx(0.9030, abs=5e-5)
    assert v1.plan.profile.period_s == pytest.approx(0.8508, abs=5e-5)  # v1 unchanged
    theta = np.linspace(-np.pi, np.pi, 4001)
    _, dq_dtheta, _ = v2.plan.joint_path.derivatives(theta)
    joint_speed = np.abs(dq_dtheta * v2.plan.profile.speed(theta)[:, None])
    # the planned joint speeds stay 3 % below the limits (grid tolerance 1e-3)
    assert (joint_speed / v2.nominal.qd_max_rad_s).max() <= 0.97 + 1e-3
    assert v2.max_steps == 226  # ceil(0.902988 / 0.004)


def test_velocities_come_from_the_encoders_and_the_presets_are_v2s():
    env = CircleTrackingEnvV2(randomization="industrial", laps=1)
    _, info = env.reset(seed=3)
    assert info["sensors"].velocity_filter_hz == 100.0
    assert env.presets is PRESETS_V2 and env.presets["held-out"].payload_kg[1] <= 6.0
    assert CircleTrackingEnvV1.presets is PRESETS_V1
    assert PRESETS_V1["held-out"].payload_kg == (6.0, 8.0)  # v1's held-out, reproducible


def test_the_score_charges_chatter_in_v2_only():
    assert score_rule_for(V2) is SCORE_V2
    assert score_rule_for("IRB140/CircleTracking-v1") is SCORE_V1
    assert score_rule_for("IRB140/CircleTracking-v0") is SCORE_V1


def test_the_tools_default_to_the_newest_version_with_its_bar():
    # v2 is registered, irb140_env.make defaults to it, and its tuned baselines ship
    # (configs/baselines_v2.yaml), so the tools default to it; the demo (agents against
    # the bar) stays on the newest version whose agents ship too
    assert newest_env_id() == V2 == irb140_env.LATEST_ENV_ID
    assert irb140_env.make().unwrapped.version == 2
    assert latest_env_id() == V2
    expected_demo = V2 if pretrained_agents(V2) else "IRB140/CircleTracking-v1"
    assert default_demo_env_id() == expected_demo


def test_the_default_base_controller_tracks_the_nominal_robot():
    """The zero action is the tuned spong-adaptive: on the nominal v2 robot (delay one
    sample, encoder velocity) it stays within a few mm of the circle for a lap."""
    env = gym.make(V2, randomization="nominal", laps=1)
    env.reset(seed=0)
    errors = []
    for _ in range(env.unwrapped.max_steps):
        _, _, terminated, truncated, info = env.step(np.zeros(6, np.float32))
        errors.append(info["path_error_mm"])
        assert not terminated
    # measured 0.8-2.8 mm RMS on the training mixture's robots (3 laps, 8 robots)
    assert np.sqrt(np.mean(np.square(errors))) < 3.0


def test_single_and_batched_v2_agree_to_the_bit():
    single = CircleTrackingEnvV2(action_mode="gains+residual", laps=1)
    batch = CircleTrackingVectorEnvV2(num_envs=2, action_mode="gains+residual", laps=1)
    rng = np.random.default_rng(0)
    obs_b, _ = batch.reset(seed=5)
    obs_s, _ = single.reset(seed=6)  # robot 1 of the batch
    np.testing.assert_array_equal(obs_b[1], obs_s)
    for _ in range(40):
        actions = rng.uniform(-1, 1, (2, 9)).astype(np.float32)
        obs_b, reward_b, *_ = batch.step(actions)
        obs_s, reward_s, *_ = single.step(actions[1])
        np.testing.assert_array_equal(obs_b[1], obs_s)
        assert reward_b[1] == reward_s
    batch.close()


def test_another_base_controller_gets_its_own_default_options():
    env = CircleTrackingEnvV2(base_controller="pid", laps=1)
    assert env.controller_options is None
    assert CircleTrackingEnvV2(laps=1).controller_options == OPTIONS_V2
    explicit = {"ki": 1.0, "smoothing_s": 0.003, "adaptation_rate": 2.0}
    assert CircleTrackingEnvV2(controller_options=explicit, laps=1).controller_options == explicit
