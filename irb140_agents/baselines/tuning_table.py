"""The table of tunings: every baseline x preset of one env version tuned at one budget
(`irb140_agents.baselines.tuning.tune`), one after another in this process or side by side as Ray
tasks on the sweep engine's connection (`irb140_agents.sweeps.sweep.connect`: this machine's cores,
or a cluster's), each result merged into the tuned file
(`irb140_agents.baselines.tuned_store.store_result`) as soon as it is done.

A job's warm start comes from results other jobs write, so a job waits for them:

| job | waits for, on its preset | why |
|---|---|---|
| an extension (`spong-adaptive`) | the baseline it extends (`spong`) | its trial 1 |
| a PD+-based law (`pid`, `adaptive`, orbital) | `best-fixed-gains` | a start at its gains |

(only where the awaited baseline is in the same table). The driver reads the warm start
from the tuned file when it starts a job and hands it to the task, so a task on another
machine needs no shared file system; only the driver writes the file.
"""

from __future__ import annotations

import time
from collections.abc import Callable, Iterable, Sequence
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

__all__ = [
    "TuningJob",
    "TuningSettings",
    "WarmStart",
    "dependencies",
    "stored_entry",
    "warm_start",
    "tune_job",
    "run_table",
]

BEST_FIXED_GAINS = "best-fixed-gains"


@dataclass(frozen=True)
class TuningJob:
    """One cell of the table: `baseline` tuned on `preset`'s training robots."""

    preset: str
    baseline: str

    def __str__(self) -> str:
        return f"{self.baseline} on {self.preset}"


@dataclass(frozen=True)
class TuningSettings:
    """The budget and robots every job of a table shares (`irb140_agents.baselines.tuning.tune`'s
    arguments): `trials` candidates (stopped after `patience` without improvement), each
    `robots` training robots (reset seeds `first_seed`...) x `laps` laps."""

    env_id: str
    trials: int
    patience: int | None = None
    robots: int = 16
    first_seed: int = 0
    laps: int = 3
    sampler_seed: int = 0
    env_kwargs: dict[str, Any] = field(default_factory=dict)
    batch: bool = True


@dataclass(frozen=True)
class WarmStart:
    """What a job starts from: the tuned values of the baseline it extends (or its own
    earlier tuning) and the preset's tuned PD+ gains; None where there are none."""

    values: dict[str, Any] | None = None
    source: str | None = None
    gains: dict[str, Any] | None = None


def dependencies(baseline: str, baselines: Iterable[str]) -> tuple[str, ...]:
    """The baselines of `baselines` whose results `baseline`'s warm start reads (table in
    the module docstring)."""
    from .tuning import SEARCH_SPACES, WARM_STARTED_CONTROLLERS

    present = set(baselines)
    space = SEARCH_SPACES[baseline]
    waits = []
    if space.warm_from is not None and space.warm_from in present:
        waits.append(space.warm_from)
    if (
        baseline != BEST_FIXED_GAINS
        and space.base_controller in WARM_STARTED_CONTROLLERS
        and BEST_FIXED_GAINS in present
    ):
        waits.append(BEST_FIXED_GAINS)
    return tuple(waits)


def stored_entry(paths: Sequence[Path], preset: str, baseline: str | None) -> dict[str, Any] | None:
    """The tuned entry of `baseline` on `preset` in the first of `paths` that has one."""
    from .tuned_store import load_tuned

    if baseline is None:
        return None
    for path in paths:
        if Path(path).exists():
            entry = load_tuned(path).get("presets", {}).get(preset, {}).get(baseline)
            if entry is not None:
                return entry
    return None


def warm_start(
    job: TuningJob, out: Path, warm_files: Sequence[Path] = (), warm_self: bool = False
) -> WarmStart:
    """`job`'s warm start as the tuned files hold it now: the values of the baseline it
    extends (from `out`, then `warm_files`), or with `warm_self` its own earlier tuning
    in `warm_files`; and the preset's tuned best-fixed-gains as PD+ gains (from `out`)."""
    from .tuning import SEARCH_SPACES

    source = SEARCH_SPACES[job.baseline].warm_from
    extended = stored_entry([out, *warm_files], job.preset, source)
    values = None if extended is None else extended.get("values")
    if warm_self:
        own = stored_entry(list(warm_files), job.preset, job.baseline)
        if own is not None:
            values, source = own.get("values"), f"{job.baseline} (earlier tuning)"
    fixed = stored_entry([out], job.preset, BEST_FIXED_GAINS)
    gains = None if fixed is None else fixed.get("effective_gains")
    return WarmStart(values=values, source=source if values is not None else None, gains=gains)


