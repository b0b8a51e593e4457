"""Run a sweep on Ray Tune: every trial is one `irb140_agents.training.train.train` run in-process,
in its own folder, reporting each periodic evaluation to Tune.

- grid and seed sweeps: Tune's grid (`tune.grid_search` over the configurations and the
  seeds); searches: Optuna through `ray.tune.search.optuna.OptunaSearch`, each proposal
  repeated over the seeds by `ray.tune.search.Repeater` (the searcher sees the seeds'
  mean); optional ASHA early stopping on env steps;
- local by default (an embedded Ray with this machine's CPUs), or an existing cluster
  through its address;
- a failed trial is retried (`FailureConfig(max_failures)`), from its latest training
  checkpoint when its folder has one; an interrupted sweep continues with `Tuner.restore`
  (finished trials are kept, not rerun);
- Ray's faults end in one line or are recovered: a Ray that does not start (its
  startup timeout included) is stopped and named; a Tune state (`tune/`) that is missing
  or damaged (checked before Tune reads it: Tune itself would silently restart every
  trial) is rebuilt from the trial folders for a grid, and refused for a search, whose
  Optuna state cannot be rebuilt; a damaged trial checkpoint falls back to the newest
  complete one (`irb140_agents.training.train.find_checkpoint`);
- a full disk (ENOSPC, a quota, a file size limit) anywhere in the sweep (a trial's own
  writes, Tune's state and its copies to the storage folder) ends in one line naming the
  sweep folder (`SweepDiskFull`), Ray's records of it kept off stderr; Tune's state, when
  the failure cut any of it short, is set aside as `tune.damaged-N` so that `--resume`
  rebuilds a grid from its trial folders rather than tripping on it.

Output folder::

    sweep.json                  the validated sweep (checked again on --resume)
    tune/                       Tune's experiment state and per-trial results
    tune.damaged-N/             a damaged state set aside when a grid was rebuilt
    trials/<config>_seed<S>_<trial id>/   the `irb140 train` folder of each trial
    results.json  learning_curves.png     written by irb140_agents.sweeps.results

Here: `run_sweep` and the Tune setup it builds (the parameter space, the searcher and
scheduler, the trials' names). What it uses lives by concept, and is re-exported here,
where users import it: Ray's start and stop and the process cleanup (`ray_connect`:
`connect`), the trial (`trial`: `run_trial`, `SweepContext`), the trials read back
from Tune (`records`: `TrialRecord`, `SweepRun`), a resumed folder's saved sweep and
Tune state (`state`), a full disk (`disk`: `SweepDiskFull`).
"""

from __future__ import annotations

import contextlib
import io
import json
import sys
from collections.abc import Callable
from pathlib import Path
from typing import Any

from irb140_env.files import write_json

from .config import SweepSpec, variant_id
from .disk import SweepDiskFull, _disk_full, _disk_full_logs, _out_of_room
from .ray_connect import _check_resources, connect
from .records import SweepRun, TrialRecord, _records
from .state import _read_saved_spec, _search_lost, _set_aside, _tune_state_problem
from .trial import _TRIAL_INDEX, SweepContext, run_trial

__all__ = [
    "run_sweep",
    "run_trial",
    "TrialRecord",
    "SweepRun",
    "SweepContext",
    "SweepDiskFull",
    "connect",
]

EXPERIMENT = "tune"


def _param_space(spec: SweepSpec) -> dict[str, Any]:
    from ray import tune

    if spec.search is None:
        variants = [{"id": v.id, "values": v.values} for v in spec.variants()]
        return {"variant": tune.grid_search(variants), "seed": tune.grid_search(spec.seeds)}
    domains = {
        "uniform": tune.uniform,
        "loguniform": tune.loguniform,
        "randint": tune.randint,
        "choice": lambda *options: tune.choice(list(options)),
    }
    values = {}
    for key, domain in spec.search["space"].items():
        ((kind, args),) = domain.items()
        values[key] = domains[kind](*args)
    return {"values": values}


def _tune_config(spec: SweepSpec):
    from ray import tune

    search_alg, num_samples = None, 1
    if spec.search is not None:
        import optuna
        from ray.tune.search import Repeater
        from ray.tune.search.optuna import OptunaSearch

        optuna.logging.set_verbosity(optuna.logging.WARNING)
        # Optuna proposes configurations; the Repeater runs each over the seeds (its
        # __trial_index__ picks the seed) and gives Optuna their mean.
        searcher = OptunaSearch(seed=int(spec.search["seed"]))
        search_alg = Repeater(searcher, repeat=len(spec.seeds), set_index=True)
        num_samples = int(spec.search["num_samples"]) * len(spec.seeds)
    scheduler = None
    if spec.asha is not None:
        from ray.tune.schedulers import ASHAScheduler

        scheduler = ASHAScheduler(
            time_attr="timesteps",
            max_t=spec.timesteps,
            grace_period=int(spec.asha["grace_period"]),
            reduction_factor=float(spec.asha["reduction_factor"]),
        )
    return tune.TuneConfig(
        metric=spec.metric,
        mode=spec.mode,
        search_alg=search_alg,
        scheduler=scheduler,
        num_samples=num_samples,
        trial_name_creator=_tune_trial_name,
        trial_dirname_creator=_tune_trial_name,
        reuse_actors=True,  # trials 3, 4, ... skip the worker start (torch, SB3, Numba imports)
    )


