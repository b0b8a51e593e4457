"""Tuning the analytic baselines: Optuna's CMA-ES over each baseline's gains, minimising
the mean RMS path error on a preset's training robots.

The objective of a candidate (its gains, as env kwargs, controller options or a
constant gain action) is the mean over the training robots `reset(seed=s)`, s in
`first_seed ... first_seed + robots - 1`, of the episode's RMS path error [mm]; an
episode that terminates counts as `penalty_mm`, the env's termination bound
`path_error_limit_mm` (100 mm on v0): no finished episode scores more (its error never
exceeded the bound), so the optimiser is pushed away from every gain that loses a
robot. An episode slower than the plan (speed/plan below `MIN_SPEED_RATIO` = 0.99) adds
`penalty_mm` for every 1 % short (capped at `penalty_mm`): an orbital law does not hold
the clock, and tuned on path error alone the constant gains of v1 drove at 0.2-0.95 of
the planned speed, buying accuracy with time. The training seeds must lie below
`EVALUATION_SEED_START` (100000, where the evaluation robots start), so tuning never
sees an evaluation robot.

The robots of one candidate run as one batch (`irb140_agents.evaluation.RobotRunner`); a
constant-action search (`best-fixed-gains`) reuses one batched env for every
candidate. The sampler is `optuna.samplers.CmaEsSampler(seed=sampler_seed)` in the
parameters' log space (linear for the action exponents); trial 0 is the baseline's
start point (the base gains unchanged), then CMA-ES starts from the centre of the box
with σ = 1/6 of its width.

Search spaces (`SEARCH_SPACES`; per joint where the env takes per-joint gains, one value
for all joints on v0):

- `best-fixed-gains` (orbital PD+): the Kp and Kd exponents a of the constant gain
  action over the env's action range [-1, 1].
- `computed-torque`, `orbital-computed-torque`: their own Kp in [25, 40 000] 1/s² and Kd in
  [2.5, 1 600] 1/s (constructor `kp`, `kd`): the error dynamics ë + Kd ė + Kp e = 0 have
  ωn = √Kp from 5 to 200 rad/s and damping ζ = Kd / (2 ωn) from 0.25 to 4 at both ends.
- `pid`, `orbital-pid` (PD+ with integral action): Kp in [10, 2e5] N m/rad, Kd in
  [1, 6 400] N m s/rad (the same ωn and ζ on joint inertias of 0.5-4 kg m²) and Ki in
  [0.1, 1e5] N m/(rad s) (`controller_options["ki"]`: from no integral action to an
  integral time Kp/Ki of 1 ms); start: the paper's Kp, Kd and the controller's Ki 300.
- `adaptive`, `orbital-adaptive` (link-3 parameter adaptation; Kp, Kd as PD+'s also in
  its Slotine–Li form, K_D = Kd, Λ = Kd⁻¹Kp): Kp, Kd as `pid`, and the adaptation gain
  in [1e-5, 10] (`controller_options["gamma"]`, Γ's dimensionless scale, three decades
  either side of the controller's default 0.01, the start).

The upper ends are above what a 4 ms loop with a one-sample delay holds (the optimiser
must find the stability edge, not be stopped by the box); the lower ends are soft
enough to lose the path. `best-fixed-gains` must end strictly inside the action range
(`MIN_INTERIOR_MARGIN` of the range from either bound): at a bound, the action range,
not the robots, chose the gains, and `check_interior` raises `BoundaryOptimum`. The
other spaces report their margins (`interior` in the tuned file).

Tuned files (`configs/baselines_v<version>.yaml`, `store_result` / `load_tuned`): for each
preset and baseline the tuned values, the env kwargs and constant action the policy
needs, the mean RMS on the training robots (and at the start point), the seeds, the
sampler and budget, the wall time and the env id.
"""

from __future__ import annotations

import inspect
import math
import os
import time
from collections.abc import Callable
from dataclasses import dataclass, field, replace
from typing import Any

