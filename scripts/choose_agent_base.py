"""Choose the base controller of an agent trained on a preset mixture, on validation robots.

An agent trained on several presets (v2's 2:1:1 mixture of paper, wide and industrial)
runs over one fixed base controller: one tuned baseline with the values tuned on one
preset. This script scores every candidate (a tuned baseline x the preset whose tuning
it uses) on the validation robots of every training preset (reset seeds 20000-20029 by
default: disjoint from training, tuning (0-), periodic evaluation (10000-) and the
evaluation robots (100000-)) by the version's one score, and ranks the candidates by
the mixture-weighted mean score. The held-out preset is never run.

Run: python scripts/choose_agent_base.py [--env-id ID] [--baseline B ...] [--json FILE]
"""

from __future__ import annotations

import argparse
import json
import sys
import time
from typing import Any

from irb140_agents.training.config_schema import VALIDATION_SEED

CANDIDATES = ("spong-adaptive", "spong", "adaptive", "deflection", "pid")
"""The baselines tried as the base by default: the flexible-joint ones, the best rigid ones."""
MIXTURE = {"paper": 2.0, "wide": 1.0, "industrial": 1.0}
"""The training mixture whose weights rank the candidates (v2's default randomisation)."""


def choose(
    env_id: str,
    baselines: list[str],
    episodes: int = 30,
    seed: int = VALIDATION_SEED,
    laps: int = 3,
    mixture: dict[str, float] = MIXTURE,
    log=print,
) -> dict[str, Any]:
    """Every candidate's validation scores and their ranking (the report's JSON)."""
    import numpy as np

    from irb140_agents.baselines.analytic import make_baseline
    from irb140_agents.env_versions import score_rule_for
    from irb140_agents.evaluation.loop import evaluate_policy, summary_scores
    from irb140_agents.provenance import provenance

    rule = score_rule_for(env_id)
    seeds = list(range(seed, seed + episodes))
    weights = np.array(list(mixture.values()), dtype=float)
    rows = []
    for baseline in baselines:
        for tuned_on in mixture:
            policy = make_baseline(baseline, env_id, randomization=tuned_on)
            started = time.perf_counter()
            scores, terminations = {}, {}
            for preset in mixture:
                summary, _ = evaluate_policy(policy, seeds, preset, laps=laps, env_id=env_id)
                per_robot = summary_scores(summary, 100.0, rule)
                scores[preset] = float(per_robot.mean())
                terminations[preset] = summary["termination_rate"]
            weighted = float(np.dot(weights, list(scores.values())) / weights.sum())
            rows.append(
                {
                    "baseline": baseline,
                    "tuned_on": tuned_on,
                    "score_mm": scores,
                    "termination_rate": terminations,
                    "mixture_score_mm": weighted,
                    "env_kwargs": policy.env_kwargs,
                    "wall_time_s": round(time.perf_counter() - started, 1),
                }
            )
            log(
                f"{baseline}@{tuned_on}: mixture {weighted:.3f} mm ("
                + ", ".join(f"{p} {s:.3f}" for p, s in scores.items())
                + ")"
            )
    rows.sort(key=lambda r: r["mixture_score_mm"])
    return {
        "env_id": env_id,
        "seeds": [seeds[0], seeds[-1]],
        "episodes": episodes,
        "laps": laps,
        "mixture": mixture,
        "score_rule": rule.statement(100.0),
        "ranking": rows,
        "chosen": {"baseline": rows[0]["baseline"], "tuned_on": rows[0]["tuned_on"]},
        "provenance": provenance(),
    }


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--env-id", default="IRB140/CircleTracking-v2")
    parser.add_argument("--baseline", action="append", default=None, help="a candidate")
    parser.add_argument("--episodes", type=int, default=30, help="validation robots a preset")
    parser.add_argument("--seed", type=int, default=VALIDATION_SEED, help="the first robot")
    parser.add_argument("--json", default=None, metavar="FILE", help="write the report")
    args = parser.parse_args(argv)
    if args.seed + args.episodes > 100_000 or args.seed < 10_100:
        parser.error(
            f"--seed {args.seed}: validation robots must lie in 10100-99999 (disjoint from "
            "training, tuning, periodic evaluation and the evaluation robots)"
        )
    report = choose(args.env_id, args.baseline or list(CANDIDATES), args.episodes, args.seed)
    chosen = report["chosen"]
    print(f"chosen base: {chosen['baseline']} tuned on {chosen['tuned_on']}")
    if args.json:
        from pathlib import Path

        from irb140_env.files import write_text

        Path(args.json).parent.mkdir(parents=True, exist_ok=True)
        write_text(args.json, json.dumps(report, indent=1) + "\n")
    return 0


if __name__ == "__main__":
    sys.exit(main())
