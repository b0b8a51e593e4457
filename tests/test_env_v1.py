"""IRB140/CircleTracking-v1: registration and Gymnasium conventions, the realistic-plant
defaults, the log-scale gain actions, the bounded reward and its lag term, the v1
presets (and v0's randomization stream unchanged), the batched env, bad input."""

import pickle
import subprocess
import sys

import gymnasium as gym
import numpy as np
import pytest
from gymnasium.utils.env_checker import check_env
from gymnasium.wrappers import TimeAwareObservation

import irb140_env
from irb140_env.envs import PRESETS, PRESETS_V1, CircleTrackingEnv, CircleTrackingEnvV1
from irb140_env.envs.gain_scale import gain_actions, gain_multipliers
from irb140_env.envs.randomization import DRAWS_V0, DRAWS_V1, Randomization
from irb140_env.envs.vector import CircleTrackingVectorEnvV1
from irb140_env.robot import RobotParams

V1 = "IRB140/CircleTracking-v1"
V1_IDS = [env_id for env_id in irb140_env.ENV_IDS if env_id.endswith("-v1")]


def run(env, seed, action=None, steps=None):
    """Steps with a constant action until the episode ends: (obs, rewards, infos)."""
    obs, info = env.reset(seed=seed)
    action = np.zeros(env.action_space.shape, np.float32) if action is None else action
    observations, rewards, infos = [obs], [], [info]
    for _ in range(steps or env.unwrapped.max_steps):
        obs, reward, terminated, truncated, info = env.step(action)
        observations.append(obs)
        rewards.append(reward)
        infos.append(info)
        if terminated or truncated:
            break
    return np.array(observations), np.array(rewards), infos


# ------------------------------------------------------------- registration, conventions
@pytest.mark.parametrize("env_id", V1_IDS)
def test_v1_ids_are_registered_with_their_time_limit_and_render_fps(env_id):
    env = gym.make(env_id)
    assert isinstance(env.unwrapped, CircleTrackingEnvV1) and env.unwrapped.version == 1
    # 3 planned laps of 0.850779 s at 4 ms: ceil(638.08) = 639, as v0
    assert env.spec.max_episode_steps == env.unwrapped.max_steps == 639
    assert gym.spec(env_id).max_episode_steps is None  # the entry point fits the limit
    assert env.metadata["render_fps"] == round(1 / env.unwrapped.dt) == 250
    assert irb140_env.env_version(env_id) == 1
    assert irb140_env.env_class(env_id) is CircleTrackingEnvV1
    assert irb140_env.env_class(env_id.replace("-v1", "-v0")) is CircleTrackingEnv
    assert env.unwrapped.action_mode == irb140_env.ENV_IDS[env_id].get("action_mode", "gains")


def test_defaults_are_the_realistic_plant_and_rigid_stays_selectable():
    env = gym.make(V1).unwrapped
    assert env.loop.config.plant == "flexible" and env.loop.config.limits_speed
    _, info = env.reset(seed=0)
    assert info["sensors"].delay_steps == 1  # the "paper" v1 preset's delay
    assert info["sensors"].quantizes(True)  # motor-side encoders, quantised
    assert env.gain_range == (1 / 16, 64.0)
    assert env.observation_space.shape == (22,)
    rigid = CircleTrackingEnvV1(plant="rigid").loop.config
    assert rigid.plant == "rigid" and not rigid.limits_speed
    # v0 untouched: the rigid plant, 1/4x-4x, 21 observations
    v0 = gym.make("IRB140/CircleTracking-v0").unwrapped
    assert (v0.loop.config.plant, v0.gain_range, v0.observation_space.shape) == (
        "rigid",
        4.0,
        (21,),
    )


def test_gymnasium_and_sb3_env_checkers_pass():
    env = gym.make(V1, action_mode="gains+residual", randomization="industrial")
    check_env(env.unwrapped, skip_render_check=True)
    sb3_checker = pytest.importorskip("stable_baselines3.common.env_checker")
    sb3_checker.check_env(env.unwrapped, warn=True)


def test_time_aware_observation_runs_to_the_time_limit():
    env = TimeAwareObservation(gym.make(V1, randomization="nominal"))
    assert env.observation_space.shape == (23,)
    observations, _, infos = run(env, seed=0, steps=10_000)
    assert len(observations) - 1 == 639 and observations[-1][-1] == 639
    assert "termination_reason" not in infos[-1]


