"""The shipped benchmark's numbers reproduce: a sample of
`irb140_agents/pretrained/benchmark_v1.json` (the table the README's headline renders), re-run,
gives every per-robot figure it records, to the digits it records them with: baselines on
the first two evaluation robots, a shipped agent on a whole preset. A change that moves
the physics, a controller, a tuned baseline or an agent's inputs fails here until the
shipped files are regenerated (`irb140 benchmark`, then `scripts/render_results.py`)."""

import json

import pytest

pytest.importorskip("stable_baselines3")

from irb140_agents.evaluate import run_evaluation  # noqa: E402
from irb140_agents.resources import PRETRAINED, shipped_file  # noqa: E402

BENCHMARK = json.loads(shipped_file(PRETRAINED, "benchmark_v1.json").read_text())
PER_ROBOT = (
    "path_error_rms_mm_per_episode",
    "terminated_per_episode",
    "path_speed_ratio_per_episode",
    "torque_increment_per_episode",
)


def _reproduce(preset: str, policies: list[str], robots: int) -> None:
    evaluation, _ = run_evaluation(
        policies,
        robots,
        preset,
        BENCHMARK["seeds"][0],
        laps=BENCHMARK["laps"],
        traces=0,
        progress=False,
        env_id=BENCHMARK["env_id"],
        reference=None,
    )
    shipped = {e["policy"]: e for e in BENCHMARK["presets"][preset]["policies"]}
    for entry in evaluation["policies"]:
        for key in PER_ROBOT:
            assert entry[key] == shipped[entry["policy"]][key][:robots], (entry["policy"], key)


@pytest.mark.parametrize(
    "preset, baselines",
    [("paper", ["spong-adaptive", "pid"]), ("industrial", ["oracle", "deflection"])],
)
def test_the_baselines_reproduce_on_the_first_two_robots(preset, baselines):
    """An analytic controller's robot is independent of the others in its batch."""
    _reproduce(preset, baselines, robots=2)


def test_a_shipped_agent_reproduces_on_the_whole_preset():
    """An agent's float32 network gives the last bits of its actions by the batch's size
    (the matrix products block differently): 2 robots of 50 differ by ~1e-5 mm, so an
    agent reproduces on the batch it was evaluated in, the preset's 50 robots."""
    _reproduce("industrial", ["pretrained:gains-v1"], robots=BENCHMARK["episodes"])
