"""Robot layer: parameters, kinematics, MuJoCo model and rigid-body dynamics of the IRB 140."""

from .dynamics import Dynamics
from .kinematics import (
    dh_frames,
    forward_kinematics,
    inverse_kinematics,
    jacobian,
    jacobian_derivative,
    wrist_center,
)
from .model import apply_params, build_model
from .params import ASSUMPTIONS, FACTS, LinkInertial, Payload, RobotParams

__all__ = [
    "ASSUMPTIONS",
    "FACTS",
    "Dynamics",
    "LinkInertial",
    "Payload",
    "RobotParams",
    "apply_params",
    "build_model",
    "dh_frames",
    "forward_kinematics",
    "inverse_kinematics",
    "jacobian",
    "jacobian_derivative",
    "wrist_center",
]
