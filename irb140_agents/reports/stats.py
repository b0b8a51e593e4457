"""The statistics of the agent report (`irb140_agents.reports.agent_report`): the IQM, the paired
bootstrap CI of the score ratio, the gap closed towards the oracle, and the bar's
thresholds (`BAR_RATIO`, `BAR_SPEED`)."""

from __future__ import annotations

import inspect
import warnings
from collections.abc import Sequence
from typing import Any

import numpy as np

__all__ = ["BAR_RATIO", "BAR_SPEED", "ratio_interval", "gap_closed"]

BAR_RATIO = 0.75
BAR_SPEED = 0.99
CONFIDENCE = 0.95
RESAMPLES = 10_000


# ------------------------------------------------------------------------ statistics
def _iqm(scores: np.ndarray) -> float:
    from ..sweeps.results import iqm_per_point

    return float(iqm_per_point(np.asarray(scores, dtype=float)[..., None])[0])


def _bootstrap_kwargs(seed: int) -> dict[str, Any]:
    from scipy import stats

    # scipy >= 1.15 names the generator `rng`, older ones `random_state`
    name = "rng" if "rng" in inspect.signature(stats.bootstrap).parameters else "random_state"
    return {name: np.random.default_rng(seed)}


def ratio_interval(
    candidate_mm: Sequence[float],
    reference_mm: Sequence[float],
    confidence: float = CONFIDENCE,
    resamples: int = RESAMPLES,
    seed: int = 0,
) -> dict[str, Any]:
    """mean(candidate) / mean(reference) over the same robots with a paired bootstrap CI
    (scipy's BCa, the robots resampled jointly; percentile where BCa is undefined).

    Raises:
        ValueError: lists of different lengths or shorter than 2, or a reference mean of 0.
    """
    from scipy import stats

    a = np.asarray(candidate_mm, dtype=float)
    b = np.asarray(reference_mm, dtype=float)
    if a.shape != b.shape or a.ndim != 1 or a.size < 2:
        raise ValueError(f"need two equally long lists of >= 2 robots, got {a.shape} and {b.shape}")
    if b.mean() <= 0:
        raise ValueError("the reference's mean score is 0: no ratio")
    ratio = float(a.mean() / b.mean())

    def statistic(x, y, axis=-1):
        return np.mean(x, axis=axis) / np.mean(y, axis=axis)

    method = "BCa"
    if np.ptp(a) == 0.0 and np.ptp(b) == 0.0:  # no spread: the interval is the point
        low = high = ratio
    else:
        for method in ("BCa", "percentile"):
            with warnings.catch_warnings():
                warnings.simplefilter("ignore")  # DegenerateDataWarning: BCa gives nan
                result = stats.bootstrap(
                    (a, b),
                    statistic,
                    paired=True,
                    vectorized=True,
                    confidence_level=confidence,
                    n_resamples=resamples,
                    method=method,
                    **_bootstrap_kwargs(seed),
                )
            low = float(result.confidence_interval.low)
            high = float(result.confidence_interval.high)
            if np.isfinite(low) and np.isfinite(high):
                break
    return {
        "ratio": ratio,
        "ci_low": low,
        "ci_high": high,
        "confidence": confidence,
        "method": f"scipy.stats.bootstrap paired {method}, {resamples} resamples, seed {seed}",
    }


def gap_closed(score_mm: float, baseline_mm: float, oracle_mm: float | None) -> float | None:
    """(baseline − score) / (baseline − oracle) of mean scores: 0 at the best baseline, 1
    at the oracle; None without an oracle or a gap."""
    if oracle_mm is None or baseline_mm <= oracle_mm:
        return None
    return (baseline_mm - score_mm) / (baseline_mm - oracle_mm)
