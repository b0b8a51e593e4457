"""Evaluating robots as one batch gives the single env's numbers to the bit (both run
the task's one `Episodes` code through one evaluation loop), and the env versions'
tables match the registered envs."""

import numpy as np
import pytest

import irb140_env
from irb140_agents import env_versions
from irb140_agents.baselines.analytic import ConstantPolicy
from irb140_agents.evaluation.loop import RobotRunner, evaluate_policy

V0 = "IRB140/CircleTracking-v0"


def _compare(a, b):
    for x, y in zip(a, b, strict=True):
        assert (x.seed, x.steps, x.terminated, x.termination_reason) == (
            y.seed, y.steps, y.terminated, y.termination_reason,
        )  # fmt: skip
        # one task code, one loop: every metric to the bit
        assert x.path_error_rms_mm == y.path_error_rms_mm
        assert x.path_error_max_mm == y.path_error_max_mm
        assert x.torque_rms_nm == y.torque_rms_nm
        assert x.torque_saturation == y.torque_saturation
        assert x.sync_error_rms == y.sync_error_rms
        assert x.path_speed_ratio == y.path_speed_ratio
        assert x.torque_increment == y.torque_increment


def test_a_batch_gives_the_single_envs_metrics_terminations_included():
    """Soft gains (Kp, Kd x 1/4) on `wide` robots: some leave the path early, so the
    batch's robots end at different steps."""
    policy = ConstantPolicy("soft", -np.ones(6), {"base_controller": "orbital"}, V0)
    seeds = [3, 4, 5, 6]
    batch, episodes_b = evaluate_policy(policy, seeds, "wide", laps=1, batch=True)
    single, episodes_s = evaluate_policy(policy, seeds, "wide", laps=1, batch=False)
    assert batch["batched"] and not single["batched"]
    assert any(e.terminated for e in episodes_s) and not all(e.terminated for e in episodes_s)
    _compare(episodes_b, episodes_s)
    assert [e.seed for e in episodes_b] == seeds


def test_every_base_controller_runs_as_a_batch_and_bad_arguments_are_the_envs_errors():
    policy = ConstantPolicy("spong", np.zeros(6), {"base_controller": "spong"}, V0)
    runner = RobotRunner(V0)
    metrics, batched = runner.run(policy, [0, 1], {**policy.env_kwargs, "laps": 1})
    runner.close()
    assert batched and len(metrics) == 2 and not any(m.terminated for m in metrics)
    with pytest.raises(ValueError, match="base_controller"):
        RobotRunner(V0).run(policy, [0, 1], {"base_controller": "lqr", "laps": 1})


def test_traces_are_the_true_flange_after_each_step():
    policy = ConstantPolicy("orbital", np.zeros(6), {"base_controller": "orbital"}, V0)
    _, episodes = evaluate_policy(policy, [2], "paper", laps=1, record_traces=1)
    trace = episodes[0].trace_m
    assert trace.shape == (episodes[0].steps, 3)
    circle = irb140_env.make(V0, laps=1).unwrapped.circle
    # within the episode's own worst path error of the circle, at every step
    distance_mm = 1e3 * np.array([circle.distance(point) for point in trace])
    assert distance_mm.max() == pytest.approx(episodes[0].path_error_max_mm, rel=1e-9)


def test_the_tools_default_is_the_newest_version_with_tuned_baselines():
    from irb140_agents.baselines.tuning import tuned_file_for

    versions = {env_versions.env_version(i) for i in irb140_env.ENV_IDS}
    newest, latest = env_versions.newest_env_id(), env_versions.latest_env_id()
    assert env_versions.env_version(newest) == max(versions)
    assert latest in irb140_env.ENV_IDS and tuned_file_for(latest).is_file()
    newer = range(env_versions.env_version(latest) + 1, max(versions) + 1)
    assert not any(tuned_file_for(f"{env_versions.FAMILY}-v{v}").is_file() for v in newer)
    with pytest.raises(ValueError, match="unknown env id"):
        env_versions.env_version("IRB140/Nope-v3")


@pytest.mark.parametrize(
    "env_id",
    sorted({f"{env_versions.FAMILY}-v{env_versions.env_version(i)}" for i in irb140_env.ENV_IDS}),
)
def test_every_preset_of_a_version_builds_its_env(env_id):
    for preset in env_versions.presets_for(env_id):
        irb140_env.make(env_id, randomization=preset, laps=1).close()
    for preset in env_versions.tuning_presets_for(env_id):
        assert preset in env_versions.presets_for(env_id)
    assert env_versions.fallback_preset_for(env_id) in env_versions.tuning_presets_for(env_id)
    with pytest.raises(ValueError, match="choose from"):
        env_versions.check_preset(env_id, "huge")


def test_both_versions_take_per_joint_gains():
    assert env_versions.per_joint_gains(V0) is True  # v0 gained per-joint kp, kd with v1