import numpy as np

from irb140_env.envs.score import (
    MIN_SPEED_RATIO,
    SCORE_V1,
    ScoreRule,
    episode_scores,
)

from .provenance import provenance
from .tuned_store import (  # the tuned files, re-exported for the tuner's users
    TUNED_FILE_FORMAT,
    load_tuned,
    store_result,
    tuned_entry,
    tuned_file_for,
)

__all__ = [
    "EVALUATION_SEED_START",
    "MIN_INTERIOR_MARGIN",
    "TUNED_FILE_FORMAT",
    "Parameter",
    "SearchSpace",
    "SEARCH_SPACES",
    "BoundaryOptimum",
    "training_seeds",
    "penalized_mean_rms",
    "minimize",
    "tune",
    "check_interior",
    "tuned_file_for",
    "load_tuned",
    "store_result",
    "tuned_entry",
]

EVALUATION_SEED_START = 100_000
"""The first evaluation robot (`irb140 evaluate`'s default seed); tuning stays below."""
MIN_INTERIOR_MARGIN = 0.01
"""An optimum closer than this fraction of a parameter's (log) range to a bound is at
the bound."""
PID_INTEGRAL_KEY = "ki"
"""`controller_options` keys of the `pid` and adaptive base controllers."""
ORACLE_KEY = "oracle"
"""The flexible-joint controllers' option that gives them each robot's true model."""
SMOOTHING_KEY = "smoothing_s"
"""The flexible-joint controllers' σ of the timing law's smoothing [s]."""
ADAPTATION_GAIN_KEY = "gamma"
"""Γ's scale: `irb140_env.control.adaptive` multiplies it by each parameter's squared
half-range (default 0.01), so it is dimensionless."""


@dataclass(frozen=True)
class Parameter:
    """One tuned quantity.

    Attributes:
        name: its name in the tuned file (`kp`, `kd`, `ki`, `kp_exponent`, ...).
        low, high: the search range (in `unit`).
        unit: its unit.
        target: where it goes: "env" (a constructor argument), "option" (a key of
            `controller_options`) or "action" (exponents of the constant gain action;
            `kp_exponent` fills action[0:3], `kd_exponent` action[3:6]).
        per_joint: three values (one a joint) where the env takes them; else one.
        log: searched on a log scale.
        start: the value at the start point (trial 0).
        off: the value at which the parameter's mechanism is (nearly) off, where it has
            one: a warm start from the baseline it extends puts it there, so that trial 1
            is that baseline (e.g. `spong-adaptive`'s adaptation rate at its range's
            bottom is `spong`); None: the warm start puts it at `start`.
    """

    name: str
    low: float
    high: float
    unit: str
    target: str
    per_joint: bool = True
    log: bool = True
    start: float = 1.0
    off: float | None = None

    def size(self, per_joint_env: bool) -> int:
        """Values of this parameter: 3 per joint, 1 when the env takes one value for all
        joints (an "env" parameter on v0)."""
        if not self.per_joint or (self.target == "env" and not per_joint_env):
            return 1
        return 3

    def fraction(self, value: float) -> float:
        """`value`'s position in the range, 0 at `low`, 1 at `high` (log or linear)."""
        if self.log:
            return math.log(value / self.low) / math.log(self.high / self.low)
        return (value - self.low) / (self.high - self.low)


