"""Training configurations: one YAML file per agent in `agents/configs/` (shipped with the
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
training robots `reset(seed=i)`, i < 8 (`python -m agents.baselines --search --robots 8`).

Importing this module imports neither torch nor Stable-Baselines3; validating a config
(`TrainConfig.from_dict`, `load_config`) does, to read the constructors' signatures.
"""

from __future__ import annotations

import collections.abc
import copy
import inspect
import math
import types
import typing
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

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
    "linear_schedule_start",
]

ALGORITHMS = ("PPO", "SAC", "TD3", "RecurrentPPO")
VEC_ENVS = ("batched", "subproc", "dummy")
EVALUATE_SEED = 100_000
MAX_SEED = 2**32 - 1
"""The largest training seed: numpy's global seed (SB3 seeds it) is 32-bit."""
MAX_TIMESTEPS = 10**10
"""The most env steps a run may ask for: ~60 days at 2 000 steps/s."""
PERIODIC_EVAL_SEED = 10_000
_KEYS = {
    "algorithm",
    "env_id",
    "env_kwargs",
    "n_envs",
    "vec_env",
    "normalize",
    "timesteps",
    "seed",
    "policy",
    "policy_kwargs",
    "hyperparameters",
    "eval",
    "checkpoint_freq",
    "description",
}
_DEFAULT_NORMALIZE = {"norm_obs": True, "norm_reward": True, "clip_obs": 10.0}
_DEFAULT_EVAL = {"episodes": 10, "seed": PERIODIC_EVAL_SEED, "freq": 50_000, "laps": 3}
# The keys that define what a checkpoint is: resuming with any of them changed would
# continue another experiment (`timesteps`, `checkpoint_freq`, `vec_env`, `description`
# and `eval.freq` may change on resume).
RESUME_KEYS = (
    "algorithm",
    "env_id",
    "env_kwargs",
    "n_envs",
    "normalize",
    "seed",
    "policy",
    "policy_kwargs",
    "hyperparameters",
)
# Set by the config's own keys or by the factory, never as hyperparameters.
_RESERVED_HYPERPARAMETERS = {
    "self",
    "policy",
    "env",
    "seed",
    "policy_kwargs",
    "tensorboard_log",
    "verbose",
    "device",
    "_init_setup_model",
    "action_noise",  # an object: give `action_noise_std` instead (SAC, TD3)
    "replay_buffer_class",
    "rollout_buffer_class",
}
_POSITIVE_INTS = ("n_steps", "batch_size", "n_epochs", "buffer_size", "policy_delay")
_NON_NEGATIVE_INTS = ("learning_starts",)
_POSITIVE_NUMBERS = ("learning_rate", "clip_range", "max_grad_norm", "target_policy_noise")
# rl-zoo3's convention: "lin_<x>" decays linearly from x at the start to 0 at the end.
SCHEDULE_PREFIX = "lin_"
_SCHEDULABLE = ("learning_rate", "clip_range")
_UNIT_INTERVAL = ("gamma", "gae_lambda", "tau")  # (0, 1]
_NET_ARCH_KEYS = {
    "PPO": ("pi", "vf"),
    "RecurrentPPO": ("pi", "vf"),
    "SAC": ("pi", "qf"),
    "TD3": ("pi", "qf"),
}


def algorithm_class(name: str):
    """The SB3 (or sb3-contrib: RecurrentPPO) class of an `ALGORITHMS` name."""
    from sb3_contrib import RecurrentPPO
    from stable_baselines3 import PPO, SAC, TD3

    classes = {"PPO": PPO, "SAC": SAC, "TD3": TD3, "RECURRENTPPO": RecurrentPPO}
    return classes[name.upper()]


def _is_int(value: Any) -> bool:
    return isinstance(value, int) and not isinstance(value, bool)


def _is_number(value: Any) -> bool:
    return (
        isinstance(value, (int, float))
        and not isinstance(value, bool)
        and math.isfinite(float(value))
    )


def _accepts(annotation: Any, value: Any) -> bool | None:
    """Whether the YAML `value` (null, bool, int, float, text, list or mapping) has the
    type `annotation` of a constructor parameter; None when that cannot be told."""
    origin = typing.get_origin(annotation)
    if origin in (typing.Union, types.UnionType):
        verdicts = [_accepts(member, value) for member in typing.get_args(annotation)]
        if True in verdicts:
            return True
        return None if None in verdicts else False
    simple = {
        type(None): lambda v: v is None,
        bool: lambda v: isinstance(v, bool),
        int: _is_int,
        float: _is_number,
        str: lambda v: isinstance(v, str),
        dict: lambda v: isinstance(v, dict),
        list: lambda v: isinstance(v, list),
    }
    check = simple.get(origin or annotation)
    if check is not None:
        return check(value)
    if origin in (tuple, type, collections.abc.Callable) or annotation is type:
        return False  # no YAML value is a tuple, a class or a function
    return None


