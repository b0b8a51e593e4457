"""Run a sweep on Ray Tune: every trial is one `irb140_agents.train.train` run in-process, in its
own folder, reporting each periodic evaluation to Tune.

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
  complete one (`irb140_agents.train.find_checkpoint`);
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
    results.json  learning_curves.png     written by irb140_agents.sweep_results
"""

from __future__ import annotations

import contextlib
import csv
import errno
import io
import json
import logging
import math
import os
import socket
import sys
from collections.abc import Callable
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import yaml

from irb140_env import files
from irb140_env.files import write_json

from .config import TrainConfig
from .sweep_config import SweepSpec, apply_overrides, variant_id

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
_TRIAL_INDEX = "__trial_index__"  # ray.tune.search.repeater.TRIAL_INDEX


@dataclass(frozen=True)
class SweepContext:
    """What every trial needs besides its Tune config (passed by `tune.with_parameters`)."""

    spec: dict[str, Any]  # SweepSpec.to_dict()
    out: str  # absolute sweep folder


@dataclass
class TrialRecord:
    """One finished, stopped or failed trial as the results table sees it.

    `curve` holds (env steps, metric) of every evaluation, in order of env steps.
    """

    trial_id: str
    config_id: str
    values: dict[str, Any]
    seed: int
    status: str  # TERMINATED, ERROR, or PENDING / RUNNING for an interrupted sweep
    metric: float | None  # the last evaluation's value
    timesteps: int
    folder: str
    node_id: str | None = None
    error: str | None = None
    curve: list[tuple[float, float]] = field(default_factory=list)


@dataclass
class SweepRun:
    spec: SweepSpec
    out: Path
    trials: list[TrialRecord]

    @property
    def finished(self) -> list[TrialRecord]:
        return [t for t in self.trials if t.status == "TERMINATED"]

    @property
    def errored(self) -> list[TrialRecord]:
        return [t for t in self.trials if t.status == "ERROR"]

    @property
    def interrupted(self) -> bool:
        return len(self.finished) + len(self.errored) < self.spec.n_trials()


def _trial_identity(config: dict[str, Any], spec: dict[str, Any]) -> tuple[str, dict, int]:
    """(configuration id, its dotted-path values, training seed) of a Tune config."""
    if "variant" in config:  # grid
        variant = config["variant"]
        values, config_id = dict(variant["values"]), str(variant["id"])
    else:  # search
        values = dict(config.get("values", {}))
        config_id = variant_id(values)
    seed = int(config["seed"]) if "seed" in config else int(spec["seeds"][config[_TRIAL_INDEX]])
    return config_id, values, seed


def _trial_folder(out: str | Path, config_id: str, seed: int, trial_id: str) -> Path:
    return Path(out) / "trials" / f"{config_id}_seed{seed}_{trial_id}"


def _evaluation_rows(folder: Path, up_to: float = math.inf) -> list[dict[str, float]]:
    """The rows of `folder`/evaluations.csv up to `up_to` env steps; [] for a missing or
    damaged file (a row that is not all numbers, or without `timesteps`)."""
    try:
        with (folder / "evaluations.csv").open() as f:
            rows = [{k: float(v) for k, v in row.items()} for row in csv.DictReader(f)]
    except (OSError, ValueError, TypeError, csv.Error):
        return []
    if not all("timesteps" in row for row in rows):
        return []
    return [row for row in rows if row["timesteps"] <= up_to]


def _completed_run(folder: Path, budget: int) -> list[dict[str, float]] | None:
    """The evaluation rows of a training run in `folder` that reached `budget` steps and
    wrote everything (the bundle agent.zip is train()'s last file), else None (a damaged
    summary or evaluations.csv included: the run is then continued from its checkpoint)."""
    try:
        summary = json.loads((folder / "summary.json").read_text())
        steps = int(summary.get("timesteps", 0))
    except (OSError, ValueError, TypeError, AttributeError):
        return None
    if not (folder / "agent.zip").is_file() or steps < budget:
        return None
    rows = _evaluation_rows(folder)
    if not rows or rows[-1]["timesteps"] < budget:
        return None
    return rows


