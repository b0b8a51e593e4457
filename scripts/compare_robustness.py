"""Compare an agent's robustness alternatives on validation robots: the agent as it is,
the agent under the safety layer (`irb140_agents.shield`), and any other candidate
agents (e.g. the median seed of a wider-randomisation sweep), each against the base
controller they share, by the version's one score.

Robots, all disjoint from training (reset seeds 0-), tuning (0-), periodic evaluation
(10000-10099) and the evaluation robots (100000-); the held-out preset is never run:

- the layer's envelope is calibrated on the base controller alone, reset seeds
  20000-20029 of every training preset (`CALIBRATION_SEED`);
- the comparison runs on reset seeds 30000-30049 of every training preset
  (`VALIDATION_SEED`): each candidate with and without the layer, and the base.

A candidate wins over the agent where its mixture-weighted mean score is lower and the
95 % interval of that mixture-weighted difference (candidate − agent, paired on the same
robots, bootstrapped within each preset) lies below zero; otherwise the agent stays.

Run: python scripts/compare_robustness.py [--agent SPEC] [--candidate NAME=SPEC ...]
     [--episodes N] [--calibration-episodes N] [--margin M] [--hold-steps K] [--json FILE]
"""

from __future__ import annotations

import argparse
import json
import sys
import time
from pathlib import Path
from typing import Any

import numpy as np

CALIBRATION_SEED = 20_000
"""The first calibration robot (the base controller alone): 20000-20029."""
VALIDATION_SEED = 30_000
"""The first validation robot of the comparison: 30000-30049."""
MIXTURE = {"paper": 2.0, "wide": 1.0, "industrial": 1.0}
"""The training mixture of the v2 agents; its weights rank the candidates."""
RESAMPLES = 10_000


def _paired_interval(
    difference: np.ndarray, weights: np.ndarray, seed: int = 0
) -> tuple[float, float, float]:
    """(the mixture-weighted mean of `difference` (presets, robots), and its 95 %
    percentile interval by a bootstrap stratified by preset: each resample draws every
    preset's robots with replacement and weights the preset means by `weights`, as the
    mixture score does)."""
    weights = np.asarray(weights, dtype=float) / np.sum(weights)
    mean = float(weights @ difference.mean(axis=1))
    if np.allclose(difference, difference.flat[0]):
        return mean, mean, mean
    rng = np.random.default_rng(seed)
    presets, robots = difference.shape
    draws = rng.integers(robots, size=(RESAMPLES, presets, robots))
    resampled = np.take_along_axis(difference[None], draws, axis=2).mean(axis=2) @ weights
    low, high = np.percentile(resampled, [2.5, 97.5])
    return mean, float(low), float(high)


def _setup(policy: Any) -> dict[str, Any]:
    """The env arguments that make two policies comparable: all but the training robots
    (`randomization`), which the comparison replaces with each preset's."""
    return {k: v for k, v in policy.env_kwargs.items() if k != "randomization"}


