"""`irb140 sweep` on an embedded Ray: the shipped smoke sweep end to end, a failed trial
retried from its checkpoint, and an interrupted sweep resumed without rerunning its
finished trials."""

import csv
import json
import os
import signal
import threading
import time
from pathlib import Path

import pytest
import yaml

pytest.importorskip("ray.tune")
pytest.importorskip("stable_baselines3")

from irb140_agents.resources import shipped_folder  # noqa: E402
from irb140_agents.sweeps.config import load_sweep  # noqa: E402
from irb140_agents.sweeps.sweep import connect, run_sweep, run_trial  # noqa: E402
from irb140_env.cli import main  # noqa: E402

ROOT = Path(__file__).resolve().parents[1]
CONFIGS = shipped_folder("configs")
SMOKE = CONFIGS / "sweep_smoke.yaml"


def tiny_sweep(folder: Path, seeds: int, cpu: float = 1.0, max_failures: int = 1) -> Path:
    """The smoke sweep's trial at half its budget: 1 536 steps, evaluation at 768."""
    data = yaml.safe_load(SMOKE.read_text())
    data["train_config"] = str(CONFIGS / data["train_config"])
    data["overrides"]["eval"] = {"episodes": 1, "seed": 10_000, "freq": 768}
    data.update(timesteps=1536, seeds=seeds, max_failures=max_failures, resources={"cpu": cpu})
    data.pop("grid")
    path = folder / "tiny.yaml"
    path.write_text(yaml.safe_dump(data))
    return path


def search_sweep(folder: Path) -> Path:
    """3 Optuna proposals x 2 seeds at 2 048 steps, ASHA from 512 steps."""
    data = yaml.safe_load(tiny_sweep(folder, seeds=2).read_text())
    data["overrides"]["eval"]["freq"] = 512
    data["timesteps"] = 2048
    data["search"] = {
        "num_samples": 3,
        "seed": 0,
        "space": {
            "hyperparameters.learning_rate": {"loguniform": [1.0e-4, 3.0e-3]},
            "hyperparameters.gamma": {"choice": [0.98, 0.99]},
            "hyperparameters.n_epochs": {"randint": [2, 5]},
        },
    }
    data["scheduler"] = {"asha": {"grace_period": 512, "reduction_factor": 2}}
    path = folder / "search.yaml"
    path.write_text(yaml.safe_dump(data))
    return path


def test_search_maps_to_optuna_repeated_over_seeds_and_asha(tmp_path):
    from ray.tune.schedulers import ASHAScheduler
    from ray.tune.search import Repeater
    from ray.tune.search.optuna import OptunaSearch
    from ray.tune.search.sample import Categorical, Float, Integer

    from irb140_agents.sweeps.sweep import _param_space, _tune_config

    spec = load_sweep(search_sweep(tmp_path))
    space = _param_space(spec)["values"]
    rate = space["hyperparameters.learning_rate"]
    assert isinstance(rate, Float) and (rate.lower, rate.upper) == (1.0e-4, 3.0e-3)
    epochs = space["hyperparameters.n_epochs"]
    assert isinstance(epochs, Integer) and (epochs.lower, epochs.upper) == (2, 5)
    assert isinstance(space["hyperparameters.gamma"], Categorical)
    config = _tune_config(spec)
    assert isinstance(config.search_alg, Repeater) and config.search_alg.repeat == 2
    assert isinstance(config.search_alg.searcher, OptunaSearch)
    assert config.num_samples == 3 * 2 and (config.metric, config.mode) == (spec.metric, "min")
    assert isinstance(config.scheduler, ASHAScheduler)


def test_smoke_sweep_end_to_end(tmp_path):
    """The README's smoke sweep: 4 trials complete, one row per configuration with its
    IQM and CI, each trial a complete `irb140 train` folder whose own final evaluation is
    the value the table aggregates. Starts and stops its own embedded Ray."""
    out, report_path = tmp_path / "sweep", tmp_path / "out.json"
    argv = ["sweep", "--config", str(SMOKE), "--out", str(out), "--json", str(report_path)]
    start = time.perf_counter()
    assert main([*argv, "--quiet"]) == 0
    print(f"smoke sweep: {time.perf_counter() - start:.1f} s")
    import ray

    assert not ray.is_initialized(), "the embedded Ray was not shut down"
    report = json.loads(report_path.read_text())
    assert report["trials"]["terminated"] == 4 and report["trials"]["errored"] == 0
    assert len(report["rows"]) == 2
    for row in report["rows"]:
        assert row["n"] == 2 and sorted(row["seeds"]) == [0, 100]
        low, high = row["ci95"]
        assert low <= row["iqm"] <= high and row["min"] <= row["median"] <= row["max"]
        assert row["best_trial"] in {t["folder"] for t in report["trial_records"]}
    for trial in report["trial_records"]:
        folder = Path(trial["folder"])
        for name in ("model.zip", "vecnormalize.pkl", "evaluations.csv", "agent.zip"):
            assert (folder / name).is_file(), (folder, name)
        summary = json.loads((folder / "summary.json").read_text())
        assert summary["timesteps"] >= 3072 and summary["seed"] == trial["seed"]
        assert trial["metric"] == pytest.approx(summary["final_eval"]["score_mm_mean"])
    assert (out / "learning_curves.png").stat().st_size > 10_000
    assert json.loads((out / "results.json").read_text())["rows"] == report["rows"]


@pytest.fixture(scope="module")
def ray_local():
    """One embedded Ray for the fault tests (run_sweep reuses a running Ray)."""
    import ray

    connect(None)
    yield
    ray.shutdown()


