"""Analytic baselines as policies with Stable-Baselines3's `predict` signature.

Each baseline is a constant action on an env with a given base controller and gains
(`ConstantPolicy.env_kwargs`), for one env id's version:

| name | base controller | gains | action |
|---|---|---|---|
| `orbital` | orbital PD+ (eq. 16) | the paper's (Kp 250, Kd 50) | zero |
| `pdplus` | PD+ (eq. 11) | the paper's | zero |
| `high-gain` | orbital PD+ | the fixed probe Kp (1e5, 1e5, 2e4), Kd (600, 600, 150) | zero |
| `best-fixed-gains:<preset>` | orbital PD+ | tuned on `<preset>` | constant exponents |
| `best-fixed-gains` | orbital PD+ | tuned on the evaluated preset | constant exponents |
| `computed-torque` | computed torque | tuned Kp [1/s²], Kd [1/s] | zero |
| `orbital-computed-torque` | orbital computed torque | tuned | zero |
| `pid`, `orbital-pid` | PD+ with integral action (and orbital) | tuned Kp, Kd, Ki | zero |
| `adaptive`, `orbital-adaptive` | link-3 adaptation (and orbital) | tuned Kp, Kd, Γ scale | zero |
| `deflection` | static deflection compensation (motor PD+I) | tuned | zero |
| `spong`, `orbital-spong` | Spong's flexible-joint feed-forward (motor PD+I) | tuned | zero |
| `spong-adaptive` | `spong`, payload and link masses learnt online | tuned | zero |
| `oracle` | `spong` with each robot's true parameters | tuned | zero |

The flexible-joint ones tune Kp, Kd, Ki per joint and the smoothing σ
(`irb140_env.control.flexible`). On v1 every tuned baseline also tunes the reference's
`speed_scale` (0.985-1), priced by the score's speed rule
(`irb140_agents.baselines.tuning.SPEED_SCALE`).

The tuned values come from the version's tuned file (`configs/baselines_v<N>.yaml`,
written by `scripts/tune_baselines.py`, see `irb140_agents.baselines.tuning`), the entry of the
evaluated preset; a preset without one (`held-out`) uses the version's fallback preset's
(`industrial` on v1, `irb140_agents.env_versions`), and the policy's `tuned_on` and `note` say so.

v0 keeps its names' meaning: `computed-torque` is computed torque at the paper's gains
(in 1/s², 1/s) and `best-fixed-gains` the grid-search result of
`configs/best_fixed_gains.yaml`; the other tuned names read `configs/baselines_v0.yaml`.
An explicit `tuned_file` makes every tuned name read that file, on any version.

Numpy only: no torch or Stable-Baselines3 here.
"""

from __future__ import annotations

from pathlib import Path
from typing import Any

import numpy as np

from ..resources import CONFIGS, shipped_file

__all__ = [
    "BASELINES",
    "FIXED_BASELINES",
    "TUNED_BASELINES",
    "ConstantPolicy",
    "is_baseline",
    "make_baseline",
    "BEST_FIXED_GAINS_FILE",
    "load_best_fixed_gains",
    "grid_search_fixed_gains",
]

BASELINES = ("orbital", "pdplus", "computed-torque", "best-fixed-gains")
"""The v0 names (kept: every version has them)."""
FIXED_BASELINES = ("orbital", "pdplus", "high-gain")
TUNED_BASELINES = (
    "best-fixed-gains",
    "computed-torque",
    "orbital-computed-torque",
    "pid",
    "orbital-pid",
    "adaptive",
    "orbital-adaptive",
    "deflection",
    "spong",
    "orbital-spong",
    "spong-adaptive",
    "oracle",
)
HIGH_GAIN_KP = (1e5, 1e5, 2e4)
HIGH_GAIN_KD = (600.0, 600.0, 150.0)
BEST_FIXED_GAINS_FILE = shipped_file(CONFIGS, "best_fixed_gains.yaml")