@dataclass(frozen=True)
class SearchSpace:
    """The tuned parameters of one baseline and its base controller."""

    baseline: str
    base_controller: str
    parameters: tuple[Parameter, ...]
    require_interior: bool = False
    fixed_options: dict[str, Any] = field(default_factory=dict)
    """`controller_options` every candidate carries (e.g. the oracle's true model)."""
    search_from_start: bool = False
    """CMA-ES's initial mean at the start values (else the box centre): for a space whose
    centre is far from any stable controller."""
    warm_from: str | None = None
    """The baseline whose tuned values (of the same preset) are this space's warm start:
    a controller that extends it starts where it ended and can only match or improve."""

    def with_parameter(self, parameter: Parameter) -> SearchSpace:
        """This space with one more searched parameter."""
        return replace(self, parameters=(*self.parameters, parameter))

    def trial_names(self, per_joint_env: bool) -> list[tuple[Parameter, int, str]]:
        """(parameter, value index, Optuna parameter name) for every searched number."""
        names = []
        for p in self.parameters:
            size = p.size(per_joint_env)
            for j in range(size):
                names.append((p, j, f"{p.name}_{j + 1}" if size > 1 else p.name))
        return names

    def values(self, params: dict[str, float], per_joint_env: bool) -> dict[str, Any]:
        """Optuna's params -> {name: float or [3 floats]}."""
        out: dict[str, Any] = {}
        for p in self.parameters:
            size = p.size(per_joint_env)
            if size == 1:
                out[p.name] = float(params[p.name])
            else:
                out[p.name] = [float(params[f"{p.name}_{j + 1}"]) for j in range(size)]
        return out

    def start(self, per_joint_env: bool) -> dict[str, float]:
        """Optuna's params of the start point."""
        return {name: p.start for p, _, name in self.trial_names(per_joint_env)}

    def candidate(self, values: dict[str, Any]) -> tuple[dict[str, Any], np.ndarray]:
        """(env kwargs, constant gain action (6,)) of tuned values."""
        env_kwargs: dict[str, Any] = {"base_controller": self.base_controller}
        options: dict[str, Any] = dict(self.fixed_options)
        action = np.zeros(6)
        for p in self.parameters:
            value = values[p.name]
            if p.target == "env":
                env_kwargs[p.name] = value
            elif p.target == "option":
                options[p.name] = value
            elif p.name == "kp_exponent":
                action[:3] = value
            elif p.name == "kd_exponent":
                action[3:] = value
            else:
                raise ValueError(f"unknown action parameter {p.name!r}")
        if options:
            env_kwargs["controller_options"] = options
        return env_kwargs, action

    def describe(self, per_joint_env: bool) -> dict[str, Any]:
        """The space as the tuned file records it."""
        return {
            p.name: {
                "low": p.low,
                "high": p.high,
                "unit": p.unit,
                "scale": "log" if p.log else "linear",
                "values": p.size(per_joint_env),
                "target": p.target,
            }
            for p in self.parameters
        }


# Computed torque: e'' + Kd e' + Kp e = 0, so Kp = ωn² and Kd = 2ζωn in 1/s², 1/s.
_CT = (
    Parameter("kp", 25.0, 4.0e4, "1/s^2", "env", start=250.0),
    Parameter("kd", 2.5, 1600.0, "1/s", "env", start=50.0),
)
# PD+ (N m/rad): the same ωn and ζ on joint inertias of 0.5-4 kg m².
_PD = (
    Parameter("kp", 10.0, 2.0e5, "N m/rad", "env", start=250.0),
    Parameter("kd", 1.0, 6400.0, "N m s/rad", "env", start=50.0),
)
_EXPONENTS = (
    Parameter("kp_exponent", -1.0, 1.0, "1", "action", log=False, start=0.0),
    Parameter("kd_exponent", -1.0, 1.0, "1", "action", log=False, start=0.0),
)
SEARCH_SPACES: dict[str, SearchSpace] = {
    "best-fixed-gains": SearchSpace("best-fixed-gains", "orbital", _EXPONENTS, True),
    "computed-torque": SearchSpace("computed-torque", "computed-torque", _CT),
    "orbital-computed-torque": SearchSpace(
        "orbital-computed-torque", "orbital-computed-torque", _CT
    ),
}
_KI = Parameter(PID_INTEGRAL_KEY, 0.1, 1.0e5, "N m/(rad s)", "option", start=300.0)
_GAMMA = Parameter(ADAPTATION_GAIN_KEY, 1e-5, 10.0, "1", "option", per_joint=False, start=0.01)
for _name, _extra in (
    ("pid", _KI),
    ("orbital-pid", _KI),
    ("adaptive", _GAMMA),
    ("orbital-adaptive", _GAMMA),
):
    SEARCH_SPACES[_name] = SearchSpace(_name, _name, (*_PD, _extra))
