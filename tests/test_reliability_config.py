"""Configs checked in full before any work (issue 25): every float setting of a training
config within a range that makes sense (`vf_coef: 1e30` trained on numbers that mean
nothing, an integer 10**30 ended in an OverflowError after the run folder was made), and
every env value of every configuration of a sweep checked as the env checks it, before
Ray starts or any folder is made."""

from __future__ import annotations

import inspect
import types
import typing

import pytest
import yaml

pytest.importorskip("stable_baselines3")

from irb140_agents.sweeps.config import load_sweep  # noqa: E402
from irb140_agents.training.config import (  # noqa: E402
    ALGORITHMS,
    HYPERPARAMETER_RANGES,
    NORMALIZE_RANGES,
    POLICY_RANGES,
    TrainConfig,
    algorithm_class,
    hyperparameter_range,
)
from irb140_env.cli import main  # noqa: E402

TINY = {
    "algorithm": "PPO",
    "env_kwargs": {"action_mode": "gains", "randomization": "none", "laps": 1},
    "n_envs": 1,
    "vec_env": "dummy",
    "timesteps": 128,
    "policy_kwargs": {"net_arch": [8]},
    "hyperparameters": {"n_steps": 32, "batch_size": 32, "n_epochs": 1},
    "eval": {"episodes": 1, "freq": 64},
}


def _floats(function) -> set[str]:
    """The parameters of `function` annotated with float (alone or in a union)."""
    found = set()
    for name, parameter in inspect.signature(function).parameters.items():
        annotation = parameter.annotation
        union = typing.get_origin(annotation) in (typing.Union, types.UnionType)
        members = typing.get_args(annotation) if union else (annotation,)
        if float in members:
            found.add(name)
    return found


@pytest.mark.parametrize("algorithm", ALGORITHMS)
def test_every_float_setting_has_a_range(algorithm):
    from stable_baselines3.common.vec_env import VecNormalize

    cls = algorithm_class(algorithm)
    for name in _floats(cls.__init__):
        assert hyperparameter_range(algorithm, name) is not None, (algorithm, name)
    for policy in cls.policy_aliases.values():
        assert _floats(policy.__init__) <= set(POLICY_RANGES), (algorithm, policy)
    assert _floats(VecNormalize.__init__) <= set(NORMALIZE_RANGES)
    # and the shipped configs' values lie well inside them (not at a bound)
    assert (
        0.5 in HYPERPARAMETER_RANGES["vf_coef"] and 3e-4 in HYPERPARAMETER_RANGES["learning_rate"]
    )


