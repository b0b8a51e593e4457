"""Sweep YAMLs, the results table's statistics and `irb140 sweep` under bad input (no Ray
cluster is started here)."""

import socket
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest
import yaml

pytest.importorskip("rliable")

from irb140_agents.resources import shipped_folder  # noqa: E402
from irb140_agents.sweeps.config import METRICS, SEED_STRIDE, apply_overrides, load_sweep  # noqa: E402
from irb140_agents.sweeps.results import (  # noqa: E402
    format_table,
    interval_estimate,
    iqm_per_point,
    summarize,
)
from irb140_agents.sweeps.sweep import SweepRun, TrialRecord  # noqa: E402
from irb140_env.cli import main  # noqa: E402

CONFIGS = shipped_folder("configs")
TRAIN_CONFIG = str(CONFIGS / "ppo_gains.yaml")


def write_sweep(folder: Path, **keys) -> Path:
    data = {"train_config": TRAIN_CONFIG, "timesteps": 3072, "seeds": 2, **keys}
    path = folder / "sweep.yaml"
    path.write_text(yaml.safe_dump(data))
    return path


def test_shipped_sweeps_load():
    smoke = load_sweep(CONFIGS / "sweep_smoke.yaml")
    assert smoke.n_configurations() == 2 and smoke.seeds == [0, SEED_STRIDE]
    assert smoke.n_trials() == 4 and smoke.timesteps < 10_000
    config = smoke.train_config(smoke.variants()[1].values)
    assert config.hyperparameters["learning_rate"] == 0.001
    assert config.env_kwargs["laps"] == 1 and config.n_envs == 2
    gains = load_sweep(CONFIGS / "sweep_seeds_gains.yaml")
    shipped = yaml.safe_load((CONFIGS / "ppo_gains_n8.yaml").read_text())
    assert gains.n_configurations() == 1 and len(gains.seeds) == 5
    assert gains.seeds[0] == shipped["seed"], "seed 0 is the shipped agent's training run"
    assert gains.timesteps == shipped["timesteps"]
    assert gains.train_config({}).hyperparameters == shipped["hyperparameters"]


def test_the_v2_agent_sweep_trains_its_config_unchanged_over_five_seeds():
    sweep = load_sweep("sweep_seeds_gains_residual_v2")
    shipped = yaml.safe_load((CONFIGS / "ppo_gains_residual_v2.yaml").read_text())
    assert sweep.n_configurations() == 1 and len(sweep.seeds) == 5
    assert sweep.seeds[0] == shipped["seed"] and sweep.timesteps == shipped["timesteps"]
    config = sweep.train_config({})
    assert config.env_id == "IRB140/CircleTracking-v2"
    assert config.env_kwargs == shipped["env_kwargs"]


def test_shipped_sweeps_by_name_and_apart_from_the_training_configs():
    from irb140_agents.resources import shipped_configs, shipped_sweeps

    assert shipped_sweeps() == [
        "sweep_gains_v2_pilot",
        "sweep_gains_v2_pilot_industrial",
        "sweep_gains_v2_pilot_kd",
        "sweep_gains_v2_pilot_kd_8m",
        "sweep_gains_v2_pilot_kd_h16",
        "sweep_seeds_gains",
        "sweep_seeds_gains_residual_v2",
        "sweep_seeds_gains_residual_v2_union",
        "sweep_seeds_gains_v2",
        "sweep_seeds_gains_v2_1mm",
        "sweep_seeds_gains_v2_capped",
        "sweep_seeds_gains_v2_kd",
        "sweep_seeds_residual_v2",
        "sweep_seeds_residual_v2_1mm",
        "sweep_smoke",
    ]
    assert not set(shipped_sweeps()) & set(shipped_configs())
    assert load_sweep("sweep_smoke").to_dict() == load_sweep(CONFIGS / "sweep_smoke.yaml").to_dict()
    with pytest.raises(
        ValueError, match="sweep_seeds_gains, sweep_seeds_gains_residual_v2, sweep_seeds_gains_res"
    ):
        load_sweep("sweep_smok")


def test_sweeps_rank_by_the_benchmarks_one_score_by_default(tmp_path):
    """The periodic evaluation's `score_mm_mean` (the score the tuner, evaluate, benchmark
    and the agent report rank by) is the default metric, and every shipped sweep uses it."""
    from irb140_agents.resources import shipped_sweeps
    from irb140_agents.training.run_folder import EVAL_COLUMNS

    assert load_sweep(write_sweep(tmp_path)).metric == "score_mm_mean" == METRICS[0]
    assert set(METRICS) <= set(EVAL_COLUMNS)
    assert {load_sweep(name).metric for name in shipped_sweeps()} == {"score_mm_mean"}


