"""Every baseline on the evaluation robots of each preset of one env version: the JSON
reports `irb140_agents/pretrained/evaluation_v<N>_<preset>.json`, a markdown table for the
README, and the paired comparison of the tuned controllers against the tuned constant
gains.

For each preset (default: all of the version's, `held-out` included), every baseline
(`orbital`, `pdplus`, `high-gain`, `best-fixed-gains`, `computed-torque`,
`orbital-computed-torque`, `pid`, `orbital-pid`, `adaptive`, `orbital-adaptive`; one the
env or the tuned file lacks is skipped and listed under `skipped`) runs on the robots
`reset(seed=S + i)`, i < `--episodes` (default 50 from S = 100000), one batch per
baseline, `--laps` laps each. The seeds are checked disjoint from every tuned entry's
training seeds. A preset without a tuned entry (`held-out`) evaluates the fallback
preset's tuning (`industrial` on v1), which the report's `note` says.

Paired comparison (`paired` in the JSON, a second table): each tuned controller
(computed torque, PID, adaptive, and their orbital versions) against `best-fixed-gains` on
the same robots: the mean per-robot difference of the RMS path error with a 95 %
bootstrap CI (BCa, 10 000 resamples) and the win rate. A terminated episode counts as
the env's termination bound there, as in the tuning objective.

Run: python scripts/evaluate_baselines.py [--env-id ID] [--preset P ...] [--episodes N]
     [--seed S] [--laps N] [--tuned FILE] [--out DIR] [--markdown FILE]
"""

from __future__ import annotations

import argparse
import sys
import time
from pathlib import Path

from irb140_agents.baselines.analytic import FIXED_BASELINES, TUNED_BASELINES
from irb140_agents.reports.bar_tables import evaluation_table
from irb140_env.files import write_text

BASELINE_ORDER = FIXED_BASELINES + TUNED_BASELINES
PAIRED = BASELINE_ORDER[4:]
REFERENCE = "best-fixed-gains"


def _check_disjoint(tuned_file: Path | None, env_id: str, seeds: list[int]) -> None:
    from irb140_agents.baselines.tuning import load_tuned, tuned_file_for

    path = tuned_file or tuned_file_for(env_id)
    if not path.is_file():
        return
    for preset, entries in load_tuned(path)["presets"].items():
        for name, entry in entries.items():
            first, last = entry.get("training", {}).get("seeds", [None, None])
            if first is not None and first <= seeds[-1] and seeds[0] <= last:
                raise ValueError(
                    f"evaluation seeds {seeds[0]}..{seeds[-1]} overlap the training seeds "
                    f"{first}..{last} of {name} on {preset} in {path}"
                )


def _usable(names, env_id, preset, tuned_file) -> tuple[list[str], dict[str, str]]:
    """The baselines that resolve and whose env builds, and why the others do not."""
    from irb140_agents.evaluation.evaluate import usable_policies

    return usable_policies(names, env_id, preset, tuned_file)


def _penalized(entry: dict, penalty_mm: float) -> list[float]:
    return [
        penalty_mm if terminated else rms
        for rms, terminated in zip(
            entry["path_error_rms_mm_per_episode"], entry["terminated_per_episode"], strict=True
        )
    ]


def evaluate_preset(
    env_id: str, preset: str, episodes: int, seed: int, laps: int, tuned_file: Path | None
) -> dict:
    from irb140_agents.evaluation.evaluate import paired_comparison, run_evaluation
    from irb140_agents.evaluation.loop import make_env

    names, skipped = _usable(BASELINE_ORDER, env_id, preset, tuned_file)
    started = time.perf_counter()
    report, _ = run_evaluation(
        names, episodes, preset, seed, laps=laps, traces=0, progress=False, env_id=env_id,
        tuned_file=tuned_file, reference=None,  # every baseline is among `names` already
    )  # fmt: skip
    report["wall_time_s"] = round(time.perf_counter() - started, 1)
    report["skipped"] = skipped
    penalty_mm = float(make_env({"laps": 1}, env_id=env_id).path_error_limit_mm)
    by_name = {e["policy"]: e for e in report["policies"]}
    report["paired"] = {}
    if REFERENCE in by_name:
        reference = _penalized(by_name[REFERENCE], penalty_mm)
        for name in PAIRED:
            if name in by_name and episodes >= 2:
                comparison = paired_comparison(_penalized(by_name[name], penalty_mm), reference)
                comparison["penalty_mm"] = penalty_mm
                report["paired"][f"{name} vs {REFERENCE}"] = comparison
    return report


def markdown(reports: dict[str, dict]) -> str:
    lines = []
    for preset, report in reports.items():
        lines += [
            f"`{preset}` ({report['env_id']}, {report['episodes']} robots, seeds "
            f"{report['seeds'][0]}…{report['seeds'][1]}, {report['laps']} laps):",
            "",
            *evaluation_table(report["policies"]),
        ]
        if report["paired"]:
            lines += [
                "",
                "| paired, same robots | mean difference [mm] (95 % CI) | relative | wins |",
                "|---|---|---|---|",
            ]
            for pair, c in report["paired"].items():
                lines.append(
                    f"| {pair} | {c['mean_difference_mm']:+.3f} ({c['ci_low_mm']:+.3f}, "
                    f"{c['ci_high_mm']:+.3f}) | {c['relative_difference']:+.1%} "
                    f"| {c['win_rate']:.0%} |"
                )
        if report["skipped"]:
            lines += [
                "",
                f"not evaluated (why: `skipped` in the JSON): {', '.join(report['skipped'])}",
            ]
        lines.append("")
    return "\n".join(lines)


def main(argv: list[str] | None = None) -> int:
    from irb140_agents.env_versions import check_preset, env_version, latest_env_id, presets_for
    from irb140_agents.evaluation.evaluate import write_json
    from irb140_agents.resources import PRETRAINED, shipped_folder

    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--env-id", default=None, help="default: the latest version")
    parser.add_argument("--preset", action="append", default=None)
    parser.add_argument("--episodes", type=int, default=50)
    parser.add_argument("--seed", type=int, default=100_000)
    parser.add_argument("--laps", type=int, default=3)
    parser.add_argument("--tuned", type=Path, default=None, help="default: the shipped file")
    parser.add_argument("--out", type=Path, default=None, help="default: irb140_agents/pretrained")
    parser.add_argument("--markdown", type=Path, default=None, help="also write the tables here")
    args = parser.parse_args(argv)
    env_id = args.env_id or latest_env_id()
    presets = args.preset or list(presets_for(env_id))
    for preset in presets:
        check_preset(env_id, preset)
    if args.seed < 100_000:
        print(f"--seed {args.seed}: evaluation robots start at 100000", file=sys.stderr)
        return 2
    seeds = list(range(args.seed, args.seed + args.episodes))
    _check_disjoint(args.tuned, env_id, seeds)
    out = args.out or shipped_folder(PRETRAINED)
    reports = {}
    for preset in presets:
        report = evaluate_preset(env_id, preset, args.episodes, args.seed, args.laps, args.tuned)
        reports[preset] = report
        path = out / f"evaluation_v{env_version(env_id)}_{preset}.json"
        write_json(report, path)
        print(f"wrote {path} ({report['wall_time_s']:.0f} s)")
    text = markdown(reports)
    print(text)
    if args.markdown:
        args.markdown.parent.mkdir(parents=True, exist_ok=True)
        write_text(args.markdown, text)
        print(f"wrote {args.markdown}")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