class ConstantPolicy:
    """A policy that returns the same action for every observation.

    Attributes:
        name: the policy's name in tables.
        action: float32 action, shape (n,), in [-1, 1].
        env_kwargs: the env arguments this policy is meant for (base controller, action
            mode, gains); the evaluator builds its env from them.
        env_id: the env id it was made for (None: any).
        tuned_on: the preset its values were tuned on (None: not tuned).
        note: what a report should say about it (e.g. a fallback tuning), or None.
    """

    def __init__(
        self,
        name: str,
        action: np.ndarray,
        env_kwargs: dict[str, Any],
        env_id: str | None = None,
        tuned_on: str | None = None,
        note: str | None = None,
    ) -> None:
        self.name = name
        self.action = np.asarray(action, dtype=np.float32)
        self.env_kwargs = dict(env_kwargs)
        self.env_id = env_id
        self.tuned_on = tuned_on
        self.note = note

    def predict(
        self,
        observation: np.ndarray,
        state: Any = None,
        episode_start: np.ndarray | None = None,
        deterministic: bool = True,
    ) -> tuple[np.ndarray, Any]:
        """SB3's signature: a batch of observations (n_env, obs_dim) gives a batch of
        actions (n_env, n); a single observation gives one action."""
        observation = np.asarray(observation)
        if observation.ndim == 2:
            return np.tile(self.action, (observation.shape[0], 1)), state
        return self.action.copy(), state

    def __repr__(self) -> str:
        return f"ConstantPolicy({self.name!r}, action={self.action.tolist()})"


def load_best_fixed_gains(path: str | Path = BEST_FIXED_GAINS_FILE) -> dict[str, Any]:
    """The stored v0 grid-search result: `action` (6 exponents), `kp_multiplier`,
    `kd_multiplier`, and how it was found.

    Raises:
        ValueError: the file is missing or malformed.
    """
    import yaml

    path = Path(path)
    if not path.is_file():
        raise ValueError(
            f"best-fixed-gains file not found: {path} "
            "(run python -m irb140_agents.baselines.analytic --search)"
        )
    data = yaml.safe_load(path.read_text())
    action = np.asarray(data.get("action", []), dtype=float) if isinstance(data, dict) else None
    if action is None or action.shape != (6,) or not np.all(np.abs(action) <= 1):
        raise ValueError(f"{path}: expected 'action': 6 gain exponents in [-1, 1]")
    return data


def is_baseline(name: str) -> bool:
    """Whether `name` is a baseline's name (`best-fixed-gains:<preset>` included)."""
    base = name.split(":", 1)[0] if name.startswith("best-fixed-gains:") else name
    return base in FIXED_BASELINES or base in TUNED_BASELINES


def make_baseline(
    name: str,
    env_id: str | None = None,
    randomization: str | None = None,
    tuned_file: str | Path | None = None,
) -> ConstantPolicy:
    """The analytic baseline called `name` for `env_id` (default: the latest version),
    its tuned values those of preset `randomization` (see the module docstring).

    Raises:
        ValueError: an unknown name (listing the choices), a tuned name without a preset
            or without a tuned entry, or a missing or malformed tuned file.
    """
    from irb140_env.control import PAPER_KD, PAPER_KP

    from ..env_versions import (
        check_preset,
        env_version,
        fallback_preset_for,
        latest_env_id,
        per_joint_gains,
    )

    if not is_baseline(name):
        choices = [*FIXED_BASELINES, *TUNED_BASELINES, "best-fixed-gains:<preset>"]
        raise ValueError(f"unknown baseline {name!r}; choose from {choices}")
    env_id = env_id or latest_env_id()
    version = env_version(env_id)
    gains = {"action_mode": "gains", "kp": PAPER_KP, "kd": PAPER_KD}
    if name in ("orbital", "pdplus"):
        return ConstantPolicy(name, np.zeros(6), {"base_controller": name, **gains}, env_id)
    if name == "high-gain":
        return _high_gain(env_id, version, per_joint_gains(env_id))
    untuned = UNTUNED_BY_VERSION.get(version, {}).get(name)
    if tuned_file is None and untuned is not None:
        return untuned(name, env_id)

    from .tuned_store import load_tuned, tuned_entry, tuned_file_for

    baseline, preset, fixed_preset = name, randomization, False
    if name.startswith("best-fixed-gains:"):
        baseline, preset, fixed_preset = "best-fixed-gains", name.split(":", 1)[1], True
    if preset is None:
        raise ValueError(f"baseline {name!r} needs a preset (its tuned values are per preset)")
    check_preset(env_id, preset)
    path = Path(tuned_file) if tuned_file is not None else tuned_file_for(env_id)
    data = load_tuned(path)
    if data.get("env_id") and env_version(data["env_id"]) != version:
        raise ValueError(f"{path} holds {data['env_id']} baselines, not {env_id}'s")
    fallback = preset if fixed_preset else fallback_preset_for(env_id)
    entry, tuned_on = tuned_entry(data, baseline, preset, fallback)
    note = None
    if tuned_on != preset:
        note = f"no {baseline} tuned on {preset!r}: uses the {tuned_on!r} tuning"
    return ConstantPolicy(
        name, np.asarray(entry["action"]), dict(entry["env_kwargs"]), env_id, tuned_on, note
    )


