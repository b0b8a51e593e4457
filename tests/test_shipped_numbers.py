"""The shipped benchmarks' numbers reproduce: a sample of
`irb140_agents/pretrained/benchmark_v<N>.json` (the tables the README's headline renders),
re-run, gives every per-robot figure it records, to the digits it records them with:
baselines on the first two evaluation robots, a shipped agent on a whole preset. A change
that moves the physics, a controller, a tuned baseline or an agent's inputs fails here
until the shipped files are regenerated (`irb140 benchmark`, then
`scripts/render_results.py`)."""

import json
import re
from pathlib import Path

import numpy as np
import pytest

pytest.importorskip("stable_baselines3")

from irb140_agents.evaluation.evaluate import run_evaluation  # noqa: E402
from irb140_agents.resources import PRETRAINED, shipped_file  # noqa: E402
from irb140_env.envs.circle_tracking_v2 import RANDOMIZATION_V2  # noqa: E402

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


def test_the_shipped_v2_agents_reproduce_on_the_whole_preset():
    agents = ["pretrained:gains-residual-v2", "pretrained:residual-v2"]
    _reproduce(2, "paper", agents, robots=BENCHMARKS[2]["episodes"])


BASE_GAINS = {"action_mode", "kp", "kd", "controller_options", "speed_scale"}
"""What every v2 agent's card states as its deviations from v2's defaults: its action mode
and the base controller's gains chosen for it on validation robots."""


@pytest.mark.slow
@pytest.mark.parametrize(
    "name, deviations",
    [
        ("gains-residual-v2", BASE_GAINS),
        ("residual-v2", BASE_GAINS | {"path_error_scale_mm"}),
    ],
)
def test_gym_make_and_a_shipped_agent_give_the_published_figure(name, deviations):
    """A user's own script: `gym.make` of the benchmark's id with the preset to evaluate
    on and only what the agent's card states as its deviations from the id's defaults
    (`deviations`: its action mode, the base controller's gains that were chosen for it
    on validation robots, and for `residual-v2` its reward's path scale, which moves no
    path error); every other argument (history, gain range, training mixture, plant) is
    the default. One episode per evaluation robot with the shipped agent from
    `load_pretrained`: each robot's path-error RMS is the shipped one within 1e-3 mm, a
    tenth of the README's last printed digit (the single env runs the agent's float32
    network on a batch of one: the last bits of its actions differ, see above, and 678
    closed-loop steps carry that to at most 1.3e-4 mm on these 50 robots), and where the
    README's headline names the agent on `paper`, the mean is its figure to its printed
    digits."""
    import gymnasium as gym

    from irb140_agents.loading import load_pretrained

    benchmark = BENCHMARKS[2]
    shipped = {e["policy"]: e for e in benchmark["presets"]["paper"]["policies"]}
    published = shipped[f"pretrained:{name}"]
    model, _ = load_pretrained(name)
    defaults = gym.make(benchmark["env_id"]).unwrapped
    stated = {
        key: value
        for key, value in model.env_kwargs.items()
        if key != "randomization" and not _equal(getattr(defaults, key), value)
    }
    assert set(stated) == deviations
    assert model.env_kwargs["randomization"] == RANDOMIZATION_V2
    env = gym.make(benchmark["env_id"], randomization="paper", **stated)
    first, last = benchmark["seeds"]
    rms_mm = []
    for seed in range(first, last + 1):
        observation, _ = env.reset(seed=seed)
        errors_mm, done = [], False
        while not done:
            action, _ = model.predict(observation)
            observation, _, terminated, truncated, info = env.step(action)
            errors_mm.append(info["path_error_mm"])
            done = terminated or truncated
        assert not terminated, seed
        rms_mm.append(float(np.sqrt(np.mean(np.square(errors_mm)))))
    np.testing.assert_allclose(rms_mm, published["path_error_rms_mm_per_episode"], atol=1e-3)
    readme = (Path(__file__).parents[1] / "README.md").read_text()
    headline = readme.split("<!-- begin headline -->")[1].split("<!-- end headline -->")[0]
    rows = re.findall(r"\| `paper` \|.*`pretrained:([\w-]+)` (\d+\.(\d+)) mm", headline)
    assert rows, "the README's headline tables have no paper row"
    for agent, figure, decimals in rows:
        if agent == name:
            assert f"{np.mean(rms_mm):.{len(decimals)}f}" == figure


def _equal(default, value) -> bool:
    if isinstance(default, dict):
        return set(default) == set(value) and all(_equal(default[k], value[k]) for k in default)
    if isinstance(default, str) or isinstance(value, str):
        return default == value
    return bool(np.allclose(np.asarray(default, dtype=float), np.asarray(value, dtype=float)))
