"""Evaluating policies: the evaluation loop on seeded robots (`loop`), `irb140 evaluate`
(`evaluate`, `explain`), `irb140 benchmark` (`benchmark`) and `irb140 demo` (`demo`).

Its modules are imported when first used (`import irb140_agents.evaluation.<module>`, or an
attribute of this package), not by the package itself: importing one module imports
none of the others, so that torch, Stable-Baselines3 and Ray stay out of `irb140 --help`
and of the numpy-only modules."""

import importlib

__all__ = [
    "benchmark",
    "demo",
    "evaluate",
    "explain",
    "loop",
]


def __getattr__(name: str):
    if name in __all__:
        return importlib.import_module(f"{__name__}.{name}")
    raise AttributeError(f"module {__name__!r} has no attribute {name!r}")