def _describe(annotation: Any) -> list[str]:
    """What YAML values `annotation` accepts, in words ("a number", "null", ...)."""
    origin = typing.get_origin(annotation)
    if origin in (typing.Union, types.UnionType):
        return [w for member in typing.get_args(annotation) for w in _describe(member)]
    words = {
        type(None): "null",
        bool: "true or false",
        int: "an integer",
        float: "a number",
        str: "text",
        dict: "a mapping",
        list: "a list",
    }
    word = words.get(origin or annotation)
    return [] if word is None else [word]


def _check_types(source: str, section: str, data: dict[str, Any], function, skip=()) -> None:
    """Each value of `data` against the annotation of `function`'s parameter of its name
    (SB3's constructors are annotated), before SB3 would fail on it with a traceback."""
    parameters = inspect.signature(function).parameters
    for name, value in data.items():
        if name in skip or name not in parameters:
            continue
        annotation = parameters[name].annotation
        if annotation is inspect.Parameter.empty or _accepts(annotation, value) is not False:
            continue
        allowed = " or ".join(_describe(annotation)) or "a value YAML cannot hold"
        raise ValueError(f"{source}: {section}.{name} must be {allowed}, got {value!r}")


def _check_keys(source: str, section: str, data: dict[str, Any], allowed: set[str]) -> None:
    unknown = sorted(set(data) - allowed)
    if unknown:
        raise ValueError(
            f"{source}: {section}: unknown key(s) {unknown}; allowed: {sorted(allowed)}"
        )


def _parameters(function) -> set[str]:
    return {
        name
        for name, p in inspect.signature(function).parameters.items()
        if p.kind not in (p.VAR_POSITIONAL, p.VAR_KEYWORD) and name != "self"
    }


def linear_schedule_start(value: Any) -> float | None:
    """The start value of an rl-zoo3 linear schedule string ("lin_0.0003" -> 0.0003),
    or None if `value` is not one (not a string, no "lin_" prefix, or not a finite
    number > 0 after it)."""
    if not isinstance(value, str) or not value.startswith(SCHEDULE_PREFIX):
        return None
    try:
        start = float(value[len(SCHEDULE_PREFIX) :])
    except ValueError:
        return None
    return start if math.isfinite(start) and start > 0 else None


def _auto(value: str, allow_start: bool) -> bool:
    """SB3's automatic entropy settings: "auto", or (`allow_start`) "auto_<x>", x > 0 the
    initial coefficient."""
    if value == "auto":
        return True
    if not (allow_start and value.startswith("auto_")):
        return False
    try:
        start = float(value.removeprefix("auto_"))
    except ValueError:
        return False
    return math.isfinite(start) and start > 0


def _positive_int(
    source: str, name: str, value: Any, minimum: int = 1, maximum: int | None = None
) -> None:
    if not _is_int(value) or value < minimum or (maximum is not None and value > maximum):
        if maximum is not None:
            what = f"an integer in [{minimum}, {maximum}]"
        else:
            what = "a positive integer" if minimum == 1 else f"an integer >= {minimum}"
        raise ValueError(f"{source}: {name} must be {what}, got {value!r}")


