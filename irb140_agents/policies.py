"""Resolve a policy SPEC (as given to `irb140 evaluate --policy`) to a policy object.

SPEC is an analytic baseline (`irb140_agents.baselines.analytic`: `orbital`, `pdplus`, `high-gain`,
`best-fixed-gains[:<preset>]`, `computed-torque`, `orbital-computed-torque`, `pid`,
`adaptive`, `orbital-adaptive`), a shipped agent (`pretrained:gains`, `pretrained:residual`
on v0; `pretrained:gains-v1`, `pretrained:residual-v1`, `pretrained:gains-residual-v1` on
v1), or a
path to a trained agent (training folder, rl-zoo3 run folder, bundle zip or SB3 model
zip).
"""

from __future__ import annotations

from pathlib import Path
from typing import Any

from .baselines.analytic import FIXED_BASELINES, TUNED_BASELINES, is_baseline, make_baseline
from .resources import PRETRAINED as PRETRAINED_FOLDER
from .resources import shipped_folder

__all__ = [
    "PRETRAINED",
    "PRETRAINED_V0",
    "PRETRAINED_V1",
    "PRETRAINED_V2",
    "PRETRAINED_BY_VERSION",
    "PRETRAINED_DIR",
    "pretrained_agents",
    "SPEC_CHOICES",
    "resolve_policy",
]

PRETRAINED_DIR = shipped_folder(PRETRAINED_FOLDER)
PRETRAINED_V0 = ("gains", "residual")
"""The shipped agents of `IRB140/CircleTracking-v0` (orbital PD+ base, `paper` robots)."""
PRETRAINED_V1 = ("gains-v1", "residual-v1", "gains-residual-v1")
"""The shipped agents of `IRB140/CircleTracking-v1` (computed-torque or PID base, preset
mixture, history); each with its model card `<name>.md` and evaluation `evaluation_<name>.json`."""
PRETRAINED_V2 = ("gains-residual-v2", "residual-v2")
"""The shipped agents of `IRB140/CircleTracking-v2` (over tuned spong-adaptive, the 2:1:1
preset mixture, encoder-derived velocity); model card `<name>.md`, evaluation
`evaluation_<name>.json` against the v2 benchmark's baselines."""
PRETRAINED_BY_VERSION: dict[int, tuple[str, ...]] = {
    0: PRETRAINED_V0,
    1: PRETRAINED_V1,
    2: PRETRAINED_V2,
}
"""Each version's shipped agents (none for a version not listed)."""
PRETRAINED = {
    name: PRETRAINED_DIR / f"{name}.zip"
    for names in PRETRAINED_BY_VERSION.values()
    for name in names
}
SPEC_CHOICES = [
    *FIXED_BASELINES,
    *TUNED_BASELINES,
    "best-fixed-gains:<preset>",
    *(f"pretrained:{name}" for name in PRETRAINED),
    "PATH",
]


def pretrained_agents(env_id: str) -> list[str]:
    """The specs (`pretrained:<name>`) of `env_id`'s version's shipped agents whose files
    are present, in `PRETRAINED_BY_VERSION`'s order."""
    from .env_versions import env_version

    names = PRETRAINED_BY_VERSION.get(env_version(env_id), ())
    return [f"pretrained:{name}" for name in names if PRETRAINED[name].is_file()]


def resolve_policy(
    spec: str,
    env_id: str | None = None,
    randomization: str | None = None,
    tuned_file: str | Path | None = None,
) -> Any:
    """The policy for `spec`; a baseline for `env_id` (default: the latest version) with
    its tuned values for preset `randomization` (see
    `irb140_agents.baselines.analytic.make_baseline`).

    Raises:
        ValueError: an unknown name (listing the choices), a missing or corrupted file, or
            a model that does not fit its env.
    """
    if is_baseline(spec):
        return make_baseline(spec, env_id, randomization, tuned_file)
    from .training.factory import load_trained  # torch and SB3 only for trained agents

    if spec.startswith("pretrained:"):
        name = spec.split(":", 1)[1]
        if name not in PRETRAINED:
            raise ValueError(
                f"unknown pretrained agent {name!r}; choose from "
                f"{[f'pretrained:{n}' for n in PRETRAINED]}"
            )
        return load_trained(PRETRAINED[name], name=spec)
    path = Path(spec)
    if not path.exists() and path.suffix not in (".zip", "") and "/" not in spec:
        raise ValueError(f"unknown policy {spec!r}; choose from {SPEC_CHOICES}")
    if not path.exists():
        if path.suffix == ".zip" or "/" in spec or path.is_absolute():
            raise ValueError(f"model file not found: {spec}")
        raise ValueError(f"unknown policy {spec!r}; choose from {SPEC_CHOICES}")
    return load_trained(path, name=spec)
