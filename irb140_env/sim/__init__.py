"""Simulation layer: the closed loop on the MuJoCo plant, its log and metrics, and the
paper's scenarios. `CONTROLLERS`, `make_controller` and `make_reference` are the control
layer's (`control.factory`, `control.reference`), re-exported here."""

from ..control.factory import CONTROLLERS, make_controller
from ..control.reference import make_reference
from .log import SimulationLog
from .loop import DEFAULT_CONTROL_PERIOD_S, ClosedLoop, LoopConfig, Push
from .measurement import MeasurementConfig, SensorBank
from .metrics import Metrics, compute_metrics
from .runner import SimulationResult, simulate
from .scenarios import (
    SCENARIOS,
    SWEEP_VARIATIONS,
    Experiment,
    Scenario,
    make_scenario,
    run_experiment,
)

__all__ = [
    "CONTROLLERS",
    "DEFAULT_CONTROL_PERIOD_S",
    "SCENARIOS",
    "SWEEP_VARIATIONS",
    "ClosedLoop",
    "Experiment",
    "LoopConfig",
    "MeasurementConfig",
    "Metrics",
    "Push",
    "Scenario",
    "SensorBank",
    "SimulationLog",
    "SimulationResult",
    "compute_metrics",
    "make_controller",
    "make_reference",
    "make_scenario",
    "run_experiment",
    "simulate",
]
