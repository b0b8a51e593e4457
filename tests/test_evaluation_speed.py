"""The evaluation's speed/plan metric: progress along the circle against the plan."""

import pytest

from irb140_agents.baselines.analytic import make_baseline
from irb140_agents.evaluation.loop import make_env, run_episode

V0 = "IRB140/CircleTracking-v0"  # the rigid plant; on v1 orbital PD+ lags (~0.96)


def test_nominal_orbital_pd_plus_drives_at_the_planned_speed():
    env = make_env({"randomization": "none", "laps": 1}, cache=False, env_id=V0)
    metrics = run_episode(env, make_baseline("orbital", V0), seed=0)
    # On the nominal robot, started on the orbit, the path error stays below 0.1 mm, so
    # the phase lag it can cause is ~1e-4 / 0.2 rad over a 2π lap: ratio 1 within 1e-3.
    assert metrics.path_speed_ratio == pytest.approx(1.0, abs=1e-3)


def test_a_model_error_changes_the_speed_and_the_metric_shows_it():
    # Orbital PD+ does not hold the clock: with every link 20 % heavier than its model the
    # robot runs ~5 % behind the plan (measured 0.950), which path error alone would hide.
    env = make_env(
        {"randomization": {"link_mass_scale": (1.2, 1.2)}, "laps": 1}, cache=False, env_id=V0
    )
    metrics = run_episode(env, make_baseline("orbital", V0), seed=0)
    assert not metrics.terminated
    assert abs(metrics.path_speed_ratio - 1.0) > 0.01
