"""The Stable-Baselines3 callbacks of a training run (`irb140_agents.training.train`), each a
`BaseCallback` (as SB3's own `common/callbacks.py`), composed with `CallbackList`:

- `AtomicCheckpoint`: checkpoints at a rollout's start, each written atomically with
  its VecNormalize statistics;
- `PeriodicEvaluation`: the deterministic policy on fixed unseen robots every
  `eval.freq` env steps (evaluations.csv with the benchmark's score, `eval/*`, the
  best model by that score);
- `TorchThreads`: torch's threads, one while the envs step, more in the update;
- `StopOnSignal`: stops training at the env step after a SIGINT / SIGTERM.

The task metrics (`task/*`) are `irb140_agents.training.telemetry.TaskTelemetryCallback`.
"""

from __future__ import annotations

import time
from collections.abc import Callable
from pathlib import Path

import numpy as np
from stable_baselines3.common.callbacks import BaseCallback, CheckpointCallback
from stable_baselines3.common.vec_env import VecNormalize

from ..evaluation.loop import EnvScore, env_score
from .checkpoints import _save_checkpoint
from .config import TrainConfig
from .interrupts import _EvalAborted, _SignalGuard
from .run_folder import EVAL_COLUMNS, _save_pair, _write_evaluations

__all__ = ["AtomicCheckpoint", "PeriodicEvaluation", "TorchThreads", "StopOnSignal"]

BEST_BY = "score_mm_mean"
"""The evaluation column that picks best_model.zip: the benchmark's one score."""


