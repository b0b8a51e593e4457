"""The `irb140` subcommands this package registers (`commands`: train, evaluate, demo,
benchmark, sweep; `sweep`: the sweep's parser and handler).

Its modules are imported when first used (`import irb140_agents.cli.<module>`, or an
attribute of this package), not by the package itself: importing one module imports
none of the others, so that torch, Stable-Baselines3 and Ray stay out of `irb140 --help`
and of the numpy-only modules."""

import importlib

__all__ = [
    "commands",
    "sweep",
]


def __getattr__(name: str):
    if name in __all__:
        return importlib.import_module(f"{__name__}.{name}")
    raise AttributeError(f"module {__name__!r} has no attribute {name!r}")
