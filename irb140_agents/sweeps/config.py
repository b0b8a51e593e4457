"""Sweep specifications: one YAML file per sweep, `irb140_agents/configs/sweep_<name>.yaml` for
the shipped ones (`configs/` in a clone), validated on load.

A sweep names a training config, the changes every trial makes to it, what varies
between configurations (a grid, or a search space that Optuna samples), how many training
seeds each configuration gets, a budget in env steps, the resources of one trial and the
metric::

    description: two learning rates of the gain scheduler
    train_config: ppo_gains.yaml          # beside this file, else a path or shipped name
    overrides:                            # fixed for every trial; dotted paths
      n_envs: 2
      env_kwargs.laps: 1
    timesteps: 3000                       # env steps per trial
    seeds: 2                              # training seeds first_seed + 100 i, i < seeds
    first_seed: 0
    grid:                                 # every combination is one configuration
      hyperparameters.learning_rate: [0.0003, 0.001]
    # or, instead of grid:
    # search:
    #   num_samples: 8                    # configurations Optuna proposes
    #   seed: 0                           # Optuna's sampler seed
    #   space:
    #     hyperparameters.learning_rate: {loguniform: [1.0e-5, 1.0e-3]}
    #     hyperparameters.n_epochs: {randint: [5, 20]}      # 5 <= n < 20
    #     hyperparameters.gamma: {choice: [0.98, 0.99]}
    scheduler:                            # optional early stopping
      asha: {grace_period: 200000, reduction_factor: 3}     # env steps
    metric: score_mm_mean                 # from the periodic evaluation; lower is better
    resources: {cpu: 1, gpu: 0}           # of one trial
    max_failures: 2                       # retries of a failed trial

Neither `grid` nor `search` is a seed sweep: one configuration (the training config plus
the overrides) over `seeds` seeds. Training seeds are spaced by 100 so that the robots of
the `n_envs` training envs of different seeds (streams seed .. seed + n_envs - 1) never
coincide, and they stay below the periodic evaluation's robot seeds.

This module imports neither Ray, torch nor Stable-Baselines3.
"""

from __future__ import annotations

import copy
import hashlib
import itertools
import json
import math
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

from ..training.config import TrainConfig, load_config

__all__ = [
    "SweepSpec",
    "Variant",
    "load_sweep",
    "sweep_path",
    "apply_overrides",
    "variant_id",
    "METRICS",
    "DISTRIBUTIONS",
    "SEED_STRIDE",
]

METRICS = (
    "score_mm_mean",
    "path_error_rms_mm_mean",
    "path_error_max_mm_worst",
    "termination_rate",
    "torque_saturation_mean",
)
"""Periodic-evaluation columns a sweep can rank by; every one is lower-is-better. The
default, `score_mm_mean`, is the benchmark's one score (the env version's rule:
`irb140_agents.evaluation.loop.env_score`), the one the tuner, `evaluate`, `benchmark` and
the agent report rank by."""

DISTRIBUTIONS = ("uniform", "loguniform", "randint", "choice")
SEED_STRIDE = 100
_KEYS = {
    "description",
    "train_config",
    "overrides",
    "timesteps",
    "seeds",
    "first_seed",
    "grid",
    "search",
    "scheduler",
    "metric",
    "resources",
    "max_failures",
}
_SEARCH_KEYS = {"num_samples", "seed", "space"}
_ASHA_KEYS = {"grace_period", "reduction_factor"}
_RESOURCE_KEYS = {"cpu", "gpu"}
# The sweep owns the budget and the seeds; varying them through a path would be ambiguous.
_RESERVED_PATHS = {"timesteps", "seed"}
_CONFIG_KEYS = set(TrainConfig.__dataclass_fields__)


@dataclass(frozen=True)
class Variant:
    """One configuration of a grid: an id (`c0`, `c1`, ...) and its dotted-path values."""

    id: str
    values: dict[str, Any]