def tune_job(
    job: TuningJob,
    settings: TuningSettings,
    warm: WarmStart,
    log: Callable[[str], None] | None = None,
) -> dict[str, Any]:
    """Tune one job (the body of a Ray task, or of the in-process loop): the tuned-file
    entry `irb140_agents.baselines.tuning.tune` returns."""
    from .tuning import tune

    return tune(
        job.baseline,
        job.preset,
        settings.env_id,
        settings.trials,
        robots=settings.robots,
        first_seed=settings.first_seed,
        laps=settings.laps,
        sampler_seed=settings.sampler_seed,
        env_kwargs=settings.env_kwargs,
        batch=settings.batch,
        log=log,
        warm_start_gains=warm.gains,
        patience=settings.patience,
        warm_start_values=warm.values,
        warm_start_source=warm.source,
    )


def _ready(job: TuningJob, jobs: Sequence[TuningJob], finished: set[TuningJob]) -> bool:
    names = [j.baseline for j in jobs if j.preset == job.preset]
    return all(
        TuningJob(job.preset, name) in finished for name in dependencies(job.baseline, names)
    )


def run_table(
    jobs: Sequence[TuningJob],
    settings: TuningSettings,
    out: str | Path,
    *,
    on_result: Callable[[TuningJob, dict[str, Any]], bool],
    warm_files: Sequence[Path] = (),
    warm_self: bool = False,
    parallel: int = 1,
    address: str | None = None,
    log: Callable[[str], None] | None = print,
) -> dict[TuningJob, str]:
    """Tune every job, each as soon as the jobs it waits for are done (`dependencies`),
    and hand each result to `on_result(job, result)` in this process (the caller checks
    and stores it; it returns whether it stored it, so that a job waiting for it starts
    from it). `parallel` 1 without `address`: one after another here (`log` gets every
    trial's line); else as Ray tasks of one CPU each, at most `parallel` at once, on an
    embedded Ray (`address` None) or the cluster at `address`.

    Returns:
        {job: the error's one line} for every job that failed (the others were handed on).

    Raises:
        ValueError: `parallel` < 1, or a Ray that cannot start or be reached.
    """
    if int(parallel) != parallel or parallel < 1:
        raise ValueError(f"parallel must be an integer >= 1, got {parallel!r}")
    out = Path(out)
    table = list(dict.fromkeys(jobs))  # what a job waits for is decided on the whole table
    pending = list(table)
    finished: set[TuningJob] = set()
    failures: dict[TuningJob, str] = {}

    def finish(job: TuningJob, result: dict[str, Any] | None, error: str | None) -> None:
        finished.add(job)
        if error is not None:
            failures[job] = error
            if log is not None:
                log(f"{job}: failed: {error}")
        elif result is not None and not on_result(job, result):
            failures[job] = "not stored"

    if parallel == 1 and address is None:
        while pending:
            job = next((j for j in pending if _ready(j, table, finished)), pending[0])
            pending.remove(job)
            warm = warm_start(job, out, warm_files, warm_self)
            try:
                result = tune_job(job, settings, warm, log)
            except ValueError as error:
                finish(job, None, str(error))
                continue
            finish(job, result, None)
        return failures

    import ray

    from ..sweeps.sweep import connect

    started_ray = connect(address)
    remote = ray.remote(num_cpus=1)(tune_job)
    running: dict[Any, tuple[TuningJob, float]] = {}
    try:
        while pending or running:
            while len(running) < parallel:
                job = next((j for j in pending if _ready(j, table, finished)), None)
                if job is None:
                    break
                pending.remove(job)
                warm = warm_start(job, out, warm_files, warm_self)
                running[remote.remote(job, settings, warm)] = (job, time.perf_counter())
                if log is not None:
                    log(f"{job}: started ({len(running)} running, {len(pending)} waiting)")
            if not running:  # cannot happen: dependencies are acyclic and all in the table
                raise RuntimeError(f"no job can start: {[str(j) for j in pending]}")
            done, _ = ray.wait(list(running), num_returns=1)
            job, began = running.pop(done[0])
            try:
                result = ray.get(done[0])
            except ray.exceptions.RayTaskError as error:
                cause = getattr(error, "cause", None) or error
                finish(job, None, " ".join(str(cause).split())[:300] or type(cause).__name__)
                continue
            if log is not None:
                log(f"{job}: done in {time.perf_counter() - began:.0f} s")
            finish(job, result, None)
    finally:
        for ref in running:
            ray.cancel(ref, force=True)
        if started_ray:
            ray.shutdown()
    return failures
