"""Training-config validation: every nested mapping is checked against what consumes it
(the env's, the algorithm's, VecNormalize's and the policy's constructors), with the
top level's one-line "unknown key(s) ...; allowed: ..." message, and bad numbers are
refused before any training."""

import pytest
import yaml

pytest.importorskip("stable_baselines3")

from irb140_agents.training.config import TrainConfig  # noqa: E402
from irb140_env.cli import main  # noqa: E402


def check(data, *fragments):
    with pytest.raises(ValueError) as error:
        TrainConfig.from_dict({"algorithm": "PPO", **data}, source="c.yaml")
    message = str(error.value)
    assert "\n" not in message
    for fragment in fragments:
        assert fragment in message, message
    return message


@pytest.mark.parametrize(
    "data, bad, allowed",
    [
        ({"env_kwargs": {"action_mod": "gains"}}, "action_mod", "action_mode"),
        ({"hyperparameters": {"n_step": 256}}, "n_step", "n_steps"),
        ({"hyperparameters": {"buffer_size": 1000}}, "buffer_size", "n_epochs"),  # SAC's
        ({"normalize": {"norm_ob": True}}, "norm_ob", "norm_obs"),
        ({"policy_kwargs": {"netarch": [8]}}, "netarch", "net_arch"),
        ({"eval": {"episode": 3}}, "episode", "episodes"),
        ({"policy_kwargs": {"net_arch": {"pi": [8], "q": [8]}}}, "'q'", "vf"),
    ],
)
def test_unknown_nested_keys_are_named_with_the_allowed_ones(data, bad, allowed):
    message = check(data, "unknown key(s)", bad, "allowed:", allowed)
    assert message.startswith("c.yaml: ")


def test_the_allowed_keys_follow_each_algorithm():
    # SAC takes a replay buffer, TD3 a policy delay, PPO neither; action_noise_std is ours.
    TrainConfig.from_dict(
        {"algorithm": "SAC", "hyperparameters": {"buffer_size": 1000, "action_noise_std": 0.1}}
    )
    TrainConfig.from_dict({"algorithm": "TD3", "hyperparameters": {"policy_delay": 2}})
    check({"hyperparameters": {"action_noise_std": 0.1}}, "action_noise_std")
    # Set by the config's own keys, never as hyperparameters.
    check({"hyperparameters": {"seed": 1}}, "unknown key(s) ['seed']")
    check({"hyperparameters": {"policy_kwargs": {}}}, "unknown key(s) ['policy_kwargs']")


@pytest.mark.parametrize(
    "data, fragment",
    [
        (
            {"hyperparameters": {"n_steps": 0}},
            "hyperparameters.n_steps must be an integer in [1, 10000000]",
        ),
        ({"hyperparameters": {"n_steps": -64}}, "got -64"),
        ({"hyperparameters": {"batch_size": 1.5}}, "batch_size"),
        ({"hyperparameters": {"learning_rate": 0}}, "learning_rate must be a number in (0, 1]"),
        ({"hyperparameters": {"gamma": 1.5}}, "gamma must be a number in (0, 1]"),
        ({"hyperparameters": {"learning_rate": "lin_abc"}}, "'lin_<x>' with x in (0, 1]"),
        ({"hyperparameters": {"learning_rate": "lin_-1e-3"}}, "got 'lin_-1e-3'"),
        ({"hyperparameters": {"clip_range": "cos_0.2"}}, "got 'cos_0.2'"),
        ({"hyperparameters": {"max_grad_norm": "lin_0.5"}}, "max_grad_norm must be a number"),
        ({"eval": {"episodes": 0}}, "eval.episodes must be a positive integer"),
        ({"eval": {"freq": -5}}, "eval.freq must be a positive integer"),
        ({"eval": {"seed": -1}}, "eval.seed must be an integer >= 0"),
        ({"eval": {"laps": 0}}, "eval.laps"),
        ({"seed": -3}, "seed must be an integer in [0, 4294967295], got -3"),
        ({"seed": True}, "seed must be an integer in [0, 4294967295]"),
        ({"timesteps": 0}, "timesteps must be an integer in [1, 10000000000]"),
        ({"checkpoint_freq": 0}, "checkpoint_freq must be a positive integer"),
        ({"n_envs": 0}, "n_envs"),
        ({"policy_kwargs": {"net_arch": [64, 0]}}, "net_arch must be a list of layer sizes"),
        ({"policy_kwargs": {"net_arch": "64,64"}}, "got '64,64'"),
        ({"policy_kwargs": {"net_arch": {"pi": [8], "vf": [-1]}}}, "net_arch"),
        ({"policy_kwargs": {"activation_fn": "Tanhh"}}, "activation_fn"),
        ({"env_id": "IRB140/Circle-v0"}, "unknown env_id 'IRB140/Circle-v0'; choose from"),
        ({"policy": "MlpPolicyy"}, "unknown policy 'MlpPolicyy'"),
        ({"normalize": {"clip_obs": -1.0}}, "normalize.clip_obs must be a number in (0, 1000]"),
        ({"normalize": {"norm_obs": "yes"}}, "normalize.norm_obs must be true or false"),
        ({"env_kwargs": [1, 2]}, "env_kwargs must be a mapping"),
        ({"vec_env": "ray"}, "unknown vec_env"),
    ],
)
def test_bad_values_are_refused_in_one_line(data, fragment):
    check(data, fragment)


