"""Learned agents against the strongest analytic baseline, per preset, from several
training seeds: the statistics, the JSON report and the model card of
`scripts/agent_report.py`.

Every run folder (`irb140 train --config C --seed S --out DIR`, one per training seed,
their configs equal but for `seed`) has its final agent (`model.zip` with its
`vecnormalize.pkl`) evaluated on the robots `reset(seed=seed + i)`, i < episodes, of each
preset (`irb140_agents.evaluation.evaluate_policy`, one batch per run and preset), and compared
with the best tuned analytic baseline of that preset on the same robots, read from the
baseline evaluation `evaluation_v<N>_<preset>.json` (`scripts/evaluate_baselines.py`) or
from a benchmark report (`irb140 benchmark --json`, e.g. `benchmark_v2.json`: the very
table the results pages show). Where the baselines' report holds the `oracle`, each
agent's share of the best-baseline-to-oracle gap it closes is reported too.

Score of an episode: the benchmark's one score (`irb140_env.envs.score`, `SCORE_RULE`),
the same the baseline tuner minimises: its RMS path error [mm], plus the env's
termination bound `path_error_limit_mm` (100 mm) for every 1 % of speed/plan below 0.99
(capped at the bound); a terminated episode scores the bound. A report without per-episode
speed ratios (an older baseline evaluation) is scored at the plan's speed. The best
baseline of a preset is the tuned baseline
(`irb140_agents.baselines.TUNED_BASELINES`) with the lowest mean score there.

Statistics per preset (lower is better):

- per seed: mean RMS path error, termination rate, speed/plan, mean score, the ratio
  mean score / best baseline's with a 95 % paired bootstrap CI over the robots (scipy's
  BCa, the robots resampled jointly for agent and baseline), the win rate (robots where
  the agent scores strictly lower) and the mean paired difference
  (`irb140_agents.evaluate.paired_comparison`);
- across seeds x robots: the IQM of the score with a 95 % stratified bootstrap CI
  (rliable through `irb140_agents.sweep_results.interval_estimate`: seeds as runs, robots as
  tasks; each robot's seeds are resampled and the robots kept, so the CI is the
  seed-to-seed uncertainty on these robots); the ratio of the seed-averaged mean score to
  the baseline's with a 95 % paired BCa CI over the robots of the seed-averaged per-robot
  scores (the uncertainty from the robot sample); the win rate and paired difference of
  those seed-averaged scores;
- the gap closed, where the oracle was run: (best baseline − agent) / (best baseline −
  oracle) of the mean scores, per seed and for the seed-averaged scores (0 at the best
  baseline, 1 at the oracle);
- the bar (`BAR_RATIO`, `BAR_SPEED`): ratio <= 0.75 (point estimate), termination rate
  <= the baseline's, mean speed/plan >= 0.99; whether the ratio's CI upper bound is below
  0.75 too is reported beside it.

The shipped seed is the median one: the run whose mean score over all evaluated presets
(each preset's robots weigh the same) is the median of the runs' (the lower middle one
for an even number of runs).

Numpy, scipy and rliable here; torch only through loading the agents
(`irb140_agents.policies.resolve_policy`).
"""

from __future__ import annotations

import argparse
import copy
import hashlib
import inspect
import json
import os
import platform
import re
import sys
import time
import warnings
from collections.abc import Callable, Sequence
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import numpy as np

from irb140_agents.benchmark import ORACLE
from irb140_env.envs.score import MIN_SPEED_RATIO, SCORE_V1, ScoreRule, episode_scores
from irb140_env.envs.score import SCORE_RULE as BENCHMARK_SCORE_RULE

__all__ = [
    "SCORE_RULE",
    "BAR_RATIO",
    "BAR_SPEED",
    "DEFAULT_PRESETS",
    "TrainingRun",
    "load_runs",
    "check_evaluation_seeds",
    "baseline_file",
    "load_baseline_report",
    "report_scores",
    "best_baseline",
    "ratio_interval",
    "evaluate_runs",
    "compare_preset",
    "median_run",
    "build_report",
    "format_table",
    "model_card",
    "write_outputs",
    "main",
]

SCORE_RULE = "score of an episode = " + BENCHMARK_SCORE_RULE.replace(
    "{min_speed_ratio:g}", f"{MIN_SPEED_RATIO:g}"
)
BEST_BASELINE_RULE = (
    "best baseline of a preset = the tuned baseline ({names}) with the lowest mean score "
    "on the preset's evaluation robots"
)
BAR_RATIO = 0.75
BAR_SPEED = 0.99
MIN_SEEDS = 3  # what the issue asks for; fewer is reported as a known limit
DEFAULT_PRESETS = ("paper", "wide", "industrial", "held-out")
CONFIDENCE = 0.95
RESAMPLES = 10_000
_NAME = re.compile(r"^[A-Za-z0-9][A-Za-z0-9._-]*$")


# ------------------------------------------------------------------------------ runs
@dataclass
class TrainingRun:
    """One training run folder: its `config.yaml` as written and `summary.json` (None
    when absent)."""

    folder: Path
    config: dict[str, Any]
    summary: dict[str, Any] | None

    @property
    def seed(self) -> int:
        return int(self.config["seed"])

    @property
    def env_id(self) -> str:
        return str(self.config["env_id"])

    def seed_ranges(self) -> list[tuple[str, int, int]]:
        """(what, first, last) of every seed this run trained or periodically evaluated
        on: the training streams seed .. seed + n_envs - 1, the periodic evaluation's
        robots eval.seed .. eval.seed + episodes - 1, and the continuation streams of a
        resume that summary.json records."""
        n_envs = int(self.config["n_envs"])
        ranges = [("training", self.seed, self.seed + n_envs - 1)]
        evaluation = self.config.get("eval") or {}
        if "seed" in evaluation and "episodes" in evaluation:
            first = int(evaluation["seed"])
            ranges.append(("periodic evaluation", first, first + int(evaluation["episodes"]) - 1))
        resumed = (self.summary or {}).get("resumed_from")
        if resumed:
            from .train import _continuation_seed

            first = _continuation_seed(self.seed, int(resumed["timesteps"]))
            ranges.append(("resumed training", first, first + n_envs - 1))
        return ranges

    def wall_time(self) -> tuple[float | None, str]:
        """(seconds, where the number comes from) of the training."""
        summary = self.summary or {}
        if "wall_time_s" in summary:
            source = "summary.json wall_time_s: the model.learn call, periodic evaluations included"
            if summary.get("resumed_from"):
                source += "; resumed run: its last session only"
            return float(summary["wall_time_s"]), source
        start, end = self.folder / "config.yaml", self.folder / "model.zip"
        if start.is_file() and end.is_file():
            return (
                end.stat().st_mtime - start.stat().st_mtime,
                "file mtimes: config.yaml (written at the start) to model.zip (at the end)",
            )
        return None, "not recorded"


