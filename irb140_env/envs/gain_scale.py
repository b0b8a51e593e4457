"""The gain actions of `CircleTracking-v1`: an action a ∈ [-1, 1] -> a multiplier of the
base gain on a log scale over [low, high], with a = 0 exactly the base gain.

    m(a) = high ** a        for a >= 0   (1 ... high)
    m(a) = low ** (-a)      for a < 0    (low ... 1)

i.e. ln m is linear in a on each side of zero, continuous and increasing, with the
slope ln(high) above zero and −ln(low) below it. For a symmetric range (low = 1/high,
v0's scalar `gain_range`) it is v0's `gain_range ** a`. Why two slopes rather than one
log-linear map of [-1, 1] onto [ln low, ln high]: that map sends a = 0 to the geometric
centre √(low · high) (2× for (1/16, 64)), and the zero action of every variant must be
the base controller unchanged (the zero-action baselines are the base gains).
"""

from __future__ import annotations

import numpy as np

__all__ = ["DEFAULT_GAIN_RANGE_V1", "gain_multipliers", "gain_actions"]

DEFAULT_GAIN_RANGE_V1 = (1.0 / 16.0, 64.0)
"""(low, high) multipliers of v1's gain actions: the grid of `scripts/gain_limits.py`,
inside which every joint's best constant multiplier lies on the flexible plant with a
one-sample delay (1/8× ... 2×), with room on both sides."""


def gain_multipliers(actions: np.ndarray, low: float, high: float) -> np.ndarray:
    """Multipliers m(a) (same shape as `actions`, clipped actions in [-1, 1])."""
    actions = np.asarray(actions, dtype=float)
    return np.where(actions >= 0, high ** np.maximum(actions, 0), low ** -np.minimum(actions, 0))


def gain_actions(multipliers: np.ndarray, low: float, high: float) -> np.ndarray:
    """The inverse of `gain_multipliers`: the actions (same shape) whose multipliers are
    `multipliers` (> 0), clipped to [low, high] first; the action of a multiplier 1 is 0.

    Raises:
        ValueError: a multiplier that is not a finite number > 0.
    """
    m = np.asarray(multipliers, dtype=float)
    if not (np.isfinite(m).all() and (m > 0).all()):
        raise ValueError(f"multipliers must be finite numbers > 0, got {m.tolist()}")
    log_m = np.log(np.clip(m, low, high))
    up = log_m / np.log(high) if high > 1 else np.zeros_like(log_m)
    down = -log_m / np.log(low) if low < 1 else np.zeros_like(log_m)
    return np.where(log_m >= 0, up, down)
