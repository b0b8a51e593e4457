"""Planning layer: flange paths, the joint path Φ(θ), velocity profiles h(θ)."""

from .joint_path import JointPath
from .paths import Circle, ClosedPath
from .profiles import SampledProfile, VelocityProfile, velocity_bound, velocity_bound_profile

__all__ = [
    "Circle",
    "ClosedPath",
    "JointPath",
    "SampledProfile",
    "VelocityProfile",
    "velocity_bound",
    "velocity_bound_profile",
]