# Flexible-joint controllers: PD (+ I) on the motor around the flexible feed-forward,
# which carries the load. The rotor (J = 0.1-0.3 kg m², link units) behind a one-sample
# delay and the hold (~6 ms of dead time) holds a loop crossover of ~100 rad/s at most:
# Kp from 30 to 3e4 N m/rad puts sqrt(Kp / J) between 10 and 550 rad/s, Kd from 0.3 to
# 300 N m s/rad puts Kd / J between 1 and 3000 /s, both ends beyond what holds. Start:
# Kp 1000, Kd 10 (a soft loop, measured stable on every v1 preset), no integral to speak
# of, the feed-forward's default smoothing σ = 3 ms (tuned with the gains, 1-20 ms).
_FLEXIBLE = (
    Parameter("kp", 30.0, 3.0e4, "N m/rad", "env", start=1000.0),
    Parameter("kd", 0.3, 300.0, "N m s/rad", "env", start=10.0),
    Parameter(PID_INTEGRAL_KEY, 0.1, 3.0e4, "N m/(rad s)", "option", start=1.0),
    Parameter(SMOOTHING_KEY, 1e-3, 2e-2, "s", "option", per_joint=False, start=3e-3),
)
for _name in ("deflection", "orbital-deflection", "spong", "orbital-spong"):
    SEARCH_SPACES[_name] = SearchSpace(_name, _name, _FLEXIBLE, search_from_start=True)
ADAPTATION_RATE_KEY = "adaptation_rate"
_ADAPTATION_RATE = Parameter(
    ADAPTATION_RATE_KEY, 0.01, 30.0, "1/s", "option", per_joint=False, start=1.0, off=0.01
)
for _name in ("spong-adaptive", "orbital-spong-adaptive"):
    SEARCH_SPACES[_name] = SearchSpace(
        _name,
        _name,
        (*_FLEXIBLE, _ADAPTATION_RATE),
        search_from_start=True,
        warm_from=_name.removesuffix("-adaptive"),
    )
SEARCH_SPACES["oracle"] = SearchSpace(
    "oracle", "spong", _FLEXIBLE, fixed_options={ORACLE_KEY: True}, search_from_start=True
)
"""`oracle`: Spong's feed-forward of each robot's *true* parameters (and its own delay),
tuned like the others: the benchmark's lower bound on error."""
SPEED_SCALE = Parameter(
    "speed_scale", 0.985, 1.0, "1", "env", per_joint=False, log=False, start=1.0
)
"""The reference's speed as a share of the plan's (the v1 env's `speed_scale`), searched
with every baseline of an env that has it: the time-optimal lap leaves the drives no
speed margin, and the score's speed rule (speed/plan against the unscaled plan) prices
the time a slower reference costs, so every baseline may buy the same margin."""


class BoundaryOptimum(RuntimeError):
    """A tuned optimum at a bound of its search range where it must be interior; the
    result is in `.result`."""

    def __init__(self, message: str, result: dict[str, Any]) -> None:
        super().__init__(message)
        self.result = result


def training_seeds(robots: int, first_seed: int = 0) -> list[int]:
    """The training robots' reset seeds, first_seed ... first_seed + robots - 1.

    Raises:
        ValueError: fewer than 1 robot, a negative seed, or a seed reaching the evaluation
            robots (>= EVALUATION_SEED_START).
    """
    if int(robots) != robots or robots < 1:
        raise ValueError(f"robots must be an integer >= 1, got {robots!r}")
    if int(first_seed) != first_seed or first_seed < 0:
        raise ValueError(f"first_seed must be an integer >= 0, got {first_seed!r}")
    last = int(first_seed) + int(robots) - 1
    if last >= EVALUATION_SEED_START:
        raise ValueError(
            f"training seeds {first_seed}..{last} reach the evaluation robots "
            f"(seeds >= {EVALUATION_SEED_START})"
        )
    return list(range(int(first_seed), last + 1))


