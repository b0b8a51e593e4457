"""Planning layer: flange paths, the joint path Φ(θ), velocity profiles h(θ) and planners."""

from .bezier import BezierProfile, bezier_profile
from .design import PLAN_V1, PLAN_V2, PlanSpec
from .feasibility import FeasibilityReport, feasibility_report
from .joint_path import JointPath
from .paths import Circle, ClosedPath
from .planners import PLANNERS, plan
from .profiles import SampledProfile, VelocityProfile, velocity_bound, velocity_bound_profile
from .topp import (
    CONSTRAINTS,
    DEFAULT_TORQUE_MARGIN,
    MAX_SPEED_MARGIN,
    topp_on_grid,
    topp_profile,
)
from .transcription import transcription_profile

__all__ = [
    "CONSTRAINTS",
    "DEFAULT_TORQUE_MARGIN",
    "MAX_SPEED_MARGIN",
    "PLAN_V1",
    "PLAN_V2",
    "PLANNERS",
    "BezierProfile",
    "Circle",
    "ClosedPath",
    "FeasibilityReport",
    "JointPath",
    "PlanSpec",
    "SampledProfile",
    "VelocityProfile",
    "bezier_profile",
    "feasibility_report",
    "plan",
    "topp_on_grid",
    "topp_profile",
    "transcription_profile",
    "velocity_bound",
    "velocity_bound_profile",
]
