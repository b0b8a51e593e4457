"""Config values checked against the types the algorithm expects (issue 25, item 5):
what SB3 would take and fail on later with a traceback, or take silently and misread,
is refused in one line when the config is read, before any folder is made."""

import pytest

pytest.importorskip("stable_baselines3")

from irb140_agents.training.config import TrainConfig  # noqa: E402
from irb140_agents.training.factory import build_model, make_vec_env  # noqa: E402
from irb140_env.cli import main  # noqa: E402


def refusal(algorithm: str, data: dict) -> str:
    with pytest.raises(ValueError) as error:
        TrainConfig.from_dict({"algorithm": algorithm, **data}, source="c.yaml")
    assert "\n" not in str(error.value)
    return str(error.value)


@pytest.mark.parametrize(
    "algorithm, data, message",
    [
        ("PPO", {"hyperparameters": {"ent_coef": "abc"}}, "ent_coef must be a number, got 'abc'"),
        ("PPO", {"hyperparameters": {"vf_coef": None}}, "vf_coef must be a number, got None"),
        ("PPO", {"hyperparameters": {"target_kl": "x"}}, "target_kl must be a number or null"),
        ("PPO", {"hyperparameters": {"clip_range_vf": "abc"}}, "clip_range_vf must be a number"),
        ("PPO", {"hyperparameters": {"normalize_advantage": "no"}}, "must be true or false"),
        ("PPO", {"hyperparameters": {"use_sde": 5}}, "use_sde must be true or false, got 5"),
        ("PPO", {"policy_kwargs": {"ortho_init": "x"}}, "ortho_init must be true or false"),
        ("PPO", {"policy_kwargs": {"log_std_init": "abc"}}, "log_std_init must be a number"),
        ("PPO", {"policy_kwargs": {"optimizer_class": "Adamm"}}, "a torch.optim optimizer"),
        ("PPO", {"policy_kwargs": {"activation_fn": "Linear"}}, "a torch.nn activation"),
        ("SAC", {"hyperparameters": {"gradient_steps": "x"}}, "gradient_steps must be an integer"),
        ("SAC", {"hyperparameters": {"ent_coef": "abc"}}, "'auto' or 'auto_<x>' with x in (0, 10]"),
        (
            "SAC",
            {"hyperparameters": {"ent_coef": "auto_-1"}},
            "ent_coef must be a number in [0, 10], 'auto'",
        ),
        ("SAC", {"hyperparameters": {"target_entropy": "x"}}, "target_entropy must be a number"),
        ("TD3", {"policy_kwargs": {"n_critics": 1.5}}, "n_critics must be an integer"),
        ("PPO", {"timesteps": 10**23}, "timesteps must be an integer in [1, 10000000000]"),
    ],
)
def test_values_of_the_wrong_type_are_refused_in_one_line(algorithm, data, message):
    text = refusal(algorithm, data)
    assert text.startswith("c.yaml: ") and message in text, text


def test_values_of_the_right_type_pass_and_build():
    config = TrainConfig.from_dict(
        {
            "algorithm": "PPO",
            "n_envs": 1,
            "vec_env": "dummy",
            "hyperparameters": {
                "n_steps": 64,
                "batch_size": 64,
                "ent_coef": 0,  # an integer is a number
                "target_kl": None,
                "clip_range_vf": 0.2,
                "normalize_advantage": False,
            },
            "policy_kwargs": {
                "net_arch": [8],
                "optimizer_class": "RMSprop",
                "activation_fn": "ReLU",
                "ortho_init": False,
                "log_std_init": -1,
                "optimizer_kwargs": {"eps": 1e-5},
            },
        }
    )
    venv = make_vec_env(config)
    try:
        model = build_model(config, venv)
    finally:
        venv.close()
    import torch

    assert isinstance(model.policy.optimizer, torch.optim.RMSprop)
    assert model.target_kl is None and model.normalize_advantage is False
    sac = {"ent_coef": "auto_0.1", "gradient_steps": -1, "train_freq": 1, "target_entropy": "auto"}
    TrainConfig.from_dict({"algorithm": "SAC", "hyperparameters": sac})


def test_cli_refuses_a_wrong_type_before_making_the_run_folder(tmp_path, capsys):
    bad = tmp_path / "bad.yaml"
    bad.write_text("algorithm: PPO\nhyperparameters: {vf_coef: null}\n")
    out = tmp_path / "run"
    assert main(["train", "--config", str(bad), "--out", str(out)]) == 2
    err = capsys.readouterr().err.strip().splitlines()
    assert len(err) == 1 and "vf_coef must be a number, got None" in err[0]
    assert not out.exists()
    with pytest.raises(SystemExit) as exit_:  # argparse's refusal
        main(["train", "--config", str(bad), "--timesteps", str(10**23)])
    assert exit_.value.code == 2
    assert "--timesteps: expected a number of env steps in [1, 10000000000]" in (
        capsys.readouterr().err
    )
