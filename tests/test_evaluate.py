"""`irb140 evaluate`: the JSON report's keys, the same robots for every policy, plots,
and bad input (missing, corrupted or mismatched model files, unknown names) -> exit 2."""

import json
import shutil
import zipfile

import pytest
import yaml

from irb140_env.cli import main

POLICY_KEYS = {
    "policy",
    "path_error_rms_mm_mean",
    "path_error_rms_mm_std",
    "path_error_max_mm_worst",
    "sync_error_rms_mean",
    "torque_rms_mean",
    "torque_saturation_mean",
    "termination_rate",
    "improvement_vs_orbital",
}


def test_evaluate_json_and_plots(tmp_path, capsys):
    report_file = tmp_path / "report.json"
    argv = [
        "evaluate",
        "--policy",
        "orbital",
        "--policy",
        "best-fixed-gains",
        "--episodes",
        "2",
        "--laps",
        "1",
        "--randomization",
        "paper",
        "--seed",
        "123456",
        "--json",
        str(report_file),
        "--plot",
        str(tmp_path / "figs"),
        "--no-progress",
    ]
    assert main(argv) == 0
    out = capsys.readouterr().out
    assert "best-fixed-gains" in out and "RMS path" in out
    report = json.loads(report_file.read_text())
    assert {"episodes", "randomization", "seed", "policies"} <= set(report)
    assert report["episodes"] == 2 and report["seed"] == 123456
    assert [p["policy"] for p in report["policies"]] == ["orbital", "best-fixed-gains"]
    for entry in report["policies"]:
        assert POLICY_KEYS <= set(entry)
    orbital, best = report["policies"]
    assert orbital["improvement_vs_orbital"] == 0.0
    # The grid search's gains are >= the paper's on these robots: more accurate by far
    # (quasi-static model error shrinks like 1/Kp), never less (a 10 % margin for noise).
    assert best["path_error_rms_mm_mean"] < 0.9 * orbital["path_error_rms_mm_mean"]
    for name in ("path_error_distribution.png", "example_traces.png"):
        assert (tmp_path / "figs" / name).stat().st_size > 1000


def test_orbital_is_added_as_reference_when_not_asked(capsys):
    from agents.evaluate import run_evaluation

    report, _ = run_evaluation(["pdplus"], episodes=1, laps=1, progress=False)
    assert [p["policy"] for p in report["policies"]] == ["pdplus"]
    assert report["orbital_path_error_rms_mm_mean"] > 0


@pytest.mark.parametrize(
    "policy, expected",
    [
        ("nonsense", "choose from"),
        ("pretrained:nope", "pretrained:gains"),
        ("missing/model.zip", "missing/model.zip"),
    ],
)
def test_unknown_or_missing_policy_exits_2(policy, expected, capsys):
    assert main(["evaluate", "--policy", policy, "--episodes", "1"]) == 2
    err = capsys.readouterr().err
    assert expected in err and len(err.strip().splitlines()) == 1


def test_bad_counts_exit_2(capsys):
    for argv in (["--episodes", "0"], ["--seed", "-1"]):
        with pytest.raises(SystemExit) as exit_info:  # argparse's own check: exit 2
            main(["evaluate", "--policy", "orbital", *argv])
        assert exit_info.value.code == 2
        assert capsys.readouterr().err.count("\n") == 1
    # the presets depend on the env's version: checked after parsing, before any episode
    assert main(["evaluate", "--policy", "orbital", "--randomization", "huge"]) == 2
    err = capsys.readouterr().err
    assert "unknown randomization 'huge'" in err and err.count("\n") == 1


@pytest.fixture(scope="module")
def residual_agent(tmp_path_factory):
    """An untrained PPO residual agent saved as a training folder (no learning needed)."""
    pytest.importorskip("stable_baselines3")
    from agents.config import TrainConfig
    from agents.factory import build_model, make_vec_env

    folder = tmp_path_factory.mktemp("agent")
    config = TrainConfig.from_dict(
        {
            "algorithm": "PPO",
            "env_kwargs": {"action_mode": "residual", "laps": 1},
            "n_envs": 1,
            "vec_env": "dummy",
            "normalize": False,
            "policy_kwargs": {"net_arch": [8]},
            "hyperparameters": {"n_steps": 64},
        }
    )
    env = make_vec_env(config)
    build_model(config, env).save(folder / "model.zip")
    env.close()
    (folder / "config.yaml").write_text(yaml.safe_dump(config.to_dict()))
    return folder


def test_a_saved_agent_evaluates(residual_agent, capsys):
    assert (
        main(
            [
                "evaluate",
                "--policy",
                str(residual_agent),
                "--episodes",
                "1",
                "--laps",
                "1",
                "--no-progress",
            ]
        )
        == 0
    )
    assert str(residual_agent) in capsys.readouterr().out


def test_model_for_another_action_mode_exits_2(residual_agent, tmp_path, capsys):
    folder = tmp_path / "mismatch"
    shutil.copytree(residual_agent, folder)
    config = yaml.safe_load((folder / "config.yaml").read_text())
    config["env_kwargs"]["action_mode"] = "gains"  # the env now expects 6 actions, 21 obs
    (folder / "config.yaml").write_text(yaml.safe_dump(config))
    assert main(["evaluate", "--policy", str(folder), "--episodes", "1"]) == 2
    err = capsys.readouterr().err
    assert str(folder) in err and "shape" in err


def test_corrupted_zip_exits_2(residual_agent, tmp_path, capsys):
    broken = tmp_path / "broken.zip"
    broken.write_bytes((residual_agent / "model.zip").read_bytes()[:200])
    assert main(["evaluate", "--policy", str(broken), "--episodes", "1"]) == 2
    assert "broken.zip" in capsys.readouterr().err
    garbage = tmp_path / "garbage.zip"
    with zipfile.ZipFile(garbage, "w") as archive:
        archive.writestr("hello.txt", "not a model")
    assert main(["evaluate", "--policy", str(garbage), "--episodes", "1"]) == 2
    assert "garbage.zip" in capsys.readouterr().err


def test_demo_writes_the_table_and_figures(tmp_path, capsys):
    """`irb140 demo` on one robot: planners, every policy shipped, figures, report."""
    assert main(["demo", "--episodes", "1", "--out", str(tmp_path), "--no-progress"]) == 0
    out = capsys.readouterr().out
    assert "topp" in out and "bezier" in out and "orbital" in out and "pdplus" in out
    report = json.loads((tmp_path / "report.json").read_text())
    assert report["planners"]["topp"]["period_s"] < report["planners"]["bezier"]["period_s"]
    for name in ("path_error_distribution.png", "example_traces.png"):
        assert (tmp_path / name).is_file()
    assert len(list(tmp_path.glob("fig*.png"))) >= 3
