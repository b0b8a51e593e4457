"""Control layer: PD+ (eq. 11), computed torque, and the orbital re-design (eqs. 14-16)
behind one `Controller` interface, with M̂, Ĉ, Ĝ from a MuJoCo model of the nominal arm."""

from .base import PAPER_KD, PAPER_KP, Controller, check_gains
from .estimator import ModelEstimator
from .friction import (
    FRICTION_MODELS,
    CoulombViscous,
    FrictionCompensation,
    SimulatorFriction,
    make_friction,
)
from .laws import ComputedTorqueLaw, PDPlusLaw, TrackingLaw
from .orbital import OrbitalRedesign, orbital
from .reference import PathReference, ReferenceState
from .saturation import TorqueLimiter
from .tracking import LawController, TrackingController, computed_torque, pd_plus

__all__ = [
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
    "check_gains",
    "computed_torque",
    "make_friction",
    "orbital",
    "pd_plus",
]
