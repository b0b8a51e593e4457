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
import csv
import io
import math
import os
import re
import secrets
import shutil
import signal
import threading
import time
import warnings
import zipfile
from collections.abc import Callable
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import numpy as np

from irb140_env.files import (
    WriteError,
    is_temp_file,
    replace_atomically,
    save_figure,
    write_json,
    write_text,
)

from .config import MAX_SEED, MAX_TIMESTEPS, RESUME_KEYS, TrainConfig, load_config

__all__ = [
    "train",
    "TrainingInterrupted",
    "CheckpointSkipped",
    "find_checkpoint",
    "plot_learning_curve",
    "write_bundle",
    "EVAL_COLUMNS",
    "RUN_FILES",
]

EVAL_COLUMNS = (
    "timesteps",
    "wall_time_s",
    "path_error_rms_mm_mean",
    "path_error_max_mm_worst",
    "sync_error_rms_mean",
    "termination_rate",
    "torque_saturation_mean",
)
# What agent.zip bundles (the shipped-agent format).
BUNDLED_FILES = (
    "model.zip",
    "vecnormalize.pkl",
    "config.yaml",
    "learning_curve.png",
    "evaluations.csv",
    "summary.json",
)
# What a run folder holds; `overwrite` clears only folders made of these.
RUN_FILES = frozenset(
    {
        *BUNDLED_FILES,
        "agent.zip",
        "best_model.zip",
        "best_vecnormalize.pkl",
        "checkpoints",
        "monitor",
        "tb",
    }
)
_CHECKPOINT = re.compile(r"^rl_model_(\d+)_steps\.zip$")
_MONITOR = re.compile(r"^([^.]+)\.monitor\.csv$")  # <i> or batched


class TrainingInterrupted(KeyboardInterrupt):
    """Training stopped by SIGINT / SIGTERM; `checkpoint` (None if none) resumes it.

    A KeyboardInterrupt, so that code catching `Exception` does not swallow a Ctrl-C."""

    def __init__(self, message: str, steps: int | None, checkpoint: Path | None) -> None:
        super().__init__(message)
        self.message = message
        self.steps = steps
        self.checkpoint = checkpoint

    def __str__(self) -> str:
        return self.message


class _Abort(BaseException):
    """A second signal: stop now (a BaseException, like KeyboardInterrupt, so that no
    library's `except Exception` swallows it)."""


class _SignalGuard:
    """SIGINT / SIGTERM set a flag that training polls at every env step; a second one
    raises `_Abort`. Installed only in the main thread (Python allows no other)."""

    def __init__(self) -> None:
        self.count = 0
        self._previous: dict[int, Any] = {}

    @property
    def requested(self) -> bool:
        return self.count > 0

    def _handle(self, signum, frame) -> None:
        self.count += 1
        if self.count > 1:
            raise _Abort

    def __enter__(self) -> _SignalGuard:
        if threading.current_thread() is threading.main_thread():
            for signum in (signal.SIGINT, signal.SIGTERM):
                self._previous[signum] = signal.signal(signum, self._handle)
        return self

    def __exit__(self, *exc) -> None:
        for signum, handler in self._previous.items():
            signal.signal(signum, handler)


class _EvalAborted(Exception):
    pass


# ------------------------------------------------------------------------ checkpoints
@dataclass
class _Checkpoint:
    model: Path
    vecnormalize: Path | None
    steps: int
    run: Path | None  # the run folder it belongs to, if any


def _stats_path(model: Path) -> Path:
    steps = _CHECKPOINT.match(model.name)
    name = f"rl_model_vecnormalize_{steps.group(1)}_steps.pkl" if steps else "vecnormalize.pkl"
    return model.parent / name


def _run_of(folder: Path) -> Path | None:
    return folder.parent if folder.name == "checkpoints" else None


class CheckpointSkipped(UserWarning):
    """A run's newer checkpoint is truncated or damaged; an older one is resumed."""


