"""irb140_agents.baselines.tuning: the CMA-ES tuner finds a known optimum, improves a baseline on
its start on a tiny budget, refuses seeds of the evaluation robots, flags an optimum at a
bound, and its tuned file round-trips into the baseline policies."""

import math

import numpy as np
import pytest

from irb140_agents.baselines.analytic import make_baseline
from irb140_agents.baselines.tuning import (
    EVALUATION_SEED_START,
    MIN_INTERIOR_MARGIN,
    SEARCH_SPACES,
    BoundaryOptimum,
    _interior,
    check_interior,
    load_tuned,
    minimize,
    penalized_mean_rms,
    store_result,
    training_seeds,
    tune,
)

V0 = "IRB140/CircleTracking-v0"


def test_cma_es_finds_the_optimum_of_a_cheap_objective():
    """A quadratic bowl in log space with its minimum at (300, 0.02), inside 3 decades
    each way: 200 evaluations of CMA-ES reach it to 1 % (a log-space error of 0.01
    costs 1e-4 in this objective, the sampler gets below that)."""
    optimum = {"kp": math.log(300.0), "ki": math.log(0.02)}

    def objective(params):
        return sum((math.log(params[k]) - v) ** 2 for k, v in optimum.items())

    space = {"kp": (1.0, 1e5, True), "ki": (1e-4, 10.0, True)}
    study = minimize(objective, space, trials=200, seed=0, start={"kp": 10.0, "ki": 1.0})
    best = study.best_params
    assert best["kp"] == pytest.approx(300.0, rel=0.01)
    assert best["ki"] == pytest.approx(0.02, rel=0.01)
    assert study.trials[0].params == {"kp": 10.0, "ki": 1.0}  # trial 0 is the start
    # the same seed, the same trials: a reproducible search
    again = minimize(objective, space, trials=20, seed=0, start={"kp": 10.0, "ki": 1.0})
    first = minimize(objective, space, trials=20, seed=0, start={"kp": 10.0, "ki": 1.0})
    assert [t.params for t in again.trials] == [t.params for t in first.trials]


def test_training_seeds_stay_below_the_evaluation_robots():
    assert training_seeds(3) == [0, 1, 2]
    assert training_seeds(2, first_seed=10) == [10, 11]
    with pytest.raises(ValueError, match="evaluation robots"):
        training_seeds(10, first_seed=EVALUATION_SEED_START - 5)
    for bad in (0, -1, 1.5):
        with pytest.raises(ValueError, match="robots"):
            training_seeds(bad)


def test_a_termination_scores_the_penalty():
    class E:
        def __init__(self, rms, terminated):
            self.path_error_rms_mm, self.terminated = rms, terminated

    assert penalized_mean_rms([E(1.0, False), E(3.0, True)], 100.0) == pytest.approx(50.5)


def test_driving_slower_than_the_plan_is_penalised():
    """Below 0.99 of the planned speed, each 1 % costs the termination penalty, capped."""
    from types import SimpleNamespace

    from irb140_agents.baselines.tuning import episode_score

    def episode(rms, ratio):
        return SimpleNamespace(path_error_rms_mm=rms, terminated=False, path_speed_ratio=ratio)

    assert episode_score(episode(2.0, 1.0), 100.0) == 2.0
    assert episode_score(episode(2.0, 0.995), 100.0) == 2.0
    assert episode_score(episode(2.0, 0.985), 100.0) == pytest.approx(52.0)
    assert episode_score(episode(2.0, 0.2), 100.0) == 100.0  # a crawler = a lost robot


@pytest.fixture(scope="module")
def tuned_ct():
    """computed torque on v0 `paper`, 2 robots x 1 lap, 6 candidates (~10 s)."""
    return tune("computed-torque", "paper", V0, trials=6, robots=2, laps=1, log=None)


def test_the_tuner_improves_on_its_start(tuned_ct):
    training = tuned_ct["training"]
    # trial 0 is the paper's gains (Kp 250 1/s², Kd 50 1/s: 2.4 mm on these robots);
    # CMA-ES starts at the box centre (Kp 1 000, Kd 63), 4x stiffer: well below it.
    # v0 takes per-joint base gains too (as v1), so the tuner searches one a joint
    assert tuned_ct["training"]["start_values"] == {"kp": [250.0] * 3, "kd": [50.0] * 3}
    assert training["objective_mm_mean"] < 0.8 * training["start_objective_mm_mean"]
    assert training["seeds"] == [0, 1] and training["penalty_mm"] == 100.0
    assert tuned_ct["env_kwargs"]["kp"] == tuned_ct["values"]["kp"]
    assert tuned_ct["effective_gains"]["kp"] == pytest.approx(tuned_ct["values"]["kp"])
    search = tuned_ct["search"]
    assert search["sampler"] == "optuna.samplers.CmaEsSampler" and search["trials"] == 6
    assert search["batched"] and search["wall_time_s"] > 0


