"""The results of a sweep: one row per configuration with the interquartile mean (IQM) of
the metric across its seeds and a 95 % stratified-bootstrap confidence interval (rliable),
the median, min and max, the median env steps trained and the best trial's folder; a
figure of the learning curves.

A trial's value is its last evaluation (the final model of a completed trial, the model at
the stop of a trial that ASHA stopped early: the `steps` column shows it). Lower is better
for every sweep metric.
"""

from __future__ import annotations

import warnings
from pathlib import Path
from typing import Any

import numpy as np

from irb140_env import files

from .sweep import SweepRun, TrialRecord

__all__ = [
    "summarize",
    "interval_estimate",
    "iqm_per_point",
    "format_table",
    "write_json",
    "plot_learning_curves",
]

BOOTSTRAP_REPS = 10_000
"""Bootstrap resamples of the table's CI; its Monte-Carlo error is well below the spread
of a handful of seeds (rliable's own default, 50 000, costs 7 s per row on 2 cores)."""
CURVE_BOOTSTRAP_REPS = 2_000
CONFIDENCE = 0.95


def iqm_per_point(scores: np.ndarray) -> np.ndarray:
    """rliable's `metrics.aggregate_iqm` (scipy's 25 % trimmed mean over runs and tasks)
    of every point at once.

    Args:
        scores: (n_runs, n_tasks, n_points).

    Returns:
        (n_points,). Written out because the bootstrap calls it once per resample and
        scipy's `trim_mean` costs ~1 ms a call in argument handling (10 s per CI).
    """
    flat = np.sort(scores.reshape(-1, scores.shape[-1]), axis=0)
    cut = int(0.25 * flat.shape[0])  # scipy.stats.trim_mean's cut
    return flat[cut : flat.shape[0] - cut].mean(axis=0)


def interval_estimate(
    scores: np.ndarray, reps: int = BOOTSTRAP_REPS, seed: int = 0
) -> tuple[np.ndarray, np.ndarray]:
    """IQM and its 95 % stratified-bootstrap CI with rliable.

    Args:
        scores: (n_runs,) one value per seed, (n_runs, n_points) one curve per seed, or
            (n_runs, n_tasks, n_points) one value per seed and task (rliable's strata:
            each task's runs are resampled, the tasks kept).

    Returns:
        iqm: (n_points,) and ci: (2, n_points) lower and upper bounds (for one run the
        CI collapses to its IQM).
    """
    from rliable import library as rly

    scores = np.asarray(scores, dtype=float)
    if scores.ndim == 1:
        scores = scores[:, None]
    runs = scores[:, None, :] if scores.ndim == 2 else scores  # (runs, tasks, points)
    if runs.shape[0] == 1:
        point = iqm_per_point(runs)
        return point, np.stack([point, point])

    with warnings.catch_warnings():
        warnings.simplefilter("ignore", FutureWarning)  # arch: RandomState -> Generator
        point, interval = rly.get_interval_estimates(
            {"x": runs},
            iqm_per_point,
            reps=reps,
            confidence_interval_size=CONFIDENCE,
            random_state=np.random.RandomState(seed),
        )
    return np.asarray(point["x"], dtype=float), np.asarray(interval["x"], dtype=float)


def _curve_band(trials: list[TrialRecord]) -> tuple[list[float], np.ndarray, np.ndarray]:
    """(env steps, IQM, CI) of the seeds' curves; at each step over the seeds that reached
    it, one bootstrap per set of such seeds (one in all when no trial stopped early)."""
    steps = sorted({s for t in trials for s, _ in t.curve})
    table = np.full((len(trials), len(steps)), np.nan)
    column = {s: j for j, s in enumerate(steps)}
    for i, trial in enumerate(trials):
        for s, v in trial.curve:
            table[i, column[s]] = v
    iqm, ci = np.empty(len(steps)), np.empty((2, len(steps)))
    present = ~np.isnan(table)
    for mask in {tuple(col) for col in present.T}:
        cols = np.flatnonzero((present.T == np.array(mask)).all(axis=1))
        rows = np.flatnonzero(mask)
        point, interval = interval_estimate(table[np.ix_(rows, cols)], CURVE_BOOTSTRAP_REPS)
        iqm[cols], ci[:, cols] = point, interval
    return steps, iqm, ci


def _rows(run: SweepRun) -> list[dict[str, Any]]:
    groups: dict[str, list[TrialRecord]] = {}
    for trial in run.trials:
        groups.setdefault(trial.config_id, []).append(trial)
    rows = []
    for config_id, trials in groups.items():
        done = [t for t in trials if t.status == "TERMINATED" and t.metric is not None]
        done.sort(key=lambda t: t.seed)
        values = np.array([t.metric for t in done], dtype=float)
        row: dict[str, Any] = {
            "config": config_id,
            "params": trials[0].values,
            "seeds": [t.seed for t in done],
            "n": len(done),
            "n_trials": len(trials),
            "failed": sum(t.status == "ERROR" for t in trials),
            "iqm": None,
            "ci95": None,
            "median": None,
            "min": None,
            "max": None,
            "timesteps_median": None,
            "best_trial": None,
            "per_seed": {str(t.seed): t.metric for t in done},
        }
        if done:
            iqm, ci = interval_estimate(values)
            best = done[int(np.argmin(values))]
            row.update(
                iqm=float(iqm[0]),
                ci95=[float(ci[0, 0]), float(ci[1, 0])],
                median=float(np.median(values)),
                min=float(values.min()),
                max=float(values.max()),
                timesteps_median=float(np.median([t.timesteps for t in done])),
                best_trial=best.folder,
            )
        rows.append(row)
    rows.sort(key=lambda r: (r["iqm"] is None, r["iqm"] if r["iqm"] is not None else 0.0))
    return rows


