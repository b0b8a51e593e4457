"""The files shipped inside the `irb140_agents` package, found through `importlib.resources`.

They install with the package (wheel or editable), so they are found the same way from a
clone, from `pip install .` and from a wheel:

| folder | files |
|---|---|
| `irb140_agents/configs/` | training configs, sweeps (`sweep_*.yaml`), best-fixed gains, |
|   | the tuned baselines (`baselines_v<N>.yaml`, `irb140_agents.baselines.tuning`), rl-zoo3's |
|   | `zoo_<algo>.yml` |
| `irb140_agents/pretrained/` | the shipped agents (`gains.zip`, `residual.zip`) and their |
|   | evaluations |

In a clone, the repository's `configs` is a link to `irb140_agents/configs`, so that
`--config configs/ppo_gains.yaml` and `--config ppo_gains` name the same file.

`EXTRAS` maps the optional modules to the extra of `pyproject.toml` that installs them
(`pip install irb140-env` alone is the env; `demo`, `train`, `sweep`, `zoo` by job):
`missing_extra` turns a missing one into a one-line error naming the install command.
"""

from __future__ import annotations

from collections.abc import Mapping
from importlib.resources import files
from pathlib import Path
from typing import Any

__all__ = [
    "shipped_folder",
    "shipped_file",
    "shipped_configs",
    "is_training_config",
    "shipped_sweeps",
    "config_path",
    "same_recipe",
    "shipped_config_for",
    "CONFIGS",
    "PRETRAINED",
    "EXTRAS",
    "EXTRA_INCLUDES",
    "install_hint",
    "extra_modules",
    "require_extra",
    "missing_extra",
]

CONFIGS = "configs"
PRETRAINED = "pretrained"
SWEEP_PREFIX = "sweep_"
TUNED_PREFIX = "baselines_v"
NOT_TRAINING = ("best_fixed_gains.yaml",)


def is_training_config(name: str) -> bool:
    """Whether the shipped file `name` is a training config (not a sweep, the
    best-fixed-gains grid search, a tuned-baselines file or an rl-zoo3 zoo_<algo>.yml)."""
    return (
        name.endswith(".yaml")
        and name not in NOT_TRAINING
        and not name.startswith((SWEEP_PREFIX, TUNED_PREFIX))
    )


def shipped_sweeps() -> list[str]:
    """Names (without `.yaml`) of the shipped sweeps (`irb140 sweep`), sorted."""
    folder = files("irb140_agents").joinpath(CONFIGS)
    return sorted(
        entry.name.removesuffix(".yaml")
        for entry in folder.iterdir()
        if entry.name.startswith(SWEEP_PREFIX) and entry.name.endswith(".yaml")
    )


def shipped_folder(folder: str) -> Path:
    """The path of the shipped folder `irb140_agents/<folder>`."""
    return Path(str(files("irb140_agents").joinpath(folder)))


def shipped_file(folder: str, name: str) -> Path:
    """The path of the shipped file `irb140_agents/<folder>/<name>` (it may not exist).

    The package is installed as files on disk (setuptools never zips it), so the
    resource is a real path that numpy, yaml and zipfile can open.
    """
    return Path(str(files("irb140_agents").joinpath(folder, name)))


def shipped_configs() -> list[str]:
    """Names (without `.yaml`) of the shipped training configs, sorted (not the sweeps,
    `sweep_*.yaml`, see `shipped_sweeps()`)."""
    folder = files("irb140_agents").joinpath(CONFIGS)
    names = [
        entry.name.removesuffix(".yaml")
        for entry in folder.iterdir()
        if is_training_config(entry.name)
    ]
    return sorted(names)


def same_recipe(config: Mapping[str, Any], other: Mapping[str, Any]) -> bool:
    """Whether two training configs (parsed YAML) are the same recipe: the same
    description (up to line breaks and spacing) and the same env arguments."""
    return config.get("description", "").split() == other.get("description", "").split() and (
        config.get("env_kwargs") == other.get("env_kwargs")
    )


