"""Gymnasium environments (registered in `irb140_env/__init__.py`) and randomisation."""

from .circle_tracking import ACTION_MODES, BASE_CONTROLLERS, INITS, CircleTrackingEnv
from .circle_tracking_v1 import CircleTrackingEnvV1
from .circle_tracking_v2 import CircleTrackingEnvV2
from .randomization import (
    EVALUATION_ONLY_PRESETS,
    PRESETS,
    PRESETS_V1,
    PRESETS_V2,
    Randomization,
    make_randomization,
)

__all__ = [
    "ACTION_MODES",
    "BASE_CONTROLLERS",
    "INITS",
    "EVALUATION_ONLY_PRESETS",
    "PRESETS",
    "PRESETS_V1",
    "PRESETS_V2",
    "CircleTrackingEnv",
    "CircleTrackingEnvV1",
    "CircleTrackingEnvV2",
    "Randomization",
    "make_randomization",
]
