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
    "score_mm_mean",
    "scores_mm",
    "ratio_to_reference",
    "label",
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
    assert "best-fixed-gains" in out and "RMS" in out
    # the table fits 100 columns; the "wrote PATH" lines are as long as the paths
    table = [line for line in out.splitlines() if not line.startswith("wrote ")]
    assert max(len(line) for line in table) <= 100
    report = json.loads(report_file.read_text())
    assert {"episodes", "randomization", "seed", "policies", "reference"} <= set(report)
    assert report["episodes"] == 2 and report["seed"] == 123456
    # v1: the reference is the best tuned baseline, listed first unless it was asked for.
    reference = report["reference"]["policy"]
    assert f"reference (/ref): {reference}" in out
    assert [p["policy"] for p in report["policies"]] == ["orbital", "best-fixed-gains"]
    if not report["reference"]["listed"]:  # evaluated on the same robots, printed first
        assert POLICY_KEYS <= set(report["reference"]["entry"])
        assert out.splitlines()[
            out.splitlines().index(
                next(line for line in out.splitlines() if line.startswith("policy "))
            )
            + 1
        ].startswith(f"{reference} *")
    for entry in report["policies"]:
        assert POLICY_KEYS <= set(entry)
    orbital, best = report["policies"]
    assert orbital["improvement_vs_orbital"] == 0.0  # kept where orbital PD+ ran
    # The grid search's gains are >= the paper's on these robots: more accurate by far
    # (quasi-static model error shrinks like 1/Kp), never less (a 10 % margin for noise).
    assert best["path_error_rms_mm_mean"] < 0.9 * orbital["path_error_rms_mm_mean"]
    for name in ("path_error_distribution.png", "example_traces.png"):
        assert (tmp_path / "figs" / name).stat().st_size > 1000


def test_v0_keeps_orbital_as_the_reference_evaluated_when_not_asked():
    from irb140_agents.evaluation.evaluate import run_evaluation

    report, per_policy = run_evaluation(
        ["pdplus"], episodes=1, laps=1, progress=False, env_id="IRB140/CircleTracking-v0"
    )
    (pdplus,) = report["policies"]
    assert list(per_policy) == ["pdplus"]
    assert report["reference"]["policy"] == "orbital" and not report["reference"]["listed"]
    orbital = report["reference"]["entry"]
    assert report["orbital_path_error_rms_mm_mean"] == orbital["path_error_rms_mm_mean"] > 0
    assert orbital["ratio_to_reference"] == 1.0
    assert pdplus["ratio_to_reference"] == pdplus["score_mm_mean"] / orbital["score_mm_mean"]
    assert pdplus["improvement_vs_orbital"] == pytest.approx(
        1 - pdplus["path_error_rms_mm_mean"] / orbital["path_error_rms_mm_mean"]
    )


def test_v1_reference_is_the_best_tuned_baseline_by_score_on_the_same_robots():
    """Every tuned baseline of the preset but the oracle runs on the evaluated robots;
    the one of lowest mean benchmark score is the reference, shown, and every /ref is a
    ratio of mean scores (`irb140_env.envs.score.episode_scores`)."""
    from irb140_agents.baselines.analytic import TUNED_BASELINES
    from irb140_agents.evaluation.evaluate import reference_candidates, run_evaluation
    from irb140_env.envs.score import episode_scores

    env_id = "IRB140/CircleTracking-v1"
    report, _ = run_evaluation(
        ["pdplus", "pid"], episodes=2, laps=1, seed=100_000, progress=False, env_id=env_id
    )
    names, skipped = reference_candidates(env_id, "paper")
    assert "oracle" not in names and set(names) | set(skipped) == set(TUNED_BASELINES) - {"oracle"}
    assert names  # the shipped tuned file has `paper` entries
    candidates = report["reference"]["candidates"]
    assert list(candidates) == names
    best = min(names, key=lambda n: candidates[n]["score_mm_mean"])
    assert report["reference"]["policy"] == best
    assert report["reference"]["skipped"] == skipped
    entries = {e["policy"]: e for e in report["policies"]}
    assert list(entries) == ["pdplus", "pid"]
    if best != "pid":
        entries[best] = report["reference"]["entry"]
    assert entries[best]["ratio_to_reference"] == 1.0
    assert entries["pid"]["score_mm_mean"] == candidates["pid"]["score_mm_mean"]
    for entry in entries.values():
        scores = episode_scores(
            entry["path_error_rms_mm_per_episode"],
            entry["terminated_per_episode"],
            entry["path_speed_ratio_per_episode"],
            penalty_mm=report["penalty_mm"],
        )
        assert entry["score_mm_mean"] == pytest.approx(scores.mean())
        assert entry["ratio_to_reference"] == pytest.approx(
            entry["score_mm_mean"] / candidates[best]["score_mm_mean"]
        )
    assert "improvement_vs_orbital" not in entries["pdplus"]  # orbital PD+ did not run


