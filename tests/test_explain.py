"""`irb140 evaluate --explain`: the gains a policy applies, along the lap, between robots
and against the robots' parameters, on policies whose answer is known."""

import json
import subprocess
import sys

import numpy as np
import pytest

from irb140_agents.baselines.analytic import ConstantPolicy
from irb140_agents.evaluation.explain import PARAMETERS, analyse, explain_policy
from irb140_agents.evaluation.loop import make_batch_env, run_batch
from irb140_env.cli import main

V0 = "IRB140/CircleTracking-v0"
V1 = "IRB140/CircleTracking-v1"
SEEDS = [100_000, 100_001, 100_002, 100_003]
SIN_AMPLITUDE = 0.8  # Kp2 exponent = 0.8 sin θ: multipliers 4^±0.8 = ×3.0 ... ×1/3.0


class KnownSchedule:
    """A v0 gain scheduler whose answer is known: Kp1 × (1 + payload / 6 kg), the row's
    robot's payload (read from the robots it will meet); Kp2's exponent 0.8 sin θ from
    the observation (obs[0] = sin θ); Kp3 and every Kd at their base values."""

    name = "known-schedule"
    env_kwargs = {"base_controller": "orbital", "action_mode": "gains"}
    env_id = V0

    def __init__(self, payload_kg: np.ndarray, gain_range: float) -> None:
        self.kp1_action = np.log1p(np.asarray(payload_kg) / 6.0) / np.log(gain_range)

    def predict(self, observation, state=None, episode_start=None, deterministic=True):
        action = np.zeros((len(observation), 6), dtype=np.float32)
        action[:, 0] = self.kp1_action
        action[:, 1] = SIN_AMPLITUDE * observation[:, 0]
        return action, state


@pytest.fixture(scope="module")
def known():
    kwargs = {**KnownSchedule.env_kwargs, "laps": 1, "randomization": "wide"}
    vec_env = make_batch_env(kwargs, len(SEEDS), V0)
    _, info = vec_env.reset(seed=SEEDS)
    payload = np.array([s["plant_params"].payload.mass_kg for s in info["starts"]])
    policy = KnownSchedule(payload, vec_env.task.gain_range)
    vec_env.close()
    report = explain_policy(
        policy.name, len(SEEDS), "wide", SEEDS[0], laps=1, env_id=V0, policy=policy
    )
    return report, payload


def test_a_policy_that_schedules_on_the_lap_position_shows_its_within_lap_spread(known):
    """Kp2 = base · 4^(0.8 sin θ): ln m = 0.8 ln 4 · sin θ. θ's bin edges (k · 30° from
    −180°) never straddle a sign change of sin, so the bin mean of ln m is 0.8 ln 4 ·
    (cos a − cos b) / (b − a) for a θ uniform in the bin [a, b]: the spread is their std.
    Two things move the measured value off it: the policy sees θ one control step
    (0.03 rad, 1/18 of a bin) before the step that `info["theta"]` reports, which only
    rotates the profile (the std of 12 equally spaced samples of a sinusoid is the same
    at any phase), and θ is not uniform within a bin (the time-optimal speed varies
    along the lap), a second-order effect of the bin width: 3 % covers both."""
    report, _ = known
    within = report["within_lap"]
    a, b = within["theta_edges_rad"][:-1], within["theta_edges_rad"][1:]
    expected = np.std(SIN_AMPLITUDE * np.log(4.0) * (np.cos(a) - np.cos(b)) / (b - a))
    assert within["kp_spread_log"][1] == pytest.approx(expected, rel=0.03)
    # the profile itself follows sin θ (its sign per bin)
    assert np.all(np.sign(within["log_kp_bin_mean"][:, 1]) == np.sign(np.sin(0.5 * (a + b))))
    # the gains the policy leaves alone do not move, exactly
    assert within["kp_spread_log"][2] == 0.0
    assert np.all(within["kd_spread_log"] == 0.0)
    # Kp1 is constant on each robot: no spread along any robot's lap
    assert within["kp_spread_log_per_robot_mean"][0] == 0.0


def test_a_policy_that_schedules_on_the_payload_correlates_with_it(known):
    """Kp1 = 250 (1 + payload / 6 kg) is linear in the payload: r = 1 to rounding."""
    report, payload = known
    kp1 = np.array([r["kp_mean_nm_rad"][0] for r in report["robots"]])
    np.testing.assert_allclose(kp1, 250.0 * (1 + payload / 6.0), rtol=1e-6)
    largest = report["largest_correlation"]
    assert (largest["gain"], largest["joint"], largest["parameter"]) == ("kp", 1, "payload_kg")
    assert largest["r"] == pytest.approx(1.0, abs=1e-9) and largest["n"] == len(SEEDS)
    cells = {(c["gain"], c["joint"], c["parameter"]): c for c in report["correlations"]}
    assert len(cells) == 2 * 3 * len(PARAMETERS)
    # Kp3 and the Kds are the same on every robot; v0's rigid plant has no stiffness spread
    assert cells[("kp", 3, "payload_kg")]["note"] == "constant gain"
    assert np.isnan(cells[("kd", 2, "payload_kg")]["r"])
    assert cells[("kp", 1, "gear_stiffness_scale")]["note"] == "constant parameter"
    # between robots: Kp1's spread is the payload's, the others none
    between = report["between_robots"]
    assert between["log_kp_std"][0] == pytest.approx(np.std(np.log1p(payload / 6.0)), rel=1e-6)
    assert between["log_kp_std"][2] == 0.0 and np.all(between["log_kd_std"] == 0.0)
    assert [r["parameters"]["payload_kg"] for r in report["robots"]] == list(payload)