def test_a_v0_id_still_makes_without_a_warning():
    """v0 is kept frozen, not superseded: Gymnasium's "out of date" warning is silenced
    for it, so an `irb140` command on v0 keeps one line of stderr."""
    code = "import gymnasium as gym; gym.make('irb140_env:IRB140/CircleTracking-v0')"
    result = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True)
    assert result.returncode == 0 and result.stderr == "", result.stderr


def test_make_fits_the_time_limit_to_laps():
    env = irb140_env.make(V1, laps=1)
    assert env.spec.max_episode_steps == env.unwrapped.max_steps == 213


def test_same_seed_same_episode_other_seed_differs_and_pickles():
    env = CircleTrackingEnvV1(action_mode="gains+residual", randomization="industrial")
    rng = np.random.default_rng(0)
    action = rng.uniform(-1, 1, 9).astype(np.float32)
    obs_a, rew_a, _ = run(env, seed=3, action=action, steps=80)
    obs_b, rew_b, _ = run(env, seed=3, action=action, steps=80)
    obs_c, _, _ = run(env, seed=4, action=action, steps=80)
    np.testing.assert_array_equal(obs_a, obs_b)
    np.testing.assert_array_equal(rew_a, rew_b)
    assert not np.array_equal(obs_a[0], obs_c[0])
    clone = pickle.loads(pickle.dumps(env))
    assert clone.version == 1 and clone.gain_range == env.gain_range
    obs_d, rew_d, _ = run(clone, seed=3, action=action, steps=80)
    np.testing.assert_array_equal(obs_a, obs_d)
    np.testing.assert_array_equal(rew_a, rew_d)


# ------------------------------------------------------------------------ gain actions
@pytest.mark.parametrize(("kp", "kd"), [(250.0, 50.0), ((300.0, 500.0, 80.0), (60.0, 100.0, 16.0))])
def test_zero_action_is_exactly_the_base_gains_and_the_ends_are_the_range(kp, kd):
    env = CircleTrackingEnvV1(kp=kp, kd=kd, randomization="nominal")
    env.reset(seed=0)
    base_kp, base_kd = np.broadcast_to(kp, 3), np.broadcast_to(kd, 3)
    info = env.step(np.zeros(6, np.float32))[4]
    np.testing.assert_array_equal(info["kp"], base_kp)  # exactly, not approximately
    np.testing.assert_array_equal(info["kd"], base_kd)
    info = env.step(np.array([1, -1, 0.5, -0.5, 1, -1], np.float32))[4]
    np.testing.assert_allclose(info["kp"], base_kp * [64, 1 / 16, 8], rtol=1e-12)
    np.testing.assert_allclose(info["kd"], base_kd * [1 / 4, 64, 1 / 16], rtol=1e-12)


def test_gain_scale_is_monotone_continuous_and_inverted_by_gain_actions():
    a = np.linspace(-1, 1, 2001)
    m = gain_multipliers(a, 1 / 16, 64)
    assert np.all(np.diff(m) > 0) and m[1000] == 1.0
    assert m[0] == pytest.approx(1 / 16) and m[-1] == pytest.approx(64)
    # continuous at zero: the multiplier of a = ±1e-9 is 1 to 1e-8
    assert gain_multipliers(np.array([-1e-9, 1e-9]), 1 / 16, 64) == pytest.approx(1, abs=1e-8)
    np.testing.assert_allclose(gain_actions(m, 1 / 16, 64), a, atol=1e-12)
    assert gain_actions(np.array([1e-3, 1e3]), 1 / 16, 64).tolist() == [-1.0, 1.0]  # clipped
    # a symmetric range is v0's gain_range ** a
    np.testing.assert_allclose(gain_multipliers(a, 0.25, 4.0), 4.0**a, rtol=1e-12)
    assert CircleTrackingEnvV1(gain_range=4.0).gain_range == (0.25, 4.0)
    with pytest.raises(ValueError, match="multipliers must be finite numbers > 0"):
        gain_actions(np.array([0.0]), 1 / 16, 64)


# ----------------------------------------------------------------------------- reward
def check_reward_terms(reward, info, penalty):
    path, lag = info["reward_path"], info["reward_lag"]
    effort, change = info["reward_effort"], info["reward_gain_change"]
    assert 0 < path <= 1 and 0 < lag <= 1
    assert -0.01 <= effort <= 0 and -0.01 <= change <= 0
    assert info["reward_termination"] in (0.0, -penalty)
    expected = path * lag * (1 + effort + change) + info["reward_termination"]
    assert reward == pytest.approx(expected, rel=1e-12, abs=1e-15)


