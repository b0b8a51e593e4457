"""The shipped benchmarks' numbers reproduce: a sample of
`irb140_agents/pretrained/benchmark_v<N>.json` (the tables the README's headline renders),
re-run, gives every per-robot figure it records, to the digits it records them with:
baselines on the first two evaluation robots, a shipped agent on a whole preset. A change
that moves the physics, a controller, a tuned baseline or an agent's inputs fails here
until the shipped files are regenerated (`irb140 benchmark`, then
`scripts/render_results.py`)."""

import json

import pytest

pytest.importorskip("stable_baselines3")

from irb140_agents.evaluation.evaluate import run_evaluation  # noqa: E402
from irb140_agents.resources import PRETRAINED, shipped_file  # noqa: E402

BENCHMARKS = {
    version: json.loads(shipped_file(PRETRAINED, f"benchmark_v{version}.json").read_text())
    for version in (1, 2)
}
PER_ROBOT = (
    "path_error_rms_mm_per_episode",
    "terminated_per_episode",
    "path_speed_ratio_per_episode",
    "torque_increment_per_episode",
)


def _reproduce(version: int, preset: str, policies: list[str], robots: int) -> None:
    benchmark = BENCHMARKS[version]
    evaluation, _ = run_evaluation(
        policies,
        robots,
        preset,
        benchmark["seeds"][0],
        laps=benchmark["laps"],
        traces=0,
        progress=False,
        env_id=benchmark["env_id"],
        reference=None,
    )
    shipped = {e["policy"]: e for e in benchmark["presets"][preset]["policies"]}
    for entry in evaluation["policies"]:
        for key in PER_ROBOT:
            assert entry[key] == shipped[entry["policy"]][key][:robots], (entry["policy"], key)


@pytest.mark.parametrize(
    "version, preset, baselines",
    [
        (1, "paper", ["spong-adaptive", "pid"]),
        (1, "industrial", ["oracle", "deflection"]),
        (2, "wide", ["spong-adaptive", "adaptive"]),
        (2, "held-out", ["oracle", "spong"]),
    ],
)
def test_the_baselines_reproduce_on_the_first_two_robots(version, preset, baselines):
    """An analytic controller's robot is independent of the others in its batch."""
    _reproduce(version, preset, baselines, robots=2)


def test_a_shipped_agent_reproduces_on_the_whole_preset():
    """An agent's float32 network gives the last bits of its actions by the batch's size
    (the matrix products block differently): 2 robots of 50 differ by ~1e-5 mm, so an
    agent reproduces on the batch it was evaluated in, the preset's 50 robots."""
    _reproduce(1, "industrial", ["pretrained:gains-v1"], robots=BENCHMARKS[1]["episodes"])


def test_the_shipped_v2_agent_reproduces_on_the_whole_preset():
    _reproduce(2, "paper", ["pretrained:gains-residual-v2"], robots=BENCHMARKS[2]["episodes"])
