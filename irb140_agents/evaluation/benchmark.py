"""`irb140 benchmark`: the benchmark's table in one command.

Every tuned baseline (`irb140_agents.baselines.analytic.TUNED_BASELINES`, the oracle among them),
orbital PD+ at the paper's gains (the paper's reference) and the shipped agents of the env's
version run on the same evaluation robots of every preset (`reset(seed=S + i)`,
i < `episodes`, S = 100000 by default: disjoint from every training, tuning and
validation seed), and are ranked by the benchmark's one score (`irb140_env.envs.score`).
Per preset:

- the best baseline: the tuned baseline, the oracle excepted, with the lowest mean score;
- each policy's mean score, its ratio to the best baseline's, termination rate,
  speed/plan, torque increment (chatter, share of τ_max a period) and chattering share;
- `gap_closed`: the share of the best-baseline-to-oracle gap a policy closes,
  (best − policy) / (best − oracle): 0 at the best baseline, 1 at the oracle.

A name the env or the tuned file cannot build (e.g. an untuned baseline) is listed under
`skipped` with the reason. The JSON (`--json`) keeps every per-episode figure.
"""

from __future__ import annotations

import argparse
import time
from collections.abc import Callable, Sequence
from typing import TYPE_CHECKING, Any

from irb140_env.argtypes import integer, output_file
from irb140_env.envs.score import (
    CHATTER_LIMIT,
)

if TYPE_CHECKING:
    from .loop import EnvScore

__all__ = [
    "ORACLE",
    "REFERENCE",
    "run_benchmark",
    "format_benchmark",
    "preset_evaluation",
    "add_benchmark_parser",
]

ORACLE = "oracle"
REFERENCE = "orbital"
"""Orbital PD+ at the paper's gains: the paper's controller, shown for reference."""


def _agents(env_id: str) -> list[str]:
    from ..policies import pretrained_agents

    return sorted(pretrained_agents(env_id))


def run_benchmark(
    presets: Sequence[str] | None = None,
    *,
    env_id: str | None = None,
    episodes: int = 50,
    seed: int = 100_000,
    laps: int = 3,
    tuned_file: str | None = None,
    agents: Sequence[str] | None = None,
    log: Callable[[str], None] | None = None,
) -> dict[str, Any]:
    """The benchmark report (module docstring) as a JSON-ready dict.

    Args:
        presets: the presets (default: every one of the version's).
        agents: policy specs of the agents (default: the shipped ones of the version).

    Raises:
        ValueError: an unknown preset or env id, or no tuned baseline that builds.
    """
    from ..baselines.analytic import TUNED_BASELINES
    from ..env_versions import (
        PRESETS_BY_VERSION,
        check_preset,
        env_version,
        latest_env_id,
    )
    from .evaluate import run_evaluation, usable_policies
    from .loop import env_score

    env_id = env_id or latest_env_id()
    version = env_version(env_id)
    presets = list(
        presets or [p for p in PRESETS_BY_VERSION[version] if p not in ("none", "nominal")]
    )
    for preset in presets:
        check_preset(env_id, preset)
    agents = list(_agents(env_id) if agents is None else agents)
    score = env_score(env_id=env_id)
    from ..provenance import provenance

    report: dict[str, Any] = {
        "provenance": provenance(),
        "env_id": env_id,
        "episodes": int(episodes),
        "seeds": [int(seed), int(seed) + int(episodes) - 1],
        "laps": int(laps),
        "penalty_mm": score.penalty_mm,
        "score_rule": score.statement(),
        "chatter_limit": CHATTER_LIMIT,
        "presets": {},
    }
    for preset in presets:
        started = time.perf_counter()
        specs, skipped = usable_policies(
            [REFERENCE, *TUNED_BASELINES, *agents], env_id, preset, tuned_file
        )
        evaluation, _ = run_evaluation(
            specs,
            episodes,
            preset,
            seed,
            laps=laps,
            traces=0,
            progress=False,
            env_id=env_id,
            tuned_file=tuned_file,
            reference=None,  # the ranking below is the benchmark's own
        )
        report["presets"][preset] = _rank(evaluation["policies"], specs, score, skipped)
        report["presets"][preset]["wall_time_s"] = round(time.perf_counter() - started, 1)
        if log is not None:
            log(f"{preset}: {len(specs)} policies in {time.perf_counter() - started:.0f} s")
    return report


def _rank(
    entries: list[dict[str, Any]],
    specs: list[str],
    score: EnvScore,
    skipped: dict[str, str],
) -> dict[str, Any]:
    from ..baselines.analytic import TUNED_BASELINES

    rows = []
    for spec, entry in zip(specs, entries, strict=True):
        scores = score.of(entry)
        rows.append(
            {
                "policy": spec,
                "kind": "oracle"
                if spec == ORACLE
                else "baseline"
                if spec in TUNED_BASELINES or spec == REFERENCE
                else "agent",
                "score_mm_mean": float(scores.mean()),
                "scores_mm": [round(float(s), 6) for s in scores],
                **{k: v for k, v in entry.items() if k != "policy"},
            }
        )
    tuned = [r for r in rows if r["kind"] == "baseline" and r["policy"] != REFERENCE]
    if not tuned:
        raise ValueError(f"no tuned baseline builds: {skipped}")
    best = min(tuned, key=lambda r: r["score_mm_mean"])
    oracle = next((r for r in rows if r["kind"] == "oracle"), None)
    for row in rows:
        row["ratio_to_best_baseline"] = row["score_mm_mean"] / best["score_mm_mean"]
        if oracle is not None and best["score_mm_mean"] > oracle["score_mm_mean"]:
            gap = best["score_mm_mean"] - oracle["score_mm_mean"]
            row["gap_closed"] = (best["score_mm_mean"] - row["score_mm_mean"]) / gap
    return {
        "best_baseline": best["policy"],
        "best_baseline_score_mm": best["score_mm_mean"],
        "oracle_score_mm": None if oracle is None else oracle["score_mm_mean"],
        "policies": rows,
        "skipped": skipped,
    }


