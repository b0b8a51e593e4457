"""Build Stable-Baselines3 agents and vectorised envs from a `TrainConfig`, and load
trained agents back as policies.

A trained agent is stored either as a training folder (`model.zip`, `vecnormalize.pkl`,
`config.yaml`), as an rl-zoo3 run folder (`irb140_agents.training.zoo`), as a bare SB3 `model.zip`
with its `vecnormalize.pkl` alongside, or as a bundle zip (`agent.zip`: those three files plus
the learning curve), the format of the shipped agents in `irb140_agents/pretrained/`.
"""

from __future__ import annotations

import functools
import io
import pickle
import signal
import zipfile
from pathlib import Path
from typing import Any

import numpy as np

from .config import TrainConfig, algorithm_class, linear_schedule_start

__all__ = [
    "RunLinearSchedule",
    "rollout_steps",
    "linear_schedules",
    "set_linear_schedules",
    "make_vec_env",
    "build_model",
    "algorithm_class",
    "TrainedPolicy",
    "load_trained",
    "BUNDLE_MEMBERS",
]

BUNDLE_MEMBERS = ("model.zip", "vecnormalize.pkl", "config.yaml")


def _make_env(env_id: str, ignore_signals: bool = False, **env_kwargs: Any):
    """One env by `irb140_env.make` (its TimeLimit of the env's own length: laps,
    control period); SB3's `make_vec_env` calls this in each worker.

    In a `SubprocVecEnv` worker (`ignore_signals`) Ctrl-C and SIGTERM are ignored: a
    terminal sends them to the whole process group, and the main process must reach
    its envs to stop cleanly and save the model."""
    import irb140_env  # registers the ids in a fresh subprocess

    if ignore_signals:
        signal.signal(signal.SIGINT, signal.SIG_IGN)
        signal.signal(signal.SIGTERM, signal.SIG_IGN)
    return _speed_saturation_info(irb140_env.make(env_id, **env_kwargs))


def _speed_saturation_info(env):
    """`env` with `info["speed_saturation"]` (bool: the drives' speed clamp acted in the
    step, `loop.last_speed_saturated`) for the task telemetry, as the batched training
    env reports it (`irb140_agents.training.vec_env`)."""
    import gymnasium as gym

    class SpeedSaturationInfo(gym.Wrapper):
        def step(self, action):
            observation, reward, terminated, truncated, info = self.env.step(action)
            loop = getattr(self.env.unwrapped, "loop", None)
            info["speed_saturation"] = bool(getattr(loop, "last_speed_saturated", False))
            return observation, reward, terminated, truncated, info

    return SpeedSaturationInfo(env)


def make_vec_env(
    config: TrainConfig,
    seed: int | None = None,
    monitor_dir: str | None = None,
    n_envs: int | None = None,
    vec_env: str | None = None,
):
    """The training VecEnv: `n_envs` robots from the random streams seeded seed,
    seed + 1, ...: the batched env in this process (`vec_env: batched`, under SB3's
    VecMonitor, monitor file `<monitor_dir>/batched.monitor.csv`), or by SB3's
    `make_vec_env` Monitor-wrapped single envs (`<monitor_dir>/<i>.monitor.csv`, reset
    here with `reset(seed=seed + i)`) in subprocesses (`subproc`) or in this process
    (`dummy`). No normalisation."""
    from stable_baselines3.common.env_util import make_vec_env as sb3_make_vec_env
    from stable_baselines3.common.vec_env import DummyVecEnv, SubprocVecEnv

    seed = config.seed if seed is None else seed
    n_envs = config.n_envs if n_envs is None else n_envs
    kind = vec_env or config.vec_env
    if kind == "batched":
        return _batched_vec_env(config, seed, n_envs, monitor_dir)
    subproc = kind == "subproc" and n_envs > 1
    venv = sb3_make_vec_env(
        functools.partial(_make_env, config.env_id, ignore_signals=subproc),
        n_envs=n_envs,
        seed=seed,
        monitor_dir=monitor_dir,
        env_kwargs=config.env_kwargs,
        vec_env_cls=SubprocVecEnv if subproc else DummyVecEnv,
        vec_env_kwargs={"start_method": "fork"} if subproc else None,
    )
    # The seeded first reset happens here, at construction (as the shipped agents were
    # trained): learning then starts on each stream's second robot, so retraining a
    # shipped config reproduces its agent.
    venv.reset()
    return venv


