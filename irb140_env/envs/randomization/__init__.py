"""Domain randomisation of the simulated robot: the ranges (`ranges`), each version's
named presets (`presets`) and mixtures of presets, the form an env takes (`mixture`)."""

from .mixture import RandomizationMixture, make_randomization, preset_names
from .presets import (
    EVALUATION_ONLY_PRESETS,
    PRESETS,
    PRESETS_V1,
    PRESETS_V2,
    VELOCITY_FILTER_HZ_V2,
)
from .ranges import DRAWS_V0, DRAWS_V1, Randomization

__all__ = [
    "DRAWS_V0",
    "DRAWS_V1",
    "EVALUATION_ONLY_PRESETS",
    "PRESETS",
    "PRESETS_V1",
    "PRESETS_V2",
    "VELOCITY_FILTER_HZ_V2",
    "Randomization",
    "RandomizationMixture",
    "make_randomization",
    "preset_names",
]