def _tune_trial_name(trial) -> str:
    config = trial.config
    if "variant" in config:
        config_id, seed = config["variant"]["id"], config["seed"]
        return f"{config_id}_seed{seed}_{trial.trial_id}"
    config_id = variant_id(dict(config.get("values", {})))
    return f"{config_id}_r{config.get(_TRIAL_INDEX, 0)}_{trial.trial_id}"


def run_sweep(
    spec: SweepSpec,
    out: str | Path,
    address: str | None = None,
    resume: bool = False,
    verbose: int = 1,
    trainable: Callable[[dict[str, Any], SweepContext], None] | None = None,
) -> SweepRun:
    """Run (or, with `resume`, continue) the sweep into the folder `out`.

    Args:
        address: a Ray cluster (HOST:PORT, ray://HOST:PORT or auto); None: embedded Ray.
        resume: continue the interrupted sweep in `out` through `Tuner.restore`; finished
            trials are kept, unfinished and failed ones run (again). When Tune's state
            (`out/tune`) is missing or damaged, a grid or seed sweep is rebuilt from its
            trial folders (the damaged state set aside as `tune.damaged-N`; every trial
            takes over its folder: finished ones are not trained again, the others
            continue from their latest complete checkpoint); a search is refused (Optuna's
            proposals cannot be rebuilt), before Ray starts.
        verbose: Tune's progress output (0 silent, 1 status lines, 2 every result).
        trainable: replaces `run_trial` (same signature), for fault-injection tests.

    Raises:
        ValueError: `out` holds another sweep (without `resume`), nothing to resume, a
            damaged sweep.json, a search whose Tune state is damaged, a sweep YAML that
            differs from the one `out` was started with, an unreachable address, a Ray
            that does not start, a trial larger than every node, or Tune's results that
            cannot be read back.
        SweepDiskFull: the disk filled (ENOSPC, a quota, a file size limit) in a trial
            that failed for it, or in Tune's own writes, or cut Tune's state short (then
            set aside as `tune.damaged-N`); Ray's records of it are kept off stderr.
    """
    out = Path(out).resolve()
    experiment = out / EXPERIMENT
    saved = out / "sweep.json"
    rebuild = None  # why a resumed grid's Tune state is rebuilt
    if resume:
        if not saved.is_file():
            raise ValueError(
                f"nothing to resume in {out}: no sweep.json (start it without --resume)"
            )
        before, now = _read_saved_spec(saved), json.loads(json.dumps(spec.to_dict()))
        if before != now:
            changed = sorted(k for k in now if before.get(k) != now[k])
            raise ValueError(
                f"{out} was started with another sweep (differs in {changed}); resume it with "
                "the same YAML and --timesteps, or choose another --out"
            )
        rebuild = _tune_state_problem(experiment)
        if rebuild is not None and spec.search is not None:
            raise ValueError(_search_lost(out, rebuild))
    elif experiment.exists() or saved.exists():
        raise ValueError(
            f"{out} already holds a sweep: continue it with --resume, or choose another --out"
        )

    started = connect(address)
    try:
        from ray import tune

        _check_resources(spec)
        context = SweepContext(spec=spec.to_dict(), out=str(out))
        fn = tune.with_resources(
            tune.with_parameters(trainable or run_trial, context=context),
            {"cpu": spec.resources["cpu"], "gpu": spec.resources.get("gpu", 0.0)},
        )
        tuner = None
        if resume and rebuild is None:
            try:
                tuner = tune.Tuner.restore(str(experiment), trainable=fn, resume_errored=True)
            except Exception as error:
                rebuild = f"{experiment} cannot be restored ({type(error).__name__})"
                if spec.search is not None:
                    raise ValueError(_search_lost(out, rebuild)) from None
        if tuner is None:
            if rebuild is not None:
                aside = _set_aside(experiment)
                kept = f"; the old state kept as {aside}" if aside else ""
                print(
                    f"irb140 sweep: {rebuild}: rebuilding the sweep from {out / 'trials'} "
                    f"(finished trials are not trained again){kept}",
                    file=sys.stderr,
                )
            else:
                out.mkdir(parents=True, exist_ok=True)
                write_json(saved, spec.to_dict())
            tuner = tune.Tuner(
                fn,
                param_space=_param_space(spec),
                tune_config=_tune_config(spec),
                run_config=tune.RunConfig(
                    name=EXPERIMENT,
                    storage_path=str(out),
                    failure_config=tune.FailureConfig(max_failures=spec.max_failures),
                    verbose=verbose,
                ),
            )
        # Tune prints its experiment banner even at verbose 0.
        quiet = verbose == 0
        with (
            contextlib.redirect_stdout(io.StringIO()) if quiet else contextlib.nullcontext(),
            _disk_full_logs() as logs,
        ):
            try:
                results = tuner.fit()
            except Exception as error:  # Tune's own writes, or reading back what it cut
                full = _disk_full(error) or logs.error
                if full is None:
                    raise
                raise _out_of_room(spec, out, experiment, full) from None
        for error in results.errors:  # a trial that failed (after its retries) for it
            if (full := _disk_full(error)) is not None:
                raise _out_of_room(spec, out, experiment, full)
        if logs.error is not None:  # Tune's state sync: recovered unless it is cut short
            failure = _out_of_room(spec, out, experiment, logs.error, always=False)
            if failure is not None:
                raise failure
        try:
            trials = _records(experiment, spec, out)
        except Exception as error:
            raise ValueError(
                f"cannot read the sweep's results back from {experiment}: "
                f"{' '.join(str(error).split())[:200] or type(error).__name__}"
            ) from None
        return SweepRun(spec=spec, out=out, trials=trials)
    finally:
        if started:
            import ray

            ray.shutdown()
