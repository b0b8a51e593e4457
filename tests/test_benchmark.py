"""`irb140 benchmark`: the ranking by the one score (best baseline without the oracle,
ratios, the share of the baseline-to-oracle gap closed) and one tiny run end to end."""

from __future__ import annotations

import json

import pytest

from irb140_agents.evaluation.benchmark import _rank, format_benchmark, run_benchmark
from irb140_agents.evaluation.loop import EnvScore
from irb140_env.cli import main
from irb140_env.envs.score import SCORE_V1


def _entry(rms, terminated=None, speed=None):
    n = len(rms)
    return {
        "path_error_rms_mm_per_episode": rms,
        "terminated_per_episode": terminated or [False] * n,
        "path_speed_ratio_per_episode": speed or [1.0] * n,
        "termination_rate": 0.0,
        "path_speed_ratio_mean": 1.0,
        "torque_increment_mean": 0.0,
        "chattering_rate": 0.0,
    }


def test_the_best_baseline_excludes_the_oracle_and_the_gap_is_measured_to_it():
    specs = ["orbital", "pid", "spong", "oracle", "pretrained:gains-v1"]
    entries = [
        _entry([0.5, 0.5]),  # the paper's reference: not a tuned baseline
        _entry([4.0, 4.0]),
        _entry([2.0, 1.0], speed=[1.0, 0.985]),  # 1.0 + 50 mm for 0.5 % short: 51.0
        _entry([1.0, 1.0]),
        _entry([2.0, 2.0]),
    ]
    ranked = _rank(entries, specs, EnvScore(100.0, SCORE_V1), {})
    assert ranked["best_baseline"] == "pid"  # spong's speed shortfall costs 50 mm
    assert ranked["oracle_score_mm"] == pytest.approx(1.0)
    rows = {r["policy"]: r for r in ranked["policies"]}
    assert rows["spong"]["score_mm_mean"] == pytest.approx((2.0 + 51.0) / 2)
    agent = rows["pretrained:gains-v1"]
    assert agent["kind"] == "agent" and agent["ratio_to_best_baseline"] == pytest.approx(0.5)
    assert agent["gap_closed"] == pytest.approx((4.0 - 2.0) / (4.0 - 1.0))
    assert rows["oracle"]["gap_closed"] == pytest.approx(1.0)


def test_benchmark_runs_every_tuned_baseline_and_writes_its_json(tmp_path, capsys):
    path = tmp_path / "bench.json"
    code = main(
        [
            "benchmark",
            "--preset",
            "paper",
            "--episodes",
            "2",
            "--laps",
            "1",
            "--agent",
            "pdplus",
            "--json",
            str(path),
        ]
    )
    assert code == 0
    report = json.loads(path.read_text())
    entry = report["presets"]["paper"]
    names = {r["policy"] for r in entry["policies"]}
    assert {"orbital", "pdplus", entry["best_baseline"]} <= names
    for row in entry["policies"]:
        assert len(row["scores_mm"]) == 2 and row["score_mm_mean"] > 0
    text = capsys.readouterr().out
    assert (
        "best baseline" in text
        and max(len(line) for line in text.splitlines() if not line.startswith("  skipped")) <= 100
    )
    assert format_benchmark(report).count("paper:") == 1


def test_benchmark_refuses_an_unknown_preset():
    with pytest.raises(ValueError, match="unknown randomization .moon."):
        run_benchmark(["moon"], episodes=1, laps=1, agents=[])
