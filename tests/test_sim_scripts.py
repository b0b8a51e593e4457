"""The simulation scripts run end to end (slow: run with pytest -m slow)."""

import json
import subprocess
import sys
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[1]


@pytest.mark.slow
def test_reproduce_paper_writes_table_and_figures(tmp_path):
    result = subprocess.run(
        [sys.executable, str(ROOT / "scripts" / "reproduce_paper.py"), "--out", str(tmp_path)],
        capture_output=True,
        text=True,
        timeout=300,
    )
    assert result.returncode == 0, result.stderr
    table = (tmp_path / "results.md").read_text()
    for heading in (
        "Nominal",
        "Feed-forward",
        "Initial error",
        "Link 3 mass",
        "Link 3 COM",
        "Push",
    ):
        assert heading in table
    assert len(list(tmp_path.glob("*.png"))) >= 10


@pytest.mark.slow
def test_benchmark_reports_real_time_factors():
    """The benchmark runs and reports both plants; whether they reach the targets (20x
    rigid, 15x flexible) is the script's verdict on the machine it runs on, not a test's:
    timings on a shared machine move up to 3x."""
    result = subprocess.run(
        [
            sys.executable,
            str(ROOT / "scripts" / "benchmark_sim.py"),
            "--laps",
            "2",
            "--min-factor",
            "0",
            "--min-flexible-factor",
            "0",
        ],
        capture_output=True,
        text=True,
        timeout=300,
    )
    assert result.returncode == 0, result.stdout + result.stderr
    assert "real-time factor" in result.stdout
    assert "flexible" in result.stdout


@pytest.mark.slow
def test_env_benchmark_prints_each_versions_ratios_to_its_own_physics(tmp_path):
    """scripts/benchmark_env.py runs every entry (v0, v1, v2: raw physics, rollout
    ceiling, our physics, single and batched envs), prints the ratios the env's speed
    targets are stated in and writes every rate to its JSON file; the ratios' values are
    the machine's, not a test's."""
    report = tmp_path / "benchmark_env.json"
    result = subprocess.run(
        [
            sys.executable,
            str(ROOT / "scripts" / "benchmark_env.py"),
            "--steps",
            "200",
            "--rounds",
            "1",
            "--no-render",
            "--json",
            str(report),
        ],
        capture_output=True,
        text=True,
        timeout=600,
    )
    assert result.returncode == 0, result.stdout + result.stderr
    for version in ("v0", "v1", "v2"):
        assert f"  {version}: single " in result.stdout
        assert f"{version} our physics of 1 plants" in result.stdout
    assert "x its physics" in result.stdout and "x ceiling" in result.stdout
    rates = json.loads(report.read_text())["robot_steps_per_s"]
    assert rates["v2 single env"] > 0 and rates["Reacher-v5 single env"] > 0


@pytest.mark.slow
def test_soak_covers_every_version_and_writes_its_counts(tmp_path):
    """scripts/soak_env.py over v0, v1 and v2: no problem found in a short soak, every
    episode's end counted by version and reason in its JSON file."""
    report = tmp_path / "soak.json"
    result = subprocess.run(
        [
            sys.executable,
            str(ROOT / "scripts" / "soak_env.py"),
            "--steps",
            "1500",
            "--episode-steps",
            "300",
            "--json",
            str(report),
        ],
        capture_output=True,
        text=True,
        timeout=600,
    )
    assert result.returncode == 0, result.stdout + result.stderr
    data = json.loads(report.read_text())
    assert data["versions"] == [0, 1, 2] and data["problems"] == []
    assert data["steps"] >= 1500
    assert sum(row["episodes"] for row in data["ended_by"]) == data["episodes"]
