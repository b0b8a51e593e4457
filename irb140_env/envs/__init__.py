"""Gymnasium environments (registered in `irb140_env/__init__.py`) and randomisation."""

from .circle_tracking import ACTION_MODES, BASE_CONTROLLERS, INITS, CircleTrackingEnv
from .randomization import PRESETS, Randomization, make_randomization

__all__ = [
    "ACTION_MODES",
    "BASE_CONTROLLERS",
    "INITS",
    "PRESETS",
    "CircleTrackingEnv",
    "Randomization",
    "make_randomization",
]