def _paper_gains(name: str, env_id: str) -> ConstantPolicy:
    """`name` as the base controller at the paper's gains, zero action."""
    from irb140_env.control import PAPER_KD, PAPER_KP

    env_kwargs = {"base_controller": name, "action_mode": "gains", "kp": PAPER_KP, "kd": PAPER_KD}
    return ConstantPolicy(name, np.zeros(6), env_kwargs, env_id)


def _grid_searched(name: str, env_id: str) -> ConstantPolicy:
    """The grid-search result of `configs/best_fixed_gains.yaml` on orbital PD+."""
    data = load_best_fixed_gains()
    env_kwargs = {"base_controller": "orbital", **data.get("env_kwargs", {})}
    tuned_on = data.get("randomization")
    return ConstantPolicy(name, np.asarray(data["action"]), env_kwargs, env_id, tuned_on)


UNTUNED_BY_VERSION = {0: {"computed-torque": _paper_gains, "best-fixed-gains": _grid_searched}}
"""Tuned names that a version defines without its tuned file (v0 keeps the meaning they
had: computed torque at the paper's gains, the grid search's fixed gains), by version
and name: a builder (name, env_id) -> ConstantPolicy. An explicit `tuned_file` reads the
file instead."""


def _high_gain(env_id: str, version: int, per_joint: bool) -> ConstantPolicy:
    """The probe on orbital PD+: per-joint base gains where the env takes them; on v0
    (one Kp, Kd for all joints) the joint-1 gains as base gains and the joint-3 ratios
    as constant exponents of its `gain_range ** a` action (gain_range 5: Kp x 1/5,
    Kd x 1/4)."""
    name = "high-gain"
    if per_joint:
        kwargs = {"kp": list(HIGH_GAIN_KP), "kd": list(HIGH_GAIN_KD)}
        env_kwargs = {"base_controller": "orbital", "action_mode": "gains", **kwargs}
        return ConstantPolicy(name, np.zeros(6), env_kwargs, env_id)
    if version != 0:
        raise ValueError(f"{env_id} takes no per-joint gains: cannot build {name!r}")
    gain_range = 5.0
    kp, kd = np.asarray(HIGH_GAIN_KP), np.asarray(HIGH_GAIN_KD)
    action = np.log(np.r_[kp / kp[0], kd / kd[0]]) / np.log(gain_range)
    env_kwargs = {
        "base_controller": "orbital",
        "action_mode": "gains",
        "kp": float(kp[0]),
        "kd": float(kd[0]),
        "gain_range": gain_range,
    }
    return ConstantPolicy(name, action, env_kwargs, env_id)


def _mean_rms(action: np.ndarray, seeds: list[int], env_kwargs: dict[str, Any]) -> float:
    from ..evaluation.loop import evaluate_policy

    policy = ConstantPolicy("search", action, {"base_controller": "orbital", **env_kwargs})
    summary, _ = evaluate_policy(policy, seeds, randomization=env_kwargs.get("randomization"))
    return summary["path_error_rms_mm_mean"]