@pytest.mark.parametrize(
    ("algorithm", "section", "key", "value", "allowed"),
    [
        ("PPO", "hyperparameters", "vf_coef", 1e30, "[0, 10]"),
        ("PPO", "hyperparameters", "vf_coef", 10**30, "[0, 10]"),  # OverflowError in torch
        ("PPO", "hyperparameters", "vf_coef", -1.0, "[0, 10]"),
        ("PPO", "hyperparameters", "ent_coef", 1e30, "[0, 1]"),
        ("PPO", "hyperparameters", "learning_rate", 2.0, "(0, 1]"),
        ("PPO", "hyperparameters", "learning_rate", "lin_5", "(0, 1]"),
        ("PPO", "hyperparameters", "clip_range", 10**30, "(0, 1]"),
        ("PPO", "hyperparameters", "clip_range", None, "(0, 1]"),  # SB3: an AssertionError
        ("PPO", "hyperparameters", "clip_range_vf", 1e30, "(0, 1000]"),
        ("PPO", "hyperparameters", "max_grad_norm", 1e9, "(0, 100]"),
        ("PPO", "hyperparameters", "target_kl", 1e30, "(0, 10]"),
        ("RecurrentPPO", "hyperparameters", "gae_lambda", 1e30, "(0, 1]"),
        ("SAC", "hyperparameters", "ent_coef", 1e30, "[0, 10]"),
        (
            "SAC",
            "hyperparameters",
            "ent_coef",
            "auto_1e30",
            "[0, 10], 'auto' or 'auto_<x>' with x in (0, 10]",
        ),
        ("SAC", "hyperparameters", "target_entropy", -1e30, "[-100, 100]"),
        ("SAC", "hyperparameters", "action_noise_std", 1e30, "[0, 2]"),
        ("SAC", "hyperparameters", "action_noise_std", "abc", "[0, 2]"),
        ("TD3", "hyperparameters", "tau", 1e30, "(0, 1]"),
        ("TD3", "hyperparameters", "target_policy_noise", 1e30, "(0, 1]"),
        ("TD3", "hyperparameters", "target_noise_clip", 1e30, "[0, 2]"),
        ("PPO", "policy_kwargs", "log_std_init", 10**30, "[-20, 2]"),
        ("SAC", "policy_kwargs", "clip_mean", 1e30, "[0, 10]"),
        ("PPO", "normalize", "clip_obs", 1e30, "(0, 1000]"),
        ("PPO", "normalize", "clip_reward", 1e30, "(0, 1000]"),
        ("PPO", "normalize", "epsilon", 10.0, "(0, 1]"),
    ],
)
def test_extreme_finite_numbers_are_one_line_naming_key_value_and_range(
    algorithm, section, key, value, allowed
):
    data = {**TINY, "algorithm": algorithm, "hyperparameters": {}}
    data[section] = {**(data.get(section) or {}), key: value}
    with pytest.raises(ValueError) as error:
        TrainConfig.from_dict(data, source="c.yaml")
    text = str(error.value)
    assert "\n" not in text
    assert text.startswith(f"c.yaml: {section}.{key} must be a number in {allowed}"), text
    assert text.endswith(f"got {value!r}"), text


@pytest.mark.parametrize(
    "algorithm, key, value, allowed",
    [
        ("PPO", "n_steps", 10**30, "[1, 10000000]"),
        ("PPO", "batch_size", 10**8, "[1, 10000000]"),
        ("PPO", "n_epochs", 10**5, "[1, 10000]"),
        ("SAC", "buffer_size", 10**12, "[1, 1000000000]"),
        ("SAC", "learning_starts", 10**30, "[0, 10000000000]"),
        ("SAC", "gradient_steps", -2, "[-1, 10000]"),
        ("TD3", "policy_delay", 0, "[1, 10000]"),
    ],
)
def test_every_integer_hyperparameter_has_bounds(algorithm, key, value, allowed):
    """An integer far beyond sense (10**30 steps a rollout overflowed in torch after the
    run folder was made) is one line naming it and its bounds, at construction."""
    data = {**TINY, "algorithm": algorithm, "hyperparameters": {key: value}}
    with pytest.raises(ValueError) as error:
        TrainConfig.from_dict(data, source="c.yaml")
    text = str(error.value)
    assert "\n" not in text and len(text) < 300
    assert text == f"c.yaml: hyperparameters.{key} must be an integer in {allowed}, got {value!r}"


@pytest.mark.parametrize(
    "optimizer_kwargs, message",
    [
        ({"eps": "tiny"}, "policy_kwargs.optimizer_kwargs.eps must be a finite number"),
        ({"eps": float("nan")}, "policy_kwargs.optimizer_kwargs.eps must be a finite number"),
        ({"momentum": 0.9}, "policy_kwargs.optimizer_kwargs: unknown key(s) ['momentum']"),
        ({"lr": 0.1}, "policy_kwargs.optimizer_kwargs: unknown key(s) ['lr']"),
        ([1, 2], "policy_kwargs.optimizer_kwargs must be a mapping"),
    ],
)
def test_optimizer_settings_are_the_optimizers_own(optimizer_kwargs, message):
    """SB3 hands `optimizer_kwargs` to the torch optimizer when the model is built: a key
    Adam does not take, or a text, failed there, after the run folder was made."""
    data = {**TINY, "policy_kwargs": {"net_arch": [8], "optimizer_kwargs": optimizer_kwargs}}
    with pytest.raises(ValueError, match=None) as error:
        TrainConfig.from_dict(data, source="c.yaml")
    assert "\n" not in str(error.value) and message in str(error.value), str(error.value)
    fine = {"eps": 1e-5, "betas": [0.9, 0.99], "amsgrad": True}
    config = TrainConfig.from_dict(
        {**TINY, "policy_kwargs": {"net_arch": [8], "optimizer_kwargs": fine}}, source="c.yaml"
    )
    assert config.policy_kwargs["optimizer_kwargs"] == fine