def _readable(model: Path, stats: Path | None) -> bool:
    """Whether a checkpoint's files are whole: the model a zip whose members pass their
    CRC check and include SB3's `data`, the statistics a pickle that loads."""
    import pickle

    try:
        with zipfile.ZipFile(model) as archive:
            if "data" not in archive.namelist() or archive.testzip() is not None:
                return False
        if stats is not None:
            with stats.open("rb") as f:
                pickle.load(f)
    except Exception:  # BadZipFile, EOFError, UnpicklingError, OSError, ...
        return False
    return True


def find_checkpoint(path: str | Path, normalize: bool = True) -> _Checkpoint:
    """The checkpoint to resume from: `path` itself (a checkpoint zip) or, for a run
    folder (or its `checkpoints/`), its latest complete checkpoint (a model zip with its
    VecNormalize statistics when `normalize`). A newer checkpoint whose files are
    truncated or damaged (a disk that filled up, a copy cut short) is skipped with a
    `CheckpointSkipped` warning naming it.

    Raises:
        ValueError: nothing there, or no complete checkpoint.
    """
    path = Path(path)
    if path.is_dir():
        folder = path / "checkpoints" if (path / "checkpoints").is_dir() else path
        complete = []
        for file in folder.glob("rl_model_*_steps.zip"):
            match = _CHECKPOINT.match(file.name)
            if match and (not normalize or _stats_path(file).is_file()):
                complete.append((int(match.group(1)), file))
        complete.sort(reverse=True)  # newest first
        damaged = []
        while complete:
            newest = complete[0][1]
            if _readable(newest, _stats_path(newest) if normalize else None):
                break
            damaged.append(complete.pop(0)[1].name)
        if not complete:  # one line: what was there and why none is usable
            skipped = f" ({', '.join(damaged)} truncated or damaged)" if damaged else ""
            raise ValueError(
                f"{path}: no complete checkpoint (rl_model_N_steps.zip) to resume{skipped}"
            )
        if damaged:
            warnings.warn(
                f"{folder}: skipped {', '.join(damaged)} (truncated or damaged); resuming "
                f"from {complete[0][1].name}",
                CheckpointSkipped,
                stacklevel=2,
            )
        steps, model = complete[0]
    elif path.is_file():
        if path.suffix != ".zip":
            raise ValueError(f"{path}: not a checkpoint (expected a .zip or a run folder)")
        model = path
        match = _CHECKPOINT.match(path.name)
        steps = int(match.group(1)) if match else -1
    else:
        raise ValueError(f"checkpoint not found: {path}")
    stats = _stats_path(model)
    if normalize and not stats.is_file():
        raise ValueError(f"{model}: no VecNormalize statistics beside it ({stats.name})")
    return _Checkpoint(model, stats if normalize else None, steps, _run_of(model.parent))


def _save_model(model, path: Path) -> None:
    replace_atomically(path, model.save)


def _save_stats(venv_norm, path: Path) -> None:
    """VecNormalize statistics, atomically (`VecNormalize.save` on the temporary path)."""
    replace_atomically(path, lambda file: venv_norm.save(file.name))


def _save_pair(model, venv_norm, model_path: Path, stats_path: Path) -> None:
    """Model and statistics, each atomically, the statistics first: a model file
    exists only with its statistics."""
    if venv_norm is not None:
        _save_stats(venv_norm, stats_path)
    _save_model(model, model_path)


def _save_checkpoint(model, venv_norm, folder: Path) -> Path:
    folder.mkdir(parents=True, exist_ok=True)
    path = folder / f"rl_model_{model.num_timesteps}_steps.zip"
    _save_pair(model, venv_norm, path, _stats_path(path))
    return path


