"""Train an agent from a YAML config: vectorised envs, VecNormalize, progress bar,
TensorBoard (SB3's `train/*`, the task metrics `task/*`, the evaluations `eval/*` and
`final_eval/*`), periodic evaluation on fixed unseen robots, checkpoints, and at the end
the model, the normalisation statistics, the config, the learning curve and a bundle.

Output folder (a *run folder*)::

    model.zip  vecnormalize.pkl  config.yaml  learning_curve.png  evaluations.csv
    summary.json  agent.zip (bundle of the above, the shipped-agent format)
    best_model.zip  best_vecnormalize.pkl  checkpoints/  monitor/  tb/

Runs are never mixed: `train` refuses a non-empty folder unless it resumes that run or
`overwrite` clears it first. A refused train leaves the file system as it found it: every
check, the envs and the model included (their monitor files go to a staging folder),
comes before the folder is cleared, its history set aside or config.yaml written.

Runs end whole or not at all: every file is written atomically (`irb140_env.files`), and
the final model, statistics, learning curve, agent.zip and summary.json are made in a
staging folder and renamed into place, summary.json last; a failure on the way leaves
the previous ones (a resumed run's earlier bundle) untouched. A folder with a
summary.json holds a finished run whose files are all of the summary's step count.

Checkpoints (`checkpoints/rl_model_N_steps.zip` with
`rl_model_vecnormalize_N_steps.pkl`, SB3's names) come at a rollout's start, after the
update, every `checkpoint_every()` env steps (at most 10 % of the run) but never more
than once a rollout, and at the end; they are written under temporary names and
renamed, statistics first and model last, so a model file always has its statistics:
an interrupted write leaves only `.tmp` files, which resuming ignores and removes, and
`overwrite` clears. Resuming a run folder skips a newest checkpoint whose files are
truncated or damaged (`CheckpointSkipped` warning) for the newest whole one. Ctrl-C or
SIGTERM stops at the next env step, saves such a checkpoint and raises
`TrainingInterrupted` (the CLI prints one line and exits 130); a second Ctrl-C stops at
once, leaving the latest complete checkpoint.

Resuming (`resume` = a run folder, meaning its latest complete checkpoint, or a
checkpoint file) continues the learning curve: earlier monitor files are kept beside
the new ones (`<i>.<k>.monitor.csv`, read together by SB3's `load_results`), the
evaluation rows up to the checkpoint are kept and new rows appended, and TensorBoard
continues the same run. The resumed envs draw their robots from fresh streams seeded
from (seed, checkpoint steps) rather than replaying the run's first robots.
"""

from __future__ import annotations

import copy
import secrets
import time
from collections.abc import Callable
from pathlib import Path
from typing import Any

import numpy as np

from irb140_env.files import write_text

from ..provenance import provenance
from .checkpoints import (
    CheckpointSkipped,
    _check_resume,
    _check_spaces,
    _Checkpoint,
    _commit_resume,
    _continuation_seed,
    _save_checkpoint,
    find_checkpoint,
)
from .config import MAX_SEED, MAX_TIMESTEPS, TrainConfig
from .interrupts import TrainingInterrupted, _Abort, _SignalGuard
from .run_folder import (
    BUNDLED_FILES,
    EVAL_COLUMNS,
    RUN_FILES,
    _check_fresh,
    _clear,
    _make_folder,
    _undo,
    _write_final_files,
    learning_curve_figure,
    plot_learning_curve,
    write_bundle,
)

# The training loop is here; what it uses lives by concept (and is re-exported here,
# where users import it): the run folder's files (`run_folder`), checkpoints and
# resuming (`checkpoints`), Ctrl-C / SIGTERM (`interrupts`), the SB3 callbacks
# (`callbacks`, imported with SB3 once training starts).
__all__ = [
    "train",
    "TrainingInterrupted",
    "CheckpointSkipped",
    "find_checkpoint",
    "plot_learning_curve",
    "learning_curve_figure",
    "write_bundle",
    "EVAL_COLUMNS",
    "BUNDLED_FILES",
    "RUN_FILES",
    "UPDATE_THREADS",
]

UPDATE_THREADS = 2
"""torch's threads in a policy update (at most the usable cores); 1 while the envs step."""


def _update_threads() -> int:
    """`UPDATE_THREADS`, never more than `usable_cores()` (affinity, `OMP_NUM_THREADS`):
    torch's threads wait for each other spinning, so on a core that another process also
    keeps busy two update threads run 2.5-10x slower than one (measured with two
    trainings on 2 cores). The callback that applies it: `callbacks.TorchThreads`."""
    from irb140_env.sim.physics import usable_cores

    return max(1, min(UPDATE_THREADS, usable_cores()))


def _integer(name: str, value: Any, minimum: int, maximum: int) -> int:
    if (
        isinstance(value, bool)
        or not isinstance(value, (int, np.integer))
        or not minimum <= value <= maximum
    ):
        raise ValueError(f"{name} must be an integer in [{minimum}, {maximum}], got {value!r}")
    return int(value)