@pytest.mark.slow  # a Ray sweep with a fault and a resume (90-140 s on 2 cores)
def test_failed_trial_is_retried_from_its_checkpoint(tmp_path, ray_local):
    """The trial raises in its first attempt after its first evaluation (768 steps); Tune
    retries it (max_failures 1) and the retry continues from the latest checkpoint to the
    full budget. Without retries the same failure leaves the trial failed."""
    marker = tmp_path / "failed_once"

    def flaky(config, context):
        import irb140_agents.training.train

        real_train = irb140_agents.training.train.train

        def train_failing_once(*args, on_evaluation, **kwargs):
            def report(row):
                on_evaluation(row)
                if not marker.exists() and row["timesteps"] >= 768:
                    marker.touch()
                    raise RuntimeError("injected failure after the first evaluation")

            return real_train(*args, on_evaluation=report, **kwargs)

        irb140_agents.training.train.train = train_failing_once
        try:
            run_trial(config, context)
        finally:
            irb140_agents.training.train.train = real_train

    spec = load_sweep(tiny_sweep(tmp_path, seeds=1, max_failures=1))
    run = run_sweep(spec, tmp_path / "retried", verbose=0, trainable=flaky)
    assert marker.exists(), "the failure was not injected"
    (trial,) = run.trials
    assert trial.status == "TERMINATED" and trial.timesteps >= 1536
    rows = _results(run.out / "tune" / Path(trial.folder).name)
    # Checkpoints every 10 % of the run (153 steps): the latest before the failure.
    assert 0 < rows[-1]["resumed_from_timesteps"] <= 768, "the retry did not continue"
    with (Path(trial.folder) / "evaluations.csv").open() as f:
        steps = [float(row["timesteps"]) for row in csv.DictReader(f)]
    assert steps[-1] >= 1536 and steps == sorted(set(steps)), steps

    marker.unlink()
    spec.max_failures = 0
    run = run_sweep(spec, tmp_path / "failed", verbose=0, trainable=flaky)
    assert [t.status for t in run.trials] == ["ERROR"] and run.errored


def _results(tune_trial: Path) -> list[dict]:
    """The results Tune recorded for a trial (its folder under OUT/tune)."""
    return [json.loads(line) for line in (tune_trial / "result.json").read_text().splitlines()]


@pytest.mark.slow  # a Ray sweep with a fault and a resume (90-140 s on 2 cores)
def test_interrupted_sweep_resumes_without_rerunning_finished_trials(tmp_path, ray_local):
    """Ctrl-C (SIGINT) once the first of 3 sequential trials has finished: the command
    exits 130 naming the resume command; `--resume` runs the rest, and the finished
    trial's folder and results are untouched."""
    path = tiny_sweep(tmp_path, seeds=3, cpu=2.0)  # one trial at a time on 2 CPUs
    out = tmp_path / "sweep"
    argv = ["sweep", "--config", str(path), "--out", str(out), "--quiet"]

    def interrupt_after_first_trial():
        deadline = time.monotonic() + 300
        while time.monotonic() < deadline:
            if list(out.glob("trials/*/agent.zip")):
                os.kill(os.getpid(), signal.SIGINT)  # Tune's handler stops the run
                return
            time.sleep(0.1)

    watcher = threading.Thread(target=interrupt_after_first_trial, daemon=True)
    watcher.start()
    assert main(argv) == 130
    watcher.join()
    # The trials that train() completed (Tune may not have recorded the last one's end).
    finished = {p.parent: _stamp(p.parent) for p in out.glob("trials/*/agent.zip")}
    assert 1 <= len(finished) < 3, finished

    assert main([*argv, "--resume"]) == 0
    report = json.loads((out / "results.json").read_text())
    assert report["trials"]["terminated"] == 3 and report["rows"][0]["n"] == 3
    assert len(list(out.glob("trials/*/agent.zip"))) == 3
    for folder, stamp in finished.items():
        assert _stamp(folder) == stamp, f"{folder.name} was trained again"


def _stamp(folder: Path) -> dict[str, int]:
    """Modification times of a training folder's results."""
    names = ("model.zip", "vecnormalize.pkl", "evaluations.csv", "summary.json", "agent.zip")
    return {name: (folder / name).stat().st_mtime_ns for name in names}


@pytest.mark.slow
def test_two_node_cluster_runs_the_smoke_sweep_through_its_address(tmp_path):
    """scripts/sweep_cluster.py: a head and a worker node (separate raylets, one CPU each)
    on this machine; `irb140 sweep --address` runs the 4 smoke trials on both."""
    import subprocess
    import sys

    result = subprocess.run(
        [sys.executable, str(ROOT / "scripts" / "sweep_cluster.py"), "--out", str(tmp_path)],
        capture_output=True,
        text=True,
        timeout=900,
    )
    assert result.returncode == 0, result.stdout[-2000:] + result.stderr[-2000:]
    assert "OK: 4 trials, both nodes" in result.stdout


@pytest.mark.slow
def test_search_with_asha_runs_every_proposal_over_the_seeds(tmp_path, ray_local):
    spec = load_sweep(search_sweep(tmp_path))
    run = run_sweep(spec, tmp_path / "search", verbose=0)
    assert len(run.finished) == 6
    by_config = {}
    for trial in run.trials:
        by_config.setdefault(trial.config_id, []).append(trial)
    assert len(by_config) == 3 and all(
        sorted(t.seed for t in trials) == [0, 100] for trials in by_config.values()
    )
    assert all(512 <= t.timesteps <= 2048 for t in run.trials)
    assert any(t.timesteps == 2048 for t in run.trials), "ASHA stopped every trial"
