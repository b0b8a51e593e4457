"""Analytic baselines as SB3-style policies, configs, and the import boundaries."""

import subprocess
import sys

import numpy as np
import pytest

from irb140_agents import BASELINES, ConstantPolicy, TrainConfig, make_baseline
from irb140_agents.baselines.analytic import load_best_fixed_gains
from irb140_agents.evaluation.loop import evaluate_policy, make_env, run_episode

# These are v0 tests (v0's baselines, spaces and the paper preset); v1 has its own.
V0 = "IRB140/CircleTracking-v0"


def test_baselines_have_sb3_predict():
    for name in BASELINES:
        policy = make_baseline(name, V0)
        action, state = policy.predict(np.zeros(21, np.float32))
        assert action.shape == (6,) and action.dtype == np.float32 and state is None
        batch, _ = policy.predict(np.zeros((4, 21), np.float32), None, np.ones(4, bool), True)
        assert batch.shape == (4, 6)
        assert np.all(np.abs(action) <= 1)


def test_zero_action_baselines_use_their_base_controller():
    assert make_baseline("orbital", V0).env_kwargs["base_controller"] == "orbital"
    assert make_baseline("pdplus", V0).env_kwargs["base_controller"] == "pdplus"
    assert make_baseline("computed-torque", V0).env_kwargs["base_controller"] == "computed-torque"
    for name in ("orbital", "pdplus", "computed-torque"):
        assert not make_baseline(name, V0).action.any()


def test_unknown_baseline_lists_the_choices():
    with pytest.raises(ValueError, match="computed-torque"):
        make_baseline("lqr", V0)


def test_best_fixed_gains_file_is_consistent():
    data = load_best_fixed_gains()
    action = np.asarray(data["action"])
    np.testing.assert_allclose(4.0 ** action[:3], data["kp_multiplier"], rtol=1e-3)
    np.testing.assert_allclose(4.0 ** action[3:], data["kd_multiplier"], rtol=1e-3)
    assert data["path_error_rms_mm_mean"] < data["orbital_path_error_rms_mm_mean"]
    # searched on training robots only: reset seeds far below the evaluation seeds
    assert max(data["search"]["training_seeds"]) < 10_000


def test_orbital_policy_episode_equals_the_zero_action_env():
    """The evaluator's episode for `orbital` is the env's zero-action episode, exactly."""
    env = make_env(
        {"base_controller": "orbital", "laps": 1, "init": "orbit", "randomization": "paper"},
        env_id=V0,
    )
    metrics = run_episode(env, make_baseline("orbital", V0), seed=42)
    env.reset(seed=42)
    errors = []
    for _ in range(env.max_steps):
        _, _, terminated, _, info = env.step(np.zeros(6, np.float32))
        errors.append(info["path_error_mm"])
        if terminated:
            break
    assert metrics.steps == len(errors)
    assert metrics.path_error_rms_mm == pytest.approx(
        np.sqrt(np.mean(np.square(errors))), rel=1e-12
    )


def test_same_seeds_same_robots_across_policies():
    seeds = [7, 8]
    a, ea = evaluate_policy(make_baseline("orbital", V0), seeds, laps=1, env_id=V0)
    b, eb = evaluate_policy(make_baseline("orbital", V0), seeds, laps=1, env_id=V0)
    assert [e.path_error_rms_mm for e in ea] == [e.path_error_rms_mm for e in eb]
    high = ConstantPolicy("high", np.ones(6), {"base_controller": "orbital"}, V0)
    c, _ = evaluate_policy(high, seeds, laps=1, env_id=V0)
    # 4x the paper's gains: the quasi-static model error drops several-fold (measured
    # ~4x on "paper" robots); 2x is a safe bar.
    assert c["path_error_rms_mm_mean"] < 0.5 * a["path_error_rms_mm_mean"]


def test_config_validation():
    config = TrainConfig.from_dict({"algorithm": "sac"})
    assert config.algorithm == "SAC" and config.normalize["norm_obs"]
    with pytest.raises(ValueError, match="choose from"):
        TrainConfig.from_dict({"algorithm": "DQN"})
    with pytest.raises(ValueError, match="unknown key"):
        TrainConfig.from_dict({"algorithm": "PPO", "learning_rate": 1e-3})
    with pytest.raises(ValueError, match="n_envs"):
        TrainConfig.from_dict({"algorithm": "PPO", "n_envs": 0})
    assert TrainConfig.from_dict({"algorithm": "PPO", "normalize": False}).normalize is None


def test_shipped_configs_load():
    from pathlib import Path

    from irb140_agents.resources import is_training_config
    from irb140_agents.training.config import load_config

    configs = sorted((Path(__file__).parent.parent / "configs").glob("*.yaml"))
    trained = [c for c in configs if is_training_config(c.name)]
    assert trained
    for path in trained:
        load_config(path)


def test_importing_agents_and_commands_imports_no_torch():
    code = (
        "import sys, irb140_env, irb140_env.cli, irb140_agents, irb140_agents.cli.commands, "
        "irb140_agents.evaluation.evaluate, irb140_agents.evaluation.demo; "
        "irb140_env.cli.build_parser(); "
        "assert 'torch' not in sys.modules and 'stable_baselines3' not in sys.modules"
    )
    subprocess.run([sys.executable, "-c", code], check=True)
