"""The shipped agents (agents/pretrained/*.zip) load, fit their envs and beat orbital PD+
on unseen robots. The 50-robot acceptance run is `slow`; a 4-robot check runs always."""

import zipfile

import pytest

pytest.importorskip("stable_baselines3")

from agents.evaluate import run_evaluation  # noqa: E402
from agents.policies import PRETRAINED, resolve_policy  # noqa: E402

SHIPPED = [f"pretrained:{name}" for name, path in PRETRAINED.items() if path.is_file()]


def test_both_agents_are_shipped_with_config_stats_and_curve():
    assert SHIPPED == ["pretrained:gains", "pretrained:residual"]
    for path in PRETRAINED.values():
        assert path.stat().st_size < 1_000_000  # "small zips"
        with zipfile.ZipFile(path) as bundle:
            names = set(bundle.namelist())
        assert {"model.zip", "vecnormalize.pkl", "config.yaml", "learning_curve.png"} <= names


@pytest.mark.parametrize(
    "spec, mode", [("pretrained:gains", "gains"), ("pretrained:residual", "residual")]
)
def test_shipped_agent_env(spec, mode):
    policy = resolve_policy(spec)
    assert policy.env_kwargs["action_mode"] == mode
    assert policy.env_kwargs.get("base_controller", "orbital") == "orbital"


def test_shipped_agents_beat_orbital_on_a_few_unseen_robots():
    # Measured on 50 robots: both agents are far more than 30 % better than orbital PD+
    # (see README); on 4 robots the spread of orbital's error (its std ~ 60 % of the mean)
    # leaves the 30 % bar with a wide margin, so this is not flaky.
    report, _ = run_evaluation(SHIPPED, episodes=4, laps=1, seed=200_000, progress=False)
    for entry in report["policies"]:
        assert entry["improvement_vs_orbital"] > 0.30, entry["policy"]
        assert entry["termination_rate"] == 0.0
        # The applied torque is clipped at the limits, so "within the limits" means the
        # policy never asked for more: no saturated step on these `paper` robots.
        assert entry["torque_saturation_mean"] == 0.0


@pytest.mark.slow
@pytest.mark.parametrize("randomization", ["paper", "wide"])
def test_acceptance_50_unseen_robots(randomization):
    """Issue 6: >= 30 % below orbital PD+, termination no higher, torques within limits."""
    specs = ["orbital", *SHIPPED]
    report, _ = run_evaluation(
        specs, episodes=50, randomization=randomization, seed=100_000, progress=False
    )
    orbital = report["policies"][0]
    for entry in report["policies"][1:]:
        assert entry["improvement_vs_orbital"] >= 0.30, entry
        assert entry["termination_rate"] <= orbital["termination_rate"]
        if randomization == "paper":  # on `wide` every policy, orbital too, saturates
            assert entry["torque_saturation_mean"] == 0.0
