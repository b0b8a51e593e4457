"""The share of each preset's robots that can drive the planned lap at all
(`irb140_env.envs.feasibility`): the true robot's flexible-joint inverse dynamics
along the lap, within a share of τ_max and of the drives' speed limits.

--version 1 (default): CircleTracking-v1's presets and lap (`planning.PLAN_V1`) under
`RULE_V1` (the slowest lap the score allows, 0.99 of the plan; 90 % of τ_max; the full
speed clamp) -> irb140_agents/pretrained/feasibility_v1.json.
--version 2: the next version's presets (`PRESETS_V2`) and lap (`planning.PLAN_V2`,
planned for the rated 6 kg payload with a 3 % drive speed margin) under `RULE_V2` (the
plan's full speed; 90 % of τ_max; 99 % of the clamp) -> feasibility_v2.json.
--torque-margin, --speed-ratio and --motor-speed-share override the version's rule.

Run: python scripts/feasibility.py [--version 1|2] [--robots N] [--seed S]
     [--torque-margin F] [--speed-ratio R] [--motor-speed-share F] [--json FILE]
"""

from __future__ import annotations

import argparse
import dataclasses
import sys
import time


def main(argv: list[str] | None = None) -> int:
    from irb140_env.envs import feasibility
    from irb140_env.envs.randomization import PRESETS_V1, PRESETS_V2
    from irb140_env.files import write_json
    from irb140_env.planning import PLAN_V1, PLAN_V2

    versions = {
        1: (PRESETS_V1, PLAN_V1, feasibility.RULE_V1),
        2: (PRESETS_V2, PLAN_V2, feasibility.RULE_V2),
    }
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--version", type=int, choices=sorted(versions), default=1)
    parser.add_argument("--robots", type=int, default=200)
    parser.add_argument("--seed", type=int, default=0)
    parser.add_argument("--torque-margin", type=float, default=None)
    parser.add_argument("--speed-ratio", type=float, default=None)
    parser.add_argument("--motor-speed-share", type=float, default=None)
    parser.add_argument("--json", default=None)
    args = parser.parse_args(argv)
    if args.robots < 1:
        parser.error(f"--robots must be >= 1, got {args.robots}")
    presets, spec, rule = versions[args.version]
    overrides = {
        name: value
        for name, value in (
            ("torque_margin", args.torque_margin),
            ("speed_ratio", args.speed_ratio),
            ("motor_speed_share", args.motor_speed_share),
        )
        if value is not None
    }
    try:
        rule = dataclasses.replace(rule, **overrides)
    except ValueError as error:
        parser.error(str(error))
    started = time.perf_counter()
    plan = feasibility.plan_reference(spec)
    print(f"v{args.version}: {spec.describe()} ({plan.period_s:.4f} s)")
    print(rule.describe())
    print(f"{'preset':<11} {'feasible':>8} {'torque':>7} {'speed':>6}   worst torque / speed ratio")
    rows = {}
    for name, randomization in presets.items():
        row = feasibility.preset_feasibility(
            randomization, plan, robots=args.robots, seed=args.seed, rule=rule
        )
        rows[name] = row
        print(
            f"{name:<11} {row['feasible_share']:>8.3f} {row['torque_infeasible_share']:>7.3f} "
            f"{row['speed_infeasible_share']:>6.3f}   {row['torque_ratio_max']} / "
            f"{row['speed_ratio_max']}"
        )
    if args.json:
        from irb140_agents.provenance import provenance

        payload: dict[str, object] = {
            "speed_ratio": rule.speed_ratio,
            "torque_margin": rule.torque_margin,
            "seed": args.seed,
            "presets": rows,
            "wall_time_s": round(time.perf_counter() - started, 1),
            "provenance": provenance(),
        }
        if args.version != 1:  # v1's file keeps v1's keys
            payload = {
                "version": args.version,
                "plan": {
                    **dataclasses.asdict(spec),
                    "description": spec.describe(),
                    "period_s": round(plan.period_s, 6),
                },
                "motor_speed_share": rule.motor_speed_share,
                "smoothing_s": rule.smoothing_s,
                "velocity_filter_hz": {n: r.velocity_filter_hz for n, r in presets.items()},
                **payload,
            }
        write_json(args.json, payload)
    return 0


if __name__ == "__main__":
    sys.exit(main())