# ------------------------------------------------------------------------------ train
def train(
    config: TrainConfig,
    out: str | Path,
    timesteps: int | None = None,
    seed: int | None = None,
    resume: str | Path | None = None,
    overwrite: bool = False,
    progress_bar: bool = True,
    verbose: int = 0,
    on_evaluation: Callable[[dict[str, float]], None] | None = None,
) -> dict[str, Any]:
    """Train per `config` into the run folder `out`; returns the summary (also
    summary.json), whose `final_eval` is this call's evaluation of the final model.

    Args:
        timesteps: total env steps (overrides the config's `timesteps`).
        seed: overrides the config's seed (training envs seed .. seed + n_envs - 1).
        resume: a run folder (its latest complete checkpoint) or a checkpoint zip to
            continue from, with its VecNormalize statistics
            (`rl_model_vecnormalize_N_steps.pkl` beside it). Training runs until
            `timesteps` in total, in `out` (the checkpoint's own run folder, or an empty
            folder into which its history is copied).
        overwrite: clear a non-empty `out` first (only a folder holding nothing but what
            a run writes, `RUN_FILES`).
        on_evaluation: called with each evaluation row (the dict written to
            evaluations.csv: `EVAL_COLUMNS`) right after it is computed, the final
            evaluation included.

    Raises:
        ValueError: a non-empty `out` without `resume` or `overwrite`; both given; a
            missing or incomplete checkpoint, one of other spaces or another config, or
            `timesteps` below the checkpoint's; bad `timesteps` / `seed`. One line each.
        TrainingInterrupted: SIGINT / SIGTERM (main thread only); the message says where
            the checkpoint is and how to continue.
    """
    with _SignalGuard() as guard:
        try:
            return _train(
                config,
                Path(out),
                timesteps,
                seed,
                resume,
                overwrite,
                progress_bar,
                verbose,
                on_evaluation,
                guard,
            )
        except _Abort:
            steps, latest = None, None
            try:
                found = find_checkpoint(out, normalize=config.normalize is not None)
                steps, latest = found.steps, found.model
            except ValueError:
                pass
            where = f"latest complete checkpoint {latest}" if latest else "no checkpoint saved"
            hint = f"; continue with --resume {out}" if latest else ""
            raise TrainingInterrupted(
                f"interrupted again, stopped at once ({where}){hint}", steps, latest
            ) from None


def _train(
    config: TrainConfig,
    out: Path,
    timesteps: int | None,
    seed: int | None,
    resume: str | Path | None,
    overwrite: bool,
    progress_bar: bool,
    verbose: int,
    on_evaluation: Callable[[dict[str, float]], None] | None,
    guard: _SignalGuard,
) -> dict[str, Any]:
    config = copy.deepcopy(config)
    if timesteps is not None:
        config.timesteps = _integer("timesteps", timesteps, 1, MAX_TIMESTEPS)
    if seed is not None:
        config.seed = _integer("seed", seed, 0, MAX_SEED)
    if resume is not None and overwrite:
        raise ValueError("--resume continues a run and --overwrite replaces it: give one")
    # Every refusal comes before the folder changes: first the checks that need no env,
    # then the envs and the model, built with their monitor files in a staging folder;
    # only then is the folder cleared (--overwrite) or its history set aside (--resume).
    resumed = None
    if resume is not None:
        resumed = _check_resume(config, out, resume)
    else:
        _check_fresh(out, overwrite)
    checkpoint = None if resumed is None else resumed.checkpoint
    rows = [] if resumed is None else resumed.rows

    import torch
    import yaml
    from stable_baselines3.common.vec_env import VecNormalize

    from .factory import (
        algorithm_class,
        build_model,
        make_vec_env,
        resume_placeholders,
        set_linear_schedules,
    )

    created = _make_folder(out)
    staging = out / f".monitor.{secrets.token_hex(4)}.tmp"
    venv = None
    try:
        staging.mkdir()
        torch.set_num_threads(1)  # the envs' cores while they step (callbacks.TorchThreads)
        tensorboard = str(out / "tb")
        venv = make_vec_env(
            config,
            seed=None if checkpoint is None else _continuation_seed(config.seed, checkpoint.steps),
            monitor_dir=str(staging),
        )
        venv_norm = None
        if checkpoint is not None:
            _check_spaces(checkpoint, venv)
            if checkpoint.vecnormalize is not None:
                venv = venv_norm = VecNormalize.load(str(checkpoint.vecnormalize), venv)
                venv_norm.training = True
            try:
                model = algorithm_class(config.algorithm).load(
                    checkpoint.model,
                    env=venv,
                    device="cpu",
                    tensorboard_log=tensorboard,
                    custom_objects=resume_placeholders(config),
                )
            except Exception as error:
                first = str(error).splitlines()[0] if str(error) else ""
                raise ValueError(
                    f"{checkpoint.model}: cannot load as {config.algorithm} "
                    f"({error.__class__.__name__}: {first})"
                ) from None
            set_linear_schedules(model, config)  # to 0 at this run's total timesteps
        else:
            if config.normalize:
                kwargs = dict(config.normalize)
                kwargs.setdefault("gamma", config.hyperparameters.get("gamma", 0.99))
                venv = venv_norm = VecNormalize(venv, **kwargs)
            model = build_model(config, venv, tensorboard_log=tensorboard, verbose=verbose)
    except BaseException:
        if venv is not None:
            venv.close()
        _undo(staging, created)
        raise
    try:
        # Accepted: now the folder changes. The monitor files stay open across the
        # rename (same folder, same file system).
        if resumed is not None:
            _commit_resume(resumed, out)
        elif overwrite:
            _clear(out, keep=staging)
        (out / "monitor").mkdir(exist_ok=True)
        for file in sorted(staging.iterdir()):
            file.rename(out / "monitor" / file.name)
        staging.rmdir()
        write_text(out / "config.yaml", yaml.safe_dump(config.to_dict(), sort_keys=False))
        return _learn_and_finish(
            config,
            out,
            model,
            venv_norm,
            checkpoint,
            rows,
            progress_bar,
            verbose,
            on_evaluation,
            guard,
        )
    finally:
        venv.close()