def episode_score(
    episode: Any,
    penalty_mm: float,
    min_speed_ratio: float = MIN_SPEED_RATIO,
    rule: ScoreRule = SCORE_V1,
) -> float:
    """One episode's objective [mm]: the benchmark's score (`irb140_env.envs.score`)."""
    return penalized_mean_rms([episode], penalty_mm, min_speed_ratio, rule)


def penalized_mean_rms(
    episodes: list,
    penalty_mm: float,
    min_speed_ratio: float = MIN_SPEED_RATIO,
    rule: ScoreRule = SCORE_V1,
) -> float:
    """Mean over episodes of the benchmark's score [mm] (`irb140_env.envs.score`, by
    `rule`: the env version's, `irb140_agents.env_versions.score_rule_for`)."""
    return float(
        np.mean(
            episode_scores(
                [e.path_error_rms_mm for e in episodes],
                [e.terminated for e in episodes],
                [getattr(e, "path_speed_ratio", 1.0) for e in episodes],
                penalty_mm=penalty_mm,
                min_speed_ratio=min_speed_ratio,
                torque_increments=[getattr(e, "torque_increment", np.nan) for e in episodes],
                rule=rule,
            )
        )
    )


def minimize(
    objective: Callable[[dict[str, float]], float],
    space: dict[str, tuple[float, float, bool]],
    trials: int,
    seed: int = 0,
    start: dict[str, float] | None = None,
    log: Callable[[str], None] | None = None,
    warm_start: dict[str, float] | None = None,
    patience: int | None = None,
    stall_above: float = math.inf,
) -> Any:
    """Optuna's CMA-ES on `objective(params)` over `space` {name: (low, high, log)}:
    `trials` evaluations, trial 0 at `start` (if given). With `warm_start`, trial 1 is
    there and CMA-ES's initial mean too (else the box centre). With `patience`, the
    search ends early once the best value has not improved for that many trials, unless
    the best is still >= `stall_above` (e.g. the score of a lost robot). Returns the
    study."""
    import optuna

    optuna.logging.set_verbosity(optuna.logging.WARNING)
    sampler = optuna.samplers.CmaEsSampler(
        x0=warm_start, seed=seed, warn_independent_sampling=False
    )
    study = optuna.create_study(direction="minimize", sampler=sampler)
    if start is not None:
        study.enqueue_trial(start)
    if warm_start is not None:
        study.enqueue_trial(warm_start)

    def wrapped(trial: Any) -> float:
        params = {
            name: trial.suggest_float(name, low, high, log=is_log)
            for name, (low, high, is_log) in space.items()
        }
        value = float(objective(params))
        if log is not None:
            log(
                f"trial {trial.number + 1}/{trials}: {value:.4f} "
                f"(best {min(value, _best(study)):.4f})"
            )
        return value

    def stop_when_stale(study: Any, trial: Any) -> None:
        if patience is None or study.best_value >= stall_above:
            return  # nothing found yet that keeps every robot: keep searching
        best = study.best_trial.number
        if trial.number - best >= patience:
            if log is not None:
                log(f"no improvement for {patience} trials: stopped at {trial.number + 1}")
            study.stop()

    study.optimize(wrapped, n_trials=int(trials), callbacks=[stop_when_stale])
    return study


def _best(study: Any) -> float:
    try:
        return float(study.best_value)
    except ValueError:  # no finished trial yet
        return math.inf


