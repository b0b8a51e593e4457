"""What a training configuration may hold (`irb140_agents.training.config`): its keys and defaults,
the algorithms and vec envs, the seed and step bounds, the keys a resume must keep, the
bounds of every integer and float setting (`INT_RANGES`, `Range`,
`HYPERPARAMETER_RANGES`, `NORMALIZE_RANGES`, `POLICY_RANGES`), the SB3 class of an
algorithm, and the 'lin_<x>' and 'auto_<x>' values. SB3 is imported only by
`algorithm_class`."""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Any

from .config_checks import _is_number

__all__ = [
    "ALGORITHMS",
    "VEC_ENVS",
    "EVALUATE_SEED",
    "MAX_SEED",
    "MAX_TIMESTEPS",
    "PERIODIC_EVAL_SEED",
    "VALIDATION_SEED",
    "RESUME_KEYS",
    "INT_RANGES",
    "SCHEDULE_PREFIX",
    "Range",
    "HYPERPARAMETER_RANGES",
    "NORMALIZE_RANGES",
    "POLICY_RANGES",
    "hyperparameter_range",
    "algorithm_class",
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
VALIDATION_SEED = 20_000
"""The first validation robot's reset seed: recipe and base choices score robots
20000-20029, disjoint from training, tuning, periodic evaluation and evaluation."""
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
