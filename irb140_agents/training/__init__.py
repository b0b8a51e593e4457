"""Training an agent (`irb140 train`): the training configuration (`config`, its schema, checks
and `TrainConfig`), the Stable-Baselines3 agents and vec envs (`factory`, `vec_env`), the run
(`train`: its callbacks, checkpoints, interrupts, run folder and telemetry) and rl-zoo3
(`zoo`).

Its modules are imported when first used (`import irb140_agents.training.<module>`, or an
attribute of this package), not by the package itself: importing one module imports
none of the others, so that torch, Stable-Baselines3 and Ray stay out of `irb140 --help`
and of the numpy-only modules."""

import importlib

__all__ = [
    "callbacks",
    "checkpoints",
    "config",
    "config_checks",
    "config_schema",
    "factory",
    "interrupts",
    "run_folder",
    "telemetry",
    "train",
    "train_config",
    "vec_env",
    "zoo",
]


def __getattr__(name: str):
    if name in __all__:
        return importlib.import_module(f"{__name__}.{name}")
    raise AttributeError(f"module {__name__!r} has no attribute {name!r}")
