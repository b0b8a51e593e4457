"""The share of each preset's robots that can drive the planned lap at all
(`irb140_env.envs.feasibility`): the true robot's flexible-joint inverse dynamics
along the lap at the slowest speed the score allows (0.99 of the plan), within 90 % of
τ_max (`--torque-margin`) and the drives' speed limits.

Run: python scripts/feasibility.py [--robots N] [--seed S] [--torque-margin F]
     [--speed-ratio R] [--json FILE]
"""

from __future__ import annotations

import argparse
import sys

import numpy as np


def main(argv: list[str] | None = None) -> int:
    from irb140_env.control.reference import make_reference
    from irb140_env.envs import feasibility
    from irb140_env.envs.randomization import PRESETS_V1
    from irb140_env.envs.score import MIN_SPEED_RATIO
    from irb140_env.files import write_json
    from irb140_env.robot.params import RobotParams

    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--robots", type=int, default=200)
    parser.add_argument("--seed", type=int, default=0)
    parser.add_argument("--torque-margin", type=float, default=feasibility.TORQUE_MARGIN)
    parser.add_argument("--speed-ratio", type=float, default=MIN_SPEED_RATIO)
    parser.add_argument("--json", default=None)
    args = parser.parse_args(argv)
    plan = make_reference("topp", RobotParams.nominal())
    reference = feasibility.slowest_reference(plan, args.speed_ratio)
    rows = {}
    print(
        f"lap at {args.speed_ratio:g} x the plan, feed-forward within "
        f"{args.torque_margin:g} x tau_max and the drives' speed limits"
    )
    print(f"{'preset':<11} {'feasible':>8} {'torque':>7} {'speed':>6}   worst torque / speed ratio")
    for name, randomization in PRESETS_V1.items():
        rng = np.random.default_rng(args.seed)
        results = []
        for _ in range(args.robots):
            params, _ = randomization.sample(rng, RobotParams.nominal(), extended=True)
            results.append(
                feasibility.robot_feasibility(params, reference, torque_margin=args.torque_margin)
            )
        torque = np.array([r.torque_ratio for r in results])
        speed = np.array([r.speed_ratio for r in results])
        row = {
            "robots": args.robots,
            "feasible_share": float(np.mean([r.feasible for r in results])),
            "torque_infeasible_share": float(np.mean((torque > args.torque_margin).any(1))),
            "speed_infeasible_share": float(np.mean((speed > 1.0).any(1))),
            "torque_ratio_max": torque.max(0).round(4).tolist(),
            "speed_ratio_max": speed.max(0).round(4).tolist(),
        }
        rows[name] = row
        print(
            f"{name:<11} {row['feasible_share']:>8.2f} {row['torque_infeasible_share']:>7.2f} "
            f"{row['speed_infeasible_share']:>6.2f}   {row['torque_ratio_max']} / "
            f"{row['speed_ratio_max']}"
        )
    if args.json:
        payload = {
            "speed_ratio": args.speed_ratio,
            "torque_margin": args.torque_margin,
            "seed": args.seed,
            "presets": rows,
        }
        write_json(args.json, payload)
    return 0


if __name__ == "__main__":
    sys.exit(main())