def _batched_vec_env(config: TrainConfig, seed: int, n_envs: int, monitor_dir: str | None):
    from stable_baselines3.common.vec_env import VecMonitor

    import irb140_env

    from .vec_env import BatchedVecEnv

    # irb140_env.make_vec_env: episodes of the env's own length (laps, control period)
    vector = irb140_env.make_vec_env(
        config.env_id,
        n_envs,
        vectorization_mode="vector_entry_point",
        env_kwargs=config.env_kwargs,
        autoreset_mode="same_step",
    )
    venv = BatchedVecEnv(vector)
    venv.seed(seed)
    file = None if monitor_dir is None else str(Path(monitor_dir) / "batched")
    return VecMonitor(venv, file)


class RunLinearSchedule:
    """rl-zoo3's `lin_<x>` schedule over one run: x falling linearly to 0 at the run's
    total timesteps T, each update taking the line's value at the start of the rollout
    it learns from, x (1 − (n − R) / T) at an update after n env steps, R the env steps
    of one rollout (capped to [0, x]).

    SB3 calls the schedule with progress_remaining p = 1 − n / T after the rollout, so
    a plain x p gives a run of one rollout (a smoke run) a rate of 0 at its only update
    and every run 0 at its last; here the first update learns at x and the last at
    x R / T.

    Args:
        start: x, the rate (or clip range) of the first update.
        rollout_fraction: R / T, one rollout's share of the run.
    """

    def __init__(self, start: float, rollout_fraction: float) -> None:
        self.start = float(start)
        self.rollout_fraction = float(rollout_fraction)

    def __call__(self, progress_remaining: float) -> float:
        return self.start * min(1.0, max(0.0, progress_remaining + self.rollout_fraction))

    def __repr__(self) -> str:
        return f"RunLinearSchedule(start={self.start}, rollout_fraction={self.rollout_fraction})"


def rollout_steps(config: TrainConfig) -> int:
    """Env steps of one rollout, between two learning phases: n_steps x n_envs for PPO
    (SB3's default n_steps 2048), train_freq x n_envs for SAC / TD3 (a train_freq in
    episodes counts as one step: the schedule then shifts by less than a rollout)."""
    hyper = config.hyperparameters
    if config.algorithm.upper() in ("PPO", "RECURRENTPPO"):
        return int(hyper.get("n_steps", 2048)) * config.n_envs
    frequency = hyper.get("train_freq", 1)
    if isinstance(frequency, list | tuple):
        frequency = frequency[0] if len(frequency) < 2 or frequency[1] == "step" else 1
    return int(frequency) * config.n_envs


def linear_schedules(config: TrainConfig, timesteps: int | None = None) -> dict[str, Any]:
    """The config's `lin_<x>` hyperparameters (`learning_rate`, `clip_range`) as
    `RunLinearSchedule`s over `timesteps` (default: the config's) total env steps."""
    total = max(1, int(config.timesteps if timesteps is None else timesteps))
    fraction = rollout_steps(config) / total
    schedules = {}
    for name in ("learning_rate", "clip_range"):
        start = linear_schedule_start(config.hyperparameters.get(name))
        if start is not None:
            schedules[name] = RunLinearSchedule(start, fraction)
    return schedules


SCHEDULE_KEYS = ("learning_rate", "lr_schedule", "clip_range")
"""The model attributes SB3 saves as pickles of their schedule objects."""


def schedule_placeholders(keys: tuple[str, ...] = SCHEDULE_KEYS) -> dict[str, Any]:
    """SB3 `load(custom_objects=...)` for a model's schedules: constants that stand in
    for the pickled schedules (`RunLinearSchedule`, which names the module that defined
    it, so a model saved under an earlier package name could not be unpickled). A loaded
    model acts without them; a resumed one gets its config's schedules back
    (`set_linear_schedules`). `lr_schedule` is rebuilt from `learning_rate` on load."""
    from stable_baselines3.common.utils import FloatSchedule

    values = {"learning_rate": 0.0, "lr_schedule": FloatSchedule(0.0), "clip_range": 0.0}
    return {key: values[key] for key in keys}


def resume_placeholders(config: TrainConfig) -> dict[str, Any]:
    """`schedule_placeholders` for the schedules that `set_linear_schedules` sets again on
    a resumed model (the config's `lin_<x>` ones), and for nothing else."""
    scheduled = linear_schedules(config)
    keys = [k for k in scheduled if k in SCHEDULE_KEYS]
    if "learning_rate" in keys:
        keys.append("lr_schedule")
    return schedule_placeholders(tuple(keys))


