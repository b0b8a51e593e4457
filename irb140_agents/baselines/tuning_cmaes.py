"""The tuner's search (`irb140_agents.baselines.tuning`): `minimize`, Optuna's CMA-ES on an
objective over a box of parameters, from given start points, with an optional early stop. Optuna
is imported when it runs."""

from __future__ import annotations

import math
from collections.abc import Callable
from typing import Any

__all__ = ["minimize"]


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
