"""The plan at a fraction of its path speed: v1's `speed_scale`, the reference a base
controller follows when it is told to drive slower than planned."""

from __future__ import annotations

import numpy as np

from ..control.reference import RESAMPLE_KNOTS
from ..planning.profiles import SampledProfile, VelocityProfile

__all__ = ["scaled_profile"]


def scaled_profile(profile: VelocityProfile, scale: float) -> SampledProfile:
    """θ̇ = scale · h(θ) along the same path: the same knots (a profile that is not a
    `SampledProfile`, the Bezier one, sampled on `RESAMPLE_KNOTS` knots as
    `PathReference` samples it), every speed times `scale` > 0, so the lap takes
    period / scale and the path acceleration θ̈ = h′h scales by scale².

    Raises:
        ValueError: scale not a finite number > 0.
    """
    if not (np.isfinite(scale) and scale > 0):
        raise ValueError(f"scale must be a finite number > 0, got {scale!r}")
    if isinstance(profile, SampledProfile):
        theta, speed = profile.grid_theta, profile.speed_knots
    else:
        theta = np.linspace(-np.pi, np.pi, RESAMPLE_KNOTS + 1)
        speed = np.asarray(profile.speed(theta), dtype=float)
        speed[-1] = speed[0]
    name = f"{profile.name} x{scale:g}"
    return SampledProfile(profile.joint_path, theta, speed * scale, name=name)
