"""Sweeps on Ray Tune (`irb140 sweep`): the sweep (`sweep`), its specification (`config`), its
trials (`trial`, `records`), Ray (`ray_connect`), a resumed sweep's state (`state`), a full
disk (`disk`) and the results table (`results`).

Its modules are imported when first used (`import irb140_agents.sweeps.<module>`, or an
attribute of this package), not by the package itself: importing one module imports
none of the others, so that torch, Stable-Baselines3 and Ray stay out of `irb140 --help`
and of the numpy-only modules."""

import importlib

__all__ = [
    "config",
    "disk",
    "ray_connect",
    "records",
    "results",
    "state",
    "sweep",
    "trial",
]


def __getattr__(name: str):
    if name in __all__:
        return importlib.import_module(f"{__name__}.{name}")
    raise AttributeError(f"module {__name__!r} has no attribute {name!r}")