def _adopt_folder(folder: Path, config_id: str, seed: int, config: TrainConfig) -> bool:
    """A grid trial without a folder takes over the folder of the same configuration and
    seed that an earlier experiment left (one rebuilt after its Tune state was lost: its
    trial ids are new), renamed to its own; only a folder trained with the same config.
    Returns whether it did. In a grid (configuration, seed) names one trial, so no two
    trials compete for a folder."""
    if folder.exists():
        return False
    candidates = []
    for old in folder.parent.glob(f"{config_id}_seed{seed}_*"):
        if not old.is_dir() or files.is_temp_file(old):
            continue
        try:
            saved = TrainConfig.from_dict(
                yaml.safe_load((old / "config.yaml").read_text()), source=str(old)
            ).to_dict()
        except (OSError, ValueError, TypeError, yaml.YAMLError):
            continue  # not a run this trial can continue
        wanted = config.to_dict()
        if {k: v for k, v in saved.items() if k not in ("timesteps", "seed")} != {
            k: v for k, v in wanted.items() if k not in ("timesteps", "seed")
        }:
            continue
        checkpoints = len(list(old.glob("checkpoints/rl_model_*_steps.zip")))
        candidates.append(((old / "agent.zip").is_file(), checkpoints, old.name, old))
    if not candidates:
        return False
    os.rename(max(candidates)[-1], folder)
    return True


def run_trial(config: dict[str, Any], context: SweepContext) -> None:
    """The Tune trainable: train one configuration with one seed into its own folder and
    `tune.report` every periodic evaluation (the final one included).

    A retried or resumed trial continues from the latest checkpoint in its folder, or
    starts afresh in an emptied folder when there is none; a folder that holds a complete
    run is reported again, not retrained. `resumed_from_timesteps` in every report says
    which. The trial keeps at most its `resources.cpu` cores busy (`OMP_NUM_THREADS`,
    which caps the physics and torch threads: `irb140_env.sim.physics.usable_cores`).
    """
    import ray
    from ray import tune

    from . import train as training

    os.environ["OMP_NUM_THREADS"] = str(max(1, int(context.spec["resources"]["cpu"])))

    train, find_checkpoint = training.train, training.find_checkpoint
    spec = context.spec
    config_id, values, seed = _trial_identity(config, spec)
    trial_id = tune.get_context().get_trial_id()
    folder = _trial_folder(context.out, config_id, seed, trial_id)
    train_config = TrainConfig.from_dict(apply_overrides(spec["base"], values), source=spec["name"])
    budget = int(spec["timesteps"])
    extra = {
        "config_id": config_id,
        "seed": seed,
        "node_id": ray.get_runtime_context().get_node_id(),
    }
    adopted = "variant" in config and _adopt_folder(folder, config_id, seed, train_config)
    completed = _completed_run(folder, budget)
    if completed is not None:
        # Trained to the budget by an attempt whose end Tune did not record (interrupted
        # or failed between train() returning and Tune marking the trial finished).
        extra["resumed_from_timesteps"] = int(completed[-1]["timesteps"])
        for row in completed:
            tune.report({**row, **extra})
        return
    try:  # train()'s own choice: the latest checkpoint with its statistics
        checkpoint = find_checkpoint(folder, normalize=train_config.normalize is not None)
    except ValueError:
        checkpoint = None  # nothing to continue from: start afresh, clearing the folder
    extra["resumed_from_timesteps"] = 0 if checkpoint is None else max(checkpoint.steps, 0)
    if adopted and checkpoint is not None:
        # A rebuilt experiment knows nothing of the evaluations before the checkpoint.
        for row in _evaluation_rows(folder, up_to=checkpoint.steps):
            tune.report({**row, **extra})

    def report(row: dict[str, float]) -> None:
        tune.report({**row, **extra})

    train(
        train_config,
        folder,
        timesteps=budget,
        seed=seed,
        resume=None if checkpoint is None else folder,
        overwrite=checkpoint is None,
        progress_bar=False,
        on_evaluation=report,
    )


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