def _differences(a: Any, b: Any, prefix: str = "") -> list[str]:
    """The dotted keys where two parsed configs differ."""
    if isinstance(a, dict) and isinstance(b, dict):
        keys = sorted(set(a) | set(b), key=str)
        return [d for k in keys for d in _differences(a.get(k), b.get(k), f"{prefix}{k}.")]
    return [] if a == b else [prefix.rstrip(".")]


def load_runs(folders: Sequence[str | Path], need_bundle: bool = False) -> list[TrainingRun]:
    """The run folders, checked to be finished runs of one config (equal but for
    `seed`) with distinct seeds.

    Raises:
        ValueError: a missing folder, one without config.yaml or model.zip (or agent.zip
            when `need_bundle`), configs that differ in anything but `seed` (naming the
            keys), or two runs of one seed.
    """
    import yaml

    if not folders:
        raise ValueError("--runs: give at least one training run folder")
    runs = []
    for folder in map(Path, folders):
        if not folder.is_dir():
            raise ValueError(f"{folder}: not a run folder (irb140 train --out DIR writes one)")
        for name in ("config.yaml", "model.zip", *(("agent.zip",) if need_bundle else ())):
            if not (folder / name).is_file():
                raise ValueError(f"{folder}: no {name}; not a finished training run")
        try:
            config = yaml.safe_load((folder / "config.yaml").read_text())
        except yaml.YAMLError:
            raise ValueError(f"{folder}/config.yaml: not valid YAML") from None
        if not isinstance(config, dict) or not {"seed", "env_id", "n_envs"} <= set(config):
            raise ValueError(f"{folder}/config.yaml: not a training config (irb140 train's)")
        summary_path = folder / "summary.json"
        summary = json.loads(summary_path.read_text()) if summary_path.is_file() else None
        runs.append(TrainingRun(folder, config, summary))
    first = runs[0]
    for run in runs[1:]:
        keys = [k for k in _differences(first.config, run.config) if k != "seed"]
        if keys:
            shown = ", ".join(
                f"{k} ({_lookup(first.config, k)!r} vs {_lookup(run.config, k)!r})"
                for k in keys[:3]
            )
            raise ValueError(
                f"runs {first.folder} and {run.folder} differ in more than seed: {shown}"
                f"{' ...' if len(keys) > 3 else ''}; give runs of one config"
            )
    seeds = [run.seed for run in runs]
    repeated = sorted({s for s in seeds if seeds.count(s) > 1})
    if repeated:
        raise ValueError(f"runs of one training seed given twice: seed(s) {repeated}")
    return runs


def _lookup(config: dict[str, Any], dotted: str) -> Any:
    value: Any = config
    for key in dotted.split("."):
        value = value.get(key) if isinstance(value, dict) else None
    return value


def check_evaluation_seeds(runs: Sequence[TrainingRun], seeds: Sequence[int]) -> None:
    """Refuse evaluation robots that any run trained or periodically evaluated on.

    Raises:
        ValueError: naming the overlapping seeds' range and the run.
    """
    wanted = {int(s) for s in seeds}
    for run in runs:
        for what, first, last in run.seed_ranges():
            hit = sorted(s for s in wanted if first <= s <= last)
            if hit:
                raise ValueError(
                    f"evaluation seeds {min(wanted)}..{max(wanted)} overlap the {what} "
                    f"seeds {first}..{last} of {run.folder} (e.g. {hit[0]}); evaluate on "
                    "unseen robots (--seed)"
                )


# ------------------------------------------------------------------------- baselines
def baseline_file(source: str | Path, env_id: str, preset: str) -> Path:
    """`source` itself where it is a file (a benchmark report, every preset in one), else
    `source/evaluation_v<N>_<preset>.json` (what scripts/evaluate_baselines.py writes)."""
    from .env_versions import env_version

    if Path(source).is_file():
        return Path(source)
    return Path(source) / f"evaluation_v{env_version(env_id)}_{preset}.json"


def load_baseline_report(
    path: str | Path, env_id: str, preset: str, seeds: Sequence[int], laps: int
) -> dict[str, Any]:
    """The baseline evaluation at `path`, checked to be of `env_id`, `preset`, `laps`
    laps and exactly the robots `seeds`.

    Raises:
        ValueError: a missing or unreadable file, or one of other robots, preset, env or
            episode length.
    """
    path = Path(path)
    if path.is_file() and path.name.startswith("benchmark"):
        from .benchmark import preset_evaluation

        try:
            report = preset_evaluation(json.loads(path.read_text()), preset)
        except (json.JSONDecodeError, UnicodeDecodeError):
            raise ValueError(
                f"{path}: not a benchmark report (irb140 benchmark --json's)"
            ) from None
        except ValueError as error:
            raise ValueError(f"{path}: {error}") from None
        return _checked_baseline_report(report, path, env_id, preset, seeds, laps)
    if not path.is_file():
        raise ValueError(
            f"{path}: no baseline evaluation of preset {preset!r} "
            f"(python scripts/evaluate_baselines.py --preset {preset})"
        )
    try:
        report = json.loads(path.read_text())
    except (json.JSONDecodeError, UnicodeDecodeError):
        raise ValueError(f"{path}: not a baseline evaluation (evaluate_baselines.py's)") from None
    return _checked_baseline_report(report, path, env_id, preset, seeds, laps)