def test_overrides_set_nested_paths_and_keep_the_base():
    base = {"hyperparameters": {"gamma": 0.99}, "env_kwargs": {}}
    out = apply_overrides(base, {"hyperparameters.learning_rate": 1e-3, "env_kwargs.laps": 1})
    assert out == {
        "hyperparameters": {"gamma": 0.99, "learning_rate": 1e-3},
        "env_kwargs": {"laps": 1},
    }
    assert base == {"hyperparameters": {"gamma": 0.99}, "env_kwargs": {}}


def test_training_seeds_never_share_robots():
    """Seed s trains on the robot streams s .. s + n_envs - 1: the stride keeps the seeds'
    streams apart and below the periodic evaluation's robots."""
    spec = load_sweep(CONFIGS / "sweep_seeds_gains.yaml")
    n_envs = spec.train_config({}).n_envs
    streams = [set(range(s, s + n_envs)) for s in spec.seeds]
    assert all(a.isdisjoint(b) for i, a in enumerate(streams) for b in streams[i + 1 :])
    assert max(max(s) for s in streams) < spec.base["eval"]["seed"]


@pytest.mark.parametrize(
    "keys, message",
    [
        ({"grid": {"hyperparameters.learning_rate": [1e-3]}, "colour": 1}, "unknown key"),
        ({"grid": {"hyperparameter.learning_rate": [1e-3]}}, "unknown key"),
        ({"overrides": {"n_env": 2}}, "unknown key"),
        ({"grid": {}}, "empty grid"),
        ({"grid": {"hyperparameters.learning_rate": []}}, "non-empty list"),
        ({"search": {"space": {}}}, "empty search space"),
        ({"search": {"num_samples": 2}}, "empty search space"),
        ({"search": {"space": {"hyperparameters.gamma": {"normal": [0, 1]}}}}, "distribution"),
        ({"search": {"space": {"hyperparameters.gamma": {"uniform": [1, 0]}}}}, "low < high"),
        ({"seeds": 0}, "seeds must be an integer >= 1"),
        ({"seeds": -2}, "seeds must be an integer >= 1"),
        ({"grid": {"seed": [1, 2]}}, "set by the sweep"),
        ({"metric": "reward"}, "unknown metric"),
        ({"resources": {"cpu": 0}}, "resources.cpu"),
        ({"seeds": 200}, "below the evaluation seed"),
        # every value of a search space, not only its first (issue 25, item 7)
        ({"search": {"space": {"hyperparameters.gamma": {"choice": [0.99, 5.0]}}}}, "5.0"),
        ({"search": {"space": {"hyperparameters.n_epochs": {"uniform": [2, 6]}}}}, "uniform"),
        (
            {"search": {"space": {"hyperparameters.n_steps": {"randint": [0, 64]}}}},
            "randint value 0",
        ),
        ({"grid": {"hyperparameters.n_epochs": [2, "abc"]}}, "n_epochs"),
        ({"resources": {"cpu": float("nan")}}, "finite"),
        ({"resources": {"gpu": float("inf")}}, "finite"),
    ],
)
def test_bad_sweeps_are_refused(tmp_path, keys, message):
    with pytest.raises(ValueError, match=message):
        load_sweep(write_sweep(tmp_path, **keys))


def run_cli(argv: list[str], capsys) -> tuple[int, list[str]]:
    """`irb140 ARGV` in-process: (exit code, stderr lines)."""
    try:
        code = main(argv)
    except SystemExit as exit_:  # argparse's errors
        code = exit_.code
    return code, capsys.readouterr().err.strip().splitlines()


def _free_port() -> int:
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


@pytest.mark.parametrize(
    "keys, extra, message",
    [
        ({"grid": {"hyperparameters.learning_rate": [1e-3]}, "colour": 1}, [], "unknown key"),
        ({"search": {"space": {}}}, [], "empty search space"),
        ({"seeds": 0}, [], "seeds"),
        ({}, ["--address", f"127.0.0.1:{_free_port()}"], "cannot reach a Ray cluster"),
        ({}, ["--address", "nowhere"], "bad --address"),
        ({}, ["--timesteps", "0"], "expected an integer >= 1"),
    ],
)
def test_cli_bad_input_exits_2_with_one_line(tmp_path, keys, extra, message, capsys):
    path = write_sweep(tmp_path, **keys)
    argv = ["sweep", "--config", str(path), "--out", str(tmp_path / "out"), *extra]
    code, lines = run_cli(argv, capsys)
    assert code == 2 and len(lines) == 1 and message in lines[0], lines
    assert not (tmp_path / "out").exists()