def test_the_tuned_file_round_trips_into_the_policies(tuned_ct, tmp_path):
    path = tmp_path / "baselines_v0.yaml"
    store_result(path, tuned_ct)
    other = {**tuned_ct, "preset": "wide", "values": {"kp": 1.0, "kd": 2.0}}
    store_result(path, other)  # merged, the first entry kept
    data = load_tuned(path)
    assert data["env_id"] == V0
    assert data["presets"]["paper"]["computed-torque"] == tuned_ct
    assert data["presets"]["wide"]["computed-torque"]["values"] == {"kp": 1.0, "kd": 2.0}
    policy = make_baseline("computed-torque", V0, "paper", tuned_file=path)
    assert policy.env_kwargs == tuned_ct["env_kwargs"] and policy.tuned_on == "paper"
    assert not policy.action.any() and policy.note is None
    # `none` has no tuned entry: v0's fallback preset, `wide`, and the note says so
    fallback = make_baseline("computed-torque", V0, "none", tuned_file=path)
    assert fallback.tuned_on == "wide" and "'wide'" in fallback.note
    # an explicit best-fixed-gains:<preset> has no fallback
    with pytest.raises(ValueError, match="no tuned 'best-fixed-gains'"):
        make_baseline("best-fixed-gains:paper", V0, tuned_file=path)
    with pytest.raises(ValueError, match="not .*'IRB140/Other-v0'"):
        store_result(path, {**tuned_ct, "env_id": "IRB140/Other-v0"})


def test_a_tuned_file_is_shipped_beside_the_configs_but_is_not_one():
    from irb140_agents.baselines.tuning import tuned_file_for
    from irb140_agents.resources import CONFIGS, is_training_config, shipped_file

    path = tuned_file_for(V0)
    assert path == shipped_file(CONFIGS, "baselines_v0.yaml")
    assert not is_training_config(path.name) and not is_training_config("baselines_v1.yaml")
    assert is_training_config("ppo_gains.yaml") and not is_training_config("sweep_smoke.yaml")


def test_a_malformed_tuned_file_is_refused(tmp_path):
    path = tmp_path / "t.yaml"
    for text, expected in (
        ("[1, 2", "not valid YAML"),
        ("- a\n", "presets"),
        ("format: 1\npresets: {paper: {pid: {env_kwargs: {}, action: [2, 0]}}}\n", "action"),
        ("format: 7\npresets: {}\n", "format"),
    ):
        path.write_text(text)
        with pytest.raises(ValueError, match=expected):
            load_tuned(path)
    with pytest.raises(ValueError, match="not found"):
        load_tuned(tmp_path / "missing.yaml")


def test_the_interior_check_fires_at_a_bound():
    space = SEARCH_SPACES["best-fixed-gains"]
    inside = {"kp_exponent": [0.5, 0.9, -0.2], "kd_exponent": [0.0, 0.3, -0.97]}
    interior = _interior(space, inside, per_joint=True)
    assert interior["ok"] and interior["margin"] == pytest.approx(0.015)  # (1 - 0.97) / 2
    result = {"baseline": "best-fixed-gains", "preset": "paper", "env_id": V0}
    assert check_interior({**result, "interior": interior})
    at_bound = {"kp_exponent": [1.0, 0.9, -0.2], "kd_exponent": [0.0, 0.3, -0.995]}
    interior = _interior(space, at_bound, per_joint=True)
    assert interior["at_bound"] == ["kp_exponent_1", "kd_exponent_3"]
    assert interior["margin"] < MIN_INTERIOR_MARGIN
    with pytest.raises(BoundaryOptimum, match="kp_exponent_1, kd_exponent_3") as error:
        check_interior({**result, "interior": interior})
    assert error.value.result["interior"] is interior
    # spaces that need not be interior only report it
    ct = _interior(SEARCH_SPACES["computed-torque"], {"kp": 4e4, "kd": 50.0}, per_joint=False)
    assert ct["at_bound"] == ["kp"] and check_interior({**result, "interior": ct})


