"""Control layer: PD+ (eq. 11), computed torque, and the orbital re-design (eqs. 14-16)
behind one `Controller` interface, with M̂, Ĉ, Ĝ from a MuJoCo model of the nominal arm;
the named controllers (`make_controller`) and the paper's circle reference
(`make_reference`)."""

from .base import DEFAULT_CONTROL_PERIOD_S, PAPER_KD, PAPER_KP, Controller, check_gains
from .estimator import ModelEstimator
from .factory import CONTROLLER_OPTIONS, CONTROLLERS, check_controller, make_controller
from .friction import (
    FRICTION_MODELS,
    CoulombViscous,
    FrictionCompensation,
    SimulatorFriction,
    make_friction,
)
from .laws import ComputedTorqueLaw, PDPlusLaw, TrackingLaw
from .orbital import OrbitalRedesign, orbital
from .reference import PathReference, ReferenceState, make_reference
from .saturation import TorqueLimiter
from .tracking import LawController, TrackingController, computed_torque, pd_plus

__all__ = [
    "CONTROLLERS",
    "CONTROLLER_OPTIONS",
    "DEFAULT_CONTROL_PERIOD_S",
    "FRICTION_MODELS",
    "PAPER_KD",
    "PAPER_KP",
    "ComputedTorqueLaw",
    "Controller",
    "CoulombViscous",
    "FrictionCompensation",
    "LawController",
    "ModelEstimator",
    "OrbitalRedesign",
    "PDPlusLaw",
    "PathReference",
    "ReferenceState",
    "SimulatorFriction",
    "TorqueLimiter",
    "TrackingController",
    "TrackingLaw",
    "check_controller",
    "check_gains",
    "computed_torque",
    "make_controller",
    "make_friction",
    "make_reference",
    "orbital",
    "pd_plus",
]