def _check_address(address: str) -> None:
    """Fail in one line, before Ray retries for a minute, when nothing listens there."""
    if address == "auto":
        return
    target = address.removeprefix("ray://")
    host, sep, port = target.rpartition(":")
    if not sep or not host or not (port.isascii() and port.isdigit()) or not 0 < int(port) <= 65535:
        raise ValueError(
            f"bad --address {address!r}: expected HOST:PORT (port 1..65535), "
            "ray://HOST:PORT or auto"
        )
    try:
        socket.create_connection((host, int(port)), timeout=5).close()
    except (OSError, UnicodeError) as error:
        reason = getattr(error, "strerror", None) or str(error) or type(error).__name__
        raise ValueError(
            f"cannot reach a Ray cluster at {address} ({reason}); start one "
            "with `ray start --head` there, or leave --address out to run locally"
        ) from None


def connect(address: str | None = None) -> bool:
    """Start an embedded Ray with this machine's CPUs (address None), or join the cluster
    at `address`; quiet, no dashboard, no usage stats. Returns whether this call started
    the connection (and so should `ray.shutdown()` it).

    A start that fails (Ray's own "node timed out during startup" on an overloaded
    machine included) leaves no Ray process behind: what it started is stopped.

    Raises:
        ValueError: an unreachable or malformed address, or a Ray that did not start.
    """
    os.environ.setdefault("RAY_USAGE_STATS_ENABLED", "0")
    import ray

    if ray.is_initialized():
        return False
    if address is not None:
        _check_address(address)
    kwargs: dict[str, Any] = {
        "logging_level": logging.ERROR,
        "log_to_driver": False,
        "configure_logging": True,
    }
    before = _child_pids()
    try:
        if address is None:
            ray.init(include_dashboard=False, **kwargs)
        else:
            ray.init(address=address, **kwargs)
    except Exception as error:  # Ray raises a bare Exception on a startup timeout
        _stop_started_ray(before)
        text = str(error).strip()
        first = text.splitlines()[0] if text else type(error).__name__
        where = f"the Ray cluster at {address}" if address else "an embedded Ray"
        hint = (
            "retry when the machine is less busy, or start Ray yourself "
            "(`ray start --head`) and pass --address auto"
            if address is None
            else "check the cluster (`ray status` there), or leave --address out"
        )
        raise ValueError(f"cannot start {where}: {first} ({hint})") from None
    except BaseException:  # Ctrl-C during the start
        _stop_started_ray(before)
        raise
    return True


def _child_pids() -> set[int]:
    """The ids of this process's descendants (Ray's GCS, raylet and agents once started),
    from /proc; empty where there is none (not Linux)."""
    parents: dict[int, int] = {}
    for stat in Path("/proc").glob("[0-9]*/stat"):
        with contextlib.suppress(OSError, ValueError, IndexError):
            # pid (comm) state ppid ...: comm may hold spaces, so split after its ')'
            parents[int(stat.parent.name)] = int(stat.read_text().rpartition(")")[2].split()[1])
    found, frontier = set(), {os.getpid()}
    while frontier:
        frontier = {pid for pid, ppid in parents.items() if ppid in frontier} - found
        found |= frontier
    return found


def _is_ray_process(pid: int) -> bool:
    """Whether the command line of `pid` is one of Ray's (its binaries, `ray::` workers
    and agents, its Python helpers: all under the ray package or named ray)."""
    try:
        return b"ray" in Path(f"/proc/{pid}/cmdline").read_bytes()
    except OSError:
        return False