@dataclass
class SweepSpec:
    """A validated sweep (see the module docstring for the keys)."""

    name: str
    source: str
    base: dict[str, Any]
    timesteps: int
    seeds: list[int]
    metric: str = "score_mm_mean"
    grid: dict[str, list[Any]] = field(default_factory=dict)
    search: dict[str, Any] | None = None
    asha: dict[str, Any] | None = None
    resources: dict[str, float] = field(default_factory=lambda: {"cpu": 1.0, "gpu": 0.0})
    max_failures: int = 2
    description: str = ""

    @property
    def mode(self) -> str:
        return "min"

    def variants(self) -> list[Variant]:
        """The grid's configurations in YAML order (one, with no values, for a seed sweep)."""
        if not self.grid:
            return [Variant("c0", {})]
        keys = list(self.grid)
        return [
            Variant(f"c{i}", dict(zip(keys, combination, strict=True)))
            for i, combination in enumerate(itertools.product(*self.grid.values()))
        ]

    def n_configurations(self) -> int:
        if self.search is not None:
            return int(self.search["num_samples"])
        return len(self.variants())

    def n_trials(self) -> int:
        return self.n_configurations() * len(self.seeds)

    def train_config(self, values: dict[str, Any]) -> TrainConfig:
        """The training config of one configuration (the base plus its values)."""
        return TrainConfig.from_dict(apply_overrides(self.base, values), source=self.source)

    def with_timesteps(self, timesteps: int) -> SweepSpec:
        """The same sweep with another budget per trial (ASHA's grace period clamped)."""
        spec = copy.deepcopy(self)
        spec.timesteps = int(timesteps)
        if spec.asha is not None:
            spec.asha["grace_period"] = min(int(spec.asha["grace_period"]), spec.timesteps)
        return spec

    def to_dict(self) -> dict[str, Any]:
        return {
            "name": self.name,
            "description": self.description,
            "base": self.base,
            "timesteps": self.timesteps,
            "seeds": self.seeds,
            "metric": self.metric,
            "mode": self.mode,
            "grid": self.grid,
            "search": self.search,
            "asha": self.asha,
            "resources": self.resources,
            "max_failures": self.max_failures,
        }


def variant_id(values: dict[str, Any]) -> str:
    """A short stable id of a searched configuration: `s` + 8 hex digits of its values."""
    text = json.dumps(values, sort_keys=True, default=str)
    return "s" + hashlib.sha1(text.encode()).hexdigest()[:8]


def apply_overrides(base: dict[str, Any], values: dict[str, Any]) -> dict[str, Any]:
    """A copy of the training-config mapping `base` with each dotted path set to its value
    (`hyperparameters.learning_rate: 0.001` sets `base["hyperparameters"]["learning_rate"]`).

    Raises:
        ValueError: a path whose first part is not a training-config key, a reserved path
            (`timesteps`, `seed`: the sweep sets them) or one that runs through a non-mapping.
    """
    data = copy.deepcopy(base)
    for path, value in values.items():
        parts = str(path).split(".")
        _check_path(str(path))
        node = data
        for depth, part in enumerate(parts[:-1]):
            child = node.get(part)
            if child is None:
                child = node[part] = {}
            if not isinstance(child, dict):
                head = ".".join(parts[: depth + 1])
                raise ValueError(f"{path!r}: {head!r} is {child!r}, not a mapping")
            node = child
        node[parts[-1]] = copy.deepcopy(value)
    return data


def _check_path(path: str) -> None:
    parts = path.split(".")
    if not path or any(not part for part in parts):
        raise ValueError(f"bad key path {path!r}: expected dotted names like env_kwargs.laps")
    if parts[0] not in _CONFIG_KEYS:
        raise ValueError(
            f"unknown key {path!r}: {parts[0]!r} is not a training-config key; "
            f"allowed: {sorted(_CONFIG_KEYS - _RESERVED_PATHS)}"
        )
    if path in _RESERVED_PATHS:
        raise ValueError(f"{path!r} is set by the sweep: use its 'timesteps' / 'seeds' keys")


def _positive_int(value: Any, name: str, low: int = 1) -> int:
    if isinstance(value, bool) or not isinstance(value, int) or value < low:
        raise ValueError(f"{name} must be an integer >= {low}, got {value!r}")
    return value


def _mapping(value: Any, name: str, allowed: set[str]) -> dict[str, Any]:
    if not isinstance(value, dict):
        raise ValueError(f"{name} must be a mapping, got {value!r}")
    unknown = sorted(set(value) - allowed)
    if unknown:
        raise ValueError(f"unknown key(s) {unknown} in {name}; allowed: {sorted(allowed)}")
    return value


