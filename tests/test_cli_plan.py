"""`irb140 plan` end to end."""

import json
import subprocess
import sys

import pytest

from irb140_env.cli import main


def test_plan_json_and_plots(capsys, tmp_path):
    assert main(["plan", "--planner", "bezier", "--json", "--plot", str(tmp_path)]) == 0
    result = json.loads(capsys.readouterr().out)
    for key in ("planner", "period_s", "max_velocity_ratio", "max_torque_ratio", "compute_time_s"):
        assert key in result
    assert result["planner"] == "bezier" and 0.83 < result["period_s"] < 0.95
    for name in ("fig3_joint_path.png", "fig4_phase_plane.png", "fig5_theta_of_time.png"):
        assert (tmp_path / name).stat().st_size > 10_000


def test_plan_topp_defaults_to_torque_limits(capsys):
    assert main(["plan", "--json", "--radius", "0.15", "--center", "0.6", "0.1", "0.45"]) == 0
    result = json.loads(capsys.readouterr().out)
    assert result["constraints"] == "velocity+torque" and result["feasible"]


@pytest.mark.parametrize(
    "argv",
    [
        ["plan", "--radius", "0"],
        ["plan", "--radius", "0.6"],
        ["plan", "--center", "0.65", "0", "2"],
        ["plan", "--planner", "fastest"],
        ["plan", "--torque-margin", "2"],
        ["plan", "--planner", "bezier", "--constraints", "velocity+torque"],
    ],
)
def test_bad_plan_arguments_exit_2_with_one_line(argv):
    result = subprocess.run(
        [sys.executable, "-m", "irb140_env.cli", *argv], capture_output=True, text=True
    )
    assert result.returncode == 2, result.stderr
    assert len(result.stderr.strip().splitlines()) == 1, result.stderr