def _warm_start(
    space: SearchSpace,
    per_joint_env: bool,
    gains: dict[str, Any] | None,
    values: dict[str, Any] | None = None,
) -> dict[str, float] | None:
    """Optuna params at `values` (tuned values: of `space.warm_from`, or the baseline's own
    earlier tuning; every parameter they hold, the others at their `off` value where they
    have one, else at their start), else at
    `gains` ({"kp", "kd"} in PD+'s units) for a space that searches PD+'s "env" `kp`,
    `kd`, else at the start for a space that searches from it; None otherwise."""
    if values is not None:
        params = space.start(per_joint_env)
        for p, j, name in space.trial_names(per_joint_env):
            if p.name not in values and p.off is not None:
                params[name] = float(p.off)  # what the warm start's source lacks: off
            if p.name in values:
                value = np.atleast_1d(np.asarray(values[p.name], dtype=float))
                params[name] = float(np.clip(value[min(j, value.size - 1)], p.low, p.high))
        return params
    if space.search_from_start:
        params = space.start(per_joint_env)
        if SPEED_SCALE.name in params:  # CMA-ES's mean inside the box, not on its bound
            params[SPEED_SCALE.name] = 0.5 * (SPEED_SCALE.low + SPEED_SCALE.high)
        return params
    if gains is None or space.base_controller not in WARM_STARTED_CONTROLLERS:
        return None
    params = space.start(per_joint_env)
    for p, j, name in space.trial_names(per_joint_env):
        if p.target == "env" and p.name in gains:
            value = np.atleast_1d(np.asarray(gains[p.name], dtype=float))
            params[name] = float(np.clip(value[min(j, value.size - 1)], p.low, p.high))
    return params


WARM_STARTED_CONTROLLERS = ("pid", "orbital-pid", "adaptive", "orbital-adaptive")
"""The base controllers whose `kp`, `kd` are PD+'s (N m/rad, N m s/rad), so that the
tuned constant gains of orbital PD+ are a meaningful start for them."""