def test_every_step_reward_is_in_its_documented_bounds_over_random_actions():
    env = gym.make(V1, action_mode="gains+residual", randomization="industrial")
    env.action_space.seed(0)
    rewards = []
    for seed in range(3):
        env.reset(seed=seed)
        for _ in range(150):
            action = env.action_space.sample()
            _, reward, terminated, truncated, info = env.step(action)
            check_reward_terms(reward, info, env.unwrapped.termination_penalty)
            rewards.append(reward)
            if terminated:
                assert -env.unwrapped.termination_penalty <= reward <= 1
                break
            assert 0 <= reward <= 1  # a step that does not end the episode: [0, 1]
    assert np.isfinite(rewards).all() and max(rewards) > 0


def test_a_diverging_robot_ends_with_the_bounded_penalty():
    # A full residual on every joint with zero feedback gains drives the arm off the circle.
    env = CircleTrackingEnvV1(
        action_mode="gains+residual",
        kp=0.0,
        kd=0.0,
        randomization="nominal",
        residual_fraction=1.0,
        termination_penalty=5.0,
    )
    observations, rewards, infos = run(env, seed=0, action=np.ones(9, np.float32))
    last = infos[-1]
    assert last["termination_reason"] in ("path_error", "joint_limit") or last[
        "termination_reason"
    ].startswith("diverged")
    assert len(rewards) < env.max_steps and np.isfinite(observations).all()
    assert last["reward_termination"] == -5.0 and rewards[-1] >= -5.0
    assert np.all(rewards[:-1] >= 0) and np.all(rewards <= 1)
    for reward, info in zip(rewards, infos[1:], strict=True):
        check_reward_terms(reward, info, 5.0)


def test_lag_is_zero_when_the_robot_follows_the_plan():
    # The rigid nominal arm without delay tracks to ~0.04 mm: its progress is the plan's,
    # so the lag (an arc length on the 0.2 m circle) stays below 1 mm all episode.
    env = CircleTrackingEnvV1(plant="rigid", randomization="nominal", delay_steps=0)
    observations, rewards, infos = run(env, seed=2)
    lags = np.array([info["lag_mm"] for info in infos])
    assert len(rewards) == 639 and np.abs(lags).max() < 1.0
    np.testing.assert_allclose(observations[:, 15], lags / 100.0, rtol=1e-6, atol=1e-7)


def test_driving_five_percent_slower_than_the_plan_scores_worse():
    """The same policies with the base controller's reference at 95 % of the plan's
    speed: less return on every robot, whatever the path error did."""
    policies = {"zero": np.zeros(6, np.float32), "stiffer": np.full(6, 0.15, np.float32)}
    envs = {s: CircleTrackingEnvV1(randomization="paper", speed_scale=s, laps=1) for s in (1, 0.95)}
    for name, action in policies.items():
        for seed in (0, 1):
            outcome = {}
            for scale in (1.0, 0.95):
                env = envs[scale]
                _, rewards, infos = run(env, seed, action)
                assert len(rewards) == env.max_steps  # no termination
                outcome[scale] = (rewards.sum(), infos[-1]["lag_mm"])
            (plan_return, plan_lag), (slow_return, slow_lag) = outcome[1.0], outcome[0.95]
            assert slow_return < plan_return, (name, seed, outcome)
            # 5 % of the two planned laps' arc (2 x 2π x 200 mm = 2513 mm) is 126 mm
            # The slower reference itself ends 5 % of the planned lap's arc behind
            # (2π x 200 mm x 0.05 = 63 mm); the robot's own lag behind its reference
            # changes with the speed by less than half of that (measured over two laps:
            # the slower runs end 1.1-2.2 x the reference's 126 mm further behind).
            assert slow_lag - plan_lag > 0.5 * 63, (name, seed, outcome)


