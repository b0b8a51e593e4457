"""Make the registered envs with the right episode length, in this process or in
worker processes that never imported `irb140_env`.

- The registered entry points (`circle_tracking_v0`, `circle_tracking_v1`) wrap the env
  in a `TimeLimit` at its own `max_steps` (ceil(laps x lap period / dt)), so that
  `gym.make(id, laps=5)` and `gym.make_vec(id, n, laps=5)` end at 1 064 steps, not at a
  registered number that fits the default arguments only. The ids are registered
  without `max_episode_steps` (None): `gym.make` adds no second `TimeLimit`, and
  `gym.make(id).spec.max_episode_steps` is the env's own length (639 by default).
  Through `gym.make`, `max_episode_steps=N` can only shorten an episode (the inner
  limit still ends it at `max_steps`); `make(id, max_episode_steps=N)` sets it to N.
- `make(env_id, **kwargs)`: `gym.make` with the standard wrapper order and one
  `TimeLimit`, at the env's `max_steps` or at an explicit `max_episode_steps`.
- `importable_id(env_id)`: the `"irb140_env:"`-prefixed id, which makes Gymnasium import
  the package (and with it the registration) in a fresh process.
- `make_vec_env(env_id, num_envs, ...)`: a Gymnasium vector env of `make` in each
  worker; for Stable-Baselines3 pass `make` itself as the env id:
  `make_vec_env(irb140_env.make, n_envs, env_kwargs={"env_id": ..., ...},
  vec_env_cls=SubprocVecEnv)`. Both pickle `make` by reference, so every worker imports
  `irb140_env` and finds the id, whatever the start method (a bare id fails there with
  Gymnasium's `NamespaceNotFound` and, under SB3, the parent's `ConnectionResetError`).

Gymnasium only: no torch or Stable-Baselines3 here.
"""

from __future__ import annotations

import dataclasses
import functools
import importlib
from typing import Any

import gymnasium as gym

__all__ = [
    "ENTRY_POINTS",
    "ENV_CLASSES",
    "ENV_IDS",
    "LATEST_ENV_ID",
    "PACKAGE_PREFIX",
    "VECTOR_ENV_CLASSES",
    "env_class",
    "env_version",
    "importable_id",
    "make",
    "make_vec_env",
]

PACKAGE_PREFIX = "irb140_env:"
# Per version: its env class and its batched env class ("module:name"; imported on first
# use, so that registering the ids imports no MuJoCo). Every other table derives from
# these, and each class carries its version's rules (`envs.version.EnvVersion`).
ENV_CLASSES: dict[int, str] = {
    0: "irb140_env.envs.circle_tracking:CircleTrackingEnv",
    1: "irb140_env.envs.circle_tracking_v1:CircleTrackingEnvV1",
    2: "irb140_env.envs.circle_tracking_v2:CircleTrackingEnvV2",
}
VECTOR_ENV_CLASSES: dict[int, str] = {
    0: "irb140_env.envs.vector:CircleTrackingVectorEnv",
    1: "irb140_env.envs.vector:CircleTrackingVectorEnvV1",
    2: "irb140_env.envs.vector:CircleTrackingVectorEnvV2",
}
# id -> registered kwargs (the action mode of each variant), for each benchmark version
ENV_IDS: dict[str, dict[str, Any]] = {
    f"IRB140/CircleTracking{variant}-v{version}": kwargs
    for version in ENV_CLASSES
    for variant, kwargs in (
        ("", {}),
        ("Gains", {"action_mode": "gains"}),
        ("Residual", {"action_mode": "residual"}),
        ("GainsResidual", {"action_mode": "gains+residual"}),
    )
}
LATEST_ENV_ID = f"IRB140/CircleTracking-v{max(ENV_CLASSES)}"
# Per version: (entry_point, vector_entry_point) of its ids: the env in a TimeLimit at
# its own max_steps (below), and the batched env (which truncates at its max_steps).
ENTRY_POINTS: dict[int, tuple[str, str]] = {
    version: (f"irb140_env.making:circle_tracking_v{version}", VECTOR_ENV_CLASSES[version])
    for version in ENV_CLASSES
}
VECTORIZATION_MODES = ("async", "sync", "vector_entry_point")


def importable_id(env_id: str) -> str:
    """`"irb140_env:<id>"` for one of `ENV_IDS` (with or without the prefix).

    Raises:
        ValueError: not one of this package's ids (lists them).
    """
    bare = env_id.removeprefix(PACKAGE_PREFIX)
    if bare not in ENV_IDS:
        raise ValueError(f"unknown env id {env_id!r}; choose from {list(ENV_IDS)}")
    return PACKAGE_PREFIX + bare


def env_version(env_id: str) -> int:
    """The benchmark version (0, 1) of one of `ENV_IDS` (with or without the prefix).

    Raises:
        ValueError: not one of this package's ids (lists them).
    """
    return int(importable_id(env_id).rsplit("-v", 1)[1])


