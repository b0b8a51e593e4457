"""Checkpoints and resuming (`irb140_agents.training.train`): finding a run's latest complete
checkpoint, saving one atomically, and the checks and the bookkeeping of a resumed run
(its config, its spaces, its monitor files and evaluation rows, its envs' fresh seeds)."""

from __future__ import annotations

import math
import re
import shutil
import warnings
import zipfile
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from .config import RESUME_KEYS, TrainConfig, load_config
from .run_folder import _read_evaluations, _save_pair

__all__ = ["CheckpointSkipped", "find_checkpoint"]

_CHECKPOINT = re.compile(r"^rl_model_(\d+)_steps\.zip$")
_MONITOR = re.compile(r"^([^.]+)\.monitor\.csv$")  # <i> or batched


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


def _save_checkpoint(model, venv_norm, folder: Path) -> Path:
    folder.mkdir(parents=True, exist_ok=True)
    path = folder / f"rl_model_{model.num_timesteps}_steps.zip"
    _save_pair(model, venv_norm, path, _stats_path(path))
    return path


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
