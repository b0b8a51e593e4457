"""Compare training recipes on validation robots: every finished trial of one or more
sweeps against the bar's best baselines, on robots no training, tuning or evaluation
touches.

A recipe (a sweep's configuration: its training config with the sweep's overrides and
grid values) is chosen before any 5-seed sweep or evaluation: this script scores each
trial's final model (`irb140 evaluate`'s loop, deterministic actions) on the validation
robots of each training preset (reset seeds 20000-20029 by default: disjoint from
training (0-), tuning (0-), periodic evaluation (10000-) and the evaluation robots
(100000-)), beside the best baseline of that preset in the version's benchmark file
(the baseline and the preset it is tuned on, e.g. spong tuned on `paper`), run on the
same robots. The ratio is the trial's mean score over that baseline's (the version's
one score). `held-out` is never run.

Run: python scripts/validate_recipes.py --sweep runs/sweeps/NAME [--sweep ...]
     [--baselines irb140_agents/pretrained/benchmark_v2.json] [--episodes 30]
     [--json FILE]

FILE (written atomically) keeps every recipe's trials, per preset, and is rendered by
`scripts/render_results.py` where it lies under results/agents_v<N>/validation/.
"""

from __future__ import annotations

import argparse
import json
import sys
import time
from pathlib import Path
from typing import Any

from irb140_agents.training.config_schema import VALIDATION_SEED

PRESETS = ("paper", "wide", "industrial")
BENCHMARK = Path("irb140_agents/pretrained/benchmark_v2.json")


def _sweep(folder: Path) -> tuple[dict[str, Any], dict[str, Any]]:
    """A finished (or interrupted) sweep's spec and results (`irb140 sweep`'s files)."""
    spec_file, results_file = folder / "sweep.json", folder / "results.json"
    for path in (spec_file, results_file):
        if not path.is_file():
            raise ValueError(f"--sweep {folder}: no {path.name} (not an `irb140 sweep` folder)")
    return (
        json.loads(spec_file.read_text(encoding="utf-8")),
        json.loads(results_file.read_text(encoding="utf-8")),
    )


def _shipped_sweep(name: str) -> dict[str, Any]:
    """The shipped sweep YAML of that name (its `train_config` and `overrides`), or {}."""
    import yaml

    from irb140_agents.resources import shipped_file, shipped_sweeps

    if name not in shipped_sweeps():
        return {}
    return yaml.safe_load(shipped_file("configs", f"{name}.yaml").read_text(encoding="utf-8"))


def validate(
    sweeps: list[Path],
    benchmark_file: Path = BENCHMARK,
    episodes: int = 30,
    seed: int = VALIDATION_SEED,
    laps: int = 3,
    log=print,
) -> dict[str, Any]:
    """Every finished trial's validation scores and ratios (the report's JSON)."""
    from irb140_agents.evaluation.loop import env_score, evaluate_policy
    from irb140_agents.policies import resolve_policy
    from irb140_agents.provenance import provenance

    loaded = [(folder, *_sweep(folder)) for folder in sweeps]
    benchmark = json.loads(benchmark_file.read_text(encoding="utf-8"))
    env_id = benchmark["env_id"]
    score = env_score(None, env_id)
    seeds = list(range(seed, seed + episodes))
    baselines = {}
    for preset in PRESETS:
        entry = benchmark["presets"][preset]
        name = entry["best_baseline"]
        tuned_on = next(p.get("tuned_on", preset) for p in entry["policies"] if p["policy"] == name)
        policy = resolve_policy(name, env_id, randomization=tuned_on)
        summary, _ = evaluate_policy(policy, seeds, preset, laps=laps, env_id=env_id)
        baselines[preset] = {
            "policy": name,
            "tuned_on": tuned_on,
            "score_mm": float(score.of(summary).mean()),
        }
        log(f"{preset}: {name} (tuned on {tuned_on}) {baselines[preset]['score_mm']:.3f} mm")
    recipes = []
    for folder, spec, results in loaded:
        records = sorted(results["trial_records"], key=lambda r: r["seed"])
        shipped = _shipped_sweep(spec["name"])
        for row in results["rows"]:
            trials = []
            for record in records:
                if record["config"] != row["config"] or record["status"] != "TERMINATED":
                    continue
                started = time.perf_counter()
                run = Path(record["folder"])
                run = run if run.is_dir() else folder / "trials" / run.name
                policy = resolve_policy(str(run), env_id)
                presets = {}
                for preset in PRESETS:
                    summary, _ = evaluate_policy(policy, seeds, preset, laps=laps, env_id=env_id)
                    value = float(score.of(summary).mean())
                    presets[preset] = {
                        "score_mm": value,
                        "path_error_rms_mm": float(summary["path_error_rms_mm_mean"]),
                        "termination_rate": float(summary["termination_rate"]),
                        "ratio": value / baselines[preset]["score_mm"],
                    }
                trials.append(
                    {
                        "seed": int(record["seed"]),
                        "trial": run.name,
                        "periodic_score_mm": record["metric"],
                        "presets": presets,
                        "wall_time_s": round(time.perf_counter() - started, 1),
                    }
                )
                log(
                    f"{spec['name']} {row['config']} seed {record['seed']}: "
                    + ", ".join(f"{p} {v['ratio']:.3f}" for p, v in presets.items())
                )
            recipes.append(
                {
                    "sweep": spec["name"],
                    "config": row["config"],
                    "description": spec["description"],
                    "train_config": spec["base"].get("description", ""),
                    "train_config_file": shipped.get("train_config"),
                    "overrides": shipped.get("overrides", {}),
                    "params": row["params"],
                    "timesteps": int(spec["timesteps"]),
                    "train_config_timesteps": spec["base"].get("timesteps"),
                    "periodic_iqm_mm": row["iqm"],
                    "periodic_ci95_mm": row["ci95"],
                    "trials": trials,
                }
            )
    return {
        "env_id": env_id,
        "seeds": [seeds[0], seeds[-1]],
        "episodes": episodes,
        "laps": laps,
        "score_rule": score.statement(),
        "baselines": baselines,
        "benchmark": str(benchmark_file),
        "recipes": recipes,
        "provenance": provenance(),
    }


def main(argv: list[str] | None = None) -> int:
    from irb140_env.files import write_json

    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("--sweep", action="append", required=True, type=Path, metavar="DIR")
    parser.add_argument("--baselines", type=Path, default=BENCHMARK, metavar="BENCHMARK.json")
    parser.add_argument("--episodes", type=int, default=30)
    parser.add_argument("--seed", type=int, default=VALIDATION_SEED)
    parser.add_argument("--json", type=Path, metavar="FILE")
    args = parser.parse_args(argv)
    if args.seed < 10_100 or args.seed + args.episodes > 100_000 or args.episodes < 1:
        parser.error(
            f"--seed {args.seed} --episodes {args.episodes}: validation robots must lie in "
            "10100-99999 (disjoint from training, tuning, periodic evaluation and evaluation)"
        )
    if not args.baselines.is_file():
        parser.error(f"--baselines {args.baselines}: no such file")
    try:
        report = validate(args.sweep, args.baselines, args.episodes, args.seed)
    except ValueError as error:
        parser.error(str(error))
    if args.json:
        args.json.parent.mkdir(parents=True, exist_ok=True)
        write_json(args.json, report)
    return 0


if __name__ == "__main__":
    sys.exit(main())