def _checked_baseline_report(
    report: Any, path: Path, env_id: str, preset: str, seeds: Sequence[int], laps: int
) -> dict[str, Any]:
    from .env_versions import bare_id

    try:
        theirs = [int(report["seed"]) + i for i in range(int(report["episodes"]))]
        listed = [int(s) for s in report["seeds"]]
        policies = list(report["policies"])
    except (KeyError, TypeError, ValueError):
        raise ValueError(f"{path}: not a baseline evaluation (evaluate_baselines.py's)") from None
    seeds = [int(s) for s in seeds]
    if theirs != seeds or listed != [theirs[0], theirs[-1]]:
        raise ValueError(
            f"{path}: baselines evaluated on seeds {listed[0]}..{listed[-1]} "
            f"({len(theirs)} robots), the agents on {seeds[0]}..{seeds[-1]} ({len(seeds)}); "
            f"give --seed {theirs[0]} --episodes {len(theirs)}"
        )
    if bare_id(report.get("env_id", "")) != bare_id(env_id):
        raise ValueError(f"{path}: baselines of {report.get('env_id')}, the agents of {env_id}")
    if report.get("randomization") != preset:
        raise ValueError(
            f"{path}: baselines on randomization {report.get('randomization')!r}, not {preset!r}"
        )
    if int(report.get("laps", -1)) != int(laps):
        raise ValueError(f"{path}: baselines ran {report.get('laps')} laps; give --laps to match")
    report["policies"] = policies
    return report


def report_scores(
    entry: dict[str, Any], penalty_mm: float, rule: ScoreRule = SCORE_V1
) -> np.ndarray:
    """(episodes,) scores [mm] of one policy's evaluation summary (`evaluate_policy`'s,
    or a JSON report's entry): the benchmark's score from its per-episode RMS path error,
    termination flags and, where recorded, speed ratios.

    Raises:
        ValueError: lists of different lengths.
    """
    return episode_scores(
        entry["path_error_rms_mm_per_episode"],
        entry["terminated_per_episode"],
        entry.get("path_speed_ratio_per_episode"),
        penalty_mm=penalty_mm,
        torque_increments=entry.get("torque_increment_per_episode"),
        rule=rule,
    )


def best_baseline(report: dict[str, Any], penalty_mm: float) -> dict[str, Any]:
    """The tuned baseline of `report` with the lowest mean score (ties: the first in the
    file), with its scores and every candidate's mean score.

    Raises:
        ValueError: no tuned baseline in the report, or per-episode lists of the wrong
            length.
    """
    from .baselines import TUNED_BASELINES

    episodes = int(report["episodes"])
    from .env_versions import score_rule_for

    rule = score_rule_for(report["env_id"]) if "env_id" in report else SCORE_V1
    candidates: dict[str, np.ndarray] = {}
    entries = {}
    oracle = None
    for entry in report["policies"]:
        name = entry.get("policy")
        if name == ORACLE:  # the lower bound, not a baseline
            oracle = report_scores(entry, penalty_mm, rule)
            continue
        if name not in TUNED_BASELINES:
            continue
        try:
            scores = report_scores(entry, penalty_mm, rule)
        except KeyError as missing:
            raise ValueError(f"{name}: no {missing} in the baseline report") from None
        if scores.size != episodes:
            raise ValueError(f"{name}: {scores.size} episodes listed, the report says {episodes}")
        candidates[name], entries[name] = scores, entry
    if not candidates:
        raise ValueError(f"no tuned baseline (one of {list(TUNED_BASELINES)}) in the report")
    name = min(candidates, key=lambda n: float(candidates[n].mean()))
    entry = entries[name]
    return {
        "policy": name,
        "tuned_on": entry.get("tuned_on"),
        "note": entry.get("note"),
        "score_mean_mm": float(candidates[name].mean()),
        "score_iqm_mm": float(_iqm(candidates[name][None, :])),
        "path_error_rms_mm_mean": float(np.mean(entry["path_error_rms_mm_per_episode"])),
        "termination_rate": float(np.mean(entry["terminated_per_episode"])),
        "path_speed_ratio_mean": entry.get("path_speed_ratio_mean"),
        "scores_mm": [float(v) for v in candidates[name]],
        "candidates_score_mean_mm": {n: float(s.mean()) for n, s in candidates.items()},
        "oracle_score_mean_mm": None if oracle is None else float(oracle.mean()),
    }


# ------------------------------------------------------------------------ statistics
def _iqm(scores: np.ndarray) -> float:
    from .sweep_results import iqm_per_point

    return float(iqm_per_point(np.asarray(scores, dtype=float)[..., None])[0])


def _bootstrap_kwargs(seed: int) -> dict[str, Any]:
    from scipy import stats

    # scipy >= 1.15 names the generator `rng`, older ones `random_state`
    name = "rng" if "rng" in inspect.signature(stats.bootstrap).parameters else "random_state"
    return {name: np.random.default_rng(seed)}


