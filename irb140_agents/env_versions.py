"""Which benchmark versions are registered, which randomisation presets each has, and
what its constructor accepts: what `irb140 evaluate`, the tuner and the baselines need
to stay parameterised by env id instead of being written for one version.

| version | presets (`randomization=`) | tuned on (`scripts/tune_baselines.py`) | fallback |
|---|---|---|---|
| v0 | none, paper, wide | paper, wide | wide |
| v1 | nominal, paper, wide, industrial, held-out | nominal, paper, wide, industrial | industrial |
| v2 | as v1 (the v2 tables) | nominal, paper, wide, industrial | industrial |

`held-out` is an evaluation-only distribution (outside every training range): nothing is
tuned on it, and a tuned baseline evaluated on it (or on any preset without a tuned
entry) uses the version's fallback preset's tuning, which the report names.

Gymnasium only: no torch or Stable-Baselines3 here.
"""

from __future__ import annotations

import functools
import re

import irb140_env

__all__ = [
    "FAMILY",
    "PRESETS_BY_VERSION",
    "TUNING_PRESETS_BY_VERSION",
    "FALLBACK_PRESET_BY_VERSION",
    "env_version",
    "bare_id",
    "latest_env_id",
    "newest_env_id",
    "check_env_id",
    "presets_for",
    "check_preset",
    "tuning_presets_for",
    "fallback_preset_for",
    "per_joint_gains",
    "score_rule_for",
]

FAMILY = "IRB140/CircleTracking"
"""The base id (without action-mode infix and version) of the benchmark."""


def _version_spec(version: int):
    """The rules (`irb140_env.envs.version.EnvVersion`) of a registered version."""
    return irb140_env.making.env_class(f"{FAMILY}-v{version}").version_spec


# Derived from the registered env classes' version rules (one place: each version's file).
PRESETS_BY_VERSION: dict[int, tuple[str, ...]] = {
    version: tuple(_version_spec(version).presets) for version in irb140_env.making.ENV_CLASSES
}
TUNING_PRESETS_BY_VERSION: dict[int, tuple[str, ...]] = {
    version: _version_spec(version).tuning_presets for version in irb140_env.making.ENV_CLASSES
}
FALLBACK_PRESET_BY_VERSION: dict[int, str] = {
    version: _version_spec(version).fallback_preset for version in irb140_env.making.ENV_CLASSES
}

_VERSION = re.compile(r"-v(\d+)$")


def bare_id(env_id: str) -> str:
    """`env_id` without the `irb140_env:` prefix."""
    return str(env_id).removeprefix(irb140_env.PACKAGE_PREFIX)


def check_env_id(env_id: str) -> str:
    """The bare id of one of `irb140_env.ENV_IDS`.

    Raises:
        ValueError: not a registered id of this package (lists them).
    """
    bare = bare_id(env_id)
    if bare not in irb140_env.ENV_IDS:
        raise ValueError(f"unknown env id {env_id!r}; choose from {list(irb140_env.ENV_IDS)}")
    return bare


def env_version(env_id: str) -> int:
    """The version number of a registered id (`...-v1` -> 1).

    Raises:
        ValueError: an unknown id.
    """
    match = _VERSION.search(check_env_id(env_id))
    if match is None:  # every registered id ends in -vN
        raise ValueError(f"env id {env_id!r} has no -vN version suffix")
    return int(match.group(1))


def newest_env_id() -> str:
    """`IRB140/CircleTracking-vN` for the largest registered N."""
    pattern = re.compile(rf"^{re.escape(FAMILY)}-v(\d+)$")
    versions = [int(m.group(1)) for i in irb140_env.ENV_IDS if (m := pattern.match(i))]
    return f"{FAMILY}-v{max(versions)}"


def latest_env_id() -> str:
    """The benchmark's default env id for the tools (`irb140 evaluate`, `benchmark`,
    `demo`, the tuner's reference): `IRB140/CircleTracking-vN` for the largest N whose
    bar ships, i.e. whose tuned baselines file `configs/baselines_v<N>.yaml` exists (a
    newer version is registered, and reachable with `--env-id`, before its baselines
    are tuned); the newest registered one if no version has its file."""
    from .resources import CONFIGS, TUNED_PREFIX, shipped_file

    newest = env_version(newest_env_id())
    for version in range(newest, -1, -1):
        if (
            f"{FAMILY}-v{version}" in irb140_env.ENV_IDS
            and shipped_file(CONFIGS, f"{TUNED_PREFIX}{version}.yaml").is_file()
        ):
            return f"{FAMILY}-v{version}"
    return newest_env_id()


def presets_for(env_id: str) -> tuple[str, ...]:
    """The named randomisation presets of `env_id`'s version.

    Raises:
        ValueError: an unknown id, or a version this table does not know yet.
    """
    version = env_version(env_id)
    if version not in PRESETS_BY_VERSION:
        raise ValueError(
            f"no preset list for {bare_id(env_id)} (version {version}): its env class "
            "has no version rules (irb140_env.envs.version.EnvVersion)"
        )
    return PRESETS_BY_VERSION[version]


def check_preset(env_id: str, preset: str) -> str:
    """`preset` if it is one of `env_id`'s presets.

    Raises:
        ValueError: naming the preset and the version's choices.
    """
    choices = presets_for(env_id)
    if preset not in choices:
        raise ValueError(
            f"unknown randomization {preset!r} for {bare_id(env_id)}; choose from {list(choices)}"
        )
    return preset


def tuning_presets_for(env_id: str) -> tuple[str, ...]:
    """The presets the baselines are tuned on (all but the evaluation-only ones)."""
    presets_for(env_id)
    return TUNING_PRESETS_BY_VERSION[env_version(env_id)]


def fallback_preset_for(env_id: str) -> str:
    """The preset whose tuning a preset without a tuned entry uses (e.g. `held-out`)."""
    presets_for(env_id)
    return FALLBACK_PRESET_BY_VERSION[env_version(env_id)]


def score_rule_for(env_id: str):
    """The benchmark's episode score of `env_id`'s version (`irb140_env.envs.score`:
    `SCORE_V1` for v0 and v1, `SCORE_V2`, which charges torque chatter, for v2)."""
    return _version_spec(env_version(env_id)).score_rule


@functools.cache
def per_joint_gains(env_id: str) -> bool:
    """Whether `env_id`'s constructor takes per-joint base gains (`kp`, `kd` as 3 values;
    v1) or only one value for all joints (v0). Probed once per id (builds one env)."""
    try:
        env = irb140_env.make(env_id, kp=(250.0, 250.0, 250.0), kd=(50.0, 50.0, 50.0), laps=1)
    except ValueError:
        return False
    env.close()
    return True