def compare(
    agent_spec: str,
    candidates: dict[str, str],
    *,
    episodes: int = 50,
    calibration_episodes: int = 30,
    laps: int = 3,
    margin: float = 1.0,
    hold_steps: int = 25,
    log=print,
) -> dict[str, Any]:
    """The comparison's report (the JSON)."""
    from irb140_agents.baselines.analytic import ConstantPolicy
    from irb140_agents.evaluation.loop import env_score, evaluate_policy, make_env, policy_env_id
    from irb140_agents.policies import resolve_policy
    from irb140_agents.provenance import provenance
    from irb140_agents.shield import ShieldedPolicy, calibrate_envelope

    started = time.perf_counter()
    agent = resolve_policy(agent_spec)
    env_id = policy_env_id(agent)
    action_size = make_env({**agent.env_kwargs, "laps": 1}, env_id=env_id).action_space.shape[0]
    base_name = f"base ({agent.env_kwargs.get('base_controller', 'the env default')} alone)"
    base = ConstantPolicy(base_name, np.zeros(action_size), agent.env_kwargs, env_id)
    calibration = list(range(CALIBRATION_SEED, CALIBRATION_SEED + calibration_episodes))
    envelope = calibrate_envelope(
        base, calibration, list(MIXTURE), env_id=env_id, laps=laps, margin=margin,
        hold_steps=hold_steps,
    )  # fmt: skip
    log(f"envelope: |y| <= {np.round(envelope.sync_error_rad, 5).tolist()} rad")
    score = env_score(agent.env_kwargs, env_id)
    seeds = list(range(VALIDATION_SEED, VALIDATION_SEED + episodes))
    policies: dict[str, Any] = {base_name: base, agent_spec: agent}
    for name, spec in candidates.items():
        policy = resolve_policy(spec)
        if policy_env_id(policy) != env_id or _setup(policy) != _setup(agent):
            raise ValueError(
                f"candidate {name} ({spec}) runs on another env or base than {agent_spec}; "
                "the comparison needs the same base controller and env"
            )
        policies[name] = policy
    for name in [n for n in policies if n != base_name]:
        policies[f"{name}+shield"] = ShieldedPolicy(policies[name], envelope)
    weights = np.array(list(MIXTURE.values()), dtype=float)
    rows, per_robot = [], {}
    for name, policy in policies.items():
        scores, terminations, shielded, all_scores = {}, {}, {}, []
        for preset in MIXTURE:
            summary, _ = evaluate_policy(policy, seeds, preset, laps=laps, env_id=env_id)
            robot_scores = score.of(summary)
            all_scores.append(robot_scores)
            scores[preset] = float(robot_scores.mean())
            terminations[preset] = summary["termination_rate"]
            if isinstance(policy, ShieldedPolicy):
                shielded[preset] = round(policy.shielded_share, 6)
                policy.robot_steps = policy.shielded_steps = 0
        per_robot[name] = np.array(all_scores)  # (presets, robots)
        mixture_score = float(np.dot(weights, list(scores.values())) / weights.sum())
        rows.append(
            {
                "policy": name,
                "score_mm": scores,
                "mixture_score_mm": mixture_score,
                "termination_rate": terminations,
                **({"shielded_share": shielded} if shielded else {}),
            }
        )
        log(
            f"{name}: mixture {mixture_score:.3f} mm ("
            + ", ".join(f"{p} {s:.3f}" for p, s in scores.items())
            + (f"; base in control {shielded}" if shielded else "")
            + ")"
        )
    for row in rows:
        difference = per_robot[row["policy"]] - per_robot[agent_spec]
        mean, low, high = _paired_interval(difference, weights)
        row["difference_to_agent_mm"] = {"mean": mean, "ci95": [low, high]}
    agent_row = next(r for r in rows if r["policy"] == agent_spec)
    candidates_rows = [r for r in rows if r["policy"] not in (base_name, agent_spec)]
    winners = [
        r
        for r in candidates_rows
        if r["mixture_score_mm"] < agent_row["mixture_score_mm"]
        and r["difference_to_agent_mm"]["ci95"][1] < 0
    ]
    chosen = min(winners, key=lambda r: r["mixture_score_mm"])["policy"] if winners else agent_spec
    return {
        "env_id": env_id,
        "agent": agent_spec,
        "candidates": candidates,
        "calibration_seeds": [calibration[0], calibration[-1]],
        "validation_seeds": [seeds[0], seeds[-1]],
        "presets": list(MIXTURE),
        "mixture": MIXTURE,
        "laps": laps,
        "envelope": envelope.to_dict(),
        "score_rule": score.statement(),
        "rule": (
            "a candidate wins where its mixture score is below the agent's and the 95 % "
            "interval of that mixture-weighted difference, paired on the same robots and "
            "bootstrapped within each preset, lies below 0"
        ),
        "results": rows,
        "chosen": chosen,
        "wall_time_s": round(time.perf_counter() - started, 1),
        "provenance": provenance(),
    }


def _candidate(text: str) -> tuple[str, str]:
    name, sep, spec = text.partition("=")
    if not sep or not name or not spec:
        raise argparse.ArgumentTypeError(f"--candidate {text!r}: need NAME=SPEC")
    return name, spec


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--agent", default="pretrained:gains-residual-v2", metavar="SPEC")
    parser.add_argument(
        "--candidate", type=_candidate, action="append", default=[], metavar="NAME=SPEC"
    )
    parser.add_argument("--episodes", type=int, default=50, help="validation robots a preset")
    parser.add_argument(
        "--calibration-episodes", type=int, default=30, help="calibration robots a preset"
    )
    parser.add_argument("--margin", type=float, default=1.0, help="envelope x base's peak")
    parser.add_argument("--hold-steps", type=int, default=25, help="control periods")
    parser.add_argument("--json", default=None, metavar="FILE", help="write the report")
    args = parser.parse_args(argv)
    if not 1 <= args.episodes <= 10_000:
        parser.error(f"--episodes {args.episodes}: need 1-10000 (seeds 30000-39999)")
    if not 1 <= args.calibration_episodes <= 10_000:
        parser.error(
            f"--calibration-episodes {args.calibration_episodes}: need 1-10000 (seeds 20000-29999)"
        )
    try:
        report = compare(
            args.agent, dict(args.candidate), episodes=args.episodes,
            calibration_episodes=args.calibration_episodes, margin=args.margin,
            hold_steps=args.hold_steps,
        )  # fmt: skip
    except ValueError as error:
        parser.error(str(error))
    print(f"chosen: {report['chosen']} ({report['wall_time_s']:.0f} s)")
    if args.json:
        from irb140_env.files import write_text

        Path(args.json).parent.mkdir(parents=True, exist_ok=True)
        write_text(args.json, json.dumps(report, indent=1) + "\n")
    return 0


if __name__ == "__main__":
    sys.exit(main())
