"""Learned agents against the strongest analytic baseline, per preset, from several
training seeds: the statistics, the JSON report and the model card of
`scripts/agent_report.py`.

Every run folder (`irb140 train --config C --seed S --out DIR`, one per training seed,
their configs equal but for `seed`) has its final agent (`model.zip` with its
`vecnormalize.pkl`) evaluated on the robots `reset(seed=seed + i)`, i < episodes, of each
preset (`irb140_agents.evaluation.loop.evaluate_policy`, one batch per run and preset), and compared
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
(`irb140_agents.baselines.analytic.TUNED_BASELINES`) with the lowest mean score there.

Statistics per preset (lower is better):

- per seed: mean RMS path error, termination rate, speed/plan, mean score, the ratio
  mean score / best baseline's with a 95 % paired bootstrap CI over the robots (scipy's
  BCa, the robots resampled jointly for agent and baseline), the win rate (robots where
  the agent scores strictly lower) and the mean paired difference
  (`irb140_agents.evaluation.evaluate.paired_comparison`);
- across seeds x robots: the IQM of the score with a 95 % stratified bootstrap CI
  (rliable through `irb140_agents.sweeps.results.interval_estimate`: seeds as runs, robots as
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
import re
import sys
from collections.abc import Callable
from pathlib import Path
from typing import Any

from .build import build_report, compare_preset, evaluate_runs, median_run, write_outputs
from .inputs import (
    BEST_BASELINE_RULE,
    SCORE_RULE,
    TrainingRun,
    baseline_file,
    best_baseline,
    check_evaluation_seeds,
    load_baseline_report,
    load_runs,
    report_scores,
)
from .stats import BAR_RATIO, BAR_SPEED, CONFIDENCE, RESAMPLES, gap_closed, ratio_interval
from .tables import MIN_SEEDS, format_table, known_limits, model_card

# The command line is here; the report is built by concept (and re-exported here, where
# users import it): its inputs (`inputs`), statistics (`stats`), tables and model card
# (`tables`), the report and its files (`build`).

__all__ = [
    "SCORE_RULE",
    "BEST_BASELINE_RULE",
    "BAR_RATIO",
    "BAR_SPEED",
    "CONFIDENCE",
    "RESAMPLES",
    "MIN_SEEDS",
    "gap_closed",
    "known_limits",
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

DEFAULT_PRESETS = ("paper", "wide", "industrial", "held-out")
_NAME = re.compile(r"^[A-Za-z0-9][A-Za-z0-9._-]*$")


# ------------------------------------------------------------------------------- CLI
def _parser() -> argparse.ArgumentParser:
    from ..resources import PRETRAINED, shipped_folder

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
    from ..env_versions import check_preset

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