def _stop_started_ray(before: set[int]) -> None:
    """After a failed `ray.init`: shut down whatever it connected, and end the processes
    it started (this process's descendants that were not there before and are Ray's), by
    their ids: SIGTERM, then SIGKILL for those alive 5 s later."""
    import signal
    import time

    import ray

    with contextlib.suppress(Exception):
        ray.shutdown()
    started = {pid for pid in _child_pids() - before if _is_ray_process(pid)}
    for sig, wait_s in ((signal.SIGTERM, 5.0), (signal.SIGKILL, 2.0)):
        for pid in started:
            with contextlib.suppress(OSError):
                os.kill(pid, sig)
        deadline = time.monotonic() + wait_s
        while started and time.monotonic() < deadline:
            time.sleep(0.1)
            for pid in started:  # reap our own children (no zombies left)
                with contextlib.suppress(OSError):
                    os.waitpid(pid, os.WNOHANG)
            started &= _child_pids()


def _check_resources(spec: SweepSpec) -> None:
    """A trial larger than every node would wait forever: say so instead."""
    import ray

    nodes = [node for node in ray.nodes() if node.get("Alive")]
    for key, name in (("cpu", "CPU"), ("gpu", "GPU")):
        need = spec.resources.get(key, 0.0)
        most = max((float(node["Resources"].get(name, 0.0)) for node in nodes), default=0.0)
        if need > most:
            raise ValueError(
                f"a trial needs {need:g} {name}s (resources.{key}) but the largest Ray node has "
                f"{most:g}; lower resources.{key} in the sweep YAML or add a bigger node"
            )


def _records(experiment: Path, spec: SweepSpec, out: Path) -> list[TrialRecord]:
    """Every trial of the experiment, read back through Tune's ExperimentAnalysis."""
    from ray.tune import ExperimentAnalysis

    analysis = ExperimentAnalysis(str(experiment), default_metric=spec.metric, default_mode="min")
    frames = analysis.trial_dataframes
    records = []
    for trial in analysis.trials:
        config_id, values, seed = _trial_identity(trial.config, spec.to_dict())
        frame = frames.get(trial.trial_id)
        curve: list[tuple[float, float]] = []
        if frame is not None and spec.metric in frame and "timesteps" in frame:
            # A retried trial reports again from its checkpoint: keep the last row per step.
            points = {}
            for steps, value in zip(frame["timesteps"], frame[spec.metric], strict=True):
                if steps == steps and value == value:  # not NaN
                    points[float(steps)] = float(value)
            curve = sorted(points.items())
        metrics = trial.last_result or {}
        metric = metrics.get(spec.metric)
        error = None
        if trial.status == "ERROR":
            error = f"trial {trial.trial_id} failed {trial.run_metadata.num_failures} time(s)"
        records.append(
            TrialRecord(
                trial_id=trial.trial_id,
                config_id=config_id,
                values=values,
                seed=seed,
                status=str(trial.status),
                metric=None if metric is None else float(metric),
                timesteps=int(metrics.get("timesteps", 0) or 0),
                folder=str(_trial_folder(out, config_id, seed, trial.trial_id)),
                node_id=metrics.get("node_id"),
                error=error,
                curve=curve,
            )
        )
    return records


def _read_saved_spec(saved: Path) -> dict[str, Any]:
    """sweep.json, the sweep a folder was started with.

    Raises:
        ValueError: unreadable or not a sweep (one line naming the file).
    """
    try:
        data = json.loads(saved.read_text())
    except (OSError, ValueError) as error:
        reason = getattr(error, "strerror", None) or type(error).__name__
        data, problem = None, f"unreadable ({reason})"
    else:
        problem = "not a sweep record"
    if not isinstance(data, dict) or not {"name", "base", "timesteps", "seeds"} <= set(data):
        raise ValueError(
            f"{saved} is damaged ({problem}): it records the sweep this folder was started "
            "with, so --resume cannot check --config against it; restore the file, or start "
            "the sweep afresh with another --out"
        )
    return data