def test_cli_refuses_to_mix_sweeps_and_resume_nothing(tmp_path, capsys):
    path = write_sweep(tmp_path)
    out = tmp_path / "out"
    argv = ["sweep", "--config", str(path), "--out", str(out)]
    code, lines = run_cli([*argv, "--resume"], capsys)
    assert code == 2 and len(lines) == 1 and "nothing to resume" in lines[0], lines
    (out / "tune").mkdir(parents=True)
    code, lines = run_cli(argv, capsys)
    assert code == 2 and len(lines) == 1 and "already holds a sweep" in lines[0], lines


def test_cli_parser_imports_neither_ray_nor_torch():
    code = (
        "import sys; from irb140_env.cli import build_parser; build_parser(); "
        "print(sorted(m for m in ('ray', 'torch', 'optuna') if m in sys.modules))"
    )
    result = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True)
    assert result.stdout.strip() == "[]", result.stdout + result.stderr


def test_iqm_is_rliables():
    from rliable import metrics

    scores = np.random.default_rng(0).normal(size=(7, 1, 4))
    expected = [metrics.aggregate_iqm(scores[..., j]) for j in range(4)]
    np.testing.assert_allclose(iqm_per_point(scores), expected, rtol=1e-12)


def test_interval_estimate_brackets_the_iqm_and_shrinks_with_seeds():
    rng = np.random.default_rng(1)
    few = rng.normal(10.0, 1.0, size=5)
    many = rng.normal(10.0, 1.0, size=80)
    iqm_few, ci_few = interval_estimate(few)
    iqm_many, ci_many = interval_estimate(many)
    for iqm, ci in ((iqm_few, ci_few), (iqm_many, ci_many)):
        assert ci[0, 0] <= iqm[0] <= ci[1, 0]
    # The CI's width falls like 1/sqrt(n): 80 vs 5 seeds is a factor 4 (2 allows for noise).
    assert (ci_many[1, 0] - ci_many[0, 0]) < (ci_few[1, 0] - ci_few[0, 0]) / 2
    # 80 draws of N(10, 1): the IQM's standard error is ~0.12, the CI holds 10.
    assert ci_many[0, 0] < 10.0 < ci_many[1, 0]
    one, ci_one = interval_estimate(np.array([3.0]))
    assert one[0] == 3.0 and ci_one[:, 0].tolist() == [3.0, 3.0]


def _trial(config_id, seed, metric, status="TERMINATED"):
    return TrialRecord(
        trial_id=f"t{config_id}{seed}",
        config_id=config_id,
        values={"hyperparameters.learning_rate": {"c0": 3e-4, "c1": 1e-3}[config_id]},
        seed=seed,
        status=status,
        metric=metric,
        timesteps=3072,
        folder=f"/runs/{config_id}_seed{seed}",
        curve=[] if metric is None else [(1536.0, metric + 1.0), (3072.0, metric)],
    )


def test_summary_rows_one_per_configuration_best_first(tmp_path):
    spec = load_sweep(write_sweep(tmp_path, grid={"hyperparameters.learning_rate": [3e-4, 1e-3]}))
    trials = [
        _trial("c0", 0, 12.0),
        _trial("c0", 100, 14.0),
        _trial("c1", 0, 9.0),
        _trial("c1", 100, 11.0),
        _trial("c1", 200, None, status="ERROR"),
    ]
    report = summarize(SweepRun(spec=spec, out=tmp_path, trials=trials))
    first, second = report["rows"]
    assert first["config"] == "c1" and second["config"] == "c0"
    assert first["n"] == 2 and first["failed"] == 1 and first["n_trials"] == 3
    assert first["iqm"] == pytest.approx(10.0) and first["median"] == pytest.approx(10.0)
    assert (first["min"], first["max"]) == (9.0, 11.0)
    assert first["ci95"][0] <= first["iqm"] <= first["ci95"][1]
    assert first["best_trial"] == "/runs/c1_seed0"
    assert report["trials"] == {
        "total": 5,
        "expected": 4,
        "terminated": 4,
        "errored": 1,
        "nodes": [],
    }
    table = format_table(report)
    assert "learning_rate=0.001" in table and "c1_seed0" in table