def test_cli_refuses_vf_coef_1e30_before_any_folder(tmp_path, monkeypatch, capsys):
    monkeypatch.chdir(tmp_path)
    config = {**TINY, "hyperparameters": {**TINY["hyperparameters"], "vf_coef": 10**30}}
    (tmp_path / "c.yaml").write_text(yaml.safe_dump(config))
    assert main(["train", "--config", "c.yaml", "--out", "run", "--no-progress"]) == 2
    err = capsys.readouterr().err
    assert err == (
        "irb140 train: error: c.yaml: hyperparameters.vf_coef must be a number in [0, 10], "
        f"got {10**30}\n"
    )
    assert sorted(p.name for p in tmp_path.iterdir()) == ["c.yaml"]


@pytest.mark.parametrize(
    ("env_kwargs", "message"),
    [
        ({"laps": 0}, "env_kwargs: laps must be an integer >= 1 and <= 10000, got 0"),
        ({"randomization": "nosuch"}, "env_kwargs: unknown randomization 'nosuch'"),
        ({"control_period_s": 1e30}, "env_kwargs: control_period_s must be a finite real"),
    ],
)
def test_env_values_are_checked_as_the_env_checks_them(env_kwargs, message):
    data = {**TINY, "env_kwargs": {**TINY["env_kwargs"], **env_kwargs}}
    with pytest.raises(ValueError, match="^c.yaml: ") as error:
        TrainConfig.from_dict(data, source="c.yaml")
    assert message in str(error.value)


def _sweep(tmp_path, body: str):
    (tmp_path / "train.yaml").write_text(yaml.safe_dump(TINY))
    (tmp_path / "sweep.yaml").write_text(
        f"train_config: train.yaml\ntimesteps: 128\nmetric: path_error_rms_mm_mean\n{body}"
    )
    return tmp_path / "sweep.yaml"


@pytest.mark.parametrize(
    ("body", "message"),
    [
        (
            "grid:\n  env_kwargs.laps: [1, 0]\n",
            "grid configuration c1 (env_kwargs.laps=0) makes the training config invalid",
        ),
        (
            "search:\n  space:\n    env_kwargs.randomization: {choice: [none, nosuch]}\n",
            "search.space.env_kwargs.randomization: the choice value 'nosuch'",
        ),
        (
            "search:\n  space:\n    env_kwargs.laps: {randint: [0, 3]}\n",
            "search.space.env_kwargs.laps: the randint value 0",
        ),
        (
            "grid:\n  hyperparameters.vf_coef: [0.5, 1.0e+30]\n",
            "grid configuration c1 (hyperparameters.vf_coef=1e+30)",
        ),
    ],
)
def test_a_sweep_checks_every_env_value_before_ray_or_a_folder(tmp_path, body, message):
    path = _sweep(tmp_path, body)
    with pytest.raises(ValueError) as error:
        load_sweep(path)
    assert message in str(error.value) and "\n" not in str(error.value), str(error.value)


def test_cli_sweep_refusal_is_one_line_and_leaves_no_folder(tmp_path, monkeypatch, capsys):
    import irb140_agents.sweeps.sweep

    def forbidden(*args, **kwargs):
        raise AssertionError("Ray was started")

    monkeypatch.setattr(irb140_agents.sweeps.sweep, "connect", forbidden)
    monkeypatch.chdir(tmp_path)
    _sweep(tmp_path, "grid:\n  env_kwargs.laps: [1, 0]\n")
    assert main(["sweep", "--config", "sweep.yaml", "--out", "out", "--quiet"]) == 2
    err = capsys.readouterr().err.splitlines()
    assert len(err) == 1 and "env_kwargs.laps=0" in err[0], err
    assert not (tmp_path / "out").exists()