def ratio_interval(
    candidate_mm: Sequence[float],
    reference_mm: Sequence[float],
    confidence: float = CONFIDENCE,
    resamples: int = RESAMPLES,
    seed: int = 0,
) -> dict[str, Any]:
    """mean(candidate) / mean(reference) over the same robots with a paired bootstrap CI
    (scipy's BCa, the robots resampled jointly; percentile where BCa is undefined).

    Raises:
        ValueError: lists of different lengths or shorter than 2, or a reference mean of 0.
    """
    from scipy import stats

    a = np.asarray(candidate_mm, dtype=float)
    b = np.asarray(reference_mm, dtype=float)
    if a.shape != b.shape or a.ndim != 1 or a.size < 2:
        raise ValueError(f"need two equally long lists of >= 2 robots, got {a.shape} and {b.shape}")
    if b.mean() <= 0:
        raise ValueError("the reference's mean score is 0: no ratio")
    ratio = float(a.mean() / b.mean())

    def statistic(x, y, axis=-1):
        return np.mean(x, axis=axis) / np.mean(y, axis=axis)

    method = "BCa"
    if np.ptp(a) == 0.0 and np.ptp(b) == 0.0:  # no spread: the interval is the point
        low = high = ratio
    else:
        for method in ("BCa", "percentile"):
            with warnings.catch_warnings():
                warnings.simplefilter("ignore")  # DegenerateDataWarning: BCa gives nan
                result = stats.bootstrap(
                    (a, b),
                    statistic,
                    paired=True,
                    vectorized=True,
                    confidence_level=confidence,
                    n_resamples=resamples,
                    method=method,
                    **_bootstrap_kwargs(seed),
                )
            low = float(result.confidence_interval.low)
            high = float(result.confidence_interval.high)
            if np.isfinite(low) and np.isfinite(high):
                break
    return {
        "ratio": ratio,
        "ci_low": low,
        "ci_high": high,
        "confidence": confidence,
        "method": f"scipy.stats.bootstrap paired {method}, {resamples} resamples, seed {seed}",
    }


def gap_closed(score_mm: float, baseline_mm: float, oracle_mm: float | None) -> float | None:
    """(baseline − score) / (baseline − oracle) of mean scores: 0 at the best baseline, 1
    at the oracle; None without an oracle or a gap."""
    if oracle_mm is None or baseline_mm <= oracle_mm:
        return None
    return (baseline_mm - score_mm) / (baseline_mm - oracle_mm)


def _seed_entry(
    seed: int, summary: dict[str, Any], scores: np.ndarray, b: np.ndarray, oracle_mm: float | None
) -> dict:
    from .evaluate import paired_comparison

    ratio = ratio_interval(scores, b)
    paired = paired_comparison(scores, b)
    return {
        "seed": seed,
        "path_error_rms_mm_mean": float(summary["path_error_rms_mm_mean"]),
        "termination_rate": float(summary["termination_rate"]),
        "path_speed_ratio_mean": float(summary["path_speed_ratio_mean"]),
        "score_mean_mm": float(scores.mean()),
        "score_iqm_mm": _iqm(scores[None, :]),
        "ratio": ratio["ratio"],
        "ratio_ci95": [ratio["ci_low"], ratio["ci_high"]],
        "gap_closed": gap_closed(float(scores.mean()), float(b.mean()), oracle_mm),
        "win_rate": paired["win_rate"],
        "mean_difference_mm": paired["mean_difference_mm"],
        "mean_difference_ci95_mm": [paired["ci_low_mm"], paired["ci_high_mm"]],
    }


def compare_preset(
    agent: Sequence[dict[str, Any]],
    seeds: Sequence[int],
    baseline: dict[str, Any],
    penalty_mm: float,
    iqm_reps: int | None = None,
    rule: ScoreRule = SCORE_V1,
) -> dict[str, Any]:
    """The statistics of one preset (see the module docstring); `rule`: the env
    version's score (`irb140_agents.env_versions.score_rule_for`).

    Args:
        agent: per training seed, `evaluate_policy`'s summary on the preset's robots.
        seeds: the training seeds, in the order of `agent`.
        baseline: `best_baseline`'s entry of the preset.
        iqm_reps: resamples of the IQM's CI (default sweep_results.BOOTSTRAP_REPS;
            rliable takes ~2 s per 10 000 at 3 seeds x 50 robots here).
    """
    from .evaluate import paired_comparison
    from .sweep_results import BOOTSTRAP_REPS, interval_estimate

    b = np.asarray(baseline["scores_mm"], dtype=float)
    scores = np.array([report_scores(s, penalty_mm, rule) for s in agent])  # (seeds, robots)
    if scores.shape[1] != b.size:
        raise ValueError(f"{scores.shape[1]} agent episodes but {b.size} baseline episodes")
    oracle_mm = baseline.get("oracle_score_mean_mm")
    per_seed = [
        _seed_entry(int(seed), summary, row, b, oracle_mm)
        for seed, summary, row in zip(seeds, agent, scores, strict=True)
    ]
    reps = BOOTSTRAP_REPS if iqm_reps is None else int(iqm_reps)
    iqm, ci = interval_estimate(scores[:, :, None], reps=reps)
    averaged = scores.mean(axis=0)
    ratio = ratio_interval(averaged, b)
    paired = paired_comparison(averaged, b)
    termination = float(np.mean([np.mean(s["terminated_per_episode"]) for s in agent]))
    speed = float(np.mean([s["path_speed_ratio_mean"] for s in agent]))
    bar = {
        "ratio_ok": ratio["ratio"] <= BAR_RATIO,
        "ratio_ci_high_ok": ratio["ci_high"] <= BAR_RATIO,
        "termination_ok": termination <= baseline["termination_rate"],
        "speed_ok": speed >= BAR_SPEED,
    }
    bar["holds"] = bar["ratio_ok"] and bar["termination_ok"] and bar["speed_ok"]
    return {
        "best_baseline": baseline,
        "agent": {
            "seeds": [int(s) for s in seeds],
            "robots": int(b.size),
            "score_mean_mm": float(scores.mean()),
            "score_iqm_mm": float(iqm[0]),
            "score_iqm_ci95_mm": [float(ci[0, 0]), float(ci[1, 0])],
            "score_iqm_method": f"rliable stratified bootstrap, seeds as runs, robots as "
            f"tasks, {reps} resamples",
            "path_error_rms_mm_mean": float(np.mean([s["path_error_rms_mm_mean"] for s in agent])),
            "termination_rate": termination,
            "path_speed_ratio_mean": speed,
            "ratio": ratio["ratio"],
            "ratio_ci95": [ratio["ci_low"], ratio["ci_high"]],
            "ratio_method": ratio["method"] + ", seed-averaged per-robot scores",
            "gap_closed": gap_closed(float(averaged.mean()), float(b.mean()), oracle_mm),
            "win_rate": paired["win_rate"],
            "mean_difference_mm": paired["mean_difference_mm"],
            "mean_difference_ci95_mm": [paired["ci_low_mm"], paired["ci_high_mm"]],
        },
        "per_seed": per_seed,
        "bar": bar,
    }