def _learn_and_finish(
    config: TrainConfig,
    out: Path,
    model,
    venv_norm,
    checkpoint: _Checkpoint | None,
    rows: list[dict[str, float]],
    progress_bar: bool,
    verbose: int,
    on_evaluation: Callable[[dict[str, float]], None] | None,
    guard: _SignalGuard,
) -> dict[str, Any]:
    import torch
    from stable_baselines3.common.callbacks import CallbackList
    from stable_baselines3.common.utils import configure_logger

    from .callbacks import AtomicCheckpoint, PeriodicEvaluation, StopOnSignal, TorchThreads
    from .telemetry import TaskTelemetryCallback

    checkpoints = out / "checkpoints"

    def interrupted() -> TrainingInterrupted:
        saved = _save_checkpoint(model, venv_norm, checkpoints)
        return TrainingInterrupted(
            f"interrupted at {model.num_timesteps} steps, saved to {saved}; continue with "
            f"--resume {out}",
            model.num_timesteps,
            saved,
        )

    periodic = PeriodicEvaluation(config, out, venv_norm, guard, rows, on_evaluation)
    callbacks = [
        AtomicCheckpoint(config.checkpoint_every(), checkpoints, venv_norm),
        periodic,
        TaskTelemetryCallback(),
        TorchThreads(_update_threads()),
        StopOnSignal(guard),
    ]
    start_steps = model.num_timesteps
    remaining = config.timesteps - start_steps
    start = time.perf_counter()
    if guard.requested:
        raise interrupted()
    if remaining > 0:
        model.learn(
            total_timesteps=remaining,
            callback=CallbackList(callbacks),
            progress_bar=progress_bar,
            reset_num_timesteps=checkpoint is None,
            tb_log_name=config.algorithm,
        )
    else:  # resumed at the end: no learning, but the final evaluation needs a logger
        model.set_logger(
            configure_logger(verbose, str(out / "tb"), config.algorithm, reset_num_timesteps=False)
        )
        periodic.init_callback(model)
    wall = time.perf_counter() - start
    if guard.requested:
        raise interrupted()
    final_checkpoint = _save_checkpoint(model, venv_norm, checkpoints)

    # The final evaluation, unless this session just evaluated this very model.
    final = periodic.rows[-1] if periodic.evaluated_at == model.num_timesteps else None
    if final is None:
        if periodic.rows and periodic.rows[-1]["timesteps"] == model.num_timesteps:
            periodic.rows.pop()  # an earlier session's row of this model: recomputed now
        model.logger.dump(model.num_timesteps)  # what SB3 has not written yet, at its step
        final = periodic.evaluate()
    if final is None:  # a signal aborted it; the final checkpoint is complete
        raise TrainingInterrupted(
            f"interrupted at {model.num_timesteps} steps (training done, final evaluation "
            f"not), saved to {final_checkpoint}; continue with --resume {out}",
            model.num_timesteps,
            final_checkpoint,
        )
    for key in EVAL_COLUMNS[2:]:
        model.logger.record(f"final_eval/{key}", final[key])
    model.logger.dump(model.num_timesteps)
    model.logger.close()  # flushes the event files

    summary = {
        "algorithm": config.algorithm,
        "env_id": config.env_id,
        "env_kwargs": config.env_kwargs,
        "timesteps": int(model.num_timesteps),
        "seed": config.seed,
        "resumed_from": (
            None
            if checkpoint is None
            else {"checkpoint": str(checkpoint.model), "timesteps": int(start_steps)}
        ),
        "wall_time_s": round(wall, 1),
        "steps_per_s": round(max(remaining, 0) / max(wall, 1e-9), 1),
        "final_eval": final,
        "best_eval_score_mm": float(periodic.best),
        "eval_seeds": [
            int(config.eval["seed"]),
            int(config.eval["seed"]) + int(config.eval["episodes"]) - 1,
        ],
        "torch": torch.__version__,
        "provenance": provenance(),
    }
    title = f"{config.algorithm} {config.env_kwargs.get('action_mode', '')}"
    _write_final_files(out, model, venv_norm, summary, title, final_checkpoint)
    return summary
