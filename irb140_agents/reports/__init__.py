"""The agent report of `scripts/agent_report.py` (`agent_report`: its inputs, statistics,
tables and build) and the tables of `docs/bar.md` (`bar_tables`).

Its modules are imported when first used (`import irb140_agents.reports.<module>`, or an
attribute of this package), not by the package itself: importing one module imports
none of the others, so that torch, Stable-Baselines3 and Ray stay out of `irb140 --help`
and of the numpy-only modules."""

import importlib

__all__ = [
    "agent_report",
    "bar_tables",
    "build",
    "inputs",
    "stats",
    "tables",
]


def __getattr__(name: str):
    if name in __all__:
        return importlib.import_module(f"{__name__}.{name}")
    raise AttributeError(f"module {__name__!r} has no attribute {name!r}")