def set_linear_schedules(model, config: TrainConfig) -> None:
    """Give a loaded model (a resumed checkpoint) the config's `lin_<x>` schedules over
    the config's total timesteps: the resumed run continues the same line, to 0 at its
    (possibly new) total."""
    from stable_baselines3.common.utils import FloatSchedule

    schedules = linear_schedules(config)
    if "learning_rate" in schedules:
        model.learning_rate = schedules["learning_rate"]
        model._setup_lr_schedule()
    if "clip_range" in schedules and hasattr(model, "clip_range"):
        model.clip_range = FloatSchedule(schedules["clip_range"])


def build_model(
    config: TrainConfig,
    env,
    seed: int | None = None,
    tensorboard_log: str | None = None,
    verbose: int = 0,
):
    """A fresh PPO / SAC / TD3 on `env` with the config's hyperparameters.

    For TD3 a `action_noise_std` hyperparameter (fraction of the action range) becomes a
    `NormalActionNoise`; a `learning_rate` or `clip_range` of "lin_<x>" (rl-zoo3's
    convention) a schedule decaying linearly from x to 0 over the config's `timesteps`
    (`RunLinearSchedule`: each update at the value of its rollout's start).
    """
    cls = algorithm_class(config.algorithm)
    hyper = {**config.hyperparameters, **linear_schedules(config)}
    if "action_noise_std" in hyper:
        from stable_baselines3.common.noise import NormalActionNoise

        n = env.action_space.shape[0]
        std = float(hyper.pop("action_noise_std"))
        hyper["action_noise"] = NormalActionNoise(np.zeros(n), std * np.ones(n))
    policy_kwargs = dict(config.policy_kwargs)
    if "activation_fn" in policy_kwargs and isinstance(policy_kwargs["activation_fn"], str):
        import torch

        policy_kwargs["activation_fn"] = getattr(torch.nn, policy_kwargs["activation_fn"])
    if "optimizer_class" in policy_kwargs and isinstance(policy_kwargs["optimizer_class"], str):
        import torch

        policy_kwargs["optimizer_class"] = getattr(torch.optim, policy_kwargs["optimizer_class"])
    return cls(
        config.policy,
        env,
        seed=config.seed if seed is None else seed,
        policy_kwargs=policy_kwargs or None,
        tensorboard_log=tensorboard_log,
        verbose=verbose,
        device="cpu",
        **hyper,
    )


class TrainedPolicy:
    """A trained SB3 model with its observation normalisation, as a policy.

    `predict` normalises the raw env observation with the training's running statistics
    (`VecNormalize.normalize_obs`, which never updates them) and calls the model's
    deterministic `predict`.

    Args:
        normalizer: the training's `VecNormalize` (a live one or one unpickled from
            `vecnormalize.pkl`), or None for a model trained without normalisation.
    """

    def __init__(self, name: str, model, normalizer: Any, config: TrainConfig) -> None:
        self.name = name
        self.model = model
        self.normalizer = normalizer
        self.config = config
        env_kwargs = config.env_constructor_kwargs()
        env_kwargs.pop("render_mode", None)
        self.env_kwargs = env_kwargs

    @property
    def obs_rms(self):
        """The observation statistics (None without observation normalisation)."""
        if self.normalizer is None or not self.normalizer.norm_obs:
            return None
        return self.normalizer.obs_rms

    def normalize(self, observation: np.ndarray) -> np.ndarray:
        if self.normalizer is None:
            return observation
        return self.normalizer.normalize_obs(observation)

    def predict(self, observation, state=None, episode_start=None, deterministic=True):
        observation = np.asarray(observation, dtype=np.float32)
        return self.model.predict(
            self.normalize(observation),
            state=state,
            episode_start=episode_start,
            deterministic=deterministic,
        )


