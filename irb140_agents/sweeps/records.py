"""A sweep's trials as the results table sees them (`irb140_agents.sweeps.sweep`): `TrialRecord`
and `SweepRun`, and `_records`, which reads every trial of the experiment back through
Tune's `ExperimentAnalysis` (imported when it runs)."""

from __future__ import annotations

from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

from .config import SweepSpec
from .trial import _trial_folder, _trial_identity

__all__ = ["TrialRecord", "SweepRun"]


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
