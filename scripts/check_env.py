"""An env version at the zero action: its default base controller on the robots of every
preset of the version, the cost of driving slower than the plan, and the single env's
speed against v0's, all in this run (v1: orbital PD+ at the paper's gains; v2: tuned
spong-adaptive, each id's default).

- Per preset of the version, `--robots` robots (reset seeds 0 .. robots-1), one full
  episode each (3 laps): termination rate (with the reasons), mean ± std and worst RMS
  path error [mm] (over the episode's steps, as `irb140 evaluate` counts it), mean
  final lag behind the plan [mm], mean return. Then the same robots with the env's
  path-error bound lifted (`path_error_limit_mm=1e9`): whether they simulate to the end
  or the loop stops them as divergent (non-finite state, a joint faster than 30 rad/s,
  or the flange 300 mm from the path), and their RMS path error.
- Slower than the plan: the same zero-action episodes on "paper" robots with the base
  controller's reference at `speed_scale` 0.95 against 1.0: return and RMS path error.
- Speed: steps/s of the version's and v0's single env (gains mode, "paper" robots, zero
  action), and of the version on the rigid plant (what it costs on v0's plant), episodes
  interleaved so that the machine's load hits all alike; and the wall time of one
  episode.

Everything goes to a JSON file (default results/benchmark/zero_action_v<N>.json, written
atomically, with the commit, machine, load and wall time), which
`scripts/render_results.py` renders into docs/benchmark.md; stdout gets a summary.

Run: python scripts/check_env.py [--version 2] [--robots 20] [--json FILE]
"""

from __future__ import annotations

import argparse
import collections
import os
import sys
import time
from pathlib import Path

import gymnasium as gym
import numpy as np

import irb140_env  # noqa: F401  (registers the ids)
from irb140_env.envs import PRESETS_V1, PRESETS_V2
from irb140_env.files import write_json

V0 = "IRB140/CircleTracking-v0"
PRESETS = {1: PRESETS_V1, 2: PRESETS_V2}
"""The versions this script checks, and their presets."""


def episode(env: gym.Env, seed: int) -> dict:
    """One zero-action episode: its metrics and wall time."""
    env.reset(seed=seed)
    zero = np.zeros(env.action_space.shape, np.float32)
    errors, total, lag, reason = [], 0.0, 0.0, None
    start = time.perf_counter()
    while True:
        _, reward, terminated, truncated, info = env.step(zero)
        errors.append(info["path_error_mm"])
        total += reward
        lag = info.get("lag_mm", 0.0)
        if terminated:
            reason = info["termination_reason"].split(":")[0]
        if terminated or truncated:
            break
    wall = time.perf_counter() - start
    errors = np.array(errors)
    return {
        "seed": seed,
        "steps": len(errors),
        "wall_s": wall,
        "terminated": reason,
        "path_error_rms_mm": float(np.sqrt(np.mean(errors**2))),
        "path_error_max_mm": float(errors.max()),
        "final_lag_mm": float(lag),
        "return": float(total),
    }


def summary(runs: list[dict]) -> dict:
    rms = np.array([r["path_error_rms_mm"] for r in runs])
    reasons = collections.Counter(r["terminated"] for r in runs if r["terminated"])
    return {
        "robots": len(runs),
        "termination_rate": sum(reasons.values()) / len(runs),
        "termination_reasons": dict(reasons),
        "path_error_rms_mm_mean": float(rms.mean()),
        "path_error_rms_mm_std": float(rms.std()),
        "path_error_rms_mm_worst": float(rms.max()),
        "path_error_max_mm_worst": float(max(r["path_error_max_mm"] for r in runs)),
        "final_lag_mm_mean": float(np.mean([r["final_lag_mm"] for r in runs])),
        "return_mean": float(np.mean([r["return"] for r in runs])),
    }


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--version", type=int, default=max(PRESETS), help="env version")
    parser.add_argument("--robots", type=int, default=20, help="robots per preset (default 20)")
    parser.add_argument(
        "--json", metavar="FILE", help="default results/benchmark/zero_action_v<N>.json"
    )
    args = parser.parse_args(argv)
    if args.version not in PRESETS:
        parser.error(f"--version {args.version}: choose one of {sorted(PRESETS)}")
    if args.robots < 1:
        parser.error(f"--robots must be >= 1, got {args.robots}")
    from irb140_agents.provenance import provenance

    started, load_at_start = time.perf_counter(), os.getloadavg()[0]
    env_id, rigid = f"IRB140/CircleTracking-v{args.version}", f"v{args.version} rigid"
    seeds = range(args.robots)
    base = gym.make(env_id).unwrapped
    results: dict = {
        "env_id": env_id,
        "robots": args.robots,
        "seeds": [0, args.robots - 1],
        "base_controller": base.base_controller,
        "path_error_limit_mm": float(base.path_error_limit_mm),
        "presets": {},
    }
    base.close()
    for preset in PRESETS[args.version]:
        env = gym.make(env_id, randomization=preset)
        runs = [episode(env, seed) for seed in seeds]
        results["presets"][preset] = {**summary(runs), "runs": runs}
        lifted = gym.make(env_id, randomization=preset, path_error_limit_mm=1e9)
        results["presets"][preset]["bound_lifted"] = summary([episode(lifted, i) for i in seeds])
        row = results["presets"][preset]
        print(
            f"{preset:<11} terminated {row['termination_rate']:.0%}, RMS "
            f"{row['path_error_rms_mm_mean']:.1f} mm; bound lifted: stopped "
            f"{row['bound_lifted']['termination_rate']:.0%}",
            flush=True,
        )
    results["speed_scale"] = {}
    for scale in (1.0, 0.95):
        slow = gym.make(env_id, randomization="paper", speed_scale=scale)
        results["speed_scale"][str(scale)] = summary([episode(slow, i) for i in seeds])
    envs = {V0: gym.make(V0), env_id: gym.make(env_id), rigid: gym.make(env_id, plant="rigid")}
    walls: dict[str, list[float]] = {k: [] for k in envs}
    steps: dict[str, int] = {k: 0 for k in envs}
    for seed in seeds:
        for name, env in envs.items():
            run = episode(env, 1000 + seed)
            walls[name].append(run["wall_s"])
            steps[name] += run["steps"]
    results["steps_per_s"] = {
        "v0": steps[V0] / sum(walls[V0]),
        "version": steps[env_id] / sum(walls[env_id]),
        "version_rigid": steps[rigid] / sum(walls[rigid]),
    }
    results["episode_steps"] = steps[env_id] // args.robots
    results["episode_wall_s_mean"] = float(np.mean(walls[env_id]))
    rate = results["steps_per_s"]
    print(
        f"single env: v{args.version} {rate['version']:.0f} steps/s, v0 {rate['v0']:.0f}, "
        f"v{args.version} rigid {rate['version_rigid']:.0f}"
    )
    out = Path(args.json or f"results/benchmark/zero_action_v{args.version}.json")
    out.parent.mkdir(parents=True, exist_ok=True)
    results["command"] = "python scripts/check_env.py " + " ".join(
        argv if argv is not None else sys.argv[1:]
    )
    results["wall_time_s"] = round(time.perf_counter() - started, 1)
    results["load_average_1min"] = [round(load_at_start, 2), round(os.getloadavg()[0], 2)]
    results["provenance"] = provenance()
    write_json(out, results)
    print(f"wrote {out}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