def test_a_given_reference_is_the_only_extra_run():
    from irb140_agents.evaluation.evaluate import run_evaluation

    report, _ = run_evaluation(
        ["pdplus"], episodes=1, laps=1, progress=False, reference="orbital", traces=0
    )
    assert [e["policy"] for e in report["policies"]] == ["pdplus"]
    assert list(report["reference"]["candidates"]) == ["orbital"]
    assert report["reference"]["entry"]["policy"] == "orbital"


def test_the_table_fits_100_columns_with_short_names():
    from irb140_agents.evaluation.evaluate import format_table, short_name

    assert short_name("pretrained:gains-v1") == "gains-v1"
    assert short_name("/tmp/runs/ppo_gains_v1") == "ppo_gains_v1"
    assert short_name("/tmp/runs/ppo_gains_v1/") == "ppo_gains_v1"
    assert short_name("/tmp/runs/ppo_gains_v1/agent.zip") == "ppo_gains_v1"
    assert short_name("runs/x/checkpoints/rl_model_4096_steps.zip") == "rl_model_4096_steps"
    assert short_name("best-fixed-gains:wide") == "best-fixed-gains:wide"
    entry = {
        "score_mm_mean": 100.0,
        "ratio_to_reference": 123.456,
        "path_error_rms_mm_mean": 99.999,
        "path_error_rms_mm_std": 49.999,
        "path_error_max_mm_worst": 100.0,
        "path_speed_ratio_mean": 0.5,
        "termination_rate": 1.0,
        "torque_saturation_mean": 1.0,
        "speed_saturation_mean": 1.0,
        "note": "no spong tuned on 'held-out': uses the 'industrial' tuning " * 3,
    }
    long = "/a/very/long/folder/name/" + "x" * 80 + "/agent.zip"
    report = {
        "env_id": "IRB140/CircleTracking-v1",
        "episodes": 1000,
        "randomization": "held-out",
        "seeds": [100_000, 100_999],
        "laps": 10,
        "reference": {
            "policy": "orbital-computed-torque",
            "label": "orbital-computed-torque",
            "rule": "the best tuned baseline of 'held-out' by mean score",
            "score_mm_mean": 0.81,
            "candidates": dict.fromkeys(range(11), {}),
            "entry": {**entry, "policy": "orbital-computed-torque"},
        },
        "policies": [
            {**entry, "policy": "pretrained:gains-residual-v1"},
            {**entry, "policy": long},
        ],
    }
    table = format_table(report)
    lines = table.splitlines()
    assert max(len(line) for line in lines) <= 100
    assert any(line.startswith("gains-residual-v1 ") for line in lines)
    assert any(line.startswith("orbital-computed-torque * ") for line in lines)
    assert any(line.startswith("xxxxxx") and "…" in line for line in lines)  # cut, not wide
    assert "/a/very" not in table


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
    from irb140_agents.training.config import TrainConfig
    from irb140_agents.training.factory import build_model, make_vec_env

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
    out = capsys.readouterr().out
    # a training folder is named by its folder's name (the JSON keeps the path)
    assert str(residual_agent) not in out
    assert any(line.startswith(f"{residual_agent.name} ") for line in out.splitlines())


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


def test_help_lists_every_shipped_agent_of_every_version(capsys):
    from irb140_agents.resources import PRETRAINED, shipped_folder

    with pytest.raises(SystemExit) as exit_info:
        main(["evaluate", "--help"])
    assert exit_info.value.code == 0
    text = " ".join(capsys.readouterr().out.split())
    shipped = sorted(path.stem for path in shipped_folder(PRETRAINED).glob("*.zip"))
    assert {"gains-v1", "residual-v1", "gains-residual-v1", "gains", "residual"} <= set(shipped)
    for name in shipped:
        assert f"pretrained:{name}" in text.replace("- ", "-"), name
    assert "v1: pretrained:gains-residual-v1" in text.replace("- ", "-")
