"""Does the adaptive baseline's link-3 estimate move toward the truth?

Runs the tuned `adaptive` (and `orbital-adaptive`) baseline of `IRB140/CircleTracking-v1`
on evaluation robots of a preset (default `paper`, robots reset(seed=100000 + i), the
seeds no tuning touched) and prints, per robot, the true link-3 mass (payload lumped),
the estimate at the start (the nominal 21.08 kg) and at the end of the episode, and
whether the end is closer to the truth than the start. Also prints the RMS path error
of orbital PD+ at the paper's gains on the same robots.

Run: python scripts/adaptive_estimates.py [--preset paper] [--robots 10] [--laps 3]
"""

from __future__ import annotations

import argparse

import numpy as np

import irb140_env
from irb140_agents.baselines.analytic import make_baseline
from irb140_env.robot.regressor import link3_parameters

ENV_ID = "IRB140/CircleTracking-v1"
FIRST_SEED = 100_000


def run(name: str, preset: str, seed: int, laps: int) -> dict[str, float]:
    """One episode of baseline `name`: true mass, estimates, RMS path error [mm]."""
    policy = make_baseline(name, ENV_ID, preset)
    env = irb140_env.make(ENV_ID, randomization=preset, laps=laps, **policy.env_kwargs)
    _, info = env.reset(seed=seed)
    true_mass = float(link3_parameters(env.unwrapped.plant_params)[0])
    start = info.get("link3_mass_estimate_kg", float("nan"))
    squared, steps, done = 0.0, 0, False
    while not done:
        _, _, terminated, truncated, info = env.step(policy.action)
        squared += info["path_error_mm"] ** 2
        steps += 1
        done = terminated or truncated
    env.close()
    return {
        "true_kg": true_mass,
        "start_kg": float(start),
        "end_kg": float(info.get("link3_mass_estimate_kg", float("nan"))),
        "rms_mm": float(np.sqrt(squared / steps)),
        "terminated": bool(terminated),
    }


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--preset", default="paper")
    parser.add_argument("--robots", type=int, default=10)
    parser.add_argument("--laps", type=int, default=3)
    args = parser.parse_args(argv)
    for name in ("adaptive", "orbital-adaptive"):
        print(f"{name} (tuned on {args.preset}), {args.robots} robots, {args.laps} laps")
        print(" seed  true [kg]  start [kg]  end [kg]  toward truth  RMS [mm]  orbital PD+ [mm]")
        toward, rms, reference = 0, [], []
        for i in range(args.robots):
            seed = FIRST_SEED + i
            row = run(name, args.preset, seed, args.laps)
            pd = run("orbital", args.preset, seed, args.laps)
            closer = abs(row["end_kg"] - row["true_kg"]) < abs(row["start_kg"] - row["true_kg"])
            toward += closer
            rms.append(row["rms_mm"])
            reference.append(pd["rms_mm"])
            print(
                f"{seed} {row['true_kg']:10.2f} {row['start_kg']:11.2f} {row['end_kg']:9.2f}"
                f"  {'yes' if closer else 'no':>12} {row['rms_mm']:9.2f} {pd['rms_mm']:17.2f}"
            )
        print(
            f"toward the truth on {toward}/{args.robots}; mean RMS {np.mean(rms):.2f} mm "
            f"against orbital PD+ at the paper's gains {np.mean(reference):.2f} mm "
            f"({100 * (1 - np.mean(rms) / np.mean(reference)):.0f} % lower)\n"
        )
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
