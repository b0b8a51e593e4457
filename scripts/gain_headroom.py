"""How much a gain schedule can gain over its base: the best constant gains per robot.

A gains agent (action mode `"gains"`) multiplies its base controller's Kp and Kd. This
script runs, on the validation robots of each preset, the base with every constant pair
of multipliers (m_p on every joint's Kp, m_d on every joint's Kd) from a grid, and
reports per preset:

- the base itself (m_p = m_d = 1: the zero action);
- the best single pair over all robots (a re-tuning of the base on these robots);
- the best pair per robot, averaged (the constant-gains oracle: what a schedule that
  knew each robot and held its best uniform gains would score).

The oracle is not a bound on a schedule, which may vary its gains along the lap and per
joint, but it says how far identifying the robot alone can take a gains agent: a
preset where the oracle is barely below the base leaves a schedule little to gain.
Scores are the version's one score (`irb140_env.envs.score`). The validation robots
(reset seeds 20000-20029 by default) are disjoint from training (0-), periodic
evaluation (10000-) and evaluation (100000-); `held-out` runs only when named.

Run: python scripts/gain_headroom.py [--config ppo_gains_v2] [--preset P ...]
     [--episodes 30] [--kp M ...] [--kd M ...] [--json FILE]
"""

from __future__ import annotations

import argparse
import sys
import time
from typing import Any

import numpy as np

from irb140_agents.training.config_schema import VALIDATION_SEED

KP_GRID = (0.5, 0.7, 0.85, 1.0, 1.2, 1.5, 2.0)
KD_GRID = (0.5, 1.0, 1.5, 2.0, 2.5, 3.0)
PRESETS = ("paper", "wide", "industrial")


class ConstantGains:
    """The gains action of constant multipliers (m_p on Kp, m_d on Kd, every joint)."""

    def __init__(self, env_kwargs: dict[str, Any], kp_multiplier: float, kd_multiplier: float):
        from irb140_env.envs.gain_scale import gain_actions

        low, high = env_kwargs["gain_range"]
        self.name = f"kp x{kp_multiplier:g}, kd x{kd_multiplier:g}"
        self.env_kwargs = env_kwargs
        multipliers = np.array([kp_multiplier] * 3 + [kd_multiplier] * 3)
        self.action = gain_actions(multipliers, low, high)

    def predict(self, observation, state=None, episode_start=None, deterministic=True):
        shape = np.shape(observation)[:-1] + self.action.shape
        return np.broadcast_to(self.action, shape).copy(), state


def headroom(
    config: str,
    presets: list[str],
    episodes: int = 30,
    seed: int = VALIDATION_SEED,
    kp_grid: tuple[float, ...] = KP_GRID,
    kd_grid: tuple[float, ...] = KD_GRID,
    laps: int = 3,
    log=print,
) -> dict[str, Any]:
    """Every preset's scores over the grid and its summary (the report's JSON)."""
    from irb140_agents.evaluation.loop import env_score, evaluate_policy
    from irb140_agents.provenance import provenance
    from irb140_agents.training.config import load_config

    train = load_config(config)
    if train.env_kwargs.get("action_mode") != "gains":
        raise ValueError(
            f"--config {config!r} trains action mode "
            f"{train.env_kwargs.get('action_mode')!r}; allowed: a gains config"
        )
    if 1.0 not in kp_grid or 1.0 not in kd_grid:
        raise ValueError("--kp and --kd must include 1 (the base)")
    env_kwargs = {k: v for k, v in train.env_kwargs.items() if k != "randomization"}
    score = env_score(env_kwargs, train.env_id)
    seeds = list(range(seed, seed + episodes))
    pairs = [(p, d) for p in kp_grid for d in kd_grid]
    report: dict[str, Any] = {
        "config": config,
        "env_id": train.env_id,
        "base_controller": env_kwargs.get("base_controller"),
        "seeds": [seeds[0], seeds[-1]],
        "laps": laps,
        "kp_grid": list(kp_grid),
        "kd_grid": list(kd_grid),
        "score_rule": score.statement(),
        "provenance": provenance(),
        "presets": {},
    }
    for preset in presets:
        started = time.perf_counter()
        scores = np.empty((len(pairs), episodes))
        for i, (kp_m, kd_m) in enumerate(pairs):
            policy = ConstantGains(env_kwargs, kp_m, kd_m)
            summary, _ = evaluate_policy(policy, seeds, preset, laps=laps, env_id=train.env_id)
            scores[i] = score.of(summary)
        base = scores[pairs.index((1.0, 1.0))]
        best_pair = int(scores.mean(axis=1).argmin())
        per_robot = scores.argmin(axis=0)
        oracle = scores[per_robot, np.arange(episodes)]
        entry = {
            "base_score_mm": float(base.mean()),
            "best_pair": list(pairs[best_pair]),
            "best_pair_score_mm": float(scores[best_pair].mean()),
            "best_pair_ratio": float(scores[best_pair].mean() / base.mean()),
            "oracle_score_mm": float(oracle.mean()),
            "oracle_ratio": float(oracle.mean() / base.mean()),
            "oracle_pairs": [list(pairs[i]) for i in per_robot],
            "scores_mm": {f"{p:g},{d:g}": scores[i].tolist() for i, (p, d) in enumerate(pairs)},
            "wall_time_s": time.perf_counter() - started,
        }
        report["presets"][preset] = entry
        log(
            f"{preset}: base {entry['base_score_mm']:.3f} mm; best pair "
            f"kp x{pairs[best_pair][0]:g}, kd x{pairs[best_pair][1]:g} "
            f"{entry['best_pair_score_mm']:.3f} ({entry['best_pair_ratio']:.3f}); "
            f"per-robot best {entry['oracle_score_mm']:.3f} ({entry['oracle_ratio']:.3f}) "
            f"[{entry['wall_time_s']:.0f} s]"
        )
    return report


def main(argv: list[str] | None = None) -> int:
    from irb140_env.files import write_json

    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("--config", default="ppo_gains_v2", help="a gains training config")
    parser.add_argument("--preset", action="append", help="presets (default: the training ones)")
    parser.add_argument("--episodes", type=int, default=30)
    parser.add_argument("--seed", type=int, default=VALIDATION_SEED)
    parser.add_argument("--kp", type=float, nargs="+", default=list(KP_GRID))
    parser.add_argument("--kd", type=float, nargs="+", default=list(KD_GRID))
    parser.add_argument("--json", help="write the report here")
    args = parser.parse_args(argv)
    if args.episodes < 1:
        parser.error(f"--episodes must be >= 1, got {args.episodes}")
    if min(args.kp + args.kd) <= 0:
        parser.error("--kp and --kd multipliers must be > 0")
    try:
        report = headroom(
            args.config,
            args.preset or list(PRESETS),
            args.episodes,
            args.seed,
            tuple(args.kp),
            tuple(args.kd),
        )
    except ValueError as error:
        parser.error(str(error))
    if args.json:
        write_json(args.json, report)
    return 0


if __name__ == "__main__":
    sys.exit(main())
