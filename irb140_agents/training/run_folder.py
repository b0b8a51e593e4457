"""The files of a run folder (`irb140_agents.training.train`): the evaluations table, the model and
its statistics written atomically, the learning curve, the bundle agent.zip, the run's
final files (whole or not at all), and the checks before a fresh run writes into a
folder. The layout is the one `irb140_agents.training.train` describes."""

from __future__ import annotations

import csv
import io
import math
import os
import secrets
import shutil
import zipfile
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

__all__ = [
    "EVAL_COLUMNS",
    "BUNDLED_FILES",
    "RUN_FILES",
    "learning_curve_figure",
    "plot_learning_curve",
    "write_bundle",
]

EVAL_COLUMNS = (
    "timesteps",
    "wall_time_s",
    "score_mm_mean",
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


# ------------------------------------------------------------------------- evaluations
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
    evaluation's mean score (the benchmark's one score, `irb140_agents.evaluation.loop.env_score`;
    the mean RMS path error for a run whose evaluations predate it) against env steps; a
    panel without data says so."""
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
        scored = all(math.isfinite(r["score_mm_mean"]) for r in rows)
        column = "score_mm_mean" if scored else "path_error_rms_mm_mean"
        ax2.plot([r["timesteps"] for r in rows], [r[column] for r in rows], "o-")
        ax2.set_yscale("log")
        ylabel = "mean score [mm]" if scored else "mean RMS path error [mm]"
    else:
        ax2.text(0.5, 0.5, "no evaluation yet", ha="center", transform=ax2.transAxes)
        ylabel = "mean score [mm]"
    ax2.set(xlabel="env steps", ylabel=ylabel, title="periodic evaluation (unseen robots)")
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
