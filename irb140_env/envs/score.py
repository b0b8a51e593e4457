"""The benchmark's episode score, defined once: what the tuner minimises, what
`irb140 evaluate`, the agent report and the sweeps rank by.

    score = penalty_mm                                  if the episode terminated
          = min(penalty_mm, rms + penalty_mm · s / 0.01) otherwise,
    s = max(0, MIN_SPEED_RATIO − speed_ratio)

with rms the episode's RMS path error [mm], `penalty_mm` the env's termination bound
`path_error_limit_mm` (100 mm on v1: no finished episode's error exceeded it, so a lost
robot never scores better than a finished one), and speed_ratio the flange's progress
along the circle over the *plan's* progress in the same time (`speed_ratio`): every
1 % below `MIN_SPEED_RATIO` (0.99) costs `penalty_mm`, so that driving slower — by low
gains under an orbital law, which does not hold the clock, or by a slowed reference
(v1's `speed_scale`) — never buys accuracy. A robot slower than 0.98 of the plan scores
as a lost one.

The plan's progress is θ*(t0 + T) − θ*(t0) of the env's planned (unscaled) profile from
the start's plan time t0, not the lap's mean rate 2π T / period: a 3-lap episode ends
mid-lap, where the time-optimal profile's speed depends on where the episode started,
and the mean rate would then rank the same motion 0.988-0.992 by its start alone.

`torque_increment` is the chatter measure every table reports beside the score: the RMS
over the episode's steps and joints of the torque change from one control period to
the next, as a share of each joint's torque limit (0 for a constant torque; a torque
alternating between ±τ_max every step gives 2). Above `CHATTER_LIMIT` an episode is
flagged as chattering (a limit cycle the path error alone does not show).
"""

from __future__ import annotations

import math

import numpy as np

__all__ = [
    "MIN_SPEED_RATIO",
    "CHATTER_LIMIT",
    "SCORE_RULE",
    "episode_scores",
    "speed_ratio",
    "torque_increment",
]

MIN_SPEED_RATIO = 0.99
"""The slowest progress against the plan (speed/plan) an episode may drive unpenalised."""
CHATTER_LIMIT = 0.25
"""The RMS torque increment per control period (share of τ_max) above which an episode
is flagged as chattering: a smooth tracking torque along the lap changes by ~0.01-0.05
of τ_max a period (measured), a limit cycle at tens of Hz by several tenths."""
SCORE_RULE = (
    "mean over robots of the episode score [mm]: the RMS path error, plus {penalty_mm:g} "
    "mm for every 1 % of speed/plan (progress against the plan's own progress over the "
    "same time) below {min_speed_ratio:g}, capped at {penalty_mm:g} mm; a terminated "
    "episode scores {penalty_mm:g} mm (the env's termination bound path_error_limit_mm)"
)
"""The score's one-sentence statement, for reports (format with penalty_mm and
min_speed_ratio)."""


def episode_scores(
    rms_mm,
    terminated,
    speed_ratios=None,
    *,
    penalty_mm: float,
    min_speed_ratio: float = MIN_SPEED_RATIO,
) -> np.ndarray:
    """The scores [mm] of episodes (module docstring), shape (episodes,).

    Args:
        rms_mm: RMS path error of each episode [mm], (episodes,).
        terminated: whether each ended by termination, (episodes,) bool.
        speed_ratios: speed/plan of each episode, (episodes,) (None: all at the plan's
            speed, for reports that did not record it).
        penalty_mm: a terminated episode's score, > 0 [mm].
        min_speed_ratio: the speed rule's threshold.

    Raises:
        ValueError: arrays of different lengths, or a penalty that is not > 0.
    """
    if not (isinstance(penalty_mm, int | float) and math.isfinite(penalty_mm) and penalty_mm > 0):
        raise ValueError(f"penalty_mm must be a finite number > 0, got {penalty_mm!r}")
    rms = np.atleast_1d(np.asarray(rms_mm, dtype=float))
    ended = np.atleast_1d(np.asarray(terminated, dtype=bool))
    speed = (
        np.ones_like(rms)
        if speed_ratios is None
        else np.atleast_1d(np.asarray(speed_ratios, dtype=float))
    )
    if not (rms.shape == ended.shape == speed.shape):
        raise ValueError(
            f"{rms.shape[0]} RMS values, {ended.shape[0]} termination flags and "
            f"{speed.shape[0]} speed ratios: one of each per episode"
        )
    shortfall = np.maximum(0.0, min_speed_ratio - speed)
    finished = np.minimum(float(penalty_mm), rms + penalty_mm * shortfall / 0.01)
    # A NaN RMS (a diverged state that did not terminate) counts as a lost robot.
    finished = np.where(np.isfinite(finished), finished, float(penalty_mm))
    return np.where(ended, float(penalty_mm), finished)


def speed_ratio(progress_rad: float, plan, theta0_rad: float, duration_s: float) -> float:
    """speed/plan of an episode: its progress along the path `progress_rad` [rad]
    (unwrapped) over the plan's own progress θ*(t0 + duration) − θ*(t0), t0 the plan's
    time at the start θ0 [rad]. `plan`: the env's planned `PathReference` (unscaled).
    1.0 for an episode of no duration."""
    if duration_s <= 0.0:
        return 1.0
    time0 = plan.time_at_theta(theta0_rad)
    planned = plan.theta_at(time0 + duration_s) - plan.theta_at(time0)
    return float(progress_rad / planned)


def torque_increment(torque_nm: np.ndarray, tau_max_nm: np.ndarray) -> float:
    """RMS over steps and joints of Δτ / τ_max between consecutive control periods
    (module docstring); torque_nm (steps, 3) [N m], tau_max_nm (3,) [N m]. 0 for fewer
    than two steps."""
    torque = np.asarray(torque_nm, dtype=float)
    if torque.shape[0] < 2:
        return 0.0
    change = np.diff(torque, axis=0) / np.asarray(tau_max_nm, dtype=float)
    return float(np.sqrt(np.mean(change**2)))
