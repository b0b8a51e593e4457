"""Soak test of the env: random actions over random presets, modes, controllers and seeds,
on CircleTracking-v0, v1 and/or v2 (`--version`, default all).

Checks that no step raises, that observations and rewards are always finite, that v1's
and v2's rewards stay within their documented bounds ([0, 1], the terminating step
[-termination_penalty, 1]), and that every episode that ends says why (a termination
with a reason, or the TimeLimit's truncation). Exits non-zero on any violation.

The counts go to a JSON file (`--json`, written atomically with the commit, machine and
wall time), which `scripts/render_results.py` renders into docs/benchmark.md.

Run: python scripts/soak_env.py [--steps 100000] [--seed 0] [--version {0,1,2,all}]
    [--json FILE]
"""

from __future__ import annotations

import argparse
import collections
import sys
import time
from pathlib import Path

import numpy as np
from gymnasium.wrappers import TimeLimit

from irb140_env.envs import (
    ACTION_MODES,
    BASE_CONTROLLERS,
    PRESETS,
    PRESETS_V1,
    PRESETS_V2,
    CircleTrackingEnv,
    CircleTrackingEnvV1,
    CircleTrackingEnvV2,
)
from irb140_env.files import write_json

CLASSES = {0: CircleTrackingEnv, 1: CircleTrackingEnvV1, 2: CircleTrackingEnvV2}
VERSION_PRESETS = {0: tuple(PRESETS), 1: tuple(PRESETS_V1), 2: tuple(PRESETS_V2)}


def make_env(version: int, **kwargs) -> TimeLimit:
    """The env with the TimeLimit that gym.make would give it (its own episode length)."""
    env = CLASSES[version](**kwargs)
    return TimeLimit(env, env.max_steps)


def reward_problem(env, reward: float, terminated: bool) -> str | None:
    """v1's and v2's documented bounds; None when the reward keeps them (v0 has none)."""
    if env.unwrapped.version == 0:
        return None
    low = -env.unwrapped.termination_penalty if terminated else 0.0
    if not low <= reward <= 1.0:
        return f"reward {reward!r} outside [{low:g}, 1]"
    return None


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--steps", type=int, default=100_000)
    parser.add_argument("--seed", type=int, default=0)
    parser.add_argument("--version", choices=("0", "1", "2", "all"), default="all")
    parser.add_argument(
        "--episode-steps",
        type=int,
        default=2000,
        help="steps before switching to another configuration",
    )
    parser.add_argument("--json", help="write the counts here (e.g. results/benchmark/soak.json)")
    args = parser.parse_args(argv)
    versions = tuple(CLASSES) if args.version == "all" else (int(args.version),)
    rng = np.random.default_rng(args.seed)
    envs: dict[tuple, TimeLimit] = {}
    reasons: collections.Counter = collections.Counter()
    problems: list[str] = []
    episodes = steps = 0
    start = time.perf_counter()
    while steps < args.steps:
        version = int(rng.choice(versions))
        key = (
            version,
            str(rng.choice(VERSION_PRESETS[version])),
            str(rng.choice(ACTION_MODES)),
            str(rng.choice(BASE_CONTROLLERS)),
            str(rng.choice(["orbit", "perturbed"])),
        )
        if key not in envs:
            envs[key] = make_env(
                version,
                randomization=key[1],
                action_mode=key[2],
                base_controller=key[3],
                init=key[4],
                init_error_rad=0.05,
            )
        env = envs[key]
        env.action_space.seed(int(rng.integers(2**31)))
        obs, _ = env.reset(seed=int(rng.integers(2**31)))
        episodes += 1
        for _ in range(args.episode_steps):
            # Mostly uniform actions, sometimes saturated ones to provoke divergence.
            action = env.action_space.sample()
            if rng.random() < 0.2:
                action = np.sign(action).astype(np.float32)
            try:
                obs, reward, terminated, truncated, info = env.step(action)
            except Exception as error:  # noqa: BLE001 - the soak reports every failure
                problems.append(f"{key}: step raised {error!r}")
                break
            steps += 1
            if not (np.isfinite(obs).all() and np.isfinite(reward)):
                problems.append(f"{key}: non-finite observation or reward at step {steps}")
            bound = reward_problem(env, reward, terminated)
            if bound:
                problems.append(f"{key}: {bound} at step {steps}")
            if terminated:
                reason = info.get("termination_reason")
                if not reason:
                    problems.append(f"{key}: termination without a reason")
                reasons[(version, str(reason).split(":")[0])] += 1
                break
            if truncated:
                reasons[(version, "truncated (laps done)")] += 1
                break
        else:
            if args.episode_steps >= env.unwrapped.max_steps:
                problems.append(f"{key}: episode neither terminated nor truncated")
            reasons[(version, "cut by --episode-steps")] += 1
    elapsed = time.perf_counter() - start
    print(
        f"{steps} steps, {episodes} episodes, {len(envs)} configurations in {elapsed:.0f} s "
        f"({steps / elapsed:.0f} steps/s)"
    )
    for (version, reason), count in sorted(reasons.items()):
        print(f"  v{version} episodes ended by {reason}: {count}")
    for problem in problems[:20]:
        print("PROBLEM:", problem)
    print("OK" if not problems else f"{len(problems)} problems")
    if args.json:
        from irb140_agents.provenance import provenance

        Path(args.json).parent.mkdir(parents=True, exist_ok=True)
        write_json(
            args.json,
            {
                "command": "python scripts/soak_env.py "
                + " ".join(argv if argv is not None else sys.argv[1:]),
                "versions": list(versions),
                "seed": args.seed,
                "steps": steps,
                "episodes": episodes,
                "configurations": len(envs),
                "ended_by": [
                    {"version": version, "reason": reason, "episodes": count}
                    for (version, reason), count in sorted(reasons.items())
                ],
                "problems": problems,
                "wall_time_s": round(elapsed, 1),
                "provenance": provenance(),
            },
        )
        print(f"wrote {args.json}")
    return 1 if problems else 0


if __name__ == "__main__":
    sys.exit(main())
