"""The analytic baselines (`analytic`) and their tuning: the tuned files (`tuned_store`), the
tuner (`tuning` and its `tuning_*` parts) and the table of tunings (`tuning_table`).

Its modules are imported when first used (`import irb140_agents.baselines.<module>`, or an
attribute of this package), not by the package itself: importing one module imports
none of the others, so that torch, Stable-Baselines3 and Ray stay out of `irb140 --help`
and of the numpy-only modules."""

import importlib

__all__ = [
    "analytic",
    "tuned_store",
    "tuning",
    "tuning_cmaes",
    "tuning_objective",
    "tuning_result",
    "tuning_space",
    "tuning_table",
]


def __getattr__(name: str):
    if name in __all__:
        return importlib.import_module(f"{__name__}.{name}")
    raise AttributeError(f"module {__name__!r} has no attribute {name!r}")
