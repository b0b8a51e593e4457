"""The baseline names of `irb140 evaluate` and `irb140_agents`: fixed ones on every version,
tuned ones from the version's tuned file (with a fallback preset), v0's kept meaning,
and the CLI's env id, preset and tuned-file handling."""

import json

import numpy as np
import pytest
import yaml

from irb140_agents.baselines.analytic import HIGH_GAIN_KD, HIGH_GAIN_KP, is_baseline, make_baseline
from irb140_agents.evaluation.loop import make_env
from irb140_env.cli import main

V0 = "IRB140/CircleTracking-v0"


def _first_gains(policy):
    env = make_env({**policy.env_kwargs, "laps": 1}, env_id=V0)
    env.reset(seed=0)
    info = env.step(policy.action)[4]
    return np.asarray(info["kp"]), np.asarray(info["kd"])


def test_high_gain_is_the_probe_on_v0():
    """v0 takes one Kp, Kd for all joints: the probe's joint-3 gains come from the
    constant gain action (float32, hence 1e-6)."""
    kp, kd = _first_gains(make_baseline("high-gain", V0))
    np.testing.assert_allclose(kp, HIGH_GAIN_KP, rtol=1e-6)
    np.testing.assert_allclose(kd, HIGH_GAIN_KD, rtol=1e-6)


def test_orbital_and_pdplus_run_at_the_paper_gains():
    for name in ("orbital", "pdplus"):
        policy = make_baseline(name, V0)
        assert policy.env_kwargs["base_controller"] == name and not policy.action.any()
        kp, kd = _first_gains(policy)
        np.testing.assert_array_equal(kp, [250.0] * 3)
        np.testing.assert_array_equal(kd, [50.0] * 3)


def test_v0_names_keep_their_meaning():
    ct = make_baseline("computed-torque", V0, "wide")
    assert ct.env_kwargs["kp"] == 250.0 and ct.tuned_on is None  # the paper's gains
    best = make_baseline("best-fixed-gains", V0, "wide")  # the shipped grid search
    assert best.tuned_on == "paper" and np.abs(best.action).max() == 1.0


def test_names_and_refusals():
    for name in ("orbital", "high-gain", "pid", "adaptive", "best-fixed-gains:wide"):
        assert is_baseline(name)
    for name in ("lqr", "pid:paper"):
        assert not is_baseline(name)
    with pytest.raises(ValueError, match="unknown baseline 'lqr'"):
        make_baseline("lqr", V0)
    with pytest.raises(ValueError, match="unknown randomization 'industrial'"):
        make_baseline("best-fixed-gains:industrial", V0)
    with pytest.raises(ValueError, match="needs a preset"):
        make_baseline("orbital-computed-torque", V0)


@pytest.fixture
def tuned_file(tmp_path):
    """A v0 tuned file with computed torque on `wide` (hand-written values)."""
    entry = {
        "env_kwargs": {"base_controller": "computed-torque", "kp": 900.0, "kd": 60.0},
        "action": [0.0] * 6,
        "training": {"seeds": [0, 3]},
    }
    data = {"format": 1, "env_id": V0, "presets": {"wide": {"computed-torque": entry}}}
    path = tmp_path / "baselines_v0.yaml"
    path.write_text(yaml.safe_dump(data))
    return path


def test_the_cli_evaluates_a_tuned_baseline_and_reports_its_fallback(tuned_file, tmp_path, capsys):
    report_file = tmp_path / "r.json"
    argv = [
        "evaluate", "--env-id", V0, "--tuned", str(tuned_file), "--policy", "computed-torque",
        "--policy", "high-gain", "--randomization", "paper", "--episodes", "2", "--laps", "1",
        "--json", str(report_file), "--no-progress",
    ]  # fmt: skip
    assert main(argv) == 0
    out = capsys.readouterr().out
    assert "uses the 'wide' tuning" in out
    report = json.loads(report_file.read_text())
    assert report["env_id"] == V0
    ct, high = report["policies"]
    assert ct["env"]["kp"] == 900.0 and ct["tuned_on"] == "wide"
    for entry in (ct, high):
        for key in (
            "path_error_rms_mm_median", "speed_saturation_mean", "torque_saturation_mean",
            "path_speed_ratio_mean", "termination_rate", "path_error_max_mm_worst",
        ):  # fmt: skip
            assert key in entry
        assert entry["batched"]


@pytest.mark.parametrize(
    "argv, expected",
    [
        (["--env-id", V0, "--randomization", "industrial"], "unknown randomization 'industrial'"),
        (["--env-id", V0, "--randomization", "held-out"], "choose from ['none', 'paper', 'wide']"),
        (["--policy", "best-fixed-gains:huge"], "unknown randomization 'huge'"),
    ],
)
def test_bad_versions_presets_and_names_exit_2(argv, expected, capsys):
    assert main(["evaluate", "--policy", "orbital", *argv, "--episodes", "1"]) == 2
    err = capsys.readouterr().err
    assert expected in err and len(err.strip().splitlines()) == 1


def test_bad_env_id_and_tuned_file_are_argparse_errors(capsys):
    for argv in (["--env-id", "IRB140/Nope-v9"], ["--tuned", "missing.yaml"]):
        with pytest.raises(SystemExit) as exit_info:
            main(["evaluate", "--policy", "orbital", *argv])
        assert exit_info.value.code == 2
        assert capsys.readouterr().err.count("\n") == 1


def test_a_missing_tuned_file_is_refused_while_parsing(capsys):
    with pytest.raises(SystemExit) as exit_info:
        main(["evaluate", "--policy", "pid", "--tuned", "no/such.yaml", "--episodes", "1"])
    assert exit_info.value.code == 2
    err = capsys.readouterr().err
    assert "--tuned: not a file: 'no/such.yaml'" in err and len(err.strip().splitlines()) == 1
