"""Training configurations: one YAML file per agent in `irb140_agents/configs/` (shipped with the
package; `configs/` in a clone links to it), validated on load.

A configuration (all keys but `algorithm` optional)::

    algorithm: PPO                 # PPO, SAC, TD3 or RecurrentPPO (sb3-contrib)
    env_id: IRB140/CircleTracking-v0
    env_kwargs: {action_mode: gains, randomization: paper}
    n_envs: 2
    vec_env: batched               # batched (one process), subproc or dummy
    normalize: {norm_obs: true, norm_reward: true, clip_obs: 10.0}   # or false
    timesteps: 1000000
    seed: 0                        # training envs are seeded seed, seed + 1, ...
    policy: MlpPolicy
    policy_kwargs: {net_arch: [64, 64]}
    hyperparameters: {learning_rate: 0.0003, n_steps: 1024}   # or learning_rate: lin_0.0003
    eval: {episodes: 10, seed: 10000, freq: 50000, laps: 3}   # fixed robots, never trained on
    checkpoint_freq: 100000        # default and upper bound: 10 % of timesteps

Every nested mapping is checked against what consumes it: `env_kwargs` against the
env's constructor, `hyperparameters` against the algorithm's (plus `action_noise_std`
for SAC/TD3), `normalize` against `VecNormalize`'s, `policy_kwargs` against the
policy class's; an unknown key gives the same one-line "unknown key(s) ...; allowed:
..." as the top level.

Seeds (disjoint by construction): the training envs draw their robots from the random
streams seeded `seed .. seed + n_envs - 1`; the periodic evaluation uses
`reset(seed=eval.seed + i)`; the acceptance evaluation (`irb140 evaluate`) defaults to
seeds from `EVALUATE_SEED` = 100 000; the best-fixed-gains grid search uses the
training robots `reset(seed=i)`, i < 8
(`python -m irb140_agents.baselines.analytic --search --robots 8`).

Importing this module imports neither torch nor Stable-Baselines3; validating a config
(`TrainConfig.from_dict`, `load_config`) does, to read the constructors' signatures.

Here: `load_config`. The rest lives by concept, and is re-exported here, where users
import it: the keys, defaults and bounds (`config_schema`: `ALGORITHMS`, `INT_RANGES`,
`Range`, `HYPERPARAMETER_RANGES`, `algorithm_class`, ...), the per-key checks
(`config_checks`), the validated configuration (`train_config`: `TrainConfig`).
"""

from __future__ import annotations

from pathlib import Path

from .config_schema import (
    ALGORITHMS,
    EVALUATE_SEED,
    HYPERPARAMETER_RANGES,
    INT_RANGES,
    MAX_SEED,
    MAX_TIMESTEPS,
    NORMALIZE_RANGES,
    PERIODIC_EVAL_SEED,
    POLICY_RANGES,
    RESUME_KEYS,
    SCHEDULE_PREFIX,
    VEC_ENVS,
    Range,
    algorithm_class,
    hyperparameter_range,
    linear_schedule_start,
)
from .train_config import TrainConfig

__all__ = [
    "ALGORITHMS",
    "TrainConfig",
    "algorithm_class",
    "load_config",
    "EVALUATE_SEED",
    "MAX_SEED",
    "MAX_TIMESTEPS",
    "PERIODIC_EVAL_SEED",
    "RESUME_KEYS",
    "HYPERPARAMETER_RANGES",
    "NORMALIZE_RANGES",
    "POLICY_RANGES",
    "Range",
    "hyperparameter_range",
    "INT_RANGES",
    "linear_schedule_start",
    "VEC_ENVS",
    "SCHEDULE_PREFIX",
]


def load_config(path: str | Path) -> TrainConfig:
    """Read and validate a YAML training configuration: a file, or the name of a shipped
    config (`ppo_gains`, see `irb140_agents.resources.shipped_configs()`).

    Raises:
        ValueError: a missing or unreadable file, invalid YAML or an invalid config.
    """
    import yaml

    from ..resources import config_path

    path = config_path(path)
    try:
        data = yaml.safe_load(path.read_text())
    except yaml.YAMLError as error:
        raise ValueError(f"{path}: invalid YAML ({error.__class__.__name__})") from None
    except (OSError, UnicodeDecodeError) as error:
        raise ValueError(f"{path}: cannot read ({error.__class__.__name__})") from None
    return TrainConfig.from_dict(data, source=str(path))
