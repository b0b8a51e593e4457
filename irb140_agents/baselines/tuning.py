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

The robots of one candidate run as one batch (`irb140_agents.evaluation.loop.RobotRunner`); a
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

Here: `tune`, one baseline's tuning on one preset. What it uses lives by concept, and is
re-exported here, where users import it: the search spaces and their start points
(`tuning_space`: `Parameter`, `SearchSpace`, `SEARCH_SPACES`, `SPEED_SCALE`), the
training robots and the objective (`tuning_objective`: `training_seeds`,
`penalized_mean_rms`), Optuna's CMA-ES (`tuning_cmaes`: `minimize`), the optimum's
effective gains and interior check (`tuning_result`: `check_interior`,
`BoundaryOptimum`); the tuned files are `irb140_agents.baselines.tuned_store`'s.
"""

from __future__ import annotations

import inspect
import os
import time
from collections.abc import Callable
from typing import Any

import numpy as np

from irb140_env.envs.score import MIN_SPEED_RATIO

from ..provenance import provenance
from .tuned_store import (  # the tuned files, re-exported for the tuner's users
    TUNED_FILE_FORMAT,
    load_tuned,
    store_result,
    tuned_entry,
    tuned_file_for,
)
from .tuning_cmaes import minimize
from .tuning_objective import (
    EVALUATION_SEED_START,
    episode_score,
    penalized_mean_rms,
    training_seeds,
)
from .tuning_result import (
    MIN_INTERIOR_MARGIN,
    BoundaryOptimum,
    _effective_gains,
    _interior,
    check_interior,
)
from .tuning_space import (
    ADAPTATION_GAIN_KEY,
    ADAPTATION_RATE_KEY,
    ORACLE_KEY,
    PID_INTEGRAL_KEY,
    SEARCH_SPACES,
    SMOOTHING_KEY,
    SPEED_SCALE,
    WARM_STARTED_CONTROLLERS,
    Parameter,
    SearchSpace,
    _warm_start,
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
    "episode_score",
    "PID_INTEGRAL_KEY",
    "ORACLE_KEY",
    "SMOOTHING_KEY",
    "ADAPTATION_GAIN_KEY",
    "ADAPTATION_RATE_KEY",
    "SPEED_SCALE",
    "WARM_STARTED_CONTROLLERS",
]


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
    from ..env_versions import bare_id, check_preset, per_joint_gains, score_rule_for
    from ..evaluation.loop import RobotRunner, make_env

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

    from .analytic import ConstantPolicy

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