_STATE_FILES = (
    "basic-variant-state-*.json",  # the grid's generator (a pickle despite the suffix)
    "search_gen_state-*.json",  # the search wrappers (Repeater)
    "searcher-state-*.pkl",  # Optuna's study
    "callback-states-*.pkl",
)


def _tune_state_problem(experiment: Path) -> str | None:
    """Why `Tuner.restore` cannot continue the experiment in `experiment`, else None.

    Reads what Tune's restore reads (tuner.pkl, the newest experiment_state-*.json with
    every trial in it, the newest state of the search algorithm and callbacks), since
    Tune itself, on a damaged experiment state, logs the error and silently starts the
    whole experiment again.
    """
    import pickle

    import ray.cloudpickle as cloudpickle
    from ray.tune.experiment import Trial
    from ray.tune.experiment.trial import _TrainingRunMetadata
    from ray.tune.utils.serialization import _loads_with_cloudpickle

    if not experiment.is_dir():
        return f"{experiment} is missing"
    tuner = experiment / "tuner.pkl"
    if not tuner.is_file():
        return f"{experiment} has no tuner.pkl (deleted or never finished writing)"
    try:
        pickle.loads(tuner.read_bytes())
    except Exception as error:
        return f"{tuner} is damaged ({type(error).__name__})"
    states = sorted(p.name for p in experiment.glob("experiment_state-*.json"))
    if not states:
        return f"{experiment} has no experiment_state-*.json"
    newest = experiment / states[-1]  # Tune's choice: the greatest name
    try:
        state = _loads_with_cloudpickle(newest.read_bytes())
        _ = state["runner_data"]["_metric"]
        if not state["trial_data"]:
            raise ValueError("no trials")
        for trial, metadata in state["trial_data"]:
            Trial.from_json_state(trial, stub=True)
            _TrainingRunMetadata.from_json_state(metadata)
    except Exception as error:
        return f"{newest} is damaged ({type(error).__name__})"
    for pattern in _STATE_FILES:
        found = sorted(p.name for p in experiment.glob(pattern))
        if found:
            try:
                cloudpickle.loads((experiment / found[-1]).read_bytes())
            except Exception as error:
                return f"{experiment / found[-1]} is damaged ({type(error).__name__})"
    return None


def _set_aside(experiment: Path) -> Path | None:
    """Move a damaged Tune folder out of the way (kept, not deleted): `tune.damaged-N`."""
    if not experiment.exists():
        return None
    n = 1
    while (aside := experiment.with_name(f"{experiment.name}.damaged-{n}")).exists():
        n += 1
    experiment.rename(aside)
    return aside


_DISK_FULL = (errno.ENOSPC, errno.EDQUOT, errno.EFBIG)  # no room: the disk, a quota, a size limit


class SweepDiskFull(OSError):
    """A sweep that ran out of room in its folder `out`; `str()` is one line naming it:
    ``cannot write into the sweep folder OUT: REASON (STATE)``, STATE what became of
    Tune's state (intact, or cut short and set aside as `aside`). `errno` / `strerror`
    are the underlying error's."""

    def __init__(
        self,
        out: str | Path,
        errno: int | None,
        strerror: str,
        state: str,
        aside: str | Path | None = None,
    ) -> None:
        super().__init__(errno, strerror)
        self.out = Path(out)
        self.state = state
        self.aside = None if aside is None else Path(aside)

    def __str__(self) -> str:
        return f"cannot write into the sweep folder {self.out}: {self.strerror} ({self.state})"

    def __reduce__(self):  # picklable despite the signature
        return (type(self), (self.out, self.errno, self.strerror, self.state, self.aside))


