"""The safety layer: the agent's action inside the envelope, the base controller's (the
zero action) outside it and for its hold time after."""

import numpy as np
import pytest

from irb140_agents.baselines.analytic import ConstantPolicy
from irb140_agents.shield import SYNC_ERROR_INDEX, Envelope, ShieldedPolicy, calibrate_envelope
from irb140_env.envs.episode import Y_SCALE_RAD

BOUND_RAD = (1e-3, 2e-3, 3e-3)


class _Ones:
    name = "ones"
    env_kwargs = {"action_mode": "gains"}

    def predict(self, observation, state=None, episode_start=None, deterministic=True):
        observation = np.asarray(observation)
        shape = (observation.shape[0], 6) if observation.ndim == 2 else (6,)
        return np.ones(shape, dtype=np.float32), state


def _observation(sync_error_rad, n_obs=40):
    sync_error_rad = np.atleast_2d(sync_error_rad)
    observation = np.zeros((sync_error_rad.shape[0], n_obs), dtype=np.float32)
    observation[:, SYNC_ERROR_INDEX] = sync_error_rad / Y_SCALE_RAD
    return observation


def test_inside_the_envelope_the_agent_acts_outside_the_base_for_the_hold_time():
    shield = ShieldedPolicy(_Ones(), Envelope(BOUND_RAD, hold_steps=2))
    inside = _observation([[0.9e-3, -1.9e-3, 2.9e-3], [0.0, 0.0, 0.0]])
    outside = _observation([[0.0, 0.0, -3.1e-3], [0.0, 0.0, 0.0]])  # joint 3 over, robot 0
    start = np.array([True, True])
    actions, _ = shield.predict(inside, episode_start=start)
    assert np.all(actions == 1.0)
    actions, _ = shield.predict(outside, episode_start=~start)
    assert np.all(actions[0] == 0.0) and np.all(actions[1] == 1.0)
    # back inside: the base keeps control hold_steps = 2 more steps, then the agent acts
    held = [shield.predict(inside, episode_start=~start)[0][0] for _ in range(3)]
    assert np.all(held[0] == 0.0) and np.all(held[1] == 0.0) and np.all(held[2] == 1.0)
    assert shield.robot_steps == 10 and shield.shielded_steps == 3
    assert shield.shielded_share == pytest.approx(0.3)


def test_a_new_episode_ends_the_hold_and_a_single_observation_is_a_batch_of_one():
    shield = ShieldedPolicy(_Ones(), Envelope(BOUND_RAD, hold_steps=100))
    shield.predict(_observation([0.0, 5e-3, 0.0])[0], episode_start=np.array([True]))
    action, _ = shield.predict(_observation([0.0, 0.0, 0.0])[0], episode_start=np.array([False]))
    assert action.shape == (6,) and np.all(action == 0.0)
    action, _ = shield.predict(_observation([0.0, 0.0, 0.0])[0], episode_start=np.array([True]))
    assert np.all(action == 1.0)


@pytest.mark.parametrize(
    "bound, hold", [((1e-3, 1e-3), 1), ((1e-3, 0.0, 1e-3), 1), ((1e-3, np.nan, 1.0), 1),
                    (BOUND_RAD, -1), (BOUND_RAD, 1.5)],
)  # fmt: skip
def test_a_bad_envelope_is_refused_in_one_line(bound, hold):
    with pytest.raises(ValueError, match="sync_error_rad|hold_steps"):
        Envelope(bound, hold_steps=hold)


def test_an_envelope_from_the_base_leaves_the_base_alone_on_its_calibration_robots():
    """Calibrated on the base controller alone, the envelope holds every |y_j| the base
    showed on those robots: a layer over the base itself never triggers there (the
    counters count triggers, whatever the action); at half the bound it does."""
    env_id = "IRB140/CircleTracking-v2"
    kwargs = {"action_mode": "gains"}
    base = ConstantPolicy("base", np.zeros(6), kwargs, env_id)
    seeds = [20000, 20001]
    envelope = calibrate_envelope(base, seeds, ["paper"], env_id=env_id, laps=1)
    assert all(0 < b < 0.05 for b in envelope.sync_error_rad)  # a tracking lap: < 3 degrees
    assert "20000-20001" in envelope.source
    from irb140_agents.evaluation.loop import evaluate_policy

    shielded = ShieldedPolicy(base, envelope)
    evaluate_policy(shielded, seeds, "paper", laps=1, env_id=env_id)
    assert shielded.robot_steps > 0 and shielded.shielded_steps == 0
    tight = ShieldedPolicy(base, Envelope(tuple(b / 2 for b in envelope.sync_error_rad)))
    evaluate_policy(tight, seeds, "paper", laps=1, env_id=env_id)
    assert tight.shielded_steps > 0


@pytest.mark.slow
def test_compare_robustness_keeps_the_agent_against_its_own_copy(tmp_path):
    """scripts/compare_robustness.py end to end on few robots: the agent, a candidate that
    is the same agent, each with and without the layer, and the base. An identical
    candidate differs by exactly 0 on every robot, so it cannot win; a candidate on
    another base is refused in one line, exit 2."""
    import json
    import subprocess
    import sys
    from pathlib import Path

    script = Path(__file__).resolve().parents[1] / "scripts" / "compare_robustness.py"
    out = tmp_path / "robustness.json"
    argv = [sys.executable, str(script), "--episodes", "2", "--calibration-episodes", "2"]
    done = subprocess.run(
        [*argv, "--candidate", "same=pretrained:gains-residual-v2", "--json", str(out)],
        capture_output=True, text=True, timeout=600,
    )  # fmt: skip
    assert done.returncode == 0, done.stderr[-2000:]
    report = json.loads(out.read_text())
    names = [row["policy"] for row in report["results"]]
    assert names[1:] == [
        "pretrained:gains-residual-v2",
        "same",
        "pretrained:gains-residual-v2+shield",
        "same+shield",
    ]
    same = next(row for row in report["results"] if row["policy"] == "same")
    assert same["difference_to_agent_mm"] == {"mean": 0.0, "ci95": [0.0, 0.0]}
    assert report["chosen"] == "pretrained:gains-residual-v2"
    assert report["validation_seeds"] == [30000, 30001]
    assert report["calibration_seeds"] == [20000, 20001]
    refused = subprocess.run(
        [*argv, "--candidate", "v1=pretrained:gains-residual-v1"],
        capture_output=True, text=True, timeout=600,
    )  # fmt: skip
    assert refused.returncode == 2
    assert "runs on another env or base" in refused.stderr.strip().splitlines()[-1]
