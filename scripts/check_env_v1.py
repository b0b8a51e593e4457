"""IRB140/CircleTracking-v1 at the zero action: the base controller (orbital PD+, paper
gains) on the robots of every v1 preset, the cost of driving slower than the plan, and
the single env's speed against v0's, all in this run.

- Per v1 preset, `--robots` robots (reset seeds 0 .. robots-1), one full episode each
  (639 steps, 3 laps): termination rate (with the reasons), mean ± std and worst RMS
  path error [mm] (over the episode's steps, as `irb140 evaluate` counts it), mean
  final lag behind the plan [mm], mean return. Then the same robots with the env's
  path-error bound lifted (`path_error_limit_mm=1e9`): whether they simulate to the end
  or the loop stops them as divergent (non-finite state, a joint faster than 30 rad/s,
  or the flange 300 mm from the path), and their RMS path error.
- Slower than the plan: the same zero-action episodes on "paper" robots with the base
  controller's reference at `speed_scale` 0.95 against 1.0: return and RMS path error.
- Speed: steps/s of v1's and v0's single env (gains mode, "paper" robots, zero action),
  and of v1 on the rigid plant (what the v1 env costs on v0's plant), episodes
  interleaved so that the machine's load hits all alike; and the wall time of one v1
  episode.

Run: python scripts/check_env_v1.py [--robots 20] [--out out/check_env_v1]
"""

from __future__ import annotations

import argparse
import collections
import sys
import time
from pathlib import Path

import gymnasium as gym
import numpy as np

import irb140_env  # noqa: F401  (registers the ids)
from irb140_env.envs import PRESETS_V1
from irb140_env.files import write_json, write_text

V1, V0 = "IRB140/CircleTracking-v1", "IRB140/CircleTracking-v0"
RIGID = "v1 rigid"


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


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--robots", type=int, default=20, help="robots per preset (default 20)")
    parser.add_argument("--out", default="out/check_env_v1", help="output directory")
    args = parser.parse_args()
    if args.robots < 1:
        parser.error(f"--robots must be >= 1, got {args.robots}")
    seeds = range(args.robots)
    results: dict = {"presets": {}}

    lines = [
        f"# {V1} at the zero action (orbital PD+, paper gains), {args.robots} robots each",
        "",
        "| preset | terminated | RMS path error [mm] mean ± std (worst) | worst max [mm] "
        "| final lag [mm] | return |",
        "|---|---|---|---|---|---|",
    ]
    lifted_lines = [
        "",
        "## The same robots with the path-error bound lifted (`path_error_limit_mm=1e9`)",
        "",
        "| preset | stopped as divergent | RMS path error [mm] mean ± std (worst) "
        "| worst max [mm] |",
        "|---|---|---|---|",
    ]
    for preset in PRESETS_V1:
        env = gym.make(V1, randomization=preset)
        runs = [episode(env, seed) for seed in seeds]
        s = results["presets"][preset] = {**summary(runs), "runs": runs}
        lifted = gym.make(V1, randomization=preset, path_error_limit_mm=1e9)
        lifted_runs = [episode(lifted, seed) for seed in seeds]
        d = results["presets"][preset]["bound_lifted"] = {**summary(lifted_runs)}
        lifted_lines.append(
            f"| {preset} | {d['termination_rate']:.0%} | {d['path_error_rms_mm_mean']:.1f} ± "
            f"{d['path_error_rms_mm_std']:.1f} ({d['path_error_rms_mm_worst']:.1f}) | "
            f"{d['path_error_max_mm_worst']:.0f} |"
        )
        why = ", ".join(f"{k} {v}" for k, v in s["termination_reasons"].items())
        lines.append(
            f"| {preset} | {s['termination_rate']:.0%}{f' ({why})' if why else ''} | "
            f"{s['path_error_rms_mm_mean']:.2f} ± {s['path_error_rms_mm_std']:.2f} "
            f"({s['path_error_rms_mm_worst']:.2f}) | {s['path_error_max_mm_worst']:.1f} | "
            f"{s['final_lag_mm_mean']:.0f} | {s['return_mean']:.2f} |"
        )

    lines += lifted_lines
    slow = {}
    for scale in (1.0, 0.95):
        env = gym.make(V1, randomization="paper", speed_scale=scale)
        slow[scale] = summary([episode(env, seed) for seed in seeds])
    results["speed_scale"] = {str(k): v for k, v in slow.items()}
    lines += [
        "",
        "## Driving 5 % slower than the plan (`speed_scale=0.95`), paper robots",
        "",
        "| speed_scale | RMS path error [mm] | final lag [mm] | return |",
        "|---|---|---|---|",
    ]
    for scale, s in slow.items():
        lines.append(
            f"| {scale:g} | {s['path_error_rms_mm_mean']:.2f} | {s['final_lag_mm_mean']:.0f} | "
            f"{s['return_mean']:.2f} |"
        )

    envs = {V0: gym.make(V0), V1: gym.make(V1), RIGID: gym.make(V1, plant="rigid")}
    walls: dict[str, list[float]] = {k: [] for k in envs}
    steps: dict[str, int] = {k: 0 for k in envs}
    for seed in seeds:
        for env_id, env in envs.items():
            run = episode(env, 1000 + seed)
            walls[env_id].append(run["wall_s"])
            steps[env_id] += run["steps"]
    rate = {k: steps[k] / sum(walls[k]) for k in envs}
    results["steps_per_s"] = rate
    results["v1_episode_wall_s_mean"] = float(np.mean(walls[V1]))
    lines += [
        "",
        "## Single-env speed (gains mode, paper robots, zero action, same run)",
        "",
        f"v1 {rate[V1]:.0f} steps/s, v0 {rate[V0]:.0f} steps/s: v1 / v0 = "
        f"{rate[V1] / rate[V0]:.2f}; v1 on the rigid plant {rate[RIGID]:.0f} steps/s "
        f"(/ v0 = {rate[RIGID] / rate[V0]:.2f}); one v1 episode "
        f"({steps[V1] // args.robots} steps) takes {np.mean(walls[V1]):.2f} s.",
    ]
    out = Path(args.out)
    out.mkdir(parents=True, exist_ok=True)
    write_text(out / "check_env_v1.md", "\n".join(lines) + "\n")
    write_json(out / "check_env_v1.json", results)
    print("\n".join(lines))
    print(f"wrote {out}/check_env_v1.md, check_env_v1.json")
    return 0


if __name__ == "__main__":
    sys.exit(main())
