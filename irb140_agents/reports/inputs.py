"""The inputs of the agent report (`irb140_agents.reports.agent_report`): the training run folders
(`TrainingRun`, `load_runs`, their evaluation seeds) and the baselines' reports (a
baseline evaluation or a benchmark report), scored by the env version's score, and the
best tuned baseline of a preset."""

from __future__ import annotations

import json
from collections.abc import Sequence
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import numpy as np

from irb140_agents.evaluation.benchmark import ORACLE
from irb140_env.envs.score import MIN_SPEED_RATIO, SCORE_V1
from irb140_env.envs.score import SCORE_RULE as BENCHMARK_SCORE_RULE

from ..evaluation.loop import summary_scores
from .stats import _iqm

__all__ = [
    "SCORE_RULE",
    "TrainingRun",
    "load_runs",
    "check_evaluation_seeds",
    "baseline_file",
    "load_baseline_report",
    "report_scores",
    "best_baseline",
]

SCORE_RULE = "score of an episode = " + BENCHMARK_SCORE_RULE.replace(
    "{min_speed_ratio:g}", f"{MIN_SPEED_RATIO:g}"
)
BEST_BASELINE_RULE = (
    "best baseline of a preset = the tuned baseline ({names}) with the lowest mean score "
    "on the preset's evaluation robots (the oracle, which knows each robot, is the floor, "
    "not a baseline)"
)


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
            from ..training.train import _continuation_seed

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
    from ..env_versions import env_version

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
        from ..evaluation.benchmark import preset_evaluation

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
    from ..env_versions import bare_id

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


report_scores = summary_scores
"""(episodes,) scores [mm] of one policy's evaluation summary:
`irb140_agents.evaluation.loop.summary_scores` (the agent report's name for it)."""


def best_baseline(report: dict[str, Any], penalty_mm: float) -> dict[str, Any]:
    """The tuned baseline of `report` with the lowest mean score (ties: the first in the
    file), with its scores and every candidate's mean score.

    Raises:
        ValueError: no tuned baseline in the report, or per-episode lists of the wrong
            length.
    """
    from ..baselines.analytic import TUNED_BASELINES

    episodes = int(report["episodes"])
    from ..env_versions import score_rule_for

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