def test_best_fixed_gains_searches_the_action_on_one_reused_batch():
    """A constant-action search: one env for every candidate; the optimum's effective
    gains are the env's own scaling of the action (v0: gain_range ** a)."""
    result = tune(
        "best-fixed-gains", "paper", V0, trials=3, robots=2, laps=1, log=None,
        env_kwargs={"gain_range": 16.0},
    )  # fmt: skip
    action = np.asarray(result["action"])
    assert result["env_kwargs"]["gain_range"] == 16.0
    gains = result["effective_gains"]
    np.testing.assert_allclose(gains["kp"], 250 * 16.0 ** action[:3], rtol=1e-6)
    np.testing.assert_allclose(gains["kd"], 50 * 16.0 ** action[3:], rtol=1e-6)
    assert result["interior"]["required"]


def test_tune_refuses_bad_input():
    with pytest.raises(ValueError, match="unknown baseline"):
        tune("lqr", "paper", V0, trials=1)
    with pytest.raises(ValueError, match="unknown randomization 'industrial'"):
        tune("computed-torque", "industrial", V0, trials=1)
    with pytest.raises(ValueError, match="trials"):
        tune("computed-torque", "paper", V0, trials=0)


def _script(name):
    import importlib.util
    import sys
    from pathlib import Path

    path = Path(__file__).resolve().parents[1] / "scripts" / f"{name}.py"
    spec = importlib.util.spec_from_file_location(name, path)
    module = importlib.util.module_from_spec(spec)
    sys.modules[name] = module
    spec.loader.exec_module(module)
    return module


def test_the_scripts_tune_then_evaluate_end_to_end(tmp_path, capsys):
    """tune_baselines.py writes the tuned file, evaluate_baselines.py evaluates every
    baseline it can on that file with the paired comparison (v0: 2 robots, 1 lap)."""
    import json

    tuned = tmp_path / "baselines_v0.yaml"
    argv = ["--env-id", V0, "--preset", "paper", "--trials", "2", "--robots", "2", "--laps", "1"]
    tune_script = _script("tune_baselines")
    assert tune_script.main([*argv, "--baseline", "computed-torque", "--out", str(tuned)]) == 0
    assert "computed-torque" in load_tuned(tuned)["presets"]["paper"]
    evaluate_script = _script("evaluate_baselines")
    out = tmp_path / "eval"
    argv = ["--env-id", V0, "--preset", "paper", "--episodes", "2", "--laps", "1"]
    assert evaluate_script.main([*argv, "--tuned", str(tuned), "--out", str(out)]) == 0
    report = json.loads((out / "evaluation_v0_paper.json").read_text())
    names = [p["policy"] for p in report["policies"]]
    assert names[:3] == ["orbital", "pdplus", "high-gain"] and "computed-torque" in names
    # best-fixed-gains is not in this tuned file (v0's shipped grid search is not read
    # with --tuned): it and the v1-only controllers are listed as skipped
    assert {"best-fixed-gains", "pid", "adaptive"} <= set(report["skipped"])
    assert "| computed-torque |" in capsys.readouterr().out
    # evaluation seeds that overlap a tuned entry's training seeds are refused
    with pytest.raises(ValueError, match="overlap"):
        evaluate_script._check_disjoint(tuned, V0, [1, 2])


def test_the_paired_comparison_of_known_differences():
    from irb140_agents.evaluation.evaluate import paired_comparison

    rng = np.random.default_rng(0)
    reference = rng.uniform(1.0, 3.0, 40)
    candidate = reference - 0.5 + rng.normal(0.0, 0.1, 40)
    c = paired_comparison(candidate, reference)
    assert c["ci_low_mm"] < -0.5 < c["ci_high_mm"] and c["ci_high_mm"] < 0
    assert c["win_rate"] == 1.0 and c["robots"] == 40
    same = paired_comparison(reference, reference)
    assert same["mean_difference_mm"] == 0.0 and same["tie_rate"] == 1.0
    with pytest.raises(ValueError, match="equally long"):
        paired_comparison([1.0, 2.0], [1.0])


