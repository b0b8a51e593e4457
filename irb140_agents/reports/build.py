"""The agent report itself (`irb140_agents.reports.agent_report`): one preset's comparison of
every seed with the best baseline and the bar (`compare_preset`), the median seed
(`median_run`), every run evaluated on every preset's robots (`evaluate_runs`), the JSON
report (`build_report`: the comparisons, the median seed, the rules and the provenance)
and the files it is written to (`write_outputs`: the report, the model card, the median
seed's bundle)."""

from __future__ import annotations

import copy
import hashlib
import json
import os
import platform
import time
from collections.abc import Callable, Sequence
from pathlib import Path
from typing import Any

import numpy as np

from irb140_env.envs.score import SCORE_V1, ScoreRule

from ..evaluation.benchmark import ORACLE
from .inputs import BEST_BASELINE_RULE, TrainingRun, best_baseline, report_scores
from .stats import BAR_RATIO, BAR_SPEED, _iqm, gap_closed, ratio_interval
from .tables import _jsonable, model_card

__all__ = ["compare_preset", "median_run", "evaluate_runs", "build_report", "write_outputs"]


# ------------------------------------------------------------------------ comparison
def _seed_entry(
    seed: int, summary: dict[str, Any], scores: np.ndarray, b: np.ndarray, oracle_mm: float | None
) -> dict:
    from ..evaluation.evaluate import paired_comparison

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
        iqm_reps: resamples of the IQM's CI (default sweeps.results.BOOTSTRAP_REPS;
            rliable takes ~2 s per 10 000 at 3 seeds x 50 robots here).
    """
    from ..evaluation.evaluate import paired_comparison
    from ..sweeps.results import BOOTSTRAP_REPS, interval_estimate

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
    from ..evaluation.loop import evaluate_policy, make_env
    from ..policies import resolve_policy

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
    from ..baselines.analytic import TUNED_BASELINES

    seeds = [int(s) for s in seeds]
    presets = list(baselines)
    first = runs[0]
    from ..env_versions import score_rule_for
    from ..provenance import provenance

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
        "best_baseline_rule": BEST_BASELINE_RULE.format(
            names=", ".join(b for b in TUNED_BASELINES if b != ORACLE)
        ),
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
    from ..env_versions import score_rule_for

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
        from ..policies import PRETRAINED_DIR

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