def _checkpoint_callback(every: int, folder: Path, venv_norm):
    from stable_baselines3.common.callbacks import CheckpointCallback

    class AtomicCheckpoint(CheckpointCallback):
        """SB3's CheckpointCallback (names, folder), each checkpoint written atomically
        with its VecNormalize statistics: at the start of the first rollout at least
        `every` env steps past the previous checkpoint's multiple of `every`, so at
        most once a rollout, and of a model that has learnt from every rollout it
        collected (a resumed run repeats no update and loses none)."""

        def _on_training_start(self) -> None:
            self.next_at = (self.num_timesteps // every + 1) * every

        def _on_rollout_start(self) -> None:
            if self.num_timesteps >= self.next_at:
                self.next_at = (self.num_timesteps // every + 1) * every
                _save_checkpoint(self.model, venv_norm, folder)

        def _on_step(self) -> bool:
            return True

    return AtomicCheckpoint(save_freq=1, save_path=str(folder))


# ------------------------------------------------------------------------- evaluation
def _read_evaluations(path: Path, up_to: float = math.inf) -> list[dict[str, float]]:
    if not path.is_file():
        return []
    with path.open() as f:
        rows = [{k: float(row.get(k) or "nan") for k in EVAL_COLUMNS} for row in csv.DictReader(f)]
    return [r for r in rows if r["timesteps"] <= up_to]


def _write_evaluations(path: Path, rows: list[dict[str, float]]) -> None:
    text = io.StringIO(newline="")
    writer = csv.DictWriter(text, fieldnames=EVAL_COLUMNS, extrasaction="ignore")
    writer.writeheader()
    writer.writerows(rows)
    write_text(path, text.getvalue())


def _evaluation_callback(
    config: TrainConfig,
    out: Path,
    venv_norm,
    guard: _SignalGuard,
    rows: list[dict[str, float]],
    on_evaluation: Callable[[dict[str, float]], None] | None,
):
    from stable_baselines3.common.callbacks import BaseCallback

    from .evaluation import evaluate_policy
    from .factory import TrainedPolicy

    seeds = [int(config.eval["seed"]) + i for i in range(int(config.eval["episodes"]))]
    freq = int(config.eval["freq"])
    csv_path = out / "evaluations.csv"
    start_time = time.perf_counter()

    def abort_on_signal() -> None:
        if guard.requested:
            raise _EvalAborted

    class PeriodicEval(BaseCallback):
        """Every `eval.freq` env steps: the deterministic policy on the fixed robots
        `reset(seed=eval.seed + i)` that training never sees; a row in evaluations.csv,
        `eval/*` in TensorBoard, `on_evaluation(row)`; keeps the best model (lowest mean
        RMS path error)."""

        def __init__(self) -> None:
            super().__init__()
            self.rows = rows
            self.best = min((r["path_error_rms_mm_mean"] for r in rows), default=np.inf)
            self.evaluated_at: int | None = None  # env steps of this session's latest row

        def _on_training_start(self) -> None:
            # After the latest row: a resumed run first makes up an evaluation that an
            # interrupt aborted.
            done = self.rows[-1]["timesteps"] if self.rows else 0
            self.next_at = (int(done) // freq + 1) * freq

        def evaluate(self) -> dict[str, float] | None:
            """One evaluation row, or None when a signal aborted it."""
            steps = self.model.num_timesteps
            policy = TrainedPolicy("training", self.model, venv_norm, config)
            try:
                summary, _ = evaluate_policy(
                    policy,
                    seeds,
                    randomization=None,
                    laps=int(config.eval["laps"]),
                    progress=abort_on_signal,
                )
            except _EvalAborted:
                return None
            row = {
                "timesteps": float(steps),
                "wall_time_s": time.perf_counter() - start_time,
                **{k: float(summary[k]) for k in EVAL_COLUMNS[2:]},
            }
            self.rows.append(row)
            self.evaluated_at = steps
            _write_evaluations(csv_path, self.rows)
            for key in EVAL_COLUMNS[2:]:
                self.logger.record(f"eval/{key}", row[key])
            self.logger.dump(steps)  # at its own step, not the next dump's
            if row["path_error_rms_mm_mean"] < self.best:
                self.best = row["path_error_rms_mm_mean"]
                _save_pair(
                    self.model, venv_norm, out / "best_model.zip", out / "best_vecnormalize.pkl"
                )
            if on_evaluation is not None:
                on_evaluation(dict(row))
            return row

        def _on_step(self) -> bool:
            if self.num_timesteps >= self.next_at and not guard.requested:
                self.next_at = (self.num_timesteps // freq + 1) * freq
                self.evaluate()
            return True

    return PeriodicEval()


UPDATE_THREADS = 2
"""torch's threads in a policy update (at most the usable cores); 1 while the envs step."""


def _torch_threads_callback():
    """torch on `UPDATE_THREADS` threads in the policy update, when the envs are idle (a
    1024-sample minibatch update of the 64x64 MLP: 0.064 s on 2 threads against 0.109 s
    on 1), and on 1 thread while they step (a forward pass of one vector step is fastest
    on one thread, and the cores are the physics threads').

    Never more than `usable_cores()` (affinity, `OMP_NUM_THREADS`): torch's threads wait
    for each other spinning, so on a core that another process also keeps busy two
    update threads run 2.5-10x slower than one (measured with two trainings on 2 cores).
    """
    import torch
    from stable_baselines3.common.callbacks import BaseCallback

    from irb140_env.sim.physics import usable_cores

    threads = max(1, min(UPDATE_THREADS, usable_cores()))

    class TorchThreads(BaseCallback):
        def _on_rollout_start(self) -> None:
            torch.set_num_threads(1)

        def _on_rollout_end(self) -> None:
            torch.set_num_threads(threads)

        def _on_step(self) -> bool:
            return True

        def _on_training_end(self) -> None:
            torch.set_num_threads(1)

    return TorchThreads()


def _stop_on_signal(guard: _SignalGuard):
    from stable_baselines3.common.callbacks import BaseCallback

    class StopOnSignal(BaseCallback):
        def _on_step(self) -> bool:
            return not guard.requested

    return StopOnSignal()


# ---------------------------------------------------------------------- learning curve
def _monitor_episodes(folder: Path) -> tuple[np.ndarray, np.ndarray]:
    """(cumulative env steps, reward per step) of every finished training episode, in
    the order they finished (SB3's `load_results` / `ts2xy` over all monitor files)."""
    from stable_baselines3.common.monitor import LoadMonitorResultsError, load_results
    from stable_baselines3.common.results_plotter import X_TIMESTEPS, ts2xy

    try:
        frame = load_results(str(folder))
    except LoadMonitorResultsError:
        return np.zeros(0), np.zeros(0)
    except (ValueError, OSError, KeyError, AssertionError) as error:  # a damaged file
        first = str(error).splitlines()[0] if str(error) else ""
        raise ValueError(
            f"{folder}: unreadable monitor file(s) ({error.__class__.__name__}: {first})"
        ) from None
    if frame.empty:
        return np.zeros(0), np.zeros(0)
    steps, reward = ts2xy(frame, X_TIMESTEPS)
    return steps, reward / np.maximum(frame["l"].to_numpy(dtype=float), 1.0)


def learning_curve_figure(out: Path, title: str):
    """The learning-curve figure: training reward per step and the periodic
    evaluation's mean RMS path error against env steps; a panel without data says so."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    steps, reward = _monitor_episodes(out / "monitor")
    fig, (ax1, ax2) = plt.subplots(1, 2, figsize=(10, 3.6))
    if steps.size:
        ax1.plot(steps, reward, ".", ms=2, alpha=0.4, color="tab:blue")
        window = max(1, steps.size // 30)
        smooth = np.convolve(reward, np.ones(window) / window, mode="valid")
        ax1.plot(steps[window - 1 :], smooth, color="tab:blue")
    else:
        ax1.text(0.5, 0.5, "no finished episode yet", ha="center", transform=ax1.transAxes)
    ax1.set(xlabel="env steps", ylabel="episode reward / step", title="training episodes")
    rows = _read_evaluations(out / "evaluations.csv")
    if rows:
        x = [r["timesteps"] for r in rows]
        ax2.plot(x, [r["path_error_rms_mm_mean"] for r in rows], "o-")
        ax2.set_yscale("log")
    else:
        ax2.text(0.5, 0.5, "no evaluation yet", ha="center", transform=ax2.transAxes)
    ax2.set(
        xlabel="env steps",
        ylabel="mean RMS path error [mm]",
        title="periodic evaluation (unseen robots)",
    )
    fig.suptitle(title)
    fig.tight_layout()
    return fig


def plot_learning_curve(out: Path, title: str, path: Path | None = None) -> Path:
    """learning_curve.png of the run folder `out` (see `learning_curve_figure`), at
    `path` (default `out`/learning_curve.png)."""
    import matplotlib.pyplot as plt

    fig = learning_curve_figure(Path(out), title)
    path = Path(out) / "learning_curve.png" if path is None else Path(path)
    try:
        save_figure(fig, path, dpi=80)
    finally:
        plt.close(fig)
    return path


def write_bundle(out: Path, staged: Path | None = None) -> Path:
    """agent.zip: model, normalisation, config, learning curve, evaluations, summary,
    each from `staged` (a folder of the files about to replace the run's) if there,
    else from the run folder `out`; written into `staged` if given, else into `out`."""
    out = Path(out)
    path = (out if staged is None else Path(staged)) / "agent.zip"

    def write(file) -> None:
        with zipfile.ZipFile(file, "w", compression=zipfile.ZIP_DEFLATED) as archive:
            for name in BUNDLED_FILES:
                source = out / name if staged is None else Path(staged) / name
                if not source.is_file():
                    source = out / name
                if source.is_file():
                    archive.write(source, name)

    return replace_atomically(path, write)


# What the end of a run replaces, summary.json last: a run folder with a summary.json
# is finished, and its files are all of the summary's step count.
_FINAL_FILES = ("model.zip", "vecnormalize.pkl", "learning_curve.png", "agent.zip", "summary.json")


def _write_final_files(
    out: Path, model, venv_norm, summary: dict[str, Any], title: str, checkpoint: Path
) -> None:
    """The run's final files, whole or not at all: written into a staging folder in
    `out` (any failure removes it and leaves the previous files as they were, a resumed
    run's earlier bundle included), then renamed into place, summary.json last.

    Raises:
        ValueError: one line, the cause and how to finish the run (its final
            `checkpoint` is complete) with `--resume`.
    """
    staged = out / f".final.{secrets.token_hex(4)}.tmp"
    try:
        staged.mkdir()
        _save_pair(model, venv_norm, staged / "model.zip", staged / "vecnormalize.pkl")
        write_json(staged / "summary.json", summary)
        plot_learning_curve(out, title, staged / "learning_curve.png")
        write_bundle(out, staged)
        (out / "summary.json").unlink(missing_ok=True)  # unfinished until the last rename
        for name in _FINAL_FILES:
            if (staged / name).is_file():
                os.replace(staged / name, out / name)
    except (OSError, ValueError) as error:
        cause = str(error)
        if isinstance(error, WriteError) and error.path.parent == staged:  # name its place
            cause = str(WriteError(out / error.path.name, error.errno, error.strerror))
        raise ValueError(
            f"{cause} (training is done and its checkpoint {checkpoint.name} complete: "
            f"once that is fixed, finish the run with --resume {out})"
        ) from error
    finally:
        shutil.rmtree(staged, ignore_errors=True)


# --------------------------------------------------------------------- run folders
def _check_fresh(out: Path, overwrite: bool) -> None:
    """Refuse a fresh run into `out` unless it is empty, or `overwrite` and it holds
    only what a run writes (temporary files of an interrupted write included).
    Changes nothing: `_clear` clears it once the run's setup succeeded."""
    if out.exists() and not out.is_dir():
        raise ValueError(f"--out {out} is a file, not a folder")
    if not out.is_dir() or not any(out.iterdir()):
        return
    if not overwrite:
        raise ValueError(
            f"{out} already holds a run; continue it with --resume {out}, replace it with "
            "--overwrite, or choose another --out"
        )
    foreign = sorted(p.name for p in out.iterdir() if p.name not in RUN_FILES)
    foreign = [name for name in foreign if not is_temp_file(name)]
    if foreign:
        raise ValueError(
            f"{out} holds files a training run does not write ({foreign[:3]}); "
            "refusing to clear it with --overwrite"
        )


def _clear(out: Path, keep: Path) -> None:
    """Empty the run folder `out` (`--overwrite`), all but `keep`."""
    for child in out.iterdir():
        if child != keep:
            shutil.rmtree(child) if child.is_dir() else child.unlink()


def _make_folder(out: Path) -> list[Path]:
    """Create `out` and its missing parents; returns those created, outermost first."""
    missing = [folder for folder in (out, *out.parents) if not folder.exists()][::-1]
    try:
        out.mkdir(parents=True, exist_ok=True)
    except OSError as error:
        raise ValueError(f"cannot create the run folder {out}: {error.strerror}") from None
    return missing


def _undo(staging: Path, created: list[Path]) -> None:
    """A refused setup: remove what it made (its staging folder, the folders created)."""
    shutil.rmtree(staging, ignore_errors=True)
    for folder in reversed(created):
        shutil.rmtree(folder, ignore_errors=True)


def _compare_configs(config: TrainConfig, run: Path, checkpoint: Path) -> int | None:
    """Refuse another config than the run's; returns the run's `timesteps` (None
    without a config.yaml)."""
    saved_path = run / "config.yaml"
    if not saved_path.is_file():
        return None
    saved = load_config(saved_path).to_dict()
    new = config.to_dict()
    different = [k for k in RESUME_KEYS if saved[k] != new[k]]
    eval_keys = ("episodes", "seed", "laps")
    if any(saved["eval"].get(k) != new["eval"].get(k) for k in eval_keys):
        different.append("eval")
    if different:
        key = different[0]
        raise ValueError(
            f"{checkpoint}: trained with another config ({', '.join(different)} differ; "
            f"{key}: {saved[key]!r} there, {new[key]!r} here); resume with {saved_path}"
        )
    return int(saved["timesteps"])


def _check_spaces(checkpoint: _Checkpoint, venv) -> None:
    """A one-line refusal for a checkpoint of other spaces (another action mode, another
    observation), before SB3's own asserts would."""
    import pickle

    from stable_baselines3.common.save_util import load_from_zip_file

    try:
        data, _, _ = load_from_zip_file(checkpoint.model, device="cpu", load_data=True)
    except Exception as error:
        raise ValueError(
            f"{checkpoint.model}: not a loadable SB3 model ({error.__class__.__name__})"
        ) from None
    for what, space in (("action", venv.action_space), ("observation", venv.observation_space)):
        theirs = getattr(data.get(f"{what}_space"), "shape", None)
        if theirs != space.shape:
            raise ValueError(
                f"{checkpoint.model}: its {what} space has shape {theirs}, this config's "
                f"env has {space.shape} (another action_mode or env?); resume with the "
                "config it was trained with"
            )
    if checkpoint.vecnormalize is not None:
        try:
            with checkpoint.vecnormalize.open("rb") as f:
                stats = pickle.load(f)
            shape = np.shape(stats.obs_rms.mean)
        except Exception as error:
            raise ValueError(
                f"{checkpoint.vecnormalize}: unreadable VecNormalize statistics "
                f"({error.__class__.__name__})"
            ) from None
        if shape != venv.observation_space.shape:
            raise ValueError(
                f"{checkpoint.vecnormalize}: statistics of shape {shape}, this config's env "
                f"observes {venv.observation_space.shape}"
            )


def _continue_monitor(monitor: Path) -> None:
    """Keep the earlier monitor files: `<name>.monitor.csv` -> `<name>.<k>.monitor.csv`
    (`<name>`: the env index, or `batched`), so that the new envs start files of their
    own (each with its start time, which `load_results` uses to order all episodes)."""
    if not monitor.is_dir():
        return
    for file in sorted(monitor.iterdir()):
        match = _MONITOR.match(file.name)
        if match:
            k = 1
            while (monitor / f"{match.group(1)}.{k}.monitor.csv").exists():
                k += 1
            file.rename(monitor / f"{match.group(1)}.{k}.monitor.csv")


@dataclass
class _Resume:
    checkpoint: _Checkpoint
    rows: list[dict[str, float]]  # the evaluation rows up to the checkpoint
    same_run: bool  # `out` is the checkpoint's own run folder


def _check_resume(config: TrainConfig, out: Path, resume: str | Path) -> _Resume:
    """Refuse a resume that cannot continue (see `train`); changes nothing."""
    checkpoint = find_checkpoint(resume, normalize=config.normalize is not None)
    run = checkpoint.run
    run_timesteps = None if run is None else _compare_configs(config, run, checkpoint.model)
    # A run stops at the first rollout boundary past its `timesteps` (PPO: n_steps x
    # n_envs), so its final checkpoint may lie beyond them: finishing that run is fine,
    # asking for fewer steps than a checkpoint already has is not.
    if checkpoint.steps > config.timesteps and config.timesteps != run_timesteps:
        raise ValueError(
            f"{checkpoint.model} is at {checkpoint.steps} steps, beyond --timesteps "
            f"{config.timesteps}; give --timesteps >= {checkpoint.steps}"
        )
    same_run = run is not None and out.resolve() == run.resolve()
    if same_run:
        with warnings.catch_warnings():  # find_checkpoint(resume) has told
            warnings.simplefilter("ignore", CheckpointSkipped)
            latest = find_checkpoint(run, normalize=config.normalize is not None)
        if latest.steps > checkpoint.steps:
            raise ValueError(
                f"{checkpoint.model} is older than the run's latest checkpoint "
                f"{latest.model.name}; resume the run folder, or resume into a new --out"
            )
    elif out.exists() and not out.is_dir():
        raise ValueError(f"--out {out} is a file, not a folder")
    elif out.is_dir() and any(out.iterdir()):
        raise ValueError(
            f"{out} already holds files; resume into the checkpoint's own run folder or an "
            "empty --out"
        )
    up_to = checkpoint.steps if checkpoint.steps >= 0 else math.inf
    rows = [] if run is None else _read_evaluations(run / "evaluations.csv", up_to)
    return _Resume(checkpoint, rows, same_run)


def _commit_resume(resume: _Resume, out: Path) -> None:
    """The resumed run's history in `out`: the earlier monitor files copied over (into a
    new folder) and set aside (`_continue_monitor`); temporary files of an interrupted
    write removed."""
    checkpoint = resume.checkpoint
    if checkpoint.run is not None and not resume.same_run:  # carry the history over
        (out / "monitor").mkdir(parents=True, exist_ok=True)
        for file in (checkpoint.run / "monitor").glob("*.monitor.csv"):
            shutil.copy2(file, out / "monitor" / file.name)
    for tmp in checkpoint.model.parent.glob(".*.tmp"):  # left by an interrupted write
        if tmp.is_file():
            tmp.unlink()
    _continue_monitor(out / "monitor")


def _continuation_seed(seed: int, steps: int) -> int:
    """The first env seed of a run resumed at `steps`: fresh robot streams, a
    deterministic function of (seed, steps), so that the continuation does not replay
    the robots the run started with (streams seed .. seed + n_envs - 1)."""
    return int(np.random.SeedSequence([seed, max(steps, 0)]).generate_state(1)[0] >> 1)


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

    from .factory import algorithm_class, build_model, make_vec_env, set_linear_schedules

    created = _make_folder(out)
    staging = out / f".monitor.{secrets.token_hex(4)}.tmp"
    venv = None
    try:
        staging.mkdir()
        torch.set_num_threads(1)  # the envs' cores while they step (_torch_threads_callback)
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
                    checkpoint.model, env=venv, device="cpu", tensorboard_log=tensorboard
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

    periodic = _evaluation_callback(config, out, venv_norm, guard, rows, on_evaluation)
    callbacks = [
        _checkpoint_callback(config.checkpoint_every(), checkpoints, venv_norm),
        periodic,
        TaskTelemetryCallback(),
        _torch_threads_callback(),
        _stop_on_signal(guard),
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
        "best_eval_path_error_rms_mm": float(periodic.best),
        "eval_seeds": [
            int(config.eval["seed"]),
            int(config.eval["seed"]) + int(config.eval["episodes"]) - 1,
        ],
        "torch": torch.__version__,
    }
    title = f"{config.algorithm} {config.env_kwargs.get('action_mode', '')}"
    _write_final_files(out, model, venv_norm, summary, title, final_checkpoint)
    return summary