class AtomicCheckpoint(CheckpointCallback):
    """SB3's CheckpointCallback (names, folder), each checkpoint written atomically with
    its VecNormalize statistics: at the start of the first rollout at least `every` env
    steps past the previous checkpoint's multiple of `every`, so at most once a rollout,
    and of a model that has learnt from every rollout it collected (a resumed run
    repeats no update and loses none).

    Args:
        every: env steps between checkpoints.
        folder: where they go (a run's `checkpoints/`).
        venv_norm: the VecNormalize whose statistics go with each, or None.
    """

    def __init__(
        self, every: int, folder: Path, venv_norm: VecNormalize | None, verbose: int = 0
    ) -> None:
        super().__init__(save_freq=1, save_path=str(folder), verbose=verbose)
        self.every = every
        self.folder = Path(folder)
        self.venv_norm = venv_norm
        self.next_at = every

    def _on_training_start(self) -> None:
        self.next_at = (self.num_timesteps // self.every + 1) * self.every

    def _on_rollout_start(self) -> None:
        if self.num_timesteps >= self.next_at:
            self.next_at = (self.num_timesteps // self.every + 1) * self.every
            _save_checkpoint(self.model, self.venv_norm, self.folder)

    def _on_step(self) -> bool:
        return True


class PeriodicEvaluation(BaseCallback):
    """Every `eval.freq` env steps: the deterministic policy on the fixed robots
    `reset(seed=eval.seed + i)` that training never sees; a row in evaluations.csv,
    `eval/*` in TensorBoard, `on_evaluation(row)`. A row holds the benchmark's mean
    score (`score_mm_mean`: the env version's rule, termination cost the env's
    `path_error_limit_mm`) beside the summary's metrics; the best model (lowest mean
    score) is kept as best_model.zip with best_vecnormalize.pkl.

    Args:
        config: the run's config (its `eval` section: episodes, seed, laps, freq).
        out: the run folder.
        venv_norm: the training VecNormalize, or None.
        guard: the run's signal guard; a signal aborts an evaluation under way and
            skips the next ones.
        rows: the evaluation rows so far (a resumed run's), appended to in place.
        on_evaluation: called with each new row.
    """

    def __init__(
        self,
        config: TrainConfig,
        out: Path,
        venv_norm: VecNormalize | None,
        guard: _SignalGuard,
        rows: list[dict[str, float]],
        on_evaluation: Callable[[dict[str, float]], None] | None = None,
        verbose: int = 0,
    ) -> None:
        super().__init__(verbose=verbose)
        self.config = config
        self.out = Path(out)
        self.venv_norm = venv_norm
        self.guard = guard
        self.on_evaluation = on_evaluation
        self.seeds = [int(config.eval["seed"]) + i for i in range(int(config.eval["episodes"]))]
        self.freq = int(config.eval["freq"])
        self.start_time = time.perf_counter()
        self.rows = rows
        # best_model.zip is the best by the benchmark's score; rows of a resumed run
        # written before the score column (NaN) never count as best.
        self.best = min((r[BEST_BY] for r in rows if np.isfinite(r[BEST_BY])), default=np.inf)
        self._score: EnvScore | None = None  # the training env's, built at the first row
        self.evaluated_at: int | None = None  # env steps of this session's latest row
        self.next_at = self.freq

    def _on_training_start(self) -> None:
        # After the latest row: a resumed run first makes up an evaluation that an
        # interrupt aborted.
        done = self.rows[-1]["timesteps"] if self.rows else 0
        self.next_at = (int(done) // self.freq + 1) * self.freq

    def _abort_on_signal(self) -> None:
        if self.guard.requested:
            raise _EvalAborted

    def evaluate(self) -> dict[str, float] | None:
        """One evaluation row, or None when a signal aborted it."""
        from ..evaluation.loop import evaluate_policy
        from .factory import TrainedPolicy

        steps = self.model.num_timesteps
        policy = TrainedPolicy("training", self.model, self.venv_norm, self.config)
        try:
            summary, _ = evaluate_policy(
                policy,
                self.seeds,
                randomization=None,
                laps=int(self.config.eval["laps"]),
                progress=self._abort_on_signal,
            )
        except _EvalAborted:
            return None
        if self._score is None:
            self._score = env_score(policy.env_kwargs, self.config.env_id)
        row = {
            "timesteps": float(steps),
            "wall_time_s": time.perf_counter() - self.start_time,
            "score_mm_mean": float(self._score.of(summary).mean()),
            **{k: float(summary[k]) for k in EVAL_COLUMNS[3:]},
        }
        self.rows.append(row)
        self.evaluated_at = steps
        _write_evaluations(self.out / "evaluations.csv", self.rows)
        for key in EVAL_COLUMNS[2:]:
            self.logger.record(f"eval/{key}", row[key])
        self.logger.dump(steps)  # at its own step, not the next dump's
        if row[BEST_BY] < self.best:
            self.best = row[BEST_BY]
            _save_pair(
                self.model,
                self.venv_norm,
                self.out / "best_model.zip",
                self.out / "best_vecnormalize.pkl",
            )
        if self.on_evaluation is not None:
            self.on_evaluation(dict(row))
        return row

    def _on_step(self) -> bool:
        if self.num_timesteps >= self.next_at and not self.guard.requested:
            self.next_at = (self.num_timesteps // self.freq + 1) * self.freq
            self.evaluate()
        return True


class TorchThreads(BaseCallback):
    """torch on `threads` threads in the policy update, when the envs are idle (a
    1024-sample minibatch update of the 64x64 MLP: 0.064 s on 2 threads against 0.109 s
    on 1), and on 1 thread while they step (a forward pass of one vector step is fastest
    on one thread, and the cores are the physics threads'), and after training.

    Args:
        threads: torch's threads in the update; never more than the usable cores
            (`irb140_agents.training.train.UPDATE_THREADS`, capped there).
    """

    def __init__(self, threads: int, verbose: int = 0) -> None:
        super().__init__(verbose=verbose)
        self.threads = threads

    def _on_rollout_start(self) -> None:
        import torch

        torch.set_num_threads(1)

    def _on_rollout_end(self) -> None:
        import torch

        torch.set_num_threads(self.threads)

    def _on_step(self) -> bool:
        return True

    def _on_training_end(self) -> None:
        import torch

        torch.set_num_threads(1)


class StopOnSignal(BaseCallback):
    """Stops training at the env step after a SIGINT / SIGTERM (`guard.requested`).

    Args:
        guard: the run's signal guard.
    """

    def __init__(self, guard: _SignalGuard, verbose: int = 0) -> None:
        super().__init__(verbose=verbose)
        self.guard = guard

    def _on_step(self) -> bool:
        return not self.guard.requested
