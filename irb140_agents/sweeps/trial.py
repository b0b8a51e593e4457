"""A sweep's trial (`irb140_agents.sweeps.sweep`): `run_trial`, the Tune trainable that trains
one configuration with one seed into its own folder and reports every periodic
evaluation, with what it needs besides its Tune config (`SweepContext`), its identity and
folder, and the runs an earlier attempt or experiment left there (a complete run is
reported again, a grid trial takes over its configuration's and seed's folder). Ray and
the training (torch, Stable-Baselines3) are imported only when a trial runs."""

from __future__ import annotations

import csv
import json
import math
import os
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import yaml

from irb140_env import files

from ..training.config import TrainConfig
from .config import apply_overrides, variant_id

__all__ = ["SweepContext", "run_trial"]

_TRIAL_INDEX = "__trial_index__"  # ray.tune.search.repeater.TRIAL_INDEX


@dataclass(frozen=True)
class SweepContext:
    """What every trial needs besides its Tune config (passed by `tune.with_parameters`)."""

    spec: dict[str, Any]  # SweepSpec.to_dict()
    out: str  # absolute sweep folder


def _trial_identity(config: dict[str, Any], spec: dict[str, Any]) -> tuple[str, dict, int]:
    """(configuration id, its dotted-path values, training seed) of a Tune config."""
    if "variant" in config:  # grid
        variant = config["variant"]
        values, config_id = dict(variant["values"]), str(variant["id"])
    else:  # search
        values = dict(config.get("values", {}))
        config_id = variant_id(values)
    seed = int(config["seed"]) if "seed" in config else int(spec["seeds"][config[_TRIAL_INDEX]])
    return config_id, values, seed


def _trial_folder(out: str | Path, config_id: str, seed: int, trial_id: str) -> Path:
    return Path(out) / "trials" / f"{config_id}_seed{seed}_{trial_id}"


def _evaluation_rows(folder: Path, up_to: float = math.inf) -> list[dict[str, float]]:
    """The rows of `folder`/evaluations.csv up to `up_to` env steps; [] for a missing or
    damaged file (a row that is not all numbers, or without `timesteps`)."""
    try:
        with (folder / "evaluations.csv").open() as f:
            rows = [{k: float(v) for k, v in row.items()} for row in csv.DictReader(f)]
    except (OSError, ValueError, TypeError, csv.Error):
        return []
    if not all("timesteps" in row for row in rows):
        return []
    return [row for row in rows if row["timesteps"] <= up_to]


def _completed_run(folder: Path, budget: int) -> list[dict[str, float]] | None:
    """The evaluation rows of a training run in `folder` that reached `budget` steps and
    wrote everything (the bundle agent.zip is train()'s last file), else None (a damaged
    summary or evaluations.csv included: the run is then continued from its checkpoint)."""
    try:
        summary = json.loads((folder / "summary.json").read_text())
        steps = int(summary.get("timesteps", 0))
    except (OSError, ValueError, TypeError, AttributeError):
        return None
    if not (folder / "agent.zip").is_file() or steps < budget:
        return None
    rows = _evaluation_rows(folder)
    if not rows or rows[-1]["timesteps"] < budget:
        return None
    return rows


def _adopt_folder(folder: Path, config_id: str, seed: int, config: TrainConfig) -> bool:
    """A grid trial without a folder takes over the folder of the same configuration and
    seed that an earlier experiment left (one rebuilt after its Tune state was lost: its
    trial ids are new), renamed to its own; only a folder trained with the same config.
    Returns whether it did. In a grid (configuration, seed) names one trial, so no two
    trials compete for a folder."""
    if folder.exists():
        return False
    candidates = []
    for old in folder.parent.glob(f"{config_id}_seed{seed}_*"):
        if not old.is_dir() or files.is_temp_file(old):
            continue
        try:
            saved = TrainConfig.from_dict(
                yaml.safe_load((old / "config.yaml").read_text()), source=str(old)
            ).to_dict()
        except (OSError, ValueError, TypeError, yaml.YAMLError):
            continue  # not a run this trial can continue
        wanted = config.to_dict()
        if {k: v for k, v in saved.items() if k not in ("timesteps", "seed")} != {
            k: v for k, v in wanted.items() if k not in ("timesteps", "seed")
        }:
            continue
        checkpoints = len(list(old.glob("checkpoints/rl_model_*_steps.zip")))
        candidates.append(((old / "agent.zip").is_file(), checkpoints, old.name, old))
    if not candidates:
        return False
    os.rename(max(candidates)[-1], folder)
    return True


def run_trial(config: dict[str, Any], context: SweepContext) -> None:
    """The Tune trainable: train one configuration with one seed into its own folder and
    `tune.report` every periodic evaluation (the final one included).

    A retried or resumed trial continues from the latest checkpoint in its folder, or
    starts afresh in an emptied folder when there is none; a folder that holds a complete
    run is reported again, not retrained. `resumed_from_timesteps` in every report says
    which. The trial keeps at most its `resources.cpu` cores busy (`OMP_NUM_THREADS`,
    which caps the physics and torch threads: `irb140_env.sim.physics.usable_cores`).
    """
    import ray
    from ray import tune

    from ..training import train as training

    os.environ["OMP_NUM_THREADS"] = str(max(1, int(context.spec["resources"]["cpu"])))

    train, find_checkpoint = training.train, training.find_checkpoint
    spec = context.spec
    config_id, values, seed = _trial_identity(config, spec)
    trial_id = tune.get_context().get_trial_id()
    folder = _trial_folder(context.out, config_id, seed, trial_id)
    train_config = TrainConfig.from_dict(apply_overrides(spec["base"], values), source=spec["name"])
    budget = int(spec["timesteps"])
    extra = {
        "config_id": config_id,
        "seed": seed,
        "node_id": ray.get_runtime_context().get_node_id(),
    }
    adopted = "variant" in config and _adopt_folder(folder, config_id, seed, train_config)
    completed = _completed_run(folder, budget)
    if completed is not None:
        # Trained to the budget by an attempt whose end Tune did not record (interrupted
        # or failed between train() returning and Tune marking the trial finished).
        extra["resumed_from_timesteps"] = int(completed[-1]["timesteps"])
        for row in completed:
            tune.report({**row, **extra})
        return
    try:  # train()'s own choice: the latest checkpoint with its statistics
        checkpoint = find_checkpoint(folder, normalize=train_config.normalize is not None)
    except ValueError:
        checkpoint = None  # nothing to continue from: start afresh, clearing the folder
    extra["resumed_from_timesteps"] = 0 if checkpoint is None else max(checkpoint.steps, 0)
    if adopted and checkpoint is not None:
        # A rebuilt experiment knows nothing of the evaluations before the checkpoint.
        for row in _evaluation_rows(folder, up_to=checkpoint.steps):
            tune.report({**row, **extra})

    def report(row: dict[str, float]) -> None:
        tune.report({**row, **extra})

    train(
        train_config,
        folder,
        timesteps=budget,
        seed=seed,
        resume=None if checkpoint is None else folder,
        overwrite=checkpoint is None,
        progress_bar=False,
        on_evaluation=report,
    )