def median_run(report: dict[str, Any]) -> dict[str, Any]:
    """The run whose mean score over all presets is the median of the runs' (the lower
    middle one for an even count; ties: the earlier run)."""
    presets = list(report["presets"])
    runs = report["runs"]
    overall = [
        float(np.mean([report["presets"][p]["per_seed"][i]["score_mean_mm"] for p in presets]))
        for i in range(len(runs))
    ]
    order = np.argsort(overall, kind="stable")
    index = int(order[(len(order) - 1) // 2])
    return {
        "index": index,
        "seed": runs[index]["seed"],
        "folder": runs[index]["folder"],
        "score_mean_mm": overall[index],
        "score_mean_mm_by_seed": {str(r["seed"]): v for r, v in zip(runs, overall, strict=True)},
        "rule": "the run whose mean score over the presets "
        f"{', '.join(presets)} is the median of the {len(runs)} runs' (lower middle one "
        "for an even count)",
    }


# ------------------------------------------------------------------------ evaluation
def evaluate_runs(
    runs: Sequence[TrainingRun],
    presets: Sequence[str],
    seeds: Sequence[int],
    laps: int,
    log: Callable[[str], None] | None = None,
) -> tuple[list[dict[str, dict[str, Any]]], float, dict[str, Any]]:
    """Every run's final agent on the robots `seeds` of every preset.

    Returns:
        (per run {preset: evaluate_policy's summary plus `path_speed_ratio_per_episode`},
        the env's path_error_limit_mm, the env's full constructor arguments).
    """
    from .evaluation import evaluate_policy, make_env
    from .policies import resolve_policy

    results, penalty_mm, env_arguments = [], None, {}
    for run in runs:
        policy = resolve_policy(str(run.folder))
        policy.name = f"seed {run.seed}"
        if penalty_mm is None:
            env = make_env({**policy.env_kwargs}, env_id=run.env_id)
            penalty_mm = float(env.path_error_limit_mm)
            env_arguments = copy.deepcopy(getattr(env, "_ezpickle_kwargs", policy.env_kwargs))
        per_preset = {}
        for preset in presets:
            started = time.perf_counter()
            summary, episodes = evaluate_policy(
                policy, seeds, randomization=preset, laps=laps, env_id=run.env_id
            )
            summary["wall_time_s"] = round(time.perf_counter() - started, 1)
            per_preset[preset] = summary
            if log is not None:
                log(
                    f"seed {run.seed} on {preset}: mean RMS "
                    f"{summary['path_error_rms_mm_mean']:.3f} mm, termination "
                    f"{summary['termination_rate']:.2f} ({summary['wall_time_s']:.0f} s)"
                )
        results.append(per_preset)
    return results, float(penalty_mm), env_arguments


def _machine() -> dict[str, Any]:
    return {
        "platform": platform.platform(),
        "machine": platform.machine(),
        "processor": platform.processor() or None,
        "cpu_count": os.cpu_count(),
        "python": platform.python_version(),
        "note": "the machine this report ran on; the run folders record none",
    }


def build_report(
    name: str,
    runs: Sequence[TrainingRun],
    evaluations: Sequence[dict[str, dict[str, Any]]],
    baselines: dict[str, dict[str, Any]],
    penalty_mm: float,
    seeds: Sequence[int],
    laps: int,
    env_arguments: dict[str, Any] | None = None,
    baseline_paths: dict[str, str] | None = None,
) -> dict[str, Any]:
    """The JSON report: settings, rules, per-preset statistics and the median run.

    Args:
        evaluations: per run, `evaluate_runs`'s {preset: summary}.
        baselines: per preset, the baseline report (`load_baseline_report`).
        env_arguments: the training env's full constructor arguments (for the card).
        baseline_paths: per preset, the baseline file read (for the record).
    """
    from .baselines import TUNED_BASELINES

    seeds = [int(s) for s in seeds]
    presets = list(baselines)
    first = runs[0]
    from .env_versions import score_rule_for
    from .provenance import provenance

    report: dict[str, Any] = {
        "provenance": provenance(),
        "name": name,
        "env_id": first.env_id,
        "env_kwargs": copy.deepcopy(first.config.get("env_kwargs", {})),
        "env_arguments": _jsonable(env_arguments or {}),
        "config": {k: v for k, v in copy.deepcopy(first.config).items() if k != "seed"},
        "runs": [],
        "evaluation": {
            "presets": presets,
            "episodes": len(seeds),
            "seed": seeds[0],
            "seeds": [seeds[0], seeds[-1]],
            "laps": int(laps),
            "baseline_files": {k: _display_path(v) for k, v in (baseline_paths or {}).items()},
        },
        "penalty_mm": penalty_mm,
        "score_rule": "score of an episode = " + score_rule_for(first.env_id).statement(penalty_mm),
        "best_baseline_rule": BEST_BASELINE_RULE.format(names=", ".join(TUNED_BASELINES)),
        "bar_rule": f"ratio <= {BAR_RATIO}, termination rate <= the best baseline's, "
        f"mean speed/plan >= {BAR_SPEED}",
        "presets": {},
        "machine": _machine(),
    }
    for run in runs:
        wall, source = run.wall_time()
        summary = run.summary or {}
        report["runs"].append(
            {
                "seed": run.seed,
                "folder": _display_path(run.folder),
                "timesteps": summary.get("timesteps", run.config.get("timesteps")),
                "wall_time_s": wall,
                "wall_time_source": source,
                "torch": summary.get("torch"),
                "seed_ranges": [list(r) for r in run.seed_ranges()],
            }
        )
    from .env_versions import score_rule_for

    for preset in presets:
        best = best_baseline(baselines[preset], penalty_mm)
        report["presets"][preset] = compare_preset(
            [evaluation[preset] for evaluation in evaluations],
            [run.seed for run in runs],
            best,
            penalty_mm,
            rule=score_rule_for(runs[0].env_id),
        )
    report["median_run"] = median_run(report)
    report["evaluations"] = {
        str(run.seed): evaluation for run, evaluation in zip(runs, evaluations, strict=True)
    }
    return report


def _jsonable(value: Any) -> Any:
    return json.loads(json.dumps(value, default=lambda v: getattr(v, "tolist", lambda: str(v))()))


# --------------------------------------------------------------------------- tables
def _ci(pair: Sequence[float], fmt: str = "{:.3f}") -> str:
    return f"[{fmt.format(pair[0])}, {fmt.format(pair[1])}]"


def _number(value: float | None, fmt: str = "{:.3f}") -> str:
    """`value` formatted, "-" where it was not measured (no oracle in the baselines)."""
    return "-" if value is None else fmt.format(value)


def _bar_text(entry: dict[str, Any]) -> str:
    return "yes" if entry["bar"]["holds"] else "no"


def format_table(report: dict[str, Any]) -> str:
    """Markdown: one row per preset (agent across seeds against the best baseline),
    then one row per preset and seed."""
    ev = report["evaluation"]
    runs = report["runs"]
    lines = [
        f"{report['name']} on {report['env_id']}: {len(runs)} training seeds "
        f"({', '.join(str(r['seed']) for r in runs)}), {ev['episodes']} robots per preset "
        f"(seeds {ev['seeds'][0]}..{ev['seeds'][1]}), {_laps(ev['laps'])}.",
        f"{report['score_rule']}; {report['best_baseline_rule']}; bar: {report['bar_rule']}.",
        "",
        "| preset | best baseline (tuned on) | baseline score [mm] | agent score [mm] "
        "| agent IQM [mm] (95 % CI) | ratio (95 % CI) | oracle [mm] | gap closed | wins "
        "| term. agent / baseline | speed/plan | bar |",
        "|---|---|---|---|---|---|---|---|---|---|---|---|",
    ]
    for preset, entry in report["presets"].items():
        base, agent = entry["best_baseline"], entry["agent"]
        lines.append(
            f"| {preset} | {base['policy']} ({base['tuned_on']}) | {base['score_mean_mm']:.3f} "
            f"| {agent['score_mean_mm']:.3f} | {agent['score_iqm_mm']:.3f} "
            f"{_ci(agent['score_iqm_ci95_mm'])} | {agent['ratio']:.3f} "
            f"{_ci(agent['ratio_ci95'])} | {_number(base.get('oracle_score_mean_mm'))} "
            f"| {_number(agent.get('gap_closed'), '{:.2f}')} | {agent['win_rate']:.0%} "
            f"| {agent['termination_rate']:.2f} / {base['termination_rate']:.2f} "
            f"| {agent['path_speed_ratio_mean']:.3f} | {_bar_text(entry)} |"
        )
    lines += [
        "",
        "| preset | seed | mean RMS [mm] | term. | speed/plan | score [mm] | ratio (95 % CI) "
        "| gap closed | wins |",
        "|---|---|---|---|---|---|---|---|---|",
    ]
    for preset, entry in report["presets"].items():
        for row in entry["per_seed"]:
            lines.append(
                f"| {preset} | {row['seed']} | {row['path_error_rms_mm_mean']:.3f} "
                f"| {row['termination_rate']:.2f} | {row['path_speed_ratio_mean']:.3f} "
                f"| {row['score_mean_mm']:.3f} | {row['ratio']:.3f} {_ci(row['ratio_ci95'])} "
                f"| {_number(row.get('gap_closed'), '{:.2f}')} | {row['win_rate']:.0%} |"
            )
    median = report["median_run"]
    lines += [
        "",
        f"median seed: {median['seed']} (mean score over the presets "
        f"{median['score_mean_mm']:.3f} mm; by seed: "
        + ", ".join(f"{s}: {v:.3f}" for s, v in median["score_mean_mm_by_seed"].items())
        + ")",
    ]
    return "\n".join(lines)


def known_limits(report: dict[str, Any]) -> list[str]:
    """One line per preset where the bar fails (the measured values), and for too few
    seeds or presets left out."""
    from .env_versions import presets_for

    lines = []
    for preset, entry in report["presets"].items():
        agent, base, bar = entry["agent"], entry["best_baseline"], entry["bar"]
        if bar["holds"]:
            continue
        reasons = []
        if not bar["ratio_ok"]:
            reasons.append(
                f"score ratio {agent['ratio']:.3f} (95 % CI {_ci(agent['ratio_ci95'])}) "
                f"> {BAR_RATIO} against {base['policy']}"
            )
        if not bar["termination_ok"]:
            reasons.append(
                f"termination rate {agent['termination_rate']:.3f} > the baseline's "
                f"{base['termination_rate']:.3f}"
            )
        if not bar["speed_ok"]:
            reasons.append(f"speed/plan {agent['path_speed_ratio_mean']:.4f} < {BAR_SPEED}")
        if bar["ratio_ok"]:
            reasons.append(
                f"(ratio {agent['ratio']:.3f}, 95 % CI {_ci(agent['ratio_ci95'])}, meets "
                f"{BAR_RATIO})"
            )
        lines.append(f"`{preset}`: bar not met: " + "; ".join(reasons))
    for preset, entry in report["presets"].items():
        agent = entry["agent"]
        if entry["bar"]["holds"] and not entry["bar"]["ratio_ci_high_ok"]:
            lines.append(
                f"`{preset}`: the bar holds at the point estimate (ratio {agent['ratio']:.3f}) "
                f"but the 95 % CI {_ci(agent['ratio_ci95'])} reaches above {BAR_RATIO}"
            )
    if len(report["runs"]) < MIN_SEEDS:
        lines.append(f"only {len(report['runs'])} training seed(s); {MIN_SEEDS} are asked for")
    missing = [p for p in presets_for(report["env_id"]) if p not in report["presets"]]
    if missing:
        lines.append(f"not evaluated on the preset(s) {', '.join(missing)}")
    return lines


def _yaml(value: Any, flow_lists: bool = True) -> str:
    import yaml

    flow = None if flow_lists else False  # None: lists of numbers on one line
    return yaml.safe_dump(_jsonable(value), sort_keys=False, default_flow_style=flow).rstrip()


def _laps(laps: int) -> str:
    return f"{laps} lap{'' if laps == 1 else 's'}"


def model_card(report: dict[str, Any], bundle: str | None = None, sha256: str | None = None) -> str:
    """The model card (markdown), generated from `report`."""
    from irb140_env.envs.randomization import preset_names

    config = report["config"]
    env_kwargs = report["env_kwargs"]
    median = report["median_run"]
    randomization = env_kwargs.get("randomization")
    mixture = (
        randomization["mixture"]
        if isinstance(randomization, dict) and "mixture" in randomization
        else None
    )
    names = preset_names(randomization)
    if len(names) > 1:
        weights = "equal weights" if mixture is None else f"weights {mixture}"
        training_presets = (
            ", ".join(f"`{p}`" for p in names) + f" (a mixture, {weights}; each episode "
            "draws its robot from one of them)"
        )
    else:
        training_presets = f"`{names[0]}`" if names else f"ranges {randomization!r}"
    ev = report["evaluation"]
    lines = [
        f"# {report['name']}: {config.get('algorithm')} "
        f"{env_kwargs.get('action_mode', '')} agent on {report['env_id']}",
        "",
        config.get("description", "").strip() or "(no description in the config)",
        "",
        "Generated by `scripts/agent_report.py` from the evaluation "
        f"`evaluation_{report['name']}.json`; every number below is read from it.",
        "",
        "## Use",
        "",
        "```python",
        "from irb140_agents.policies import resolve_policy",
        "",
        f'policy = resolve_policy("{bundle or report["name"] + ".zip"}")',
        "```",
        "",
        f"or `irb140 evaluate --env-id {report['env_id']} --policy "
        f"{bundle or report['name'] + '.zip'} --randomization wide`.",
        "",
    ]
    if sha256:
        lines += [f"`{bundle}` sha256: `{sha256}`", ""]
    lines += [
        "## Environment",
        "",
        f"env id: `{report['env_id']}`; env kwargs of the training config:",
        "",
        "```yaml",
        _yaml(env_kwargs),
        "```",
        "",
        "all constructor arguments of the training env (the config's over the defaults):",
        "",
        "```yaml",
        _yaml(report["env_arguments"]),
        "```",
        "",
        "## Training",
        "",
        f"- presets: {training_presets}",
        f"- seeds: {', '.join(str(r['seed']) for r in report['runs'])} (one run each); "
        "robots they trained or periodically evaluated on:",
    ]
    for run in report["runs"]:
        ranges = "; ".join(f"{what} {a}..{b}" for what, a, b in run["seed_ranges"])
        lines.append(f"  - seed {run['seed']}: {ranges}")
    lines += [
        f"- algorithm: {config.get('algorithm')}, policy {config.get('policy')}, "
        f"policy kwargs {config.get('policy_kwargs')}",
        f"- {config.get('n_envs')} envs ({config.get('vec_env')}), "
        f"{config.get('timesteps')} timesteps, normalize {config.get('normalize')}",
        "- hyperparameters:",
        "",
        "```yaml",
        _yaml(config.get("hyperparameters", {}), flow_lists=False),
        "```",
        "",
        "- wall time per run:",
    ]
    for run in report["runs"]:
        wall = "-" if run["wall_time_s"] is None else f"{run['wall_time_s']:.0f} s"
        lines.append(
            f"  - seed {run['seed']}: {wall} ({run['wall_time_source']}), "
            f"{run['timesteps']} steps, torch {run['torch'] or 'version not recorded'}"
        )
    walls = [r["wall_time_s"] for r in report["runs"] if r["wall_time_s"] is not None]
    if walls:
        lines.append(f"  - all {len(walls)} runs: {sum(walls) / 60:.1f} min of training")
    machine = report["machine"]
    lines += [
        f"- machine: {machine['platform']}, {machine['cpu_count']} CPUs ({machine['note']})",
        "",
        "## Evaluation",
        "",
        f"{ev['episodes']} unseen robots per preset (`reset(seed=s)`, s = "
        f"{ev['seeds'][0]}..{ev['seeds'][1]}), {_laps(ev['laps'])}, the same robots as the "
        "baselines' evaluation. Statistics: the IQM's CI is "
        f"{next(iter(report['presets'].values()))['agent']['score_iqm_method']} (the "
        "seed-to-seed uncertainty on these robots); the ratio's CI is "
        f"{next(iter(report['presets'].values()))['agent']['ratio_method']} (the "
        "uncertainty from the robot sample).",
        "",
        format_table(report),
        "",
        "## Shipped seed",
        "",
        f"The bundle is the run of training seed {median['seed']}, the median seed: "
        f"{median['rule']} ({median['score_mean_mm']:.3f} mm).",
        "",
        "## Known limits",
        "",
    ]
    limits = known_limits(report)
    lines += [f"- {line}" for line in limits] or [
        "- none: the bar holds on every evaluated preset."
    ]
    return "\n".join(lines) + "\n"


def _display_path(path: str | Path) -> str:
    """`path` relative to the working folder when inside it (no machine's absolute
    paths in shipped files), else as given."""
    path = Path(path).resolve()
    try:
        return str(path.relative_to(Path.cwd().resolve()))
    except ValueError:
        return str(path)


def write_outputs(
    report: dict[str, Any], out: str | Path, bundle_median: bool, json_path: str | Path | None
) -> list[Path]:
    """With `bundle_median`: OUT/<name>.zip (the median run's agent.zip),
    OUT/evaluation_<name>.json and OUT/<name>.md; `json_path` also (or only) writes the
    JSON report there."""
    written = []
    name = report["name"]
    text = json.dumps(report, indent=2)
    if bundle_median:
        out = Path(out)
        out.mkdir(parents=True, exist_ok=True)
        source = Path(report["median_run"]["folder"]) / "agent.zip"
        bundle = out / f"{name}.zip"
        from irb140_env.files import copy_file, write_text

        copy_file(source, bundle)
        sha256 = hashlib.sha256(bundle.read_bytes()).hexdigest()
        from .policies import PRETRAINED_DIR

        # How a user names it: the shipped agent by its spec, any other by its path.
        shipped = out.resolve() == Path(PRETRAINED_DIR).resolve()
        spec = f"pretrained:{name}" if shipped else _display_path(bundle)
        report["median_run"]["bundle"] = {"path": spec, "sha256": sha256}
        text = json.dumps(report, indent=2)
        write_text(out / f"evaluation_{name}.json", text)
        write_text(out / f"{name}.md", model_card(report, spec, sha256))
        written += [bundle, out / f"evaluation_{name}.json", out / f"{name}.md"]
    if json_path is not None:
        path = Path(json_path)
        path.parent.mkdir(parents=True, exist_ok=True)
        from irb140_env.files import write_text

        write_text(path, text)
        written.append(path)
    return written


# ------------------------------------------------------------------------------- CLI
def _parser() -> argparse.ArgumentParser:
    from .resources import PRETRAINED, shipped_folder

    shipped = shipped_folder(PRETRAINED)
    parser = argparse.ArgumentParser(
        prog="agent_report.py",
        description="Learned agents of several training seeds against the best tuned "
        "analytic baseline, per preset: rliable statistics, a markdown table, optionally "
        "the median seed's bundle, its JSON report and model card.",
    )
    parser.add_argument("--name", required=True, help="the agent's name, e.g. gains-v1")
    parser.add_argument("--runs", nargs="+", required=True, help="training run folders")
    parser.add_argument("--presets", nargs="+", default=list(DEFAULT_PRESETS))
    parser.add_argument("--episodes", type=int, default=50, help="robots per preset")
    parser.add_argument("--seed", type=int, default=100_000, help="first robot's seed")
    parser.add_argument("--laps", type=int, default=3)
    parser.add_argument(
        "--baselines",
        type=Path,
        default=shipped,
        help="folder of evaluation_v<N>_<preset>.json (default: the shipped one), or a "
        "benchmark report (irb140 benchmark --json, e.g. "
        "irb140_agents/pretrained/benchmark_v2.json)",
    )
    parser.add_argument(
        "--out", type=Path, default=shipped, help="where --bundle-median writes its files"
    )
    parser.add_argument(
        "--bundle-median",
        action="store_true",
        help="copy the median seed's agent.zip to OUT/<name>.zip; write "
        "OUT/evaluation_<name>.json and the model card OUT/<name>.md",
    )
    parser.add_argument("--json", type=Path, default=None, help="also write the report here")
    parser.add_argument("--quiet", action="store_true", help="no progress lines on stderr")
    return parser


def run(args: argparse.Namespace, log: Callable[[str], None] | None = None) -> dict[str, Any]:
    """Check everything, evaluate, build the report and write the outputs.

    Raises:
        ValueError: a bad name, count, preset, run set, seed range or baseline file.
    """
    from .env_versions import check_preset

    if not _NAME.match(args.name):
        raise ValueError(f"--name {args.name!r}: letters, digits, '.', '_' and '-' only")
    if args.episodes < 2:
        raise ValueError(f"--episodes must be >= 2 (a paired bootstrap), got {args.episodes}")
    if args.laps < 1:
        raise ValueError(f"--laps must be >= 1, got {args.laps}")
    presets = list(dict.fromkeys(args.presets))
    runs = load_runs(args.runs, need_bundle=args.bundle_median)
    env_id = runs[0].env_id
    for preset in presets:
        check_preset(env_id, preset)
    seeds = [args.seed + i for i in range(args.episodes)]
    check_evaluation_seeds(runs, seeds)
    baselines, paths = {}, {}
    for preset in presets:
        paths[preset] = str(baseline_file(args.baselines, env_id, preset))
        baselines[preset] = load_baseline_report(paths[preset], env_id, preset, seeds, args.laps)
        best_baseline(baselines[preset], 1.0)  # a malformed file fails before the evaluation
    evaluations, penalty_mm, arguments = evaluate_runs(runs, presets, seeds, args.laps, log)
    for preset, baseline in baselines.items():
        for pair, entry in (baseline.get("paired") or {}).items():
            if "penalty_mm" in entry and float(entry["penalty_mm"]) != penalty_mm:
                raise ValueError(
                    f"{paths[preset]}: {pair} scored a termination as "
                    f"{entry['penalty_mm']} mm, the agents' env as {penalty_mm} mm"
                )
    report = build_report(
        args.name, runs, evaluations, baselines, penalty_mm, seeds, args.laps, arguments, paths
    )
    report["written"] = [
        str(p) for p in write_outputs(report, args.out, args.bundle_median, args.json)
    ]
    return report


def main(argv: list[str] | None = None) -> int:
    args = _parser().parse_args(argv)
    log = None if args.quiet else (lambda line: print(line, file=sys.stderr, flush=True))
    try:
        report = run(args, log)
    except ValueError as error:
        print(f"agent_report.py: error: {error}", file=sys.stderr)
        return 2
    print(format_table(report))
    for path in report["written"]:
        print(f"wrote {path}")
    return 0
