"""`TrainConfig`, a validated training configuration (`irb140_agents.training.config`, whose
docstring gives the keys, their defaults and the seeds): the checks of every key and
nested mapping against what consumes it (the env's constructor and arguments, the
algorithm's, VecNormalize's and the policy's), and its queries (checkpoint interval, the
env's constructor arguments, the dict it round-trips through). Validating imports torch
and Stable-Baselines3; importing this module does not."""

from __future__ import annotations

import copy
import math
from dataclasses import dataclass, field
from typing import Any

from .config_checks import (
    _check_keys,
    _check_types,
    _is_int,
    _is_number,
    _parameters,
    _positive_int,
)
from .config_schema import (
    _DEFAULT_EVAL,
    _DEFAULT_NORMALIZE,
    _KEYS,
    _NET_ARCH_KEYS,
    _RESERVED_HYPERPARAMETERS,
    _SAC_AUTO_START,
    _SCHEDULABLE,
    ALGORITHMS,
    HYPERPARAMETER_RANGES,
    INT_RANGES,
    MAX_SEED,
    MAX_TIMESTEPS,
    NORMALIZE_RANGES,
    POLICY_RANGES,
    SCHEDULE_PREFIX,
    VEC_ENVS,
    _auto_start,
    algorithm_class,
    hyperparameter_range,
    linear_schedule_start,
)

__all__ = ["TrainConfig"]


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
        self._validate_env_values(source, env_class)
        from irb140_env.envs.randomization import EVALUATION_ONLY_PRESETS, preset_names

        spec = self.env_kwargs.get("randomization")
        held_out = [name for name in preset_names(spec) if name in EVALUATION_ONLY_PRESETS]
        if held_out:
            raise ValueError(
                f"{source}: env_kwargs.randomization {spec!r} trains on the evaluation-only "
                f"preset(s) {held_out}; train on others (the robots must stay unseen)"
            )

    def _validate_env_values(self, source: str, env_class: type) -> None:
        """The env's arguments checked as the env checks them when it is built, without
        building it (no lap planned, no model loaded): its task's arguments
        (`envs.arguments.check_arguments`, the version's own included), the rendering
        ones and the randomisation preset or mixture. So a bad value (`laps: 0`, an
        unknown preset) is refused when the config is read, and a sweep refuses every
        configuration that has one before Ray starts."""
        from irb140_env.envs.arguments import check_arguments
        from irb140_env.envs.randomization import make_randomization
        from irb140_env.envs.rendering import check_render_arguments

        version = env_class.version_spec
        try:
            arguments = env_class.task_arguments(**self.env_constructor_kwargs())
            check_render_arguments(arguments)
            check_arguments(version, arguments)
            make_randomization(arguments["randomization"], version.presets)
        except ValueError as error:
            raise ValueError(f"{source}: env_kwargs: {error}") from None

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
        for name, (low, high) in INT_RANGES.items():
            if name in hyper:
                _positive_int(source, f"hyperparameters.{name}", hyper[name], low, high)
        _check_types(source, "hyperparameters", hyper, cls.__init__, skip=_SCHEDULABLE)
        typed = _parameters(cls.__init__) - set(_SCHEDULABLE)  # what _check_types saw
        for name, value in hyper.items():
            self._check_hyperparameter_range(source, name, value, typed)
        value = hyper.get("target_entropy")
        if isinstance(value, str) and value != "auto":
            raise ValueError(
                f"{source}: hyperparameters.target_entropy must be a number in "
                f"{HYPERPARAMETER_RANGES['target_entropy']} or 'auto', got {value!r}"
            )

        if self.normalize is not None:
            allowed = _parameters(VecNormalize.__init__) - {"venv", "training"}
            _check_keys(source, "normalize", self.normalize, allowed)
            for name, bounds in NORMALIZE_RANGES.items():
                if name in self.normalize and self.normalize[name] not in bounds:
                    raise ValueError(
                        f"{source}: normalize.{name} must be a number in {bounds}, "
                        f"got {self.normalize[name]!r}"
                    )
            for name in ("norm_obs", "norm_reward"):
                if not isinstance(self.normalize.get(name, True), bool):
                    raise ValueError(
                        f"{source}: normalize.{name} must be true or false, "
                        f"got {self.normalize[name]!r}"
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
            skip=("net_arch", "activation_fn", "optimizer_class", "optimizer_kwargs"),
        )
        if "optimizer_kwargs" in self.policy_kwargs:
            self._validate_optimizer_kwargs(source)
        for name, bounds in POLICY_RANGES.items():
            if name in self.policy_kwargs and self.policy_kwargs[name] not in bounds:
                raise ValueError(
                    f"{source}: policy_kwargs.{name} must be a number in {bounds}, "
                    f"got {self.policy_kwargs[name]!r}"
                )

    def _validate_optimizer_kwargs(self, source: str) -> None:
        """`policy_kwargs.optimizer_kwargs`: a mapping of the optimizer's own settings
        (its constructor's arguments but `params` and `lr`, which SB3 sets), each a
        finite number, true/false, or a list of finite numbers (Adam's betas)."""
        import torch

        given = self.policy_kwargs["optimizer_kwargs"]
        where = f"{source}: policy_kwargs.optimizer_kwargs"
        if given is None:
            return
        if not isinstance(given, dict):
            raise ValueError(f"{where} must be a mapping, got {given!r}")
        name = self.policy_kwargs.get("optimizer_class", "Adam")
        optimizer = getattr(torch.optim, name)
        _check_keys(
            source,
            "policy_kwargs.optimizer_kwargs",
            given,
            _parameters(optimizer.__init__) - {"self", "params", "lr"},
        )
        for key, value in given.items():
            values = value if isinstance(value, list) else [value]
            if not values or not all(isinstance(v, bool) or _is_number(v) for v in values):
                raise ValueError(
                    f"{where}.{key} must be a finite number, true/false or a list of "
                    f"numbers, got {value!r}"
                )

    def _check_hyperparameter_range(
        self, source: str, name: str, value: Any, typed: set[str]
    ) -> None:
        """A float hyperparameter in its range (`hyperparameter_range`), and the start of
        a 'lin_<x>' schedule or of SAC's 'auto_<x>' temperature in it too. Text and null
        for a parameter the type check saw (`typed`) are that check's."""
        bounds = hyperparameter_range(self.algorithm, name)
        if bounds is None:
            return
        key = f"{source}: hyperparameters.{name}"
        if name in _SCHEDULABLE and isinstance(value, str):
            if linear_schedule_start(value) not in bounds:
                raise ValueError(
                    f"{key} must be a number in {bounds} or '{SCHEDULE_PREFIX}<x>' with x in "
                    f"{bounds} (linear decay to 0), got {value!r}"
                )
        elif name == "ent_coef" and self.algorithm == "SAC" and isinstance(value, str):
            start = _auto_start(value.removeprefix("auto_")) if value.startswith("auto_") else None
            if value != "auto" and start not in _SAC_AUTO_START:
                raise ValueError(
                    f"{key} must be a number in {bounds}, 'auto' or 'auto_<x>' with x in "
                    f"{_SAC_AUTO_START}, got {value!r}"
                )
        elif (isinstance(value, str) or value is None) and name in typed:
            return  # 'auto', or null where allowed; else refused by the type check
        elif value not in bounds:
            raise ValueError(f"{key} must be a number in {bounds}, got {value!r}")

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
