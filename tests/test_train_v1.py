"""CI smoke test of every v1 training path: the shipped v1 configs (gains, residual,
gains+residual; a preset mixture, the observation history, the batched env) and a
RecurrentPPO policy, each trained for ~2 000 steps through `irb140_agents.training.train.train` and
loaded back as a policy that `irb140 evaluate` runs."""

from pathlib import Path

import numpy as np
import pytest

pytest.importorskip("stable_baselines3")
pytest.importorskip("sb3_contrib")

from irb140_agents.evaluation.loop import evaluate_policy  # noqa: E402
from irb140_agents.policies import resolve_policy  # noqa: E402
from irb140_agents.resources import CONFIGS, shipped_file  # noqa: E402
from irb140_agents.training.config import TrainConfig, load_config  # noqa: E402
from irb140_agents.training.train import train  # noqa: E402
from irb140_env.envs.episode import HISTORY_FRAME_SIZE  # noqa: E402

V1_CONFIGS = ("ppo_gains_v1", "ppo_residual_v1", "ppo_gains_residual_v1")


def smoke(config: TrainConfig, algorithm: str | None = None) -> dict:
    """The config shrunk to seconds: 1-lap episodes, 4 robots, tiny networks."""
    data = config.to_dict()
    data["env_kwargs"]["laps"] = 1
    data.update(
        n_envs=4,
        timesteps=2048,
        eval={"episodes": 1, "seed": 10_000, "freq": 2048, "laps": 1},
        checkpoint_freq=2048,
        policy_kwargs={**data["policy_kwargs"], "net_arch": [16, 16]},
    )
    data["hyperparameters"] = {**data["hyperparameters"], "n_steps": 128, "n_epochs": 2}
    data["hyperparameters"]["batch_size"] = 128
    if algorithm is not None:
        data["algorithm"] = algorithm
        data["policy"] = "MlpLstmPolicy"
        data["policy_kwargs"] = {"net_arch": [16], "lstm_hidden_size": 16}
    return data


@pytest.mark.parametrize("name", V1_CONFIGS)
def test_shipped_v1_config_trains_and_evaluates(tmp_path: Path, name: str):
    config = load_config(shipped_file(CONFIGS, f"{name}.yaml"))
    assert config.env_id == "IRB140/CircleTracking-v1"
    mixture = config.env_kwargs["randomization"]  # trained on a preset mixture
    presets = mixture["mixture"] if isinstance(mixture, dict) else mixture.split("+")
    assert {"paper", "wide", "industrial"} <= set(presets)
    history = config.env_kwargs["history_steps"]
    assert history > 0
    out = tmp_path / name
    train(TrainConfig.from_dict(smoke(config)), out, progress_bar=False)
    policy = resolve_policy(str(out / "agent.zip"))
    n_obs = policy.model.observation_space.shape[0]
    assert n_obs == policy.model.action_space.shape[0] + 16 + HISTORY_FRAME_SIZE * history
    summary, episodes = evaluate_policy(policy, [100_000, 100_001], "industrial", laps=1)
    assert summary["batched"] and len(episodes) == 2
    assert np.isfinite(summary["path_error_rms_mm_mean"])


def test_recurrent_ppo_trains_and_carries_its_state(tmp_path: Path):
    config = load_config(shipped_file(CONFIGS, "ppo_gains_v1.yaml"))
    data = smoke(config, algorithm="RecurrentPPO")
    data["env_kwargs"]["history_steps"] = 0  # the LSTM is the memory
    out = tmp_path / "recurrent"
    train(TrainConfig.from_dict(data), out, progress_bar=False)
    policy = resolve_policy(str(out))
    assert type(policy.model).__name__ == "RecurrentPPO"
    observation = np.zeros((2, policy.model.observation_space.shape[0]), dtype=np.float32)
    _, state = policy.predict(observation, state=None, episode_start=np.ones(2, dtype=bool))
    assert state is not None and np.shape(state[0])[1] == 2  # (layers, robots, hidden)
    summary, _ = evaluate_policy(policy, [100_000, 100_001], "paper", laps=1)
    assert np.isfinite(summary["path_error_rms_mm_mean"])
