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

Score rules (`ScoreRule`). v1's rule (`SCORE_V1`, the default) stops at the above: the
torque increment is flagged, not charged. The next version's (`SCORE_V2`) charges it,
in the same form as the speed rule, before the same cap:

    finished score = min(penalty_mm, rms + penalty_mm · s / 0.01
                                         + penalty_mm · c / CHATTER_WIDTH_V2),
    c = max(0, torque_increment − CHATTER_LIMIT)

so every 0.01 of RMS torque increment above 0.25 costs 10 mm (on the 100 mm bound), and
an episode at 0.35 or above scores as a lost robot. Why a steep charge and these
constants (measured in docs/bar.md): every controller that tracks smoothly lies below
0.25 (oracle 0.05, spong-adaptive 0.06-0.09 and up to 0.22 in issue 22's independent
check, the agents 0.11-0.16 on the training presets), every chattering one above
(computed torque 0.45 on `industrial`, 40 % of its torque variance above 20 Hz; a 54 Hz
±200 N m limit cycle on one joint: RMS increment √2 · 200 · sin(π · 54 Hz · 4 ms)
≈ 178 N m a step, 0.26 of the whole measure on axis 2, 0.41 on axis 1). 10 mm per
0.01 is more than the gap between the best baseline and the oracle on any training
preset (0.7-5.8 mm), so no accuracy a controller could gain is worth chattering for; and
a limit cycle of axis 1 or computed torque's 0.45 scores as lost. A charge rather than a
bound (episode counted failed above the limit): the tuner sees a continuous objective
instead of a 100 mm cliff at 0.25, and a controller at 0.251 is not ranked with a
diverged one.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

__all__ = [
    "MIN_SPEED_RATIO",
    "CHATTER_LIMIT",
    "CHATTER_WIDTH_V2",
    "SCORE_RULE",
    "ScoreRule",
    "SCORE_V1",
    "SCORE_V2",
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
CHATTER_WIDTH_V2 = 0.10
"""The torque increment above `CHATTER_LIMIT` at which v2's chatter charge reaches a lost
robot's score (10 mm per 0.01 on a 100 mm bound; module docstring)."""


@dataclass(frozen=True)
class ScoreRule:
    """Which charges an episode's score carries beyond the RMS error and the speed rule.

    Attributes:
        chatter_limit: the torque increment charged above (share of τ_max), or None for
            no chatter charge (v1).
        chatter_width: the increment above the limit that costs `penalty_mm` (> 0).
    """

    chatter_limit: float | None = None
    chatter_width: float = CHATTER_WIDTH_V2

    def __post_init__(self) -> None:
        for name, value in (
            ("chatter_limit", self.chatter_limit),
            ("chatter_width", self.chatter_width),
        ):
            if name == "chatter_limit" and value is None:
                continue
            if isinstance(value, bool) or not (
                isinstance(value, int | float) and math.isfinite(value) and value > 0
            ):
                raise ValueError(f"{name} must be a finite number > 0, got {value!r}")

    @property
    def charges_chatter(self) -> bool:
        return self.chatter_limit is not None

    def statement(self, penalty_mm: float, min_speed_ratio: float = MIN_SPEED_RATIO) -> str:
        """The rule in one sentence (`SCORE_RULE`, plus the chatter charge if any)."""
        text = SCORE_RULE.format(penalty_mm=penalty_mm, min_speed_ratio=min_speed_ratio)
        if not self.charges_chatter:
            return text
        per_hundredth = penalty_mm * 0.01 / self.chatter_width
        return (
            f"{text}; plus {per_hundredth:g} mm for every 0.01 of RMS torque increment per "
            f"control period (share of tau_max) above {self.chatter_limit:g}, within the "
            "same cap"
        )


SCORE_V1 = ScoreRule()
"""CircleTracking-v1's score: chatter flagged, not charged."""
SCORE_V2 = ScoreRule(chatter_limit=CHATTER_LIMIT, chatter_width=CHATTER_WIDTH_V2)
"""The next version's score: 10 mm per 0.01 of torque increment above 0.25 (100 mm bound)."""


def episode_scores(
    rms_mm,
    terminated,
    speed_ratios=None,
    *,
    penalty_mm: float,
    min_speed_ratio: float = MIN_SPEED_RATIO,
    torque_increments=None,
    rule: ScoreRule = SCORE_V1,
) -> np.ndarray:
    """The scores [mm] of episodes (module docstring), shape (episodes,).

    Args:
        rms_mm: RMS path error of each episode [mm], (episodes,).
        terminated: whether each ended by termination, (episodes,) bool.
        speed_ratios: speed/plan of each episode, (episodes,) (None: all at the plan's
            speed, for reports that did not record it).
        penalty_mm: a terminated episode's score, > 0 [mm].
        min_speed_ratio: the speed rule's threshold.
        torque_increments: each episode's `torque_increment` (share of τ_max),
            (episodes,); needed when `rule` charges chatter (a NaN scores as lost),
            ignored otherwise.
        rule: `SCORE_V1` (default: no chatter charge) or `SCORE_V2`.

    Raises:
        ValueError: arrays of different lengths, a penalty that is not > 0, or a rule
            that charges chatter without torque_increments.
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
    if not isinstance(rule, ScoreRule):
        raise ValueError(f"rule must be a ScoreRule (SCORE_V1 or SCORE_V2), got {rule!r}")
    shortfall = np.maximum(0.0, min_speed_ratio - speed)
    charged = rms + penalty_mm * shortfall / 0.01
    if rule.charges_chatter:
        if torque_increments is None:
            raise ValueError("this score rule charges chatter: give torque_increments")
        increment = np.atleast_1d(np.asarray(torque_increments, dtype=float))
        if increment.shape != rms.shape:
            raise ValueError(
                f"{rms.shape[0]} RMS values and {increment.shape[0]} torque increments: "
                "one of each per episode"
            )
        excess = np.maximum(0.0, increment - rule.chatter_limit)
        charged = charged + penalty_mm * excess / rule.chatter_width  # NaN stays NaN: lost
    finished = np.minimum(float(penalty_mm), charged)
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