def tune(
    baseline: str,
    preset: str,
    env_id: str,
    trials: int,
    robots: int = 16,
    first_seed: int = 0,
    laps: int = 3,
    sampler_seed: int = 0,
    env_kwargs: dict[str, Any] | None = None,
    batch: bool = True,
    log: Callable[[str], None] | None = print,
    warm_start_gains: dict[str, Any] | None = None,
    patience: int | None = None,
    warm_start_values: dict[str, Any] | None = None,
    warm_start_source: str | None = None,
) -> dict[str, Any]:
    """Tune `baseline` (one of `SEARCH_SPACES`) on `preset`'s training robots of `env_id`.

    Args:
        trials: the evaluation budget (candidates, each `robots` episodes of `laps` laps).
        env_kwargs: further env arguments held fixed (e.g. `gain_range` on v0).
        warm_start_gains: {"kp": [3], "kd": [3]} [N m/rad, N m s/rad] (the preset's
            tuned constant gains) for a baseline that searches PD+'s `kp`, `kd`: a second
            start point, and CMA-ES's initial mean, with every other parameter at its
            start (clipped into the box). So a controller that contains PD+ (pid,
            adaptive) starts where tuned PD+ ended and can only match or improve on it.
        patience: end the search once the best score has not improved for this many
            trials (None: run every trial).
        warm_start_values: tuned values (a tuned file entry's `values`: of
            `SEARCH_SPACES[baseline].warm_from`, or of the baseline's own earlier tuning):
            trial 1 and CMA-ES's initial mean.
        warm_start_source: where `warm_start_values` come from, for the tuned file.

    Returns:
        The tuned-file entry (see the module docstring); `check_interior` checks it.

    Raises:
        ValueError: an unknown baseline, preset or env id, bad seeds or env kwargs.
    """
    from .env_versions import bare_id, check_preset, per_joint_gains, score_rule_for
    from .evaluation import RobotRunner, make_env

    if baseline not in SEARCH_SPACES:
        raise ValueError(f"unknown baseline {baseline!r}; choose from {list(SEARCH_SPACES)}")
    if int(trials) != trials or trials < 1:
        raise ValueError(f"trials must be an integer >= 1, got {trials!r}")
    env_id = bare_id(env_id)
    check_preset(env_id, preset)
    seeds = training_seeds(robots, first_seed)
    space = SEARCH_SPACES[baseline]
    fixed = {"action_mode": "gains", **(env_kwargs or {})}
    run_kwargs = {"randomization": preset, "laps": int(laps), "init": "orbit"}
    per_joint = per_joint_gains(env_id)
    start_kwargs, start_action = space.candidate(space.values(space.start(per_joint), per_joint))
    probe = make_env({**fixed, **start_kwargs, **run_kwargs}, cache=False, env_id=env_id)
    penalty_mm = float(probe.path_error_limit_mm)
    takes_speed_scale = SPEED_SCALE.name in inspect.signature(type(probe)).parameters
    if takes_speed_scale and SPEED_SCALE.name not in fixed:
        space = space.with_parameter(SPEED_SCALE)
    probe.close()
    rule = score_rule_for(env_id)

    from .baselines import ConstantPolicy

    runner = RobotRunner(env_id, batch=batch)
    history: list[dict[str, Any]] = []
    batched_runs: list[bool] = []

    def objective(params: dict[str, float]) -> float:
        values = space.values(params, per_joint)
        kwargs, action = space.candidate(values)
        policy = ConstantPolicy(baseline, action, {**fixed, **kwargs}, env_id=env_id)
        episodes, batched = runner.run(policy, seeds, {**policy.env_kwargs, **run_kwargs})
        batched_runs.append(batched)
        score = penalized_mean_rms(episodes, penalty_mm, rule=rule)
        history.append(
            {
                "score": score,
                "rms": float(np.mean([e.path_error_rms_mm for e in episodes])),
                "speed_ratio": float(np.mean([e.path_speed_ratio for e in episodes])),
                "termination_rate": float(np.mean([e.terminated for e in episodes])),
                "values": values,
            }
        )
        return score

    trial_names = space.trial_names(per_joint)
    bounds = {name: (p.low, p.high, p.log) for p, _, name in trial_names}
    started = time.perf_counter()
    try:
        study = minimize(
            objective,
            bounds,
            trials,
            seed=sampler_seed,
            start=space.start(per_joint),
            log=(lambda line: log(f"{baseline} on {preset}: {line}")) if log else None,
            warm_start=_warm_start(space, per_joint, warm_start_gains, warm_start_values),
            patience=patience,
            stall_above=penalty_mm,
        )
    finally:
        runner.close()
    wall_s = time.perf_counter() - started
    best = history[study.best_trial.number]
    values = best["values"]
    kwargs, action = space.candidate(values)
    import optuna

    result = {
        "baseline": baseline,
        "preset": preset,
        "env_id": env_id,
        "base_controller": space.base_controller,
        "env_kwargs": {**fixed, **kwargs},
        "action": [float(a) for a in action],
        "values": values,
        "effective_gains": _effective_gains(env_id, {**fixed, **kwargs, **run_kwargs}, action),
        "training": {
            "objective_mm_mean": round(best["score"], 6),
            "path_error_rms_mm_mean": round(best["rms"], 6),
            "path_speed_ratio_mean": round(best["speed_ratio"], 6),
            "termination_rate": best["termination_rate"],
            "start_objective_mm_mean": round(history[0]["score"], 6),
            "start_path_error_rms_mm_mean": round(history[0]["rms"], 6),
            "start_values": history[0]["values"],
            "seeds": [seeds[0], seeds[-1]],
            "robots": len(seeds),
            "laps": int(laps),
            "init": "orbit",
            "penalty_mm": penalty_mm,
            "min_speed_ratio": MIN_SPEED_RATIO,
            "objective": rule.statement(penalty_mm),
        },
        "interior": _interior(space, values, per_joint),
        "search": {
            "sampler": "optuna.samplers.CmaEsSampler",
            "sampler_seed": int(sampler_seed),
            "trials": int(trials),
            "start": (
                "trial 0 = the start values; trial 1 and CMA-ES's initial mean = the "
                f"preset's tuned {warm_start_source or space.warm_from} values, sigma = 1/6"
                if warm_start_values is not None
                else "trial 0 = the start values; trial 1 and CMA-ES's initial mean = the start "
                "values (speed_scale at its range's centre), sigma = 1/6"
                if space.search_from_start
                else "trial 0 = the start values; CMA-ES from the box centre, sigma = 1/6"
                if warm_start_gains is None or space.base_controller not in WARM_STARTED_CONTROLLERS
                else "trial 0 = the start values; trial 1 and CMA-ES's initial mean = the "
                "preset's tuned constant gains (best-fixed-gains), sigma = 1/6"
            ),
            "patience": patience,
            "trials_run": len(history),
            "space": space.describe(per_joint),
            "batched": bool(batched_runs and all(batched_runs)),
            "wall_time_s": round(wall_s, 1),
            "seconds_per_trial": round(wall_s / len(history), 3),
            "optuna": optuna.__version__,
            "cpu_count": os.cpu_count(),
        },
        "provenance": provenance(),
    }
    return result