def test_warm_start_is_tried_and_centres_cma_for_pd_plus_family():
    """pid and adaptive search PD+'s kp, kd: the preset's tuned constant gains become
    trial 1 (clipped into the box); a computed-torque space (other units) gets none."""
    from irb140_agents.baselines.tuning import SEARCH_SPACES, _warm_start

    gains = {"kp": [2641.2, 1159.0, 1e9], "kd": [27.0, 29.9, 10.4]}
    params = _warm_start(SEARCH_SPACES["pid"], True, gains)
    assert params["kp_1"] == pytest.approx(2641.2) and params["kd_3"] == pytest.approx(10.4)
    assert params["kp_3"] == SEARCH_SPACES["pid"].parameters[0].high  # clipped
    assert params["ki_1"] == SEARCH_SPACES["pid"].start(True)["ki_1"]
    assert _warm_start(SEARCH_SPACES["computed-torque"], True, gains) is None
    assert _warm_start(SEARCH_SPACES["pid"], True, None) is None


def test_spong_adaptive_starts_where_tuned_spong_ended():
    from irb140_agents.baselines.tuning import SEARCH_SPACES, _warm_start

    space = SEARCH_SPACES["spong-adaptive"]
    assert space.warm_from == "spong"
    spong = {
        "kp": [2000.0, 3000.0, 900.0],
        "kd": [20.0, 15.0, 4.0],
        "ki": [1.0] * 3,
        "smoothing_s": 0.004,
        "speed_scale": 0.995,
    }
    params = _warm_start(space, True, None, spong)
    assert [params[f"kp_{j}"] for j in (1, 2, 3)] == spong["kp"]
    assert params["smoothing_s"] == 0.004
    # spong has no adaptation: it starts off (its range's bottom), so trial 1 is spong
    assert params["adaptation_rate"] == space.parameters[-1].off == space.parameters[-1].low
    # Without spong's values the flexible spaces search from their own start.
    assert _warm_start(space, True, None)["kp_1"] == 1000.0


def test_spong_adaptive_at_its_off_rate_is_spong():
    """The warm start's premise: at the adaptation rate's `off` value (0.01 /s) the
    estimates barely move over an episode, so spong-adaptive tracks as spong does: on this
    wide robot adaptation at rate 1 lowers one lap's RMS error by 17 % (5.68 -> 4.73 mm),
    at the off rate by under 1 % (measured 0.8 %); 2 % tells the two apart."""
    from irb140_agents.baselines.tuning import ADAPTATION_RATE_KEY
    from irb140_agents.evaluation.loop import make_env, run_episode

    rate = next(
        p for p in SEARCH_SPACES["spong-adaptive"].parameters if p.name == ADAPTATION_RATE_KEY
    )
    common = {"action_mode": "gains", "kp": 3000.0, "kd": 10.0, "laps": 1}
    rms = {}
    for name, options in (
        ("spong", {"ki": 1.0}),
        ("spong-adaptive", {"ki": 1.0, ADAPTATION_RATE_KEY: rate.off}),
    ):
        env = make_env(
            {
                **common,
                "base_controller": name,
                "controller_options": options,
                "randomization": "wide",
            },
            cache=False,
            env_id="IRB140/CircleTracking-v2",
        )
        policy = make_baseline("orbital", "IRB140/CircleTracking-v2")
        rms[name] = run_episode(env, policy, seed=3).path_error_rms_mm
        env.close()
    assert rms["spong-adaptive"] == pytest.approx(rms["spong"], rel=0.02)


def test_the_speed_rule_measures_a_slowed_reference_against_the_plan():
    # speed_scale 0.98 slows the reference the base controller follows; the score's
    # speed/plan compares the robot's progress with the unscaled plan's, so the slower
    # lap costs 100 mm per 1 % below 0.99 (capped at a lost robot's 100 mm).
    from irb140_agents.baselines.analytic import make_baseline
    from irb140_agents.evaluation.loop import make_env, run_episode
    from irb140_env.envs.score import episode_scores

    env_id = "IRB140/CircleTracking-v1"
    policy = make_baseline("orbital", env_id)
    # Spong's feed-forward holds the clock within ~1 mm on the nominal robot (a phase error
    # of ~1e-3 / 0.2 m over a 2π lap: 1e-3 relative).
    kwargs = {**policy.env_kwargs, "base_controller": "spong", "kp": 1000.0, "kd": 10.0}
    env = make_env(
        {**kwargs, "randomization": "nominal", "laps": 1, "speed_scale": 0.98},
        cache=False,
        env_id=env_id,
    )
    metrics = run_episode(env, policy, seed=0)
    assert metrics.path_speed_ratio == pytest.approx(0.98, abs=2e-3)
    score = episode_scores(
        [metrics.path_error_rms_mm], [False], [metrics.path_speed_ratio], penalty_mm=100.0
    )[0]
    assert score == pytest.approx(100.0)