def _read_members(path: Path) -> dict[str, bytes]:
    """The model, normalisation and config bytes of a folder (ours or an rl-zoo3 run),
    bundle or bare model."""
    if path.is_dir():
        from .zoo import is_zoo_run, zoo_run_members

        if is_zoo_run(path):
            return zoo_run_members(path)
        files = {name: path / name for name in BUNDLE_MEMBERS}
        if not files["model.zip"].is_file():
            raise ValueError(f"{path}: no model.zip in this folder")
        return {name: f.read_bytes() for name, f in files.items() if f.is_file()}
    if not path.is_file():
        raise ValueError(f"model file not found: {path}")
    try:
        with zipfile.ZipFile(path) as archive:
            names = set(archive.namelist())
            if "model.zip" in names:  # a bundle
                return {n: archive.read(n) for n in BUNDLE_MEMBERS if n in names}
            if "data" not in names:
                raise ValueError(
                    f"{path}: neither an agent bundle (model.zip inside) nor an SB3 model"
                )
    except zipfile.BadZipFile:
        raise ValueError(f"{path}: not a valid zip file (corrupted or wrong format)") from None
    members = {"model.zip": path.read_bytes()}
    # The statistics saved with this model first: best_model.zip's are
    # best_vecnormalize.pkl (irb140_agents.training.train), not the final vecnormalize.pkl beside
    # it.
    own = [path.stem + "_vecnormalize.pkl"]
    if path.stem.endswith("_model"):
        own.insert(0, path.stem.removesuffix("_model") + "_vecnormalize.pkl")
    for name, candidates in (
        ("vecnormalize.pkl", [*own, "vecnormalize.pkl"]),
        ("config.yaml", ["config.yaml"]),
    ):
        for candidate in candidates:
            if (path.parent / candidate).is_file():
                members[name] = (path.parent / candidate).read_bytes()
                break
    # checkpoints: rl_model_N_steps.zip + rl_model_vecnormalize_N_steps.pkl
    if "vecnormalize.pkl" not in members and "_steps" in path.stem:
        prefix, _, rest = path.stem.rpartition("_")
        head, _, steps = prefix.rpartition("_")
        candidate = path.parent / f"{head}_vecnormalize_{steps}_steps.pkl"
        if candidate.is_file():
            members["vecnormalize.pkl"] = candidate.read_bytes()
    if "config.yaml" not in members and (path.parent.parent / "config.yaml").is_file():
        members["config.yaml"] = (path.parent.parent / "config.yaml").read_bytes()
    return members


def load_trained(
    path: str | Path, name: str | None = None, expect_env_kwargs: dict[str, Any] | None = None
) -> TrainedPolicy:
    """Load a trained agent (folder, bundle zip or SB3 model zip) as a `TrainedPolicy`.

    Raises:
        ValueError: a missing file, a corrupted zip, a missing config, or a model whose
            action or observation space does not match the env its config describes;
            the message names the file.
    """
    import yaml

    path = Path(path)
    members = _read_members(path)
    if "config.yaml" not in members:
        raise ValueError(f"{path}: no config.yaml with it (needed to rebuild its env)")
    try:
        config = TrainConfig.from_dict(yaml.safe_load(members["config.yaml"]), source=str(path))
    except yaml.YAMLError:
        raise ValueError(f"{path}: its config.yaml is not valid YAML") from None
    if expect_env_kwargs:
        config.env_kwargs.update(expect_env_kwargs)
    cls = algorithm_class(config.algorithm)
    try:
        model = cls.load(
            io.BytesIO(members["model.zip"]), device="cpu", custom_objects=schedule_placeholders()
        )
    except Exception as error:  # SB3 raises many kinds on a damaged archive
        raise ValueError(
            f"{path}: cannot load the {config.algorithm} model ({error.__class__.__name__}: "
            f"{str(error).splitlines()[0] if str(error) else ''}); corrupted or another algorithm"
        ) from None
    normalizer = None
    if "vecnormalize.pkl" in members:
        from stable_baselines3.common.vec_env import VecNormalize

        try:
            normalizer = pickle.loads(members["vecnormalize.pkl"])
        except Exception:
            raise ValueError(f"{path}: its vecnormalize.pkl is corrupted") from None
        if not isinstance(normalizer, VecNormalize):
            raise ValueError(f"{path}: its vecnormalize.pkl holds no VecNormalize statistics")
    elif config.normalize and config.normalize.get("norm_obs", True):
        raise ValueError(f"{path}: trained with VecNormalize but no vecnormalize.pkl found")
    policy = TrainedPolicy(name or str(path), model, normalizer, config)
    _check_spaces(policy, path)
    return policy


def _check_spaces(policy: TrainedPolicy, path: Path) -> None:
    import irb140_env

    from ..env_versions import bare_id

    env_class = irb140_env.env_class(bare_id(policy.config.env_id))
    fixed = "none" if "none" in env_class.presets else "nominal"  # no draw needed
    env = env_class(**{**policy.env_kwargs, "randomization": fixed})
    model = policy.model
    if model.action_space.shape != env.action_space.shape:
        raise ValueError(
            f"{path}: model acts with shape {model.action_space.shape} but its env "
            f"(action_mode={env.action_mode!r}) expects {env.action_space.shape}"
        )
    if model.observation_space.shape != env.observation_space.shape:
        raise ValueError(
            f"{path}: model observes shape {model.observation_space.shape} but its env "
            f"expects {env.observation_space.shape}"
        )
    if policy.obs_rms is not None and np.shape(policy.obs_rms.mean) != env.observation_space.shape:
        raise ValueError(f"{path}: normalisation statistics do not match the observation size")
    env.close()