def grid_search_fixed_gains(
    seeds: list[int],
    levels: int = 9,
    env_kwargs: dict[str, Any] | None = None,
    refine_rounds: int = 1,
    log=print,
) -> dict[str, Any]:
    """Constant gain exponents minimising the mean RMS path error on the robots `seeds`.

    A full 6-D grid is out of reach (9^6 points), so the search runs in two stages over
    the exponents a ∈ [-1, 1] (multipliers `gain_range ** a`): a `levels` x `levels` grid
    over a joint-common (a_Kp, a_Kd), then `refine_rounds` of coordinate descent over
    the six per-joint exponents on the same levels.

    Returns:
        A dict with `action`, `kp_multiplier`, `kd_multiplier`, `path_error_rms_mm_mean`
        (on `seeds`), the orbital reference value and the search settings.
    """
    env_kwargs = {"randomization": "paper", **(env_kwargs or {})}
    grid = np.linspace(-1.0, 1.0, levels)
    scores: dict[tuple, float] = {}

    def score(action: np.ndarray) -> float:
        key = tuple(np.round(action, 6))
        if key not in scores:
            scores[key] = _mean_rms(action, seeds, env_kwargs)
        return scores[key]

    orbital_rms = score(np.zeros(6))
    best, best_score = np.zeros(6), orbital_rms
    for a_kp in grid:
        for a_kd in grid:
            action = np.r_[np.full(3, a_kp), np.full(3, a_kd)]
            value = score(action)
            if value < best_score:
                best, best_score = action, value
    log(f"joint-common grid: best {best.tolist()} -> {best_score:.3f} mm")
    for _ in range(refine_rounds):
        for index in range(6):
            for level in grid:
                action = best.copy()
                action[index] = level
                value = score(action)
                if value < best_score:
                    best, best_score = action, value
        log(f"coordinate descent: best {best.tolist()} -> {best_score:.3f} mm")
    gain_range = float(env_kwargs.get("gain_range", 4.0))
    multipliers = gain_range**best
    return {
        "action": [float(v) for v in best],
        "kp_multiplier": [round(float(v), 4) for v in multipliers[:3]],
        "kd_multiplier": [round(float(v), 4) for v in multipliers[3:]],
        "path_error_rms_mm_mean": round(float(best_score), 4),
        "orbital_path_error_rms_mm_mean": round(float(orbital_rms), 4),
        "search": {
            "training_seeds": [int(s) for s in seeds],
            "levels": levels,
            "refine_rounds": refine_rounds,
            "evaluated_points": len(scores),
        },
        "env_kwargs": {k: v for k, v in env_kwargs.items() if k != "randomization"},
        "randomization": env_kwargs["randomization"],
    }


def _main(argv: list[str] | None = None) -> int:
    import argparse
    import time

    import yaml

    parser = argparse.ArgumentParser(description="grid search of the best fixed gains")
    parser.add_argument("--search", action="store_true", required=True)
    parser.add_argument("--robots", type=int, default=8, help="training robots: seeds 0..N-1")
    parser.add_argument("--levels", type=int, default=9)
    parser.add_argument("--rounds", type=int, default=2, help="coordinate-descent rounds")
    parser.add_argument("--out", default=str(BEST_FIXED_GAINS_FILE))
    args = parser.parse_args(argv)
    start = time.perf_counter()
    result = grid_search_fixed_gains(
        list(range(args.robots)), levels=args.levels, refine_rounds=args.rounds
    )
    result["search"]["wall_time_s"] = round(time.perf_counter() - start, 1)
    header = (
        "# best-fixed-gains: constant orbital PD+ gain exponents a (multiplier gain_range**a)\n"
        "# minimising the mean RMS path error on the training robots (reset seeds listed).\n"
        "# Regenerate: python -m irb140_agents.baselines.analytic --search\n"
    )
    from irb140_env.files import write_text

    write_text(args.out, header + yaml.safe_dump(result, sort_keys=False))
    print(yaml.safe_dump(result, sort_keys=False))
    return 0


if __name__ == "__main__":
    raise SystemExit(_main())
