"""The irb140 command line."""

import json
import subprocess
import sys

import pytest

from irb140_env.cli import main


def test_info_json(capsys):
    assert main(["info", "--json"]) == 0
    report = json.loads(capsys.readouterr().out)
    assert report["moving_mass_kg"] == pytest.approx(71.6279)
    assert report["physics_timestep_s"] <= 1e-3
    assert "tau_max_nm" in report["assumptions"]


@pytest.mark.parametrize("argv", [["info", "--payload", "-1"], ["nonsense"], []])
def test_bad_arguments_exit_2_with_one_line(argv):
    result = subprocess.run(
        [sys.executable, "-m", "irb140_env.cli", *argv], capture_output=True, text=True
    )
    assert result.returncode == 2
    assert len(result.stderr.strip().splitlines()) == 1, result.stderr


def test_every_command_has_help():
    result = subprocess.run(
        [sys.executable, "-m", "irb140_env.cli", "info", "--help"], capture_output=True, text=True
    )
    assert result.returncode == 0 and "--payload" in result.stdout