def shipped_config_for(config: Mapping[str, Any]) -> str | None:
    """The name of the shipped training config that `config` (a run's `config.yaml`, parsed)
    was made from (`same_recipe`), or None."""
    import yaml

    for name in shipped_configs():
        shipped = yaml.safe_load(shipped_file(CONFIGS, f"{name}.yaml").read_text(encoding="utf-8"))
        if isinstance(shipped, dict) and same_recipe(shipped, config):
            return name
    return None


def config_path(spec: str | Path) -> Path:
    """A training config: an existing file, else a shipped config's name.

    `spec` is a path (`configs/ppo_gains.yaml`, `/abs/my.yaml`) or a shipped name
    (`ppo_gains` or `ppo_gains.yaml`, see `shipped_configs()`).

    Raises:
        ValueError: neither an existing file nor a shipped name; lists the shipped names.
    """
    path = Path(spec)
    if path.is_file():
        return path
    name = path.name if path.suffix in (".yaml", ".yml") else f"{path.name}.yaml"
    if len(path.parts) == 1 and name.removesuffix(".yaml") in shipped_configs():
        return shipped_file(CONFIGS, name)
    raise ValueError(
        f"config file not found: {spec} (a path, or a shipped config: "
        f"{', '.join(shipped_configs())})"
    )


# ----------------------------------------------------------------------------- extras
EXTRAS: dict[str, str] = {
    # demo: the shipped agents (SB3 models), the tuned baselines (YAML), progress bars
    "torch": "demo",
    "stable_baselines3": "demo",
    "sb3_contrib": "demo",
    "yaml": "demo",
    "tqdm": "demo",
    # train: TensorBoard, SB3's progress bar and monitor reader
    "tensorboard": "train",
    "rich": "train",
    "pandas": "train",
    # sweep: Ray Tune, Optuna and its CMA-ES sampler, rliable
    "ray": "sweep",
    "optuna": "sweep",
    "cmaes": "sweep",
    "rliable": "sweep",
    # zoo: rl-zoo3 and what its entry points import
    "rl_zoo3": "zoo",
    "requests": "zoo",
    "moviepy": "zoo",
}
"""Top-level module -> the extra of `pyproject.toml` that installs it (the smallest
one, where several do)."""
EXTRA_INCLUDES: dict[str, tuple[str, ...]] = {
    "demo": (),
    "train": ("demo",),
    "sweep": ("train",),
    "zoo": ("train",),
    "docs": ("train",),
}
"""The extras each extra installs too (`irb140-env[...]` in its requirements)."""
TORCH_FIRST = "pip install torch==2.13.0"
"""The CPU torch to install before any extra (every extra needs torch: a bare torch
requirement with no torch installed pulls a multi-gigabyte CUDA build)."""


def install_hint(extra: str) -> str:
    """The command line that installs `extra` (torch first)."""
    return f'{TORCH_FIRST} && pip install "irb140-env[{extra}]"'


def extra_modules(extra: str) -> list[str]:
    """The modules of `EXTRAS` that `extra` installs (those of its included extras too)."""
    extras, todo = set(), [extra]
    while todo:
        name = todo.pop()
        extras.add(name)
        todo += [e for e in EXTRA_INCLUDES[name] if e not in extras]
    return [module for module, owner in EXTRAS.items() if owner in extras]


def require_extra(extra: str) -> None:
    """Check, without importing them, that the modules of `extra` are installed.

    Raises:
        RuntimeError: one line naming the first missing module and the install command.
    """
    from importlib.util import find_spec

    for module in extra_modules(extra):
        if find_spec(module) is None:
            raise RuntimeError(
                f"the {extra!r} extra is not installed (no module named {module!r}): "
                f"{install_hint(extra)}"
            )


def missing_extra(error: ImportError) -> RuntimeError | None:
    """A one-line error for `error`, a missing module of an extra, naming the extra and
    how to install it; None if the module is no extra's (a broken install, not a missing
    extra: raise the original)."""
    name = (getattr(error, "name", None) or "").split(".")[0]
    extra = EXTRAS.get(name)
    if extra is None:
        return None
    return RuntimeError(
        f"the {extra!r} extra is not installed (no module named {name!r}): {install_hint(extra)}"
    )
