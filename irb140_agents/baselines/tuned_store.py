"""The tuned-baselines files (`configs/baselines_v<N>.yaml`): where a version's file is,
how it is read (checked, parsed once per version of the file) and how a tuning result is
merged into it (atomically, under a lock). Both the tuner (`irb140_agents.baselines.tuning`) and the
baseline policies (`irb140_agents.baselines.analytic`) use it; it imports neither.

A file is {"format": 1, "env_id", "presets": {preset: {baseline: entry}}}, each entry a
`tuning.tune` result (its `env_kwargs`, `action`, `values`, training figures, budget).
"""

from __future__ import annotations

import functools
from pathlib import Path
from typing import Any

import numpy as np

from irb140_env.control.law_state import number_array

from ..resources import CONFIGS, shipped_file

__all__ = ["TUNED_FILE_FORMAT", "load_tuned", "store_result", "tuned_entry", "tuned_file_for"]

TUNED_FILE_FORMAT = 1
"""The tuned file's format number (`load_tuned` refuses another)."""


def tuned_file_for(env_id: str) -> Path:
    """The shipped tuned file of `env_id`'s version: `configs/baselines_v<N>.yaml`."""
    from ..env_versions import env_version

    return shipped_file(CONFIGS, f"baselines_v{env_version(env_id)}.yaml")


@functools.lru_cache(maxsize=8)
def _parse_yaml(path: str, mtime_ns: int, size: int) -> Any:
    """The YAML file at `path`, parsed once per (path, modification time, size): the
    shipped v1 file (150 kB) takes ~1 s with PyYAML's Python parser, and an evaluation
    resolves each tuned baseline from it (libyaml's parser where PyYAML has it: ~10x
    faster, the same values)."""
    import yaml

    loader = getattr(yaml, "CSafeLoader", yaml.SafeLoader)
    return yaml.load(Path(path).read_text(), Loader=loader)


def load_tuned(path: str | Path) -> dict[str, Any]:
    """A tuned file: {"format", "env_id", "presets": {preset: {baseline: entry}}}.

    Raises:
        ValueError: a missing or malformed file (names it).
    """
    import copy

    import yaml

    path = Path(path)
    if not path.is_file():
        raise ValueError(
            f"tuned baselines file not found: {path} (write it with scripts/tune_baselines.py)"
        )
    stat = path.stat()
    try:
        # a copy: callers may change it (store_result merges into it)
        data = copy.deepcopy(_parse_yaml(str(path.resolve()), stat.st_mtime_ns, stat.st_size))
    except yaml.YAMLError:
        raise ValueError(f"{path}: not valid YAML") from None
    if not isinstance(data, dict) or not isinstance(data.get("presets"), dict):
        raise ValueError(f"{path}: expected a mapping with presets: {{preset: {{baseline: ..}}}}")
    if data.get("format") != TUNED_FILE_FORMAT:
        raise ValueError(f"{path}: format {data.get('format')!r}, expected {TUNED_FILE_FORMAT}")
    for preset, entries in data["presets"].items():
        if not isinstance(entries, dict):
            raise ValueError(f"{path}: presets.{preset} must map baselines to entries")
        for baseline, entry in entries.items():
            where = f"{path}: presets.{preset}.{baseline}"
            if not isinstance(entry, dict) or not isinstance(entry.get("env_kwargs"), dict):
                raise ValueError(f"{where}: needs env_kwargs (a mapping)")
            given = entry.get("action")
            action = number_array(given, (6,)) if isinstance(given, list) else None
            if action is None or not np.all(np.abs(action) <= 1):
                raise ValueError(
                    f"{where}: needs action, 6 gain exponents in [-1, 1], got {given!r}"
                )
    return data


def store_result(path: str | Path, result: dict[str, Any]) -> dict[str, Any]:
    """Merge `result` (a `tune` entry) into the tuned file at `path` (created if absent;
    other presets and baselines kept) and write it atomically. Returns the file's data.

    Raises:
        ValueError: the file is malformed or holds another env id.
    """
    import fcntl

    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    # Several tuning processes (one a preset) may finish at once: read-merge-write under
    # an exclusive lock, so that none loses another's entry.
    with open(path.with_name(path.name + ".lock"), "w") as lock:
        fcntl.flock(lock, fcntl.LOCK_EX)
        return _merge(path, result)


def _merge(path: Path, result: dict[str, Any]) -> dict[str, Any]:
    import yaml

    if path.exists():
        data = load_tuned(path)
        if data.get("env_id") != result["env_id"]:
            raise ValueError(
                f"{path} holds {data.get('env_id')!r} baselines, not {result['env_id']!r}"
            )
    else:
        data = {"format": TUNED_FILE_FORMAT, "env_id": result["env_id"], "presets": {}}
    data["presets"].setdefault(result["preset"], {})[result["baseline"]] = result
    header = (
        f"# Tuned analytic baselines of {result['env_id']} (irb140_agents/baselines/tuning.py): "
        "per preset\n"
        "# and baseline, the values minimising the benchmark's score (irb140_env.envs.score)\n"
        "# on the training robots, at the budget each entry's `search` records.\n"
        "# Regenerate: python scripts/tune_baselines.py (docs/bar.md).\n"
    )
    from irb140_env.files import write_text

    write_text(path, header + yaml.safe_dump(_plain(data), sort_keys=False))
    return data


def _plain(value: Any) -> Any:
    """Numpy scalars and tuples as YAML's plain types."""
    if isinstance(value, dict):
        return {str(k): _plain(v) for k, v in value.items()}
    if isinstance(value, list | tuple):
        return [_plain(v) for v in value]
    if isinstance(value, np.generic):
        return value.item()
    return value


def tuned_entry(
    data: dict[str, Any], baseline: str, preset: str, fallback: str
) -> tuple[dict[str, Any], str]:
    """(entry, preset it was tuned on): `preset`'s, else `fallback`'s.

    Raises:
        ValueError: neither preset has a tuned `baseline`.
    """
    presets = data["presets"]
    for name in (preset, fallback):
        if baseline in presets.get(name, {}):
            return presets[name][baseline], name
    tuned = sorted(p for p, entries in presets.items() if baseline in entries)
    raise ValueError(
        f"no tuned {baseline!r} for preset {preset!r} (nor the fallback {fallback!r}) in "
        f"{data.get('env_id')}'s tuned file; tuned on {tuned or 'no preset'} (run "
        f"python scripts/tune_baselines.py --baseline {baseline} --preset {preset})"
    )