def _domain(path: str, spec: Any) -> tuple[str, list[Any]]:
    """`{loguniform: [1e-5, 1e-3]}` -> ("loguniform", [1e-5, 1e-3]), validated."""
    if not isinstance(spec, dict) or len(spec) != 1:
        raise ValueError(
            f"search.space.{path}: expected one of {{{', '.join(DISTRIBUTIONS)}: [...]}}, "
            f"got {spec!r}"
        )
    ((kind, args),) = spec.items()
    if kind not in DISTRIBUTIONS:
        raise ValueError(
            f"search.space.{path}: unknown distribution {kind!r}; allowed: {list(DISTRIBUTIONS)}"
        )
    if not isinstance(args, list) or not args:
        raise ValueError(f"search.space.{path}: {kind} needs a non-empty list, got {args!r}")
    if kind == "choice":
        return kind, args
    if len(args) != 2 or not all(
        isinstance(a, int | float) and not isinstance(a, bool) and math.isfinite(a) for a in args
    ):
        raise ValueError(f"search.space.{path}: {kind} needs [low, high], got {args!r}")
    low, high = args
    if not low < high:
        raise ValueError(f"search.space.{path}: {kind} needs low < high, got {args!r}")
    if kind == "loguniform" and low <= 0:
        raise ValueError(f"search.space.{path}: loguniform needs low > 0, got {args!r}")
    if kind == "randint" and not (isinstance(low, int) and isinstance(high, int)):
        raise ValueError(f"search.space.{path}: randint needs integers, got {args!r}")
    return kind, list(args)