@dataclass
class TrainConfig:
    """A validated training configuration (see the module docstring for the keys).

    `checkpoint_freq` None (the default) means every 10 % of `timesteps`; see
    `checkpoint_every`.
    """

    algorithm: str
    env_id: str = "IRB140/CircleTracking-v0"
    env_kwargs: dict[str, Any] = field(default_factory=dict)
    n_envs: int = 2
    vec_env: str = "subproc"
    normalize: dict[str, Any] | None = field(default_factory=lambda: dict(_DEFAULT_NORMALIZE))
    timesteps: int = 100_000
    seed: int = 0
    policy: str = "MlpPolicy"
    policy_kwargs: dict[str, Any] = field(default_factory=dict)
    hyperparameters: dict[str, Any] = field(default_factory=dict)
    eval: dict[str, Any] = field(default_factory=lambda: dict(_DEFAULT_EVAL))
    checkpoint_freq: int | None = None
    description: str = ""

    @classmethod
    def from_dict(cls, data: Any, source: str = "config") -> TrainConfig:
        """Validate a parsed YAML mapping.

        Raises:
            ValueError: not a mapping, an unknown key at any level (listing the allowed
                ones), an unknown algorithm, env_id, vec_env or policy, or a bad number.
        """
        if not isinstance(data, dict):
            raise ValueError(f"{source}: expected a mapping of keys, got {type(data).__name__}")
        unknown = sorted(set(data) - _KEYS)
        if unknown:
            raise ValueError(f"{source}: unknown key(s) {unknown}; allowed: {sorted(_KEYS)}")
        if "algorithm" not in data:
            raise ValueError(f"{source}: missing 'algorithm'; choose from {list(ALGORITHMS)}")
        data = copy.deepcopy(data)
        canonical = {name.upper(): name for name in ALGORITHMS}
        algorithm = canonical.get(str(data["algorithm"]).upper())
        if algorithm is None:
            raise ValueError(
                f"{source}: unknown algorithm {data['algorithm']!r}; choose from {list(ALGORITHMS)}"
            )
        data["algorithm"] = algorithm
        normalize = data.get("normalize", dict(_DEFAULT_NORMALIZE))
        if normalize is True:
            normalize = dict(_DEFAULT_NORMALIZE)
        if normalize is False or normalize is None:
            normalize = None
        data["normalize"] = normalize
        for name in ("env_kwargs", "policy_kwargs", "hyperparameters", "eval"):
            if name in data and data[name] is None:
                data[name] = {}
            if name in data and not isinstance(data[name], dict):
                raise ValueError(
                    f"{source}: {name} must be a mapping, got {type(data[name]).__name__}"
                )
        if normalize is not None and not isinstance(normalize, dict):
            raise ValueError(f"{source}: normalize must be a mapping, true or false")
        if "description" in data and data["description"] is None:
            data["description"] = ""
        config = cls(**data)
        config._validate(source)
        return config

    # ------------------------------------------------------------------ validation
    def _validate(self, source: str) -> None:
        if self.vec_env not in VEC_ENVS:
            raise ValueError(
                f"{source}: unknown vec_env {self.vec_env!r}; choose from {list(VEC_ENVS)}"
            )
        _positive_int(source, "n_envs", self.n_envs)
        _positive_int(source, "timesteps", self.timesteps, maximum=MAX_TIMESTEPS)
        if self.checkpoint_freq is not None:
            _positive_int(source, "checkpoint_freq", self.checkpoint_freq)
        _positive_int(source, "seed", self.seed, minimum=0, maximum=MAX_SEED)
        if not isinstance(self.description, str):
            raise ValueError(f"{source}: description must be text")
        self._validate_env(source)
        self._validate_eval(source)
        self._validate_sb3(source)

    def _validate_env(self, source: str) -> None:
        import irb140_env

        env_id = str(self.env_id).removeprefix("irb140_env:")
        if env_id not in irb140_env.ENV_IDS:
            choices = sorted(irb140_env.ENV_IDS)
            raise ValueError(f"{source}: unknown env_id {self.env_id!r}; choose from {choices}")
        env_class = irb140_env.env_class(env_id)  # v1 has arguments v0 lacks
        _check_keys(source, "env_kwargs", self.env_kwargs, _parameters(env_class.__init__))
        if self.env_kwargs.get("controller_options") is not None:
            # The env checks them only after planning its reference: refuse them first.
            import inspect

            from irb140_env.control.factory import check_controller_options

            parameters = inspect.signature(env_class.__init__).parameters
            default = getattr(parameters.get("base_controller"), "default", "orbital")
            base = self.env_kwargs.get("base_controller", default)
            try:
                check_controller_options(str(base), self.env_kwargs["controller_options"])
            except ValueError as error:
                raise ValueError(f"{source}: env_kwargs.controller_options: {error}") from None
        from irb140_env.envs.randomization import EVALUATION_ONLY_PRESETS, preset_names

        spec = self.env_kwargs.get("randomization")
        held_out = [name for name in preset_names(spec) if name in EVALUATION_ONLY_PRESETS]
        if held_out:
            raise ValueError(
                f"{source}: env_kwargs.randomization {spec!r} trains on the evaluation-only "
                f"preset(s) {held_out}; train on others (the robots must stay unseen)"
            )

    def _validate_eval(self, source: str) -> None:
        _check_keys(source, "eval", self.eval, set(_DEFAULT_EVAL))
        self.eval = {**_DEFAULT_EVAL, **self.eval}
        for name in ("episodes", "freq", "laps"):
            _positive_int(source, f"eval.{name}", self.eval[name])
        _positive_int(source, "eval.seed", self.eval["seed"], minimum=0)

    def _validate_sb3(self, source: str) -> None:
        import torch
        from stable_baselines3.common.vec_env import VecNormalize

        cls = algorithm_class(self.algorithm)
        allowed = _parameters(cls.__init__) - _RESERVED_HYPERPARAMETERS
        if self.algorithm in ("SAC", "TD3"):
            allowed.add("action_noise_std")
        hyper = self.hyperparameters
        _check_keys(source, "hyperparameters", hyper, allowed)
        for name in _POSITIVE_INTS:
            if name in hyper:
                _positive_int(source, f"hyperparameters.{name}", hyper[name])
        for name in _NON_NEGATIVE_INTS:
            if name in hyper:
                _positive_int(source, f"hyperparameters.{name}", hyper[name], minimum=0)
        for name in _POSITIVE_NUMBERS:
            if name not in hyper:
                continue
            value = hyper[name]
            if name in _SCHEDULABLE and isinstance(value, str):
                if linear_schedule_start(value) is None:
                    raise ValueError(
                        f"{source}: hyperparameters.{name} must be a number > 0 or "
                        f"'{SCHEDULE_PREFIX}<number > 0>' (linear decay to 0), got {value!r}"
                    )
            elif not (_is_number(value) and value > 0):
                raise ValueError(
                    f"{source}: hyperparameters.{name} must be a number > 0, got {value!r}"
                )
        for name in _UNIT_INTERVAL:
            if name in hyper and not (_is_number(hyper[name]) and 0 < hyper[name] <= 1):
                raise ValueError(
                    f"{source}: hyperparameters.{name} must be a number in (0, 1], "
                    f"got {hyper[name]!r}"
                )
        _check_types(source, "hyperparameters", hyper, cls.__init__, skip=_SCHEDULABLE)
        for name, what in (
            ("ent_coef", "'auto' or 'auto_<number > 0>'"),
            ("target_entropy", "'auto'"),
        ):
            value = hyper.get(name)
            if isinstance(value, str) and not _auto(value, allow_start=name == "ent_coef"):
                raise ValueError(
                    f"{source}: hyperparameters.{name} must be a number or {what}, got {value!r}"
                )
        if "action_noise_std" in hyper and not (
            _is_number(hyper["action_noise_std"]) and hyper["action_noise_std"] >= 0
        ):
            raise ValueError(
                f"{source}: hyperparameters.action_noise_std must be a number >= 0, "
                f"got {hyper['action_noise_std']!r}"
            )

        if self.normalize is not None:
            allowed = _parameters(VecNormalize.__init__) - {"venv", "training"}
            _check_keys(source, "normalize", self.normalize, allowed)
            for name in ("clip_obs", "clip_reward", "epsilon"):
                value = self.normalize.get(name, 1.0)
                if not (_is_number(value) and value > 0):
                    raise ValueError(
                        f"{source}: normalize.{name} must be a number > 0, got {value!r}"
                    )
            for name in ("norm_obs", "norm_reward"):
                if not isinstance(self.normalize.get(name, True), bool):
                    raise ValueError(
                        f"{source}: normalize.{name} must be true or false, "
                        f"got {self.normalize[name]!r}"
                    )
            if "gamma" in self.normalize and not (
                _is_number(self.normalize["gamma"]) and 0 < self.normalize["gamma"] <= 1
            ):
                raise ValueError(
                    f"{source}: normalize.gamma must be a number in (0, 1], "
                    f"got {self.normalize['gamma']!r}"
                )

        if self.policy not in cls.policy_aliases:
            raise ValueError(
                f"{source}: unknown policy {self.policy!r} for {self.algorithm}; "
                f"choose from {sorted(cls.policy_aliases)}"
            )
        policy_cls = cls.policy_aliases[self.policy]
        allowed = _parameters(policy_cls.__init__) - {
            "observation_space",
            "action_space",
            "lr_schedule",
        }
        _check_keys(source, "policy_kwargs", self.policy_kwargs, allowed)
        if "net_arch" in self.policy_kwargs:
            self._validate_net_arch(source, self.policy_kwargs["net_arch"])
        if "activation_fn" in self.policy_kwargs:
            name = self.policy_kwargs["activation_fn"]
            module = getattr(torch.nn, name, None) if isinstance(name, str) else None
            if not (
                isinstance(module, type)
                and issubclass(module, torch.nn.Module)
                and module.__module__ == torch.nn.modules.activation.__name__
            ):
                raise ValueError(
                    f"{source}: policy_kwargs.activation_fn must name a torch.nn activation "
                    f"(e.g. 'Tanh', 'ReLU'), got {name!r}"
                )
        if "optimizer_class" in self.policy_kwargs:
            name = self.policy_kwargs["optimizer_class"]
            optimizer = getattr(torch.optim, name, None) if isinstance(name, str) else None
            if not (isinstance(optimizer, type) and issubclass(optimizer, torch.optim.Optimizer)):
                raise ValueError(
                    f"{source}: policy_kwargs.optimizer_class must name a torch.optim "
                    f"optimizer (e.g. 'Adam', 'RMSprop'), got {name!r}"
                )
        _check_types(
            source,
            "policy_kwargs",
            self.policy_kwargs,
            policy_cls.__init__,
            skip=("net_arch", "activation_fn", "optimizer_class"),
        )

    def _validate_net_arch(self, source: str, net_arch: Any) -> None:
        def layers_ok(layers: Any) -> bool:
            return isinstance(layers, list) and all(_is_int(n) and n >= 1 for n in layers)

        keys = _NET_ARCH_KEYS[self.algorithm]
        if isinstance(net_arch, dict):
            _check_keys(source, "policy_kwargs.net_arch", net_arch, set(keys))
            bad = {k: v for k, v in net_arch.items() if not layers_ok(v)}
        else:
            bad = {} if layers_ok(net_arch) else {"net_arch": net_arch}
        if bad:
            raise ValueError(
                f"{source}: policy_kwargs.net_arch must be a list of layer sizes >= 1 (e.g. "
                f"[64, 64]) or a mapping {{{', '.join(f'{k}: [...]' for k in keys)}}}, "
                f"got {net_arch!r}"
            )

    # ------------------------------------------------------------------- queries
    def checkpoint_every(self) -> int:
        """Env steps between checkpoints: `checkpoint_freq`, at most 10 % of the run."""
        tenth = max(1, math.ceil(self.timesteps / 10))
        return tenth if self.checkpoint_freq is None else min(self.checkpoint_freq, tenth)

    def env_constructor_kwargs(self) -> dict[str, Any]:
        """The keyword arguments the env is built with: the registered id's own (e.g.
        `action_mode` of `IRB140/CircleTrackingResidual-v0`) updated by `env_kwargs`."""
        import irb140_env

        registered = irb140_env.ENV_IDS[str(self.env_id).removeprefix("irb140_env:")]
        return {**copy.deepcopy(registered), **copy.deepcopy(self.env_kwargs)}

    def to_dict(self) -> dict[str, Any]:
        return {
            "algorithm": self.algorithm,
            "description": self.description,
            "env_id": self.env_id,
            "env_kwargs": copy.deepcopy(self.env_kwargs),
            "n_envs": self.n_envs,
            "vec_env": self.vec_env,
            "normalize": copy.deepcopy(self.normalize) if self.normalize else False,
            "timesteps": self.timesteps,
            "seed": self.seed,
            "policy": self.policy,
            "policy_kwargs": copy.deepcopy(self.policy_kwargs),
            "hyperparameters": copy.deepcopy(self.hyperparameters),
            "eval": copy.deepcopy(self.eval),
            "checkpoint_freq": self.checkpoint_freq,
        }


def load_config(path: str | Path) -> TrainConfig:
    """Read and validate a YAML training configuration: a file, or the name of a shipped
    config (`ppo_gains`, see `agents.resources.shipped_configs()`).

    Raises:
        ValueError: a missing or unreadable file, invalid YAML or an invalid config.
    """
    import yaml

    from .resources import config_path

    path = config_path(path)
    try:
        data = yaml.safe_load(path.read_text())
    except yaml.YAMLError as error:
        raise ValueError(f"{path}: invalid YAML ({error.__class__.__name__})") from None
    except (OSError, UnicodeDecodeError) as error:
        raise ValueError(f"{path}: cannot read ({error.__class__.__name__})") from None
    return TrainConfig.from_dict(data, source=str(path))