def test_a_constant_policy_on_v1_has_no_spread_and_no_correlation(tmp_path, capsys):
    """best-fixed-gains is one constant action: every spread is exactly 0 and no
    correlation is defined; the CLI prints the tables and writes the JSON and figure."""
    out, figure = tmp_path / "explain.json", tmp_path / "explain.png"
    argv = ["evaluate", "--explain", "best-fixed-gains", "--env-id", V1, "--episodes", "3"]
    argv += ["--laps", "1", "--json", str(out), "--plot", str(figure)]
    assert main(argv) == 0
    printed = capsys.readouterr().out
    assert "Within the lap" in printed and "largest |r|: none defined" in printed
    report = json.loads(out.read_text())
    within, between = report["within_lap"], report["between_robots"]
    for name in ("kp", "kd"):
        assert within[f"{name}_spread_log"] == [0.0, 0.0, 0.0]
        assert between[f"log_{name}_std"] == [0.0, 0.0, 0.0]
    assert report["largest_correlation"] is None
    notes = {c["parameter"]: c["note"] for c in report["correlations"]}
    # v1 "paper": only link 3 varies (its gain is constant); payload, stiffness, delay do not
    assert notes == {
        "payload_kg": "constant parameter",
        "link3_mass_kg": "constant gain",
        "gear_stiffness_scale": "constant parameter",
        "gear_stiffness_scale_joint": "constant parameter",
        "delay_samples": "constant parameter",
    }
    assert all(c["r"] is None for c in report["correlations"])  # NaN as JSON null
    assert report["seeds"] == [100_000, 100_002] and len(report["robots"]) == 3
    assert {r["parameters"]["delay_samples"] for r in report["robots"]} == {1}
    assert {r["parameters"]["preset"] for r in report["robots"]} == {"paper"}
    assert figure.stat().st_size > 10_000


def test_the_shipped_gain_scheduler_schedules():
    """pretrained:gains on v0: its multipliers stay in v0's range (1/4, 4) and move
    along the lap (the trained network's output depends on the observation)."""
    report = explain_policy("pretrained:gains", 3, "paper", laps=1, env_id=V0)
    within = report["within_lap"]
    for name in ("kp", "kd"):
        m = within[f"{name}_multiplier_bin_geomean"]
        assert np.all((m >= 0.25 - 1e-9) & (m <= 4 + 1e-9))
    assert max(within["kp_spread_log"]) > 0.1
    assert report["seeds"] == [100_000, 100_002]  # the evaluation robots by default


def test_recording_leaves_the_batch_metrics_unchanged():
    policy = ConstantPolicy("soft", -np.ones(6), {"base_controller": "orbital"}, V0)
    kwargs = {**policy.env_kwargs, "laps": 1, "randomization": "wide"}
    seeds = [3, 4, 5]  # soft gains on `wide`: some robots end early
    runs = []
    for record in ((), ("kp", "kd", "theta")):
        vec_env = make_batch_env(kwargs, len(seeds), V0)
        runs.append(run_batch(vec_env, policy, seeds, record=record))
        vec_env.close()
    plain, recorded = runs
    assert len({e.steps for e in plain}) > 1
    for a, b in zip(plain, recorded, strict=True):
        assert a.to_dict() == b.to_dict()
        assert a.recorded is None
        assert b.recorded["kp"].shape == (b.steps, 3) and b.recorded["theta"].shape == (b.steps,)
        np.testing.assert_array_equal(b.recorded["kp"], np.full((b.steps, 3), 250.0 / 4))
        assert b.recorded["start"]["plant_params"] is not None


def test_analyse_refuses_mismatched_robots():
    with pytest.raises(ValueError, match="same number"):
        analyse([np.ones((2, 3))], [], [np.zeros(2)], [{}], np.ones(3), np.ones(3))


@pytest.mark.parametrize(
    "argv, message",
    [
        (["--explain", "pretrained:residual"], "pretrained:residual has action mode 'residual'"),
        (["--explain", "orbital", "--policy", "pdplus"], "leave out --policy pdplus"),
        ([], "give --policy SPEC"),
        (["--explain", "orbital", "--randomization", "held-out", "--env-id", V0], "held-out"),
    ],
)
def test_bad_explain_arguments_exit_2_with_one_line(argv, message, capsys):
    assert main(["evaluate", "--laps", "1", "--episodes", "2", *argv]) == 2
    err = capsys.readouterr().err.strip()
    assert len(err.splitlines()) == 1 and message in err, err


def test_the_module_imports_numpy_only():
    code = (
        "import sys, irb140_agents.evaluation.explain; "
        "print(sorted(m for m in ('torch', 'scipy', 'matplotlib', 'stable_baselines3') "
        "if m in sys.modules))"
    )
    result = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True)
    assert result.returncode == 0 and result.stdout.strip() == "[]", result