def _domain_samples(kind: str, args: list[Any]) -> list[Any]:
    """The values of a search domain that stand for all it can propose: every choice; the
    ends and the middle of a range, as the sampler returns them (floats for uniform and
    loguniform, integers low .. high - 1 for randint)."""
    if kind == "choice":
        return list(args)
    low, high = args
    if kind == "randint":
        return sorted({low, (low + high - 1) // 2, high - 1})
    if kind == "loguniform":
        return [float(low), math.sqrt(low * high), float(high)]
    return [float(low), (low + high) / 2, float(high)]


def sweep_path(spec: str | Path) -> Path:
    """A sweep YAML: an existing file, else a shipped sweep's name (`sweep_smoke`).

    Raises:
        ValueError: neither; lists the shipped sweeps.
    """
    from ..resources import CONFIGS, shipped_file, shipped_sweeps

    path = Path(spec)
    if path.is_file():
        return path
    name = path.name.removesuffix(".yaml").removesuffix(".yml")
    if len(path.parts) == 1 and name in shipped_sweeps():
        return shipped_file(CONFIGS, f"{name}.yaml")
    raise ValueError(
        f"sweep file not found: {spec} (a path, or a shipped sweep: {', '.join(shipped_sweeps())})"
    )


def load_sweep(path: str | Path) -> SweepSpec:
    """Read and validate a sweep YAML (see the module docstring): a file, or the name of
    a shipped sweep (`sweep_smoke`, `sweep_seeds_gains`).

    Raises:
        ValueError: a missing or unreadable file, invalid YAML, an unknown key, an empty
            grid or search space, seeds <= 0, a bad metric, distribution or resource, or a
            training config that the overrides or any configuration make invalid.
    """
    import yaml

    path = sweep_path(path)
    try:
        data = yaml.safe_load(path.read_text())
    except yaml.YAMLError as error:
        raise ValueError(f"{path}: invalid YAML ({error.__class__.__name__})") from None
    try:
        return _parse(data, path)
    except ValueError as error:
        raise ValueError(f"{path}: {error}") from None


def _parse(data: Any, path: Path) -> SweepSpec:
    data = _mapping(data, "the sweep", _KEYS)
    if "train_config" not in data:
        raise ValueError("missing 'train_config' (a training config YAML, relative to this file)")
    # A file beside the sweep (shipped sweeps name shipped configs), else load_config's
    # own resolution (a path from the working folder, or a shipped config's name).
    train_path = (path.parent / str(data["train_config"])).resolve()
    if not train_path.is_file():
        train_path = Path(str(data["train_config"]))
    base = load_config(train_path).to_dict()
    overrides = data.get("overrides") or {}
    if not isinstance(overrides, dict):
        raise ValueError(f"overrides must be a mapping of key paths, got {overrides!r}")
    base = apply_overrides(base, overrides)
    source = f"{train_path.name} with the overrides of {path.name}"
    base_config = TrainConfig.from_dict(base, source=source)
    if int(base_config.eval.get("episodes", 0)) < 1 or int(base_config.eval.get("freq", 0)) < 1:
        raise ValueError(
            "the sweep's metric comes from the periodic evaluation: eval.episodes and eval.freq "
            f"must be >= 1, got {base_config.eval}"
        )
    base = base_config.to_dict()

    timesteps = _positive_int(data.get("timesteps", base_config.timesteps), "timesteps")
    n_seeds = _positive_int(data.get("seeds", 1), "seeds")
    first_seed = _positive_int(data.get("first_seed", base_config.seed), "first_seed", low=0)
    seeds = [first_seed + SEED_STRIDE * i for i in range(n_seeds)]
    eval_seed = int(base_config.eval["seed"])

    metric = data.get("metric", METRICS[0])
    if metric not in METRICS:
        raise ValueError(f"unknown metric {metric!r}; allowed (lower is better): {list(METRICS)}")

    if "grid" in data and "search" in data:
        raise ValueError("give either 'grid' or 'search', not both")
    grid: dict[str, list[Any]] = {}
    search = None
    if "grid" in data:
        raw = data["grid"]
        if not isinstance(raw, dict) or not raw:
            raise ValueError(
                f"empty grid {raw!r}: give at least one key path with a list of values"
            )
        for key, values in raw.items():
            _check_path(str(key))
            if not isinstance(values, list) or not values:
                raise ValueError(f"grid.{key}: expected a non-empty list of values, got {values!r}")
            grid[str(key)] = values
    if "search" in data:
        raw = _mapping(data["search"], "search", _SEARCH_KEYS)
        space = raw.get("space")
        if not isinstance(space, dict) or not space:
            raise ValueError(
                f"empty search space {space!r}: give search.space with at least one key"
            )
        parsed = {}
        for key, spec in space.items():
            _check_path(str(key))
            parsed[str(key)] = _domain(str(key), spec)
        search = {
            "num_samples": _positive_int(raw.get("num_samples", 8), "search.num_samples"),
            "seed": _positive_int(raw.get("seed", 0), "search.seed", low=0),
            "space": {key: {kind: args} for key, (kind, args) in parsed.items()},
        }

    asha = None
    if data.get("scheduler") is not None:
        scheduler = _mapping(data["scheduler"], "scheduler", {"asha"})
        if "asha" not in scheduler:
            raise ValueError("scheduler: expected {asha: {grace_period: N, reduction_factor: R}}")
        raw = _mapping(scheduler["asha"] or {}, "scheduler.asha", _ASHA_KEYS)
        grace = _positive_int(raw.get("grace_period", max(timesteps // 10, 1)), "grace_period")
        factor = raw.get("reduction_factor", 3)
        if isinstance(factor, bool) or not isinstance(factor, int | float) or not factor > 1:
            raise ValueError(f"scheduler.asha.reduction_factor must be > 1, got {factor!r}")
        asha = {"grace_period": min(grace, timesteps), "reduction_factor": float(factor)}

    raw = _mapping(data.get("resources", {}) or {}, "resources", _RESOURCE_KEYS)
    resources = {"cpu": 1.0, "gpu": 0.0}
    for key, value in raw.items():
        if (
            isinstance(value, bool)
            or not isinstance(value, int | float)
            or not math.isfinite(value)
            or value < 0
        ):
            raise ValueError(f"resources.{key} must be a finite number >= 0, got {value!r}")
        resources[key] = float(value)
    if resources["cpu"] <= 0:
        raise ValueError(f"resources.cpu must be > 0, got {resources['cpu']!r}")
    max_failures = _positive_int(data.get("max_failures", 2), "max_failures", low=0)

    spec = SweepSpec(
        name=path.stem,
        source=source,
        base=base,
        timesteps=timesteps,
        seeds=seeds,
        metric=metric,
        grid=grid,
        search=search,
        asha=asha,
        resources=resources,
        max_failures=max_failures,
        description=str(data.get("description", "")).strip(),
    )
    # Every configuration must make a valid training config before any trial starts, env
    # values included (`TrainConfig` checks them as the env does): of a grid, every
    # combination; of a search, every choice and both ends (and the middle) of every
    # range, each key alone.
    if search is not None:
        configs = []
        for key, (kind, args) in parsed.items():
            for value in _domain_samples(kind, args):
                try:
                    configs.append(spec.train_config({key: value}))
                except ValueError as error:
                    raise ValueError(
                        f"search.space.{key}: the {kind} value {value!r} makes the training "
                        f"config invalid ({error})"
                    ) from None
    else:
        configs = []
        for variant in spec.variants():
            try:
                configs.append(spec.train_config(variant.values))
            except ValueError as error:
                values = ", ".join(f"{key}={value!r}" for key, value in variant.values.items())
                raise ValueError(
                    f"grid configuration {variant.id} ({values}) makes the training config "
                    f"invalid ({error})"
                ) from None
    for config in configs:
        top = seeds[-1] + config.n_envs
        if config.n_envs > SEED_STRIDE or top > eval_seed:
            raise ValueError(
                f"training seeds {seeds[0]}..{top - 1} (seeds {n_seeds}, n_envs "
                f"{config.n_envs}) must stay below the evaluation seed {eval_seed} with "
                f"n_envs <= {SEED_STRIDE}"
            )
    return spec