def preset_evaluation(benchmark: dict[str, Any], preset: str) -> dict[str, Any]:
    """One preset of a benchmark report in the shape of an evaluation report
    (`irb140 evaluate --json`, `scripts/evaluate_baselines.py`): {"env_id",
    "randomization", "seed", "episodes", "seeds", "laps", "policies": [entry, ...]}, each
    entry with its per-episode lists; so that the agent report compares agents with the
    very robots and baselines of the benchmark's table.

    Raises:
        ValueError: `preset` is not in the report, or the report is malformed.
    """
    try:
        entry = benchmark["presets"][preset]
        first, last = (int(s) for s in benchmark["seeds"])
        policies = [dict(row) for row in entry["policies"]]
        return {
            "env_id": benchmark["env_id"],
            "randomization": preset,
            "seed": first,
            "episodes": int(benchmark["episodes"]),
            "seeds": [first, last],
            "laps": int(benchmark["laps"]),
            "policies": policies,
            "source": "benchmark",
        }
    except KeyError as missing:
        presets = list(benchmark.get("presets", {})) if isinstance(benchmark, dict) else []
        if missing.args and missing.args[0] == preset:
            raise ValueError(f"the benchmark report has no preset {preset!r} ({presets})") from None
        raise ValueError(f"not a benchmark report (no {missing})") from None
    except (TypeError, ValueError):
        raise ValueError("not a benchmark report (irb140 benchmark --json's)") from None


def format_benchmark(report: dict[str, Any]) -> str:
    """The report as one plain-text table a preset, at most 100 columns wide."""
    lines = [
        f"{report['env_id']}: {report['episodes']} robots (seeds "
        f"{report['seeds'][0]}-{report['seeds'][1]}), {report['laps']} laps; "
        "score [mm], lower is better"
    ]
    header = (
        f"{'policy':<30} {'score':>8} {'/best':>6} {'gap':>6} {'term':>5} "
        f"{'speed':>6} {'dτ/τmax':>8} {'chat.':>5}"
    )
    for preset, entry in report["presets"].items():
        lines += [
            "",
            f"{preset}: best baseline {entry['best_baseline']} "
            f"({entry['best_baseline_score_mm']:.3f} mm)",
            header,
        ]
        for row in sorted(entry["policies"], key=lambda r: r["score_mm_mean"]):
            gap = row.get("gap_closed")
            lines.append(
                f"{row['policy'].removeprefix('pretrained:'):<30.30} "
                f"{row['score_mm_mean']:>8.3f} {row['ratio_to_best_baseline']:>6.3f} "
                f"{'' if gap is None else f'{gap:.2f}':>6} {row['termination_rate']:>5.2f} "
                f"{row['path_speed_ratio_mean']:>6.3f} {row['torque_increment_mean']:>8.3f} "
                f"{row['chattering_rate']:>5.2f}"
            )
        for name, why in entry["skipped"].items():
            lines.append(f"  skipped {name}: {why}")
    return "\n".join(lines)


def add_benchmark_parser(subparsers) -> None:
    """`irb140 benchmark` (see the module docstring)."""
    import irb140_env

    parser = subparsers.add_parser(
        "benchmark",
        help="every tuned baseline, the oracle and the shipped agents on every preset",
        description=__doc__.split("\n\n")[1].replace("\n", " "),
    )
    parser.add_argument(
        "--env-id",
        choices=list(irb140_env.ENV_IDS),
        default=None,
        metavar="ID",
        help="the env (default: the newest version whose tuned baselines ship)",
    )
    parser.add_argument(
        "--preset",
        action="append",
        default=None,
        metavar="PRESET",
        help="a preset to run, repeatable (default: every preset of the version but none "
        "and nominal)",
    )
    parser.add_argument(
        "--episodes",
        type=integer(1, "an integer in [1, 1000]", 1000),
        default=50,
        metavar="N",
        help="evaluation robots per preset: reset seeds SEED to SEED+N-1 (default 50)",
    )
    parser.add_argument(
        "--seed",
        type=integer(0, "an integer >= 0"),
        default=100_000,
        help="the first evaluation robot's reset seed (default 100000, disjoint from every "
        "training and tuning seed)",
    )
    parser.add_argument(
        "--laps",
        type=integer(1, "an integer in [1, 10]", 10),
        default=3,
        help="laps an episode (default 3)",
    )
    parser.add_argument(
        "--tuned",
        default=None,
        metavar="FILE",
        help="tuned baselines file (default: the version's shipped baselines_v<N>.yaml)",
    )
    parser.add_argument(
        "--agent",
        action="append",
        default=None,
        metavar="SPEC",
        help="an agent to rank (pretrained:NAME, a run folder or a .zip), repeatable "
        "(default: the version's shipped agents)",
    )
    parser.add_argument(
        "--json",
        type=output_file,
        default=None,
        metavar="FILE",
        help="write the report (with its provenance) to FILE, atomically",
    )
    parser.set_defaults(handler=_benchmark)


def _benchmark(args: argparse.Namespace) -> int:
    from .evaluate import write_json

    report = run_benchmark(
        args.preset,
        env_id=args.env_id,
        episodes=args.episodes,
        seed=args.seed,
        laps=args.laps,
        tuned_file=args.tuned,
        agents=args.agent,
        log=print,
    )
    print(format_benchmark(report))
    if args.json:
        write_json(report, args.json)
        print(f"wrote {args.json}")
    return 0
