"""What a resumed sweep finds on disk (`irb140_agents.sweeps.sweep`): the sweep it was started
with (sweep.json), whether Tune's state (`tune/`) can be restored (checked before Tune
reads it: Tune itself would silently restart every trial) and whether its per-trial
files are whole, setting a damaged state aside as `tune.damaged-N`, and the refusal of a
search whose state is lost. Ray is imported only when the checks run."""

from __future__ import annotations

import json
from pathlib import Path
from typing import Any

__all__: list[str] = []


def _read_saved_spec(saved: Path) -> dict[str, Any]:
    """sweep.json, the sweep a folder was started with.

    Raises:
        ValueError: unreadable or not a sweep (one line naming the file).
    """
    try:
        data = json.loads(saved.read_text())
    except (OSError, ValueError) as error:
        reason = getattr(error, "strerror", None) or type(error).__name__
        data, problem = None, f"unreadable ({reason})"
    else:
        problem = "not a sweep record"
    if not isinstance(data, dict) or not {"name", "base", "timesteps", "seeds"} <= set(data):
        raise ValueError(
            f"{saved} is damaged ({problem}): it records the sweep this folder was started "
            "with, so --resume cannot check --config against it; restore the file, or start "
            "the sweep afresh with another --out"
        )
    return data


_STATE_FILES = (
    "basic-variant-state-*.json",  # the grid's generator (a pickle despite the suffix)
    "search_gen_state-*.json",  # the search wrappers (Repeater)
    "searcher-state-*.pkl",  # Optuna's study
    "callback-states-*.pkl",
)


def _tune_state_problem(experiment: Path) -> str | None:
    """Why `Tuner.restore` cannot continue the experiment in `experiment`, else None.

    Reads what Tune's restore reads (tuner.pkl, the newest experiment_state-*.json with
    every trial in it, the newest state of the search algorithm and callbacks), since
    Tune itself, on a damaged experiment state, logs the error and silently starts the
    whole experiment again.
    """
    import pickle

    import ray.cloudpickle as cloudpickle
    from ray.tune.experiment import Trial
    from ray.tune.experiment.trial import _TrainingRunMetadata
    from ray.tune.utils.serialization import _loads_with_cloudpickle

    if not experiment.is_dir():
        return f"{experiment} is missing"
    tuner = experiment / "tuner.pkl"
    if not tuner.is_file():
        return f"{experiment} has no tuner.pkl (deleted or never finished writing)"
    try:
        pickle.loads(tuner.read_bytes())
    except Exception as error:
        return f"{tuner} is damaged ({type(error).__name__})"
    states = sorted(p.name for p in experiment.glob("experiment_state-*.json"))
    if not states:
        return f"{experiment} has no experiment_state-*.json"
    newest = experiment / states[-1]  # Tune's choice: the greatest name
    try:
        state = _loads_with_cloudpickle(newest.read_bytes())
        _ = state["runner_data"]["_metric"]
        if not state["trial_data"]:
            raise ValueError("no trials")
        for trial, metadata in state["trial_data"]:
            Trial.from_json_state(trial, stub=True)
            _TrainingRunMetadata.from_json_state(metadata)
    except Exception as error:
        return f"{newest} is damaged ({type(error).__name__})"
    for pattern in _STATE_FILES:
        found = sorted(p.name for p in experiment.glob(pattern))
        if found:
            try:
                cloudpickle.loads((experiment / found[-1]).read_bytes())
            except Exception as error:
                return f"{experiment / found[-1]} is damaged ({type(error).__name__})"
    return None


def _set_aside(experiment: Path) -> Path | None:
    """Move a damaged Tune folder out of the way (kept, not deleted): `tune.damaged-N`."""
    if not experiment.exists():
        return None
    n = 1
    while (aside := experiment.with_name(f"{experiment.name}.damaged-{n}")).exists():
        n += 1
    experiment.rename(aside)
    return aside


def _trial_files_problem(experiment: Path) -> str | None:
    """A per-trial file of Tune's that Tune or `records._records` reads back
    (params.json, every row of result.json, error.pkl) and that is not whole, else None."""
    import ray.cloudpickle as cloudpickle

    if not experiment.is_dir():
        return None
    for folder in sorted(p for p in experiment.iterdir() if p.is_dir()):
        for name in ("params.json", "result.json", "error.pkl"):
            path = folder / name
            if not path.is_file():
                continue
            try:
                data = path.read_bytes()
                if name == "error.pkl":
                    cloudpickle.loads(data)
                elif name == "params.json":
                    json.loads(data)
                else:
                    for line in data.decode().splitlines():
                        if line.strip():
                            json.loads(line)
            except Exception as error:
                return f"{path} is damaged ({type(error).__name__})"
    return None


def _search_lost(out: Path, problem: str) -> str:
    return (
        f"cannot resume {out}: {problem}, and a search cannot continue without it (Optuna's "
        f"proposals are not in the trial folders); start it afresh with another --out (the "
        f"trained trials stay in {out / 'trials'})"
    )
