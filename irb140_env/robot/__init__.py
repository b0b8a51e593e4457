"""Robot layer: parameters, kinematics, MuJoCo model and rigid-body dynamics of the IRB 140."""

from .dynamics import Dynamics
from .inertials import LinkInertial, Payload
from .kinematics import (
    dh_frames,
    forward_kinematics,
    inverse_kinematics,
    jacobian,
    jacobian_derivative,
    wrist_center,
)
from .model import build_model
from .model_update import apply_params
from .nominal import ASSUMPTIONS, FACTS
from .params import RobotParams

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
