"""Simulation engine: N robots on the MuJoCo plant (drives, sensors, delay, torque and
speed limits) in a closed loop with a controller. `CONTROLLERS`, `make_controller` and
`make_reference` are the control layer's (`control.factory`, `control.reference`),
re-exported here. The paper's experiments on this engine (scenarios, a run's log, metrics
and plots) are `irb140_env.experiments`."""

from ..control.factory import CONTROLLERS, make_controller
from ..control.reference import make_reference
from .loop import DEFAULT_CONTROL_PERIOD_S, ClosedLoop, LoopConfig, Push
from .loop_controller import make_loop_controller
from .measurement import MeasurementConfig, SensorBank

__all__ = [
    "CONTROLLERS",
    "DEFAULT_CONTROL_PERIOD_S",
    "ClosedLoop",
    "LoopConfig",
    "MeasurementConfig",
    "Push",
    "SensorBank",
    "make_controller",
    "make_loop_controller",
    "make_reference",
]
