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
training robots `reset(seed=i)`, i < 8 (`python -m irb140_agents.baselines --search --robots 8`).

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
    "HYPERPARAMETER_RANGES",
    "NORMALIZE_RANGES",
    "POLICY_RANGES",
    "Range",
    "hyperparameter_range",
    "INT_RANGES",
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
# Every integer hyperparameter with its bounds: where a value stops making sense (a
# rollout of 10**8 steps a robot, 10**5 epochs over one), not where tuning goes; beyond
# them SB3 fails mid-run or allocates what no machine has (10**30 overflows in torch).
INT_RANGES: dict[str, tuple[int, int]] = {
    "n_steps": (1, 10**7),
    "batch_size": (1, 10**7),
    "n_epochs": (1, 10**4),
    "buffer_size": (1, 10**9),
    "policy_delay": (1, 10**4),
    "learning_starts": (0, 10**10),
    "gradient_steps": (-1, 10**4),  # SB3: -1 = as many as the env steps of the rollout
}
# rl-zoo3's convention: "lin_<x>" decays linearly from x at the start to 0 at the end.
SCHEDULE_PREFIX = "lin_"
_SCHEDULABLE = ("learning_rate", "clip_range")


@dataclass(frozen=True)
class Range:
    """The numbers a float setting may take: [low, high], or (low, high] if `open_low`."""

    low: float
    high: float
    open_low: bool = False

    def __contains__(self, value: Any) -> bool:
        if not _is_number(value):
            return False
        above = value > self.low if self.open_low else value >= self.low
        return above and value <= self.high

    def __str__(self) -> str:
        return f"{'(' if self.open_low else '['}{self.low:g}, {self.high:g}]"


# Every float setting of a config (SB3's constructors, VecNormalize, the policies) and
# its range. The bounds are where a value stops making sense, not where tuning goes,
# so no tuned value is near them; beyond them SB3 trains on numbers that mean nothing
# (vf_coef 1e30 drowns the policy loss) or fails mid-run (an integer 10**30 overflows
# in torch: "OverflowError: int too big to convert"). The envs' actions are all in
# [-1, 1]; VecNormalize keeps observations, rewards and so values at O(1).
HYPERPARAMETER_RANGES: dict[str, Range] = {
    # Adam moves each weight by about the learning rate per step whatever the gradient's
    # scale; the MLPs' weights are O(0.1-1), so 1 rewrites them at every update.
    "learning_rate": Range(0.0, 1.0, open_low=True),
    # The discount and GAE's lambda are weights in (0, 1] (1: no discounting).
    "gamma": Range(0.0, 1.0, open_low=True),
    "gae_lambda": Range(0.0, 1.0, open_low=True),
    # PPO clips the probability ratio to [1 - eps, 1 + eps]: eps >= 1 removes the bound
    # below (a ratio is >= 0).
    "clip_range": Range(0.0, 1.0, open_low=True),
    # A change of the value prediction (O(1) under VecNormalize, <= 1 / (1 - gamma) =
    # 1e3 at gamma 0.999 without) beyond 1e3 is never clipped.
    "clip_range_vf": Range(0.0, 1e3, open_low=True),
    # PPO's entropy bonus and value loss beside a policy loss of O(1) (normalised
    # advantages): an entropy weight above 1 only spreads the policy out; the gradient
    # is clipped as a whole, so a value weight above 10 leaves the policy < 10 % of it.
    "ent_coef": Range(0.0, 1.0),
    "vf_coef": Range(0.0, 10.0),
    # The gradient's global L2 norm is clipped to this: an MLP with O(1) losses has
    # norms of O(0.1-10), so 100 already clips nothing.
    "max_grad_norm": Range(0.0, 100.0, open_low=True),
    # PPO stops an update's epochs once the KL between old and new policy exceeds 1.5 x
    # this [nats]; the clip range keeps it far below 10.
    "target_kl": Range(0.0, 10.0, open_low=True),
    # SAC / TD3: the target networks' Polyak weight.
    "tau": Range(0.0, 1.0, open_low=True),
    # TD3's target smoothing noise (std and clip) on actions in [-1, 1]: a std of 1
    # covers the whole range, a clip of 2 (its width) clips nothing.
    "target_policy_noise": Range(0.0, 1.0, open_low=True),
    "target_noise_clip": Range(0.0, 2.0),
    # SAC's target entropy [nats]: 'auto' is -dim(A) (-3 .. -9 here); a tanh-squashed
    # action in [-1, 1]^9 has at most 9 ln 2 = 6.2 nats, and far below 0 the
    # temperature only goes to 0: beyond +-100 the target is a typo.
    "target_entropy": Range(-100.0, 100.0),
    # SAC / TD3 (the project's): the std of Gaussian exploration noise on actions in
    # [-1, 1]; at 2 nearly every action is clipped to a bound.
    "action_noise_std": Range(0.0, 2.0),
}
_SAC_ENT_COEF = Range(0.0, 10.0)
"""SAC's temperature (a fixed number, or the start of 'auto_<x>'): it weighs the log
probability (O(1) per action dimension) against Q values of O(1 / (1 - gamma)) under
VecNormalize; above 10 the policy ignores the reward."""
_SAC_AUTO_START = Range(0.0, 10.0, open_low=True)  # SB3 asserts the start is > 0
NORMALIZE_RANGES: dict[str, Range] = {
    # Normalised observations and rewards (unit std) are clipped to +-clip: beyond 1e3
    # std nothing is clipped.
    "clip_obs": Range(0.0, 1e3, open_low=True),
    "clip_reward": Range(0.0, 1e3, open_low=True),
    # Added to the variance before dividing by its root (default 1e-8): from 1 on it
    # swamps a unit variance and stops normalising.
    "epsilon": Range(0.0, 1.0, open_low=True),
    "gamma": Range(0.0, 1.0, open_low=True),
}
POLICY_RANGES: dict[str, Range] = {
    # The Gaussian policy's initial log std: SB3's SAC clamps log std to [-20, 2]
    # (stable_baselines3.sac.policies.LOG_STD_MIN / MAX): std 2e-9 is deterministic in
    # float32, 7.4 covers the action range [-1, 1] many times over.
    "log_std_init": Range(-20.0, 2.0),
    # SAC clips the action's mean before the tanh to +-clip_mean (0: no clip);
    # tanh(10) = 1 - 4e-9, so a mean beyond 10 is the bound itself.
    "clip_mean": Range(0.0, 10.0),
}


def hyperparameter_range(algorithm: str, name: str) -> Range | None:
    """The range of the float hyperparameter `name` of `algorithm`, None if not one."""
    if name == "ent_coef" and algorithm == "SAC":
        return _SAC_ENT_COEF
    return HYPERPARAMETER_RANGES.get(name)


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
    """A finite int or float (not a bool); an int of any size (float() of 10**400
    overflows, so ints are not converted)."""
    if isinstance(value, bool):
        return False
    if isinstance(value, int):
        return True
    return isinstance(value, float) and math.isfinite(value)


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


def _auto_start(text: str | None) -> float | None:
    """The <x> of SAC's 'auto_<x>' as a number, None if it is not one."""
    try:
        return float(text) if text is not None else None
    except ValueError:
        return None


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


def load_config(path: str | Path) -> TrainConfig:
    """Read and validate a YAML training configuration: a file, or the name of a shipped
    config (`ppo_gains`, see `irb140_agents.resources.shipped_configs()`).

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