# ---------------------------------------------------------------------------- presets
def test_v0_randomization_stream_is_unchanged():
    """v0 presets draw exactly 18 uniforms per robot, used as before."""
    nominal = RobotParams.nominal()
    for seed in range(5):
        u = np.random.default_rng(seed).uniform(size=DRAWS_V0)
        rng = np.random.default_rng(seed)
        params, sensors = PRESETS["wide"].sample(rng, nominal)
        after = np.random.default_rng(seed)
        after.uniform(size=DRAWS_V0)
        assert rng.bit_generator.state == after.bit_generator.state
        for link in range(3):
            scale = 0.8 + 0.4 * u[2 * link]
            assert params.links[link].mass_kg == pytest.approx(
                nominal.links[link].mass_kg * scale, rel=1e-12
            )
        assert params.payload.mass_kg == pytest.approx(6.0 * u[6], rel=1e-12)
        np.testing.assert_array_equal(params.payload.com_m, 0.0)
        assert sensors.delay_steps == int(u[17] < 0.5)
        np.testing.assert_array_equal(params.gear_stiffness_nm_rad, nominal.gear_stiffness_nm_rad)


def test_v1_presets_draw_a_fixed_stream_so_a_seed_gives_the_same_start_everywhere():
    """25 uniforms per robot whatever the preset: the start drawn after the robot (θ0,
    the sensor seed) is the same under every v1 preset for one seed."""
    for name, preset in PRESETS_V1.items():
        rng = np.random.default_rng(7)
        preset.sample(rng, extended=True)
        after = np.random.default_rng(7)
        after.uniform(size=DRAWS_V1)
        assert rng.bit_generator.state == after.bit_generator.state, name


def test_v1_presets_stay_in_their_documented_ranges():
    nominal = RobotParams.nominal()
    rng = np.random.default_rng(0)
    draws = {
        name: [p.sample(rng, nominal, extended=True) for _ in range(60)]
        for p, name in ((p, n) for n, p in PRESETS_V1.items())
    }
    params, sensors = draws["nominal"][0]
    assert params == nominal and sensors.delay_steps == 1 and sensors.encoder_noise_rad == 0
    for params, sensors in draws["paper"]:
        assert 0.9 - 1e-12 <= params.links[2].mass_kg / nominal.links[2].mass_kg <= 1.1 + 1e-12
        assert params.links[0] == nominal.links[0] and sensors.delay_steps == 1
    k0 = nominal.gear_stiffness_nm_rad
    for name, payload, com_z, stiffness, friction in (
        ("industrial", (0, 6), (0, 0.10), (0.7, 1.3), (0.5, 1.5)),
        ("held-out", (6, 8), (0.10, 0.15), (0.5, 0.7), (1.5, 2.0)),
    ):
        delays = set()
        for params, sensors in draws[name]:
            assert payload[0] <= params.payload.mass_kg <= payload[1]
            assert com_z[0] <= params.payload.com_m[2] <= com_z[1]
            assert np.all(
                np.abs(params.payload.com_m[:2]) <= (0.03 if name == "industrial" else 0.05)
            )
            ratio = params.gear_stiffness_nm_rad / k0
            assert np.all((stiffness[0] - 1e-12 <= ratio) & (ratio <= stiffness[1] + 1e-12))
            ratio = params.coulomb_nm / nominal.coulomb_nm
            assert np.all((friction[0] - 1e-12 <= ratio) & (ratio <= friction[1] + 1e-12))
            masses = [
                p.mass_kg / q.mass_kg for p, q in zip(params.links, nominal.links, strict=True)
            ]
            assert np.all((0.85 - 1e-12 <= np.array(masses)) & (np.array(masses) <= 1.15 + 1e-12))
            assert 0 <= sensors.encoder_noise_rad <= 2e-5
            delays.add(sensors.delay_steps)
        assert delays == {1, 2}, name


def test_preset_names_resolve_per_version():
    assert CircleTrackingEnvV1(randomization="paper").randomization is PRESETS_V1["paper"]
    assert CircleTrackingEnv(randomization="paper").randomization is PRESETS["paper"]
    with pytest.raises(ValueError, match=r"choose from \['held-out', 'industrial', 'nominal'"):
        CircleTrackingEnvV1(randomization="none")
    with pytest.raises(ValueError, match=r"choose from \['none', 'paper', 'wide'\]"):
        CircleTrackingEnv(randomization="industrial")