def env_class(env_id: str) -> type:
    """The env class of one of `ENV_IDS` (`CircleTrackingEnv` for v0 ids,
    `CircleTrackingEnvV1` for v1 ids), e.g. to check kwargs against its signature;
    its `version_spec` holds the version's rules (presets, tuning presets, ...).

    Raises:
        ValueError: not one of this package's ids (lists them).
    """
    return _load(ENV_CLASSES[env_version(env_id)])


def _load(path: str) -> Any:
    module, name = path.split(":")
    return getattr(importlib.import_module(module), name)


class FittedEnvCreator:
    """The registered entry point of one version's ids: `creator(**kwargs)` is the env
    of that version in `TimeLimit(env, env.max_steps)`, so every argument that changes
    the episode's length (`laps`, `control_period_s`, `planner`) changes the limit too.

    `metadata` is the env class's (read by `gym.make` for `render_mode`); the class is
    imported on first use, so that registering the ids does not import MuJoCo.
    """

    def __init__(self, version: int) -> None:
        self.version = version

    @property
    def metadata(self) -> dict[str, Any]:
        return _load(ENV_CLASSES[self.version]).metadata

    def __call__(self, **kwargs: Any) -> gym.Env:
        from .envs.validation import check_known

        env_class = _load(ENV_CLASSES[self.version])
        check_known(env_class, kwargs)
        env = env_class(**kwargs)
        # looked up now: rl-zoo3 replaces gym.wrappers.TimeLimit with its patched one
        return gym.wrappers.TimeLimit(env, env.max_steps)

    def __repr__(self) -> str:
        return f"irb140_env.making:circle_tracking_v{self.version}"


circle_tracking_v0 = FittedEnvCreator(0)
circle_tracking_v1 = FittedEnvCreator(1)
circle_tracking_v2 = FittedEnvCreator(2)


def _raw_spec(env_id: str) -> gym.envs.registration.EnvSpec:
    """The registered spec of `env_id` with the bare env class as its entry point."""
    spec = gym.envs.registry[importable_id(env_id).removeprefix(PACKAGE_PREFIX)]
    return dataclasses.replace(spec, entry_point=ENV_CLASSES[env_version(env_id)])


def make(env_id: str = LATEST_ENV_ID, **kwargs: Any) -> gym.Env:
    """`gym.make(env_id, **kwargs)` with one `TimeLimit(env, env.unwrapped.max_steps)`.

    An explicit `max_episode_steps=N` sets the limit to N, longer or shorter than
    `max_steps` (N = -1: no TimeLimit). The wrappers are gym.make's (PassiveEnvChecker,
    OrderEnforcing, TimeLimit), so `env.spec.max_episode_steps` is the episode length.

    Raises:
        ValueError: an unknown id or a bad env argument.
    """
    spec = _raw_spec(env_id)
    if "max_episode_steps" in kwargs:
        return gym.make(spec, **kwargs)
    env = gym.make(spec, max_episode_steps=-1, **kwargs)
    return gym.wrappers.TimeLimit(env, env.unwrapped.max_steps)


def make_vec_env(
    env_id: str = LATEST_ENV_ID,
    num_envs: int = 2,
    vectorization_mode: str = "async",
    env_kwargs: dict[str, Any] | None = None,
    **vector_kwargs: Any,
) -> gym.vector.VectorEnv:
    """`num_envs` robots of `env_id` with `env_kwargs` in a Gymnasium vector env:
    `"async"` (`make` in one worker process each), `"sync"` (in this process), or
    `"vector_entry_point"` (the batched `CircleTrackingVectorEnv`, one process).
    `vector_kwargs` go to `AsyncVectorEnv` / `SyncVectorEnv` (e.g. `context="spawn"`) or
    to the batched env (`autoreset_mode`, `nthread`). Episodes end at the env's own
    `max_steps` unless `env_kwargs` gives `max_episode_steps` (as `gym.make_vec` does).

    Raises:
        ValueError: an unknown id or mode, or `num_envs` < 1.
    """
    importable_id(env_id)
    if vectorization_mode not in VECTORIZATION_MODES:
        raise ValueError(
            f"unknown vectorization_mode {vectorization_mode!r}; "
            f"choose from {list(VECTORIZATION_MODES)}"
        )
    if int(num_envs) != num_envs or num_envs < 1:
        raise ValueError(f"num_envs must be an integer >= 1, got {num_envs!r}")
    env_kwargs = dict(env_kwargs or {})
    if vectorization_mode == "vector_entry_point":
        return gym.make_vec(
            importable_id(env_id),
            num_envs=num_envs,
            vectorization_mode="vector_entry_point",
            **{**env_kwargs, **vector_kwargs},
        )
    env_fns = [functools.partial(make, env_id, **env_kwargs) for _ in range(num_envs)]
    if vectorization_mode == "async":
        return gym.vector.AsyncVectorEnv(env_fns, **vector_kwargs)
    return gym.vector.SyncVectorEnv(env_fns, **vector_kwargs)