def _effective_gains(
    env_id: str, env_kwargs: dict[str, Any], action: np.ndarray
) -> dict[str, list[float]]:
    """The Kp, Kd the base controller gets from `env_kwargs` and the constant `action`
    (the env's own scaling of the gain action), per joint."""
    from .evaluation import make_env

    env = make_env(env_kwargs, cache=False, env_id=env_id)
    try:
        env.reset(seed=0)
        _, _, _, _, info = env.step(np.asarray(action, dtype=np.float32))
        return {
            "kp": [round(float(v), 6) for v in np.asarray(info["kp"]).reshape(-1)],
            "kd": [round(float(v), 6) for v in np.asarray(info["kd"]).reshape(-1)],
        }
    finally:
        env.close()


def _interior(space: SearchSpace, values: dict[str, Any], per_joint: bool) -> dict[str, Any]:
    """Each tuned number's distance to its nearest bound as a fraction of its (log)
    range; `margin` the least, `at_bound` the names closer than MIN_INTERIOR_MARGIN."""
    margins: dict[str, float] = {}
    for p, j, name in space.trial_names(per_joint):
        value = values[p.name] if p.size(per_joint) == 1 else values[p.name][j]
        f = p.fraction(value)
        margins[name] = round(float(min(f, 1.0 - f)), 6)
    # speed_scale = 1 (the plan's own speed) is a choice, not a range's artefact
    at_bound = [
        name for name, m in margins.items() if m < MIN_INTERIOR_MARGIN and name != SPEED_SCALE.name
    ]
    return {
        "required": space.require_interior,
        "margin": min(margins.values()),
        "margins": margins,
        "at_bound": at_bound,
        "ok": not at_bound,
    }


def check_interior(result: dict[str, Any]) -> dict[str, Any]:
    """`result` if its optimum is interior or need not be.

    Raises:
        BoundaryOptimum: a baseline that must be interior (best-fixed-gains) ended within
            MIN_INTERIOR_MARGIN of a bound; names the parameters and the way out.
    """
    interior = result["interior"]
    if interior["required"] and not interior["ok"]:
        raise BoundaryOptimum(
            f"{result['baseline']} on {result['preset']} ({result['env_id']}): the optimum "
            f"sits at a bound of its range ({', '.join(interior['at_bound'])}, margin "
            f"{interior['margin']:.4f} < {MIN_INTERIOR_MARGIN}); widen the gain action's "
            "range (v0: env kwarg gain_range) and tune again",
            result,
        )
    return result
