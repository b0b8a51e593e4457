"""`irb140 simulate`: JSON report, figures, and one-line errors with exit code 2."""

import json
import subprocess
import sys

import pytest

from irb140_env.cli import main

REQUIRED_KEYS = {
    "controller",
    "scenario",
    "period_s",
    "path_error_rms_mm",
    "path_error_max_mm",
    "convergence_time_s",
    "sync_error_rms",
    "sync_error_max",
    "torque_saturation",
}


def test_simulate_json_has_the_issue_keys(capsys):
    assert main(["simulate", "--controller", "pdplus", "--laps", "1.5", "--json"]) == 0
    report = json.loads(capsys.readouterr().out)
    assert REQUIRED_KEYS <= set(report)
    assert report["controller"] == "pdplus" and report["control_period_s"] == 0.004
    # PD+ holds the clock: the achieved lap is the planned one (to one control period).
    assert abs(report["period_s"] - report["planned_lap_period_s"]) < 0.004
    assert report["path_error_max_mm"] < 0.5
    assert report["stopped_reason"] is None


def test_simulate_plot_and_three_gains(tmp_path, capsys):
    argv = ["simulate", "--scenario", "link3-com", "--variation", "-5", "--laps", "1.2"]
    argv += ["--kp", "250", "250", "300", "--plot", str(tmp_path), "--json"]
    assert main(argv) == 0
    report = json.loads(capsys.readouterr().out)
    assert report["kp"] == [250.0, 250.0, 300.0] and report["variation_pct"] == -5.0
    assert len(report["figures"]) == 3
    for name in report["figures"]:
        assert (tmp_path / name.split("/")[-1]).stat().st_size > 1000


def test_simulate_flexible_plant_options(capsys):
    argv = ["simulate", "--plant", "flexible", "--delay-samples", "2", "--laps", "1.2"]
    argv += ["--encoder-resolution", "12", "--scenario", "link3-mass", "--json"]
    assert main(argv) == 0
    report = json.loads(capsys.readouterr().out)
    assert report["plant"] == "flexible" and report["delay_samples"] == 2
    assert report["encoder_resolution_bits"] == 12 and report["speed_limits"] is True
    assert report["speed_saturation"] > 0 and report["drive_speed_ratio_max"] < 1.005
    rigid = ["simulate", "--laps", "1.2", "--json", "--speed-limits"]
    assert main(rigid) == 0
    report = json.loads(capsys.readouterr().out)
    assert report["plant"] == "rigid" and report["speed_limits"] is True
    assert report["encoder_resolution_bits"] is None


def test_simulate_text_output(capsys):
    assert main(["simulate", "--laps", "1.1", "--control-period", "0.002"]) == 0
    assert "path_error_max_mm" in capsys.readouterr().out


@pytest.mark.parametrize(
    "argv",
    [
        ["simulate", "--kp", "-1"],
        ["simulate", "--kd", "1", "-2", "3"],
        ["simulate", "--controller", "lqr"],
        ["simulate", "--controller", "pid", "--controller-options", '{"gamma": 1}'],
        ["simulate", "--controller", "adaptive", "--controller-options", "gamma=1"],
        ["simulate", "--scenario", "earthquake"],
        ["simulate", "--control-period", "0.0025"],
        ["simulate", "--kp", "1", "2"],
        ["simulate", "--plant", "soft"],
        ["simulate", "--delay-samples", "3"],
        ["simulate", "--encoder-resolution", "7"],
        ["simulate", "--encoder-resolution", "33"],
    ],
)
def test_simulate_bad_input_exits_2_with_one_line(argv, capsys):
    try:
        code = main(argv)
    except SystemExit as stop:  # argparse's errors
        code = stop.code
    assert code == 2
    err = capsys.readouterr().err
    assert len(err.strip().splitlines()) == 1 and "error" in err, err


def test_simulate_bad_input_from_the_shell():
    result = subprocess.run(
        [sys.executable, "-m", "irb140_env.cli", "simulate", "--controller", "lqr"],
        capture_output=True,
        text=True,
    )
    assert result.returncode == 2
    assert len(result.stderr.strip().splitlines()) == 1, result.stderr