def summarize(run: SweepRun) -> dict[str, Any]:
    """The sweep's report: its settings, the trial counts and one row per configuration,
    best (lowest IQM) first."""
    spec = run.spec
    return {
        "sweep": spec.name,
        "description": spec.description,
        "metric": spec.metric,
        "mode": spec.mode,
        "aggregate": f"IQM across seeds, {CONFIDENCE:.0%} stratified bootstrap CI "
        f"(rliable, {BOOTSTRAP_REPS} resamples)",
        "timesteps_per_trial": spec.timesteps,
        "seeds": spec.seeds,
        "out": str(run.out),
        "trials": {
            "total": len(run.trials),
            "expected": spec.n_trials(),
            "terminated": len(run.finished),
            "errored": len(run.errored),
            "nodes": sorted({t.node_id for t in run.trials if t.node_id}),
        },
        "rows": _rows(run),
        "trial_records": [
            {
                "trial_id": t.trial_id,
                "config": t.config_id,
                "seed": t.seed,
                "status": t.status,
                "metric": t.metric,
                "timesteps": t.timesteps,
                "folder": t.folder,
                "node_id": t.node_id,
                "error": t.error,
            }
            for t in run.trials
        ],
    }


def _params_text(params: dict[str, Any]) -> str:
    if not params:
        return "(training config)"
    return " ".join(
        f"{key.rpartition('.')[2]}={f'{value:.4g}' if isinstance(value, float) else value}"
        for key, value in params.items()
    )


def _number(value: float | None) -> str:
    return "-" if value is None else f"{value:.4g}"


def format_table(report: dict[str, Any]) -> str:
    """The rows as a text table (one line per configuration)."""
    header = (
        f"{'config':<10} {'params':<40} {'n':>5} {'IQM':>9} {'95% CI':>21} "
        f"{'median':>9} {'min':>9} {'max':>9} {'steps':>9}  best trial"
    )
    lines = [
        f"sweep {report['sweep']}: {report['metric']} (lower is better), "
        f"{report['aggregate']}; {report['trials']['terminated']}/"
        f"{report['trials']['expected']} trials finished",
        header,
        "-" * len(header),
    ]
    for row in report["rows"]:
        ci = "-" if row["ci95"] is None else f"[{row['ci95'][0]:.4g}, {row['ci95'][1]:.4g}]"
        folder = "-" if row["best_trial"] is None else Path(row["best_trial"]).name
        lines.append(
            f"{row['config']:<10} {_params_text(row['params'])[:40]:<40} "
            f"{row['n']:>2}/{row['n_trials']:<2} {_number(row['iqm']):>9} {ci:>21} "
            f"{_number(row['median']):>9} {_number(row['min']):>9} {_number(row['max']):>9} "
            f"{_number(row['timesteps_median']):>9}  {folder}"
        )
    return "\n".join(lines)


def write_json(report: dict[str, Any], path: str | Path) -> Path:
    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    return files.write_json(path, report)


def plot_learning_curves(run: SweepRun, path: str | Path) -> Path:
    """learning_curves.png: per configuration the IQM across seeds of the metric against
    env steps, with its 95 % bootstrap band (at each evaluation, over the seeds that
    reached it)."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    groups: dict[str, list[TrialRecord]] = {}
    for trial in run.trials:
        if trial.curve:
            groups.setdefault(trial.config_id, []).append(trial)
    fig, ax = plt.subplots(figsize=(7, 4))
    for config_id, trials in sorted(groups.items()):
        steps, iqm, ci = _curve_band(trials)
        low, high = ci
        label = f"{config_id}: {_params_text(trials[0].values)} ({len(trials)} seeds)"
        (line,) = ax.plot(steps, iqm, "o-", ms=3, label=label)
        ax.fill_between(steps, low, high, color=line.get_color(), alpha=0.2)
    ax.set(
        xlabel="env steps",
        ylabel=f"{run.spec.metric} (IQM across seeds)",
        title=f"sweep {run.spec.name}: periodic evaluation, {CONFIDENCE:.0%} bootstrap bands",
    )
    values = [v for ts in groups.values() for t in ts for _, v in t.curve]
    if values and min(values) > 0 and max(values) > 10 * min(values):
        ax.set_yscale("log")  # errors that fall by decades
    if groups:
        ax.legend(fontsize=7)
    fig.tight_layout()
    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    try:
        files.save_figure(fig, path, dpi=90)
    finally:
        plt.close(fig)
    return path