# ------------------------------------------------------------------------ batched env
def test_batched_v1_robots_follow_the_single_env_across_autoresets():
    kwargs = {"action_mode": "gains+residual", "randomization": "industrial", "laps": 1}
    n, seed = 2, 21
    vec = gym.make_vec(V1, num_envs=n, vectorization_mode="vector_entry_point", **kwargs)
    assert isinstance(vec.unwrapped, CircleTrackingVectorEnvV1)
    vec = vec.unwrapped
    vec.max_steps = 213  # laps=1 (gym.make_vec would pass the registered 639)
    steps = 2 * vec.max_steps + 20
    actions = np.random.default_rng(1).uniform(-0.5, 0.5, (steps, n, 9))
    vec.reset(seed=seed)
    batch = [vec.step(actions[k]) for k in range(steps)]
    assert np.array([b[2] | b[3] for b in batch]).sum(axis=0).min() >= 2  # two autoresets
    for i in range(n):
        env = gym.wrappers.TimeLimit(CircleTrackingEnvV1(**kwargs), 213)
        env.reset(seed=seed + i)
        pending = False
        for k in range(steps):
            if pending:
                obs, reward, done = env.reset()[0], 0.0, False
            else:
                obs, reward, terminated, truncated, info = env.step(actions[k, i])
                done = terminated or truncated
                assert batch[k][4]["lag_mm"][i] == pytest.approx(info["lag_mm"], abs=1e-6)
            pending = done
            np.testing.assert_allclose(batch[k][0][i], obs, rtol=0, atol=1e-4)
            assert batch[k][1][i] == pytest.approx(reward, rel=1e-9, abs=1e-12)
            assert bool(batch[k][2][i] | batch[k][3][i]) == done
    vec.close()


# -------------------------------------------------------------------------- bad input
@pytest.mark.parametrize(
    ("kwargs", "words"),
    [
        ({"speed_scale": 0.0}, "speed_scale must be a finite real number > 0 and <= 1"),
        ({"speed_scale": 1.05}, "speed_scale"),
        ({"speed_scale": "1"}, "speed_scale"),
        ({"lag_scale_mm": 0}, "lag_scale_mm"),
        ({"termination_penalty": -1.0}, "termination_penalty"),
        ({"termination_penalty": float("inf")}, "termination_penalty"),
        ({"gain_range": (2.0, 4.0)}, "gain_range low"),
        ({"gain_range": (0.0, 4.0)}, "gain_range low"),
        ({"gain_range": (0.5, 0.9)}, "gain_range high"),
        ({"gain_range": (1 / 16,)}, "gain_range must be one number >= 1 or a \\(low, high\\)"),
        ({"gain_range": 0.5}, "gain_range"),
        ({"kp": [250.0, 250.0]}, "kp must be one number or 3"),
        ({"kd": [50.0, -1.0, 50.0]}, "kd\\[1\\]"),
        ({"kp": 2e6}, "kp \\* gain_range\\[1\\] must be <= 1e\\+08, got 2e\\+06 \\* 64"),
        ({"kd": (1.0, 1.0, float("nan"))}, "kd\\[2\\]"),
        ({"effort_weight": 0.6, "gain_change_weight": 0.6}, "effort_weight \\+ gain_change"),
        ({"randomization": {"delay_steps": (1, 3)}}, "delay_steps"),
        ({"randomization": {"delay_steps": (2, 1)}}, "delay_steps must satisfy low <= high"),
        (
            {"randomization": {"delay_steps": (1, 1), "delay_probability": 0.5}},
            "not both",
        ),
        ({"randomization": {"gear_stiffness_scale": (0.0, 1.0)}}, "gear_stiffness_scale"),
        ({"randomization": {"payload_com_m": (0.0, 0.1)}}, "payload_com_m needs one"),
        ({"randomization": {"payload_com_m": [(0, 0), (0, 0), (0, 5)]}}, "payload_com_m"),
    ],
)
def test_bad_v1_arguments_raise_naming_them(kwargs, words):
    with pytest.raises(ValueError, match=words):
        CircleTrackingEnvV1(**kwargs)


def test_a_v1_field_cannot_be_drawn_on_the_v0_stream():
    randomization = Randomization(gear_stiffness_scale=(0.7, 1.3))
    with pytest.raises(ValueError, match="extended=True"):
        randomization.sample(np.random.default_rng(0), extended=False)
    # v0 envs draw it on the extended stream (v0 presets keep theirs, tested above)
    params = CircleTrackingEnv(randomization=randomization).reset(seed=0)[1]["plant_params"]
    assert not np.array_equal(
        params.gear_stiffness_nm_rad, RobotParams.nominal().gear_stiffness_nm_rad
    )