def _disk_full(error: BaseException | str | None) -> OSError | None:
    """The OSError of a full disk (`_DISK_FULL`) in `error` or its chain (causes,
    contexts, a Ray task error's `cause`), else None; an error whose text alone says so
    (a cause Ray could not send back whole, a trial's traceback as text) counts too."""
    seen: set[int] = set()
    stack = [error]
    texts = []
    while stack:
        found = stack.pop()
        if found is None or id(found) in seen:
            continue
        seen.add(id(found))
        if isinstance(found, OSError) and found.errno in _DISK_FULL:
            return found
        texts.append(str(found))  # ResultGrid.errors may hold a trial's traceback as text
        for link in ("__cause__", "__context__", "cause"):
            stack.append(getattr(found, link, None))
    return _disk_full_text(" ".join(texts))


def _disk_full_text(text: str) -> OSError | None:
    for code in _DISK_FULL:
        if os.strerror(code) in text:
            return OSError(code, os.strerror(code))
    return None


class _DiskFullLogs(logging.Filter):
    """On the handlers of Ray's logger while Tune runs: Ray's records of a full disk (a
    trial's traceback, Tune's failed state sync) and every record after the first are
    kept off stderr (the sweep ends in one line about it); `error` is that first OSError."""

    def __init__(self) -> None:
        super().__init__()
        self.error: OSError | None = None

    def filter(self, record: logging.LogRecord) -> bool:
        if self.error is None:
            cause = record.exc_info[1] if record.exc_info else None
            self.error = _disk_full(cause) or _disk_full_text(record.getMessage())
        return self.error is None


@contextlib.contextmanager
def _disk_full_logs():
    """`_DiskFullLogs` on the handlers of the `ray` logger (where Ray's and Tune's records
    end: `ray.init(configure_logging=True)`), for the duration."""
    logs = _DiskFullLogs()
    handlers = list(logging.getLogger("ray").handlers)
    for handler in handlers:
        handler.addFilter(logs)
    try:
        yield logs
    finally:
        for handler in handlers:
            handler.removeFilter(logs)


def _trial_files_problem(experiment: Path) -> str | None:
    """A per-trial file of Tune's that Tune or `_records` reads back (params.json, every
    row of result.json, error.pkl) and that is not whole, else None."""
    import ray.cloudpickle as cloudpickle

    if not experiment.is_dir():
        return None
    for folder in sorted(p for p in experiment.iterdir() if p.is_dir()):
        for name in ("params.json", "result.json", "error.pkl"):
            path = folder / name
            if not path.is_file():
                continue
            try:
                data = path.read_bytes()
                if name == "error.pkl":
                    cloudpickle.loads(data)
                elif name == "params.json":
                    json.loads(data)
                else:
                    for line in data.decode().splitlines():
                        if line.strip():
                            json.loads(line)
            except Exception as error:
                return f"{path} is damaged ({type(error).__name__})"
    return None


def _out_of_room(
    spec: SweepSpec, out: Path, experiment: Path, error: OSError, always: bool = True
) -> SweepDiskFull | None:
    """The `SweepDiskFull` of a sweep whose disk filled (`error`), Tune's state set aside
    as `tune.damaged-N` when the failure cut any of it short. `always` False: None when
    the state is whole (a failure that Tune recovered from, by a retry)."""
    problem = None
    if experiment.exists():
        problem = _tune_state_problem(experiment) or _trial_files_problem(experiment)
    if problem is None:
        if not always:
            return None
        state = "Tune's state is whole"
        aside = None
    else:
        aside = _set_aside(experiment)
        state = f"Tune's state, cut short, is set aside as {aside}: {problem}"
        if spec.search is not None:
            state += "; a search cannot continue without it"
    return SweepDiskFull(out, error.errno, error.strerror or str(error), state, aside)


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


def _search_lost(out: Path, problem: str) -> str:
    return (
        f"cannot resume {out}: {problem}, and a search cannot continue without it (Optuna's "
        f"proposals are not in the trial folders); start it afresh with another --out (the "
        f"trained trials stay in {out / 'trials'})"
    )
