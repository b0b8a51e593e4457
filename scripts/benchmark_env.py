"""Env steps per second of IRB140/CircleTracking-v0, against Gymnasium's Reacher-v5 and
against the raw physics of the same plant, all measured in this run on one core.

- Reacher-v5: Gymnasium's MuJoCo reference env (frame_skip 2), random actions.
- raw ceiling: `mujoco.mj_step(model, data, nstep=frame_skip)` on our plant's model,
  frame_skip = control period / physics step (4), no controller, no Python env code.
- ours: random actions in each action mode, through the Gymnasium API (reset when done).

Run: python scripts/benchmark_env.py [--steps N]
"""

from __future__ import annotations

import argparse
import os
import time

import gymnasium as gym
import mujoco

import irb140_env  # noqa: F401  (registers the ids)


def steps_per_second(env: gym.Env, steps: int, seed: int = 0) -> float:
    env.reset(seed=seed)
    env.action_space.seed(seed)
    actions = [env.action_space.sample() for _ in range(256)]
    start = time.perf_counter()
    for k in range(steps):
        _, _, terminated, truncated, _ = env.step(actions[k % 256])
        if terminated or truncated:
            env.reset()
    return steps / (time.perf_counter() - start)


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--steps", type=int, default=20000)
    args = parser.parse_args()
    if hasattr(os, "sched_setaffinity"):
        os.sched_setaffinity(0, {sorted(os.sched_getaffinity(0))[0]})  # one core
    reacher = steps_per_second(gym.make("Reacher-v5"), args.steps)

    ours = gym.make("IRB140/CircleTracking-v0").unwrapped
    model, data = ours.loop.model, ours.loop.data
    frame_skip = ours.loop.config.substeps
    start = time.perf_counter()
    for _ in range(args.steps):
        mujoco.mj_step(model, data, nstep=frame_skip)
    raw = args.steps / (time.perf_counter() - start)

    print(f"{'env':<44} {'steps/s':>9} {'vs Reacher-v5':>14} {'vs raw mj_step':>15}")
    print(f"{'Reacher-v5 (Gymnasium reference)':<44} {reacher:9.0f} {1.0:13.2f}x {'':>15}")
    print(
        f"{f'raw mj_step(nstep={frame_skip}), our plant (RK4, 1 ms)':<44} {raw:9.0f} "
        f"{raw / reacher:13.2f}x {1.0:14.2f}x"
    )
    for mode in ("gains", "residual", "gains+residual"):
        for randomization in ("paper", "wide"):
            env = gym.make(
                "IRB140/CircleTracking-v0", action_mode=mode, randomization=randomization
            )
            rate = steps_per_second(env, args.steps)
            label = f"IRB140/CircleTracking-v0 {mode}, {randomization}"
            print(f"{label:<44} {rate:9.0f} {rate / reacher:13.2f}x {rate / raw:14.2f}x")


if __name__ == "__main__":
    main()
