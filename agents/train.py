"""Train an agent from a YAML config: vectorised envs, VecNormalize, progress bar,
TensorBoard, periodic evaluation on fixed unseen robots, checkpoints, and at the end the
model, the normalisation statistics, the config, the learning curve and a bundle.

Output folder::

    model.zip  vecnormalize.pkl  config.yaml  learning_curve.png  evaluations.csv
    summary.json  agent.zip (bundle of the above, the shipped-agent format)
    checkpoints/  monitor/  tb/
"""

from __future__ import annotations

import copy
import csv
import json
import time
import zipfile
from pathlib import Path
from typing import Any

import numpy as np

from .config import TrainConfig
from .evaluation import evaluate_policy
from .factory import TrainedPolicy, algorithm_class, build_model, make_vec_env

__all__ = ["train", "plot_learning_curve", "write_bundle"]


def _periodic_eval_callback(config: TrainConfig, out: Path, venv_norm, verbose: int):
    from stable_baselines3.common.callbacks import BaseCallback

    seeds = [int(config.eval["seed"]) + i for i in range(int(config.eval["episodes"]))]
    freq = int(config.eval["freq"])
    env_kwargs = {k: v for k, v in config.env_kwargs.items() if k != "render_mode"}
    csv_path = out / "evaluations.csv"

    class PeriodicEval(BaseCallback):
        """Every `freq` env steps: the deterministic policy on the fixed robots
        `reset(seed=eval.seed + i)` that training never sees; logs to TensorBoard and
        evaluations.csv and keeps the best model (lowest mean RMS path error)."""

        def __init__(self) -> None:
            super().__init__(verbose)
            self.next_at = freq
            self.best = np.inf
            self.rows: list[dict[str, Any]] = []

        def _on_training_start(self) -> None:
            self.next_at = (self.num_timesteps // freq + 1) * freq
            if csv_path.is_file():  # resumed run: keep the earlier rows
                with csv_path.open() as f:
                    self.rows = [{k: float(v) for k, v in row.items()} for row in csv.DictReader(f)]
                if self.rows:
                    self.best = min(r["path_error_rms_mm_mean"] for r in self.rows)

        def evaluate(self) -> None:
            obs_rms = copy.deepcopy(venv_norm.obs_rms) if venv_norm is not None else None
            clip = venv_norm.clip_obs if venv_norm is not None else 10.0
            eps = venv_norm.epsilon if venv_norm is not None else 1e-8
            policy = TrainedPolicy("training", self.model, obs_rms, clip, eps, config)
            policy.env_kwargs = env_kwargs
            summary, _ = evaluate_policy(policy, seeds, randomization=None)
            row = {
                "timesteps": float(self.num_timesteps),
                "wall_time_s": time.perf_counter() - start_time,
                "path_error_rms_mm_mean": summary["path_error_rms_mm_mean"],
                "path_error_max_mm_worst": summary["path_error_max_mm_worst"],
                "termination_rate": summary["termination_rate"],
                "torque_saturation_mean": summary["torque_saturation_mean"],
            }
            self.rows.append(row)
            with csv_path.open("w", newline="") as f:
                writer = csv.DictWriter(f, fieldnames=list(row))
                writer.writeheader()
                writer.writerows(self.rows)
            for key in ("path_error_rms_mm_mean", "termination_rate", "torque_saturation_mean"):
                self.logger.record(f"eval/{key}", row[key])
            if row["path_error_rms_mm_mean"] < self.best:
                self.best = row["path_error_rms_mm_mean"]
                self.model.save(out / "best_model.zip")
                if venv_norm is not None:
                    venv_norm.save(out / "best_vecnormalize.pkl")

        def _on_step(self) -> bool:
            if self.num_timesteps >= self.next_at:
                self.next_at += freq
                self.evaluate()
            return True

    start_time = time.perf_counter()
    return PeriodicEval()


def _read_monitor(folder: Path) -> tuple[np.ndarray, np.ndarray]:
    """(cumulative env steps, reward per step) of every finished training episode."""
    rows = []
    for file in sorted(folder.glob("*.monitor.csv")):
        with file.open() as f:
            next(f)  # the JSON header line
            for row in csv.DictReader(f):
                rows.append((float(row["t"]), float(row["r"]), int(row["l"])))
    if not rows:
        return np.zeros(0), np.zeros(0)
    rows.sort()
    lengths = np.array([r[2] for r in rows])
    return np.cumsum(lengths), np.array([r[1] / max(r[2], 1) for r in rows])


def plot_learning_curve(out: Path, title: str) -> Path:
    """learning_curve.png: training reward per step and the periodic evaluation's mean
    RMS path error against env steps."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    steps, reward = _read_monitor(out / "monitor")
    fig, (ax1, ax2) = plt.subplots(1, 2, figsize=(10, 3.6))
    if steps.size:
        ax1.plot(steps, reward, ".", ms=2, alpha=0.4, color="tab:blue")
        window = max(1, steps.size // 30)
        smooth = np.convolve(reward, np.ones(window) / window, mode="valid")
        ax1.plot(steps[window - 1 :], smooth, color="tab:blue")
    ax1.set(xlabel="env steps", ylabel="episode reward / step", title="training episodes")
    csv_path = out / "evaluations.csv"
    if csv_path.is_file():
        with csv_path.open() as f:
            rows = list(csv.DictReader(f))
        if rows:
            x = [float(r["timesteps"]) for r in rows]
            ax2.plot(x, [float(r["path_error_rms_mm_mean"]) for r in rows], "o-")
            ax2.set_yscale("log")
    ax2.set(
        xlabel="env steps",
        ylabel="mean RMS path error [mm]",
        title="periodic evaluation (unseen robots)",
    )
    fig.suptitle(title)
    fig.tight_layout()
    path = out / "learning_curve.png"
    fig.savefig(path, dpi=80)
    plt.close(fig)
    return path


def write_bundle(out: Path) -> Path:
    """agent.zip: model, normalisation, config, learning curve, evaluations, summary."""
    path = out / "agent.zip"
    with zipfile.ZipFile(path, "w", compression=zipfile.ZIP_DEFLATED) as archive:
        for name in (
            "model.zip",
            "vecnormalize.pkl",
            "config.yaml",
            "learning_curve.png",
            "evaluations.csv",
            "summary.json",
        ):
            if (out / name).is_file():
                archive.write(out / name, name)
    return path


def _checkpoint_vecnormalize(checkpoint: Path) -> Path | None:
    """rl_model_N_steps.zip -> rl_model_vecnormalize_N_steps.pkl (SB3's naming)."""
    stem = checkpoint.stem
    if stem.endswith("_steps"):
        head, _, steps = stem[: -len("_steps")].rpartition("_")
        candidate = checkpoint.parent / f"{head}_vecnormalize_{steps}_steps.pkl"
        if candidate.is_file():
            return candidate
    candidate = checkpoint.parent / "vecnormalize.pkl"
    return candidate if candidate.is_file() else None


def train(
    config: TrainConfig,
    out: str | Path,
    timesteps: int | None = None,
    seed: int | None = None,
    resume: str | Path | None = None,
    progress_bar: bool = True,
    verbose: int = 0,
) -> dict[str, Any]:
    """Train per `config` into the folder `out`; returns the summary (also summary.json).

    Args:
        timesteps: total env steps (overrides the config's `timesteps`).
        seed: overrides the config's seed (training envs seed .. seed + n_envs - 1).
        resume: a checkpoint (`.zip`) to continue from; its VecNormalize statistics are
            taken from the matching `_vecnormalize_N_steps.pkl` beside it. Training runs
            until `timesteps` in total.

    Raises:
        ValueError: a missing checkpoint, or one for another algorithm or spaces.
    """
    import torch
    import yaml
    from stable_baselines3.common.callbacks import CallbackList, CheckpointCallback
    from stable_baselines3.common.vec_env import VecNormalize

    config = copy.deepcopy(config)
    if timesteps is not None:
        config.timesteps = int(timesteps)
    if seed is not None:
        config.seed = int(seed)
    out = Path(out)
    (out / "monitor").mkdir(parents=True, exist_ok=True)
    (out / "config.yaml").write_text(yaml.safe_dump(config.to_dict(), sort_keys=False))
    torch.set_num_threads(1)  # 2 cores: leave the other to the env subprocesses

    venv = make_vec_env(config, monitor_dir=str(out / "monitor"))
    venv_norm = None
    if resume is not None:
        resume = Path(resume)
        if not resume.is_file():
            raise ValueError(f"checkpoint not found: {resume}")
        stats = _checkpoint_vecnormalize(resume)
        if config.normalize:
            if stats is None:
                raise ValueError(f"{resume}: no VecNormalize statistics beside the checkpoint")
            venv = venv_norm = VecNormalize.load(str(stats), venv)
            venv_norm.training = True
        try:
            model = algorithm_class(config.algorithm).load(
                resume, env=venv, device="cpu", tensorboard_log=str(out / "tb")
            )
        except ValueError as error:
            raise ValueError(f"{resume}: {error}") from None
        except Exception as error:
            raise ValueError(f"{resume}: cannot load as {config.algorithm} ({error})") from None
    else:
        if config.normalize:
            kwargs = dict(config.normalize)
            kwargs.setdefault("gamma", config.hyperparameters.get("gamma", 0.99))
            venv = venv_norm = VecNormalize(venv, **kwargs)
        model = build_model(config, venv, tensorboard_log=str(out / "tb"), verbose=verbose)

    callbacks = [
        CheckpointCallback(
            save_freq=max(config.checkpoint_freq // config.n_envs, 1),
            save_path=str(out / "checkpoints"),
            save_vecnormalize=venv_norm is not None,
        )
    ]
    periodic = None
    if int(config.eval.get("episodes", 0)) > 0 and int(config.eval.get("freq", 0)) > 0:
        periodic = _periodic_eval_callback(config, out, venv_norm, verbose)
        callbacks.append(periodic)
    remaining = config.timesteps - model.num_timesteps
    start = time.perf_counter()
    if remaining > 0:
        model.learn(
            total_timesteps=remaining,
            callback=CallbackList(callbacks),
            progress_bar=progress_bar,
            reset_num_timesteps=resume is None,
            tb_log_name=config.algorithm,
        )
    wall = time.perf_counter() - start
    if periodic is not None and (
        not periodic.rows or periodic.rows[-1]["timesteps"] < model.num_timesteps
    ):
        periodic.evaluate()  # the final model on the periodic-eval robots
    model.save(out / "model.zip")
    if venv_norm is not None:
        venv_norm.save(str(out / "vecnormalize.pkl"))
    venv.close()
    summary = {
        "algorithm": config.algorithm,
        "env_kwargs": config.env_kwargs,
        "timesteps": int(model.num_timesteps),
        "seed": config.seed,
        "wall_time_s": round(wall, 1),
        "steps_per_s": round(max(remaining, 0) / max(wall, 1e-9), 1),
        "final_eval": periodic.rows[-1] if periodic is not None and periodic.rows else None,
        "best_eval_path_error_rms_mm": (
            float(periodic.best) if periodic is not None and periodic.rows else None
        ),
        "eval_seeds": [
            int(config.eval["seed"]),
            int(config.eval["seed"]) + int(config.eval["episodes"]) - 1,
        ],
        "torch": torch.__version__,
    }
    (out / "summary.json").write_text(json.dumps(summary, indent=2))
    plot_learning_curve(out, f"{config.algorithm} {config.env_kwargs.get('action_mode', '')}")
    write_bundle(out)
    return summary