def test_lin_schedules_decay_linearly_to_zero_over_the_run():
    from irb140_agents.training.factory import build_model
    from irb140_env import make

    config = TrainConfig.from_dict(
        {
            "algorithm": "PPO",
            "env_kwargs": {"laps": 1},
            "n_envs": 1,
            "timesteps": 640,
            "hyperparameters": {
                "learning_rate": "lin_0.001",
                "clip_range": "lin_0.2",
                "n_steps": 64,
            },
        }
    )
    model = build_model(config, make("IRB140/CircleTracking-v0", laps=1))
    # SB3 calls the schedules with the fraction of training left after the rollout,
    # 1 - n / 640; each update gets the line's value at its rollout's start, n - 64.
    assert model.lr_schedule(1.0) == pytest.approx(1e-3)
    assert model.lr_schedule(1 - 64 / 640) == pytest.approx(1e-3)  # the first update
    assert model.lr_schedule(0.25) == pytest.approx(1e-3 * (0.25 + 0.1))
    assert model.clip_range(0.5) == pytest.approx(0.2 * 0.6)
    assert model.clip_range(0.0) == pytest.approx(0.02)  # the last update, not 0
    assert model.clip_range(-0.5) == 0.0


def test_valid_nested_configs_pass():
    config = TrainConfig.from_dict(
        {
            "algorithm": "PPO",
            "env_id": "irb140_env:IRB140/CircleTrackingResidual-v0",
            "env_kwargs": {"laps": 1, "gain_range": 2.0},
            "normalize": {"norm_obs": True, "norm_reward": False, "clip_obs": 5.0},
            "policy_kwargs": {"net_arch": {"pi": [8], "vf": [8]}, "activation_fn": "ReLU"},
            "hyperparameters": {"n_steps": 64, "gamma": 0.98},
            "eval": {"episodes": 2},
        }
    )
    assert config.eval == {"episodes": 2, "seed": 10_000, "freq": 50_000, "laps": 3}
    # The registered id's own kwargs are part of the env the agent acts in.
    assert config.env_constructor_kwargs()["action_mode"] == "residual"


def test_checkpoints_come_at_least_every_tenth_of_the_run():
    assert TrainConfig.from_dict({"algorithm": "PPO", "timesteps": 5000}).checkpoint_every() == 500
    explicit = {"algorithm": "PPO", "timesteps": 1_200_000, "checkpoint_freq": 250_000}
    assert TrainConfig.from_dict(explicit).checkpoint_every() == 120_000
    explicit["checkpoint_freq"] = 50_000
    assert TrainConfig.from_dict(explicit).checkpoint_every() == 50_000


def test_cli_refuses_a_bad_nested_key_in_one_line(tmp_path, capsys):
    path = tmp_path / "bad.yaml"
    path.write_text(yaml.safe_dump({"algorithm": "PPO", "hyperparameters": {"n_step": 64}}))
    assert main(["train", "--config", str(path), "--out", str(tmp_path / "run")]) == 2
    err = capsys.readouterr().err.strip()
    assert len(err.splitlines()) == 1 and "n_step" in err and "allowed:" in err
    assert not (tmp_path / "run").exists()


def test_v1_env_kwargs_are_checked_against_the_v1_signature(tmp_path):
    """A v1 config may use v1's own arguments (speed_scale); v0 refuses them."""
    from irb140_agents.training.config import load_config

    body = {
        "algorithm": "PPO",
        "env_id": "IRB140/CircleTracking-v1",
        "env_kwargs": {"speed_scale": 0.95, "lag_scale_mm": 5.0},
        "timesteps": 1000,
    }
    path = tmp_path / "v1.yaml"
    path.write_text(yaml.safe_dump(body))
    assert load_config(path).env_kwargs["speed_scale"] == 0.95
    body["env_id"] = "IRB140/CircleTracking-v0"
    path.write_text(yaml.safe_dump(body))
    with pytest.raises(ValueError, match="speed_scale"):
        load_config(path)
