"""Does a v1 agent use its observation history (`history_steps`)?

Evaluates each agent twice on the same evaluation robots: as trained, and with the
history frames replaced by copies of the newest (current) frame, which is exactly what
the agent sees at an episode's start (so the ablated input stays in the training
distribution), the rest of the observation unchanged. A large rise of the path error
means the policy relies on the history.

Every figure also goes to a JSON file (default results/agents/history_ablation.json,
written atomically, with the commit, machine and wall time), which
`scripts/render_results.py` renders into docs/training.md.

Run: python scripts/ablate_history.py pretrained:gains-v1 [more agents]
         [--presets paper industrial] [--episodes 50] [--seed 100000] [--laps 3]
         [--json FILE]
"""

from __future__ import annotations

import argparse
import sys
import time
from pathlib import Path
from typing import Any

import numpy as np

from irb140_agents.evaluation.loop import evaluate_policy, policy_env_id
from irb140_agents.policies import resolve_policy
from irb140_env.envs.episode import HISTORY_FRAME_SIZE
from irb140_env.files import write_json


class WithoutHistory:
    """`policy` seeing every history frame equal to the newest one."""

    def __init__(self, policy: Any) -> None:
        self.policy = policy
        self.name = f"{policy.name} (history removed)"
        self.env_kwargs = policy.env_kwargs
        self.config = policy.config
        self.frames = int(policy.env_kwargs.get("history_steps", 0))
        if self.frames < 2:
            raise ValueError(f"{policy.name}: history_steps {self.frames}; nothing to remove")

    def predict(self, observation, state=None, episode_start=None, deterministic=True):
        observation = np.array(observation, dtype=np.float32, copy=True)
        start = observation.shape[-1] - HISTORY_FRAME_SIZE * self.frames
        lead = observation.shape[:-1]
        frames = observation[..., start:].reshape(*lead, self.frames, HISTORY_FRAME_SIZE)
        frames[..., 1:, :] = frames[..., :1, :]
        observation[..., start:] = frames.reshape(*lead, -1)
        return self.policy.predict(observation, state, episode_start, deterministic)


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("agents", nargs="+", help="agent specs (pretrained:NAME or a path)")
    parser.add_argument("--presets", nargs="+", default=["paper", "industrial"])
    parser.add_argument("--episodes", type=int, default=50)
    parser.add_argument("--seed", type=int, default=100_000)
    parser.add_argument("--laps", type=int, default=3)
    parser.add_argument("--json", default="results/agents/history_ablation.json")
    args = parser.parse_args(argv)
    from irb140_agents.provenance import provenance

    began = time.perf_counter()
    seeds = range(args.seed, args.seed + args.episodes)
    rows = []
    print("| agent | preset | RMS [mm] with history | history removed | term. with / removed |")
    print("|---|---|---|---|---|")
    for spec in args.agents:
        policy = resolve_policy(spec)
        ablated = WithoutHistory(policy)
        for preset in args.presets:
            full, _ = evaluate_policy(policy, seeds, preset, laps=args.laps)
            cut, _ = evaluate_policy(ablated, seeds, preset, laps=args.laps)
            rows.append(
                {
                    "agent": spec,
                    "env_id": policy_env_id(policy, None),
                    "history_steps": ablated.frames,
                    "preset": preset,
                    "with_history": _summary(full),
                    "history_removed": _summary(cut),
                }
            )
            print(
                f"| {spec} | {preset} | {full['path_error_rms_mm_mean']:.2f} | "
                f"{cut['path_error_rms_mm_mean']:.2f} | "
                f"{full['termination_rate']:.0%} / {cut['termination_rate']:.0%} |",
                flush=True,
            )
    Path(args.json).parent.mkdir(parents=True, exist_ok=True)
    write_json(
        args.json,
        {
            "command": "python scripts/ablate_history.py "
            + " ".join(argv if argv is not None else sys.argv[1:]),
            "episodes": args.episodes,
            "seeds": [args.seed, args.seed + args.episodes - 1],
            "laps": args.laps,
            "rows": rows,
            "wall_time_s": round(time.perf_counter() - began, 1),
            "provenance": provenance(),
        },
    )
    print(f"wrote {args.json}")
    return 0


def _summary(evaluation: dict[str, Any]) -> dict[str, float]:
    """The figures of one evaluation the table shows."""
    keys = ("path_error_rms_mm_mean", "termination_rate", "path_speed_ratio_mean")
    return {key: float(evaluation[key]) for key in keys if key in evaluation}


if __name__ == "__main__":
    raise SystemExit(main())
