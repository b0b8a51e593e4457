"""The tuner's objective (`irb140_agents.baselines.tuning`): the training robots' seeds, kept below
the evaluation robots (`training_seeds`), and a candidate's score over its episodes, the
benchmark's score (`penalized_mean_rms`, `episode_score`)."""

from __future__ import annotations

from typing import Any

import numpy as np

from irb140_env.envs.score import (
    MIN_SPEED_RATIO,
    SCORE_V1,
    ScoreRule,
    episode_scores,
)

__all__ = ["EVALUATION_SEED_START", "training_seeds", "episode_score", "penalized_mean_rms"]


EVALUATION_SEED_START = 100_000
"""The first evaluation robot (`irb140 evaluate`'s default seed); tuning stays below."""


def training_seeds(robots: int, first_seed: int = 0) -> list[int]:
    """The training robots' reset seeds, first_seed ... first_seed + robots - 1.

    Raises:
        ValueError: fewer than 1 robot, a negative seed, or a seed reaching the evaluation
            robots (>= EVALUATION_SEED_START).
    """
    if int(robots) != robots or robots < 1:
        raise ValueError(f"robots must be an integer >= 1, got {robots!r}")
    if int(first_seed) != first_seed or first_seed < 0:
        raise ValueError(f"first_seed must be an integer >= 0, got {first_seed!r}")
    last = int(first_seed) + int(robots) - 1
    if last >= EVALUATION_SEED_START:
        raise ValueError(
            f"training seeds {first_seed}..{last} reach the evaluation robots "
            f"(seeds >= {EVALUATION_SEED_START})"
        )
    return list(range(int(first_seed), last + 1))


def episode_score(
    episode: Any,
    penalty_mm: float,
    min_speed_ratio: float = MIN_SPEED_RATIO,
    rule: ScoreRule = SCORE_V1,
) -> float:
    """One episode's objective [mm]: the benchmark's score (`irb140_env.envs.score`)."""
    return penalized_mean_rms([episode], penalty_mm, min_speed_ratio, rule)


def penalized_mean_rms(
    episodes: list,
    penalty_mm: float,
    min_speed_ratio: float = MIN_SPEED_RATIO,
    rule: ScoreRule = SCORE_V1,
) -> float:
    """Mean over episodes of the benchmark's score [mm] (`irb140_env.envs.score`, by
    `rule`: the env version's, `irb140_agents.env_versions.score_rule_for`)."""
    return float(
        np.mean(
            episode_scores(
                [e.path_error_rms_mm for e in episodes],
                [e.terminated for e in episodes],
                [getattr(e, "path_speed_ratio", 1.0) for e in episodes],
                penalty_mm=penalty_mm,
                min_speed_ratio=min_speed_ratio,
                torque_increments=[getattr(e, "torque_increment", np.nan) for e in episodes],
                rule=rule,
            )
        )
    )
