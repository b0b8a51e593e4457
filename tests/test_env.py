"""The Gymnasium environment: API conventions, zero-action equivalence, randomisation."""

import os
import pickle
import subprocess
import sys

import gymnasium as gym
import numpy as np
import pytest
from gymnasium.utils.env_checker import check_env

import irb140_env  # noqa: F401  (registers the ids)
from irb140_env.envs import CircleTrackingEnv
from irb140_env.experiments.runner import simulate
from irb140_env.robot import RobotParams
from irb140_env.sim import make_loop_controller
from irb140_env.sim.loop import ClosedLoop, LoopConfig

ENV_ID = "IRB140/CircleTracking-v0"


@pytest.fixture(scope="module")
def env():
    environment = CircleTrackingEnv(randomization="wide", action_mode="gains+residual")
    yield environment
    environment.close()


def run_episode(environment, seed, action=None, steps=None):
    obs, info = environment.reset(seed=seed)
    zero = np.zeros(environment.action_space.shape, dtype=np.float32)
    data = environment.unwrapped.data
    observations, rewards, qs = [obs], [], [data.qpos.copy()]
    for _ in range(steps or environment.unwrapped.max_steps):
        obs, reward, terminated, truncated, step_info = environment.step(
            zero if action is None else action
        )
        observations.append(obs)
        rewards.append(reward)
        qs.append(data.qpos.copy())
        if terminated or truncated:
            break
    return info, np.array(observations), np.array(rewards), np.array(qs), step_info


def test_gymnasium_and_sb3_env_checkers():
    environment = gym.make(ENV_ID, action_mode="gains+residual")
    check_env(environment.unwrapped, skip_render_check=True)
    from stable_baselines3.common.env_checker import check_env as sb3_check_env

    sb3_check_env(environment.unwrapped, warn=True)
    assert environment.action_space.dtype == np.float32
    np.testing.assert_array_equal(environment.action_space.low, -1.0)
    np.testing.assert_array_equal(environment.action_space.high, 1.0)


@pytest.mark.parametrize("base", ["orbital", "pdplus"])
@pytest.mark.parametrize("seed", [7, 5])  # a "wide" robot without, and with, a delay
def test_zero_action_episode_equals_the_closed_loop_runner(base, seed):
    environment = CircleTrackingEnv(base_controller=base, randomization="wide", laps=1)
    info, _, _, env_q, _ = run_episode(environment, seed=seed)
    assert info["sensors"].delay_steps == (seed == 5)
    # The same robot, sensors, seed and start through the runner of `irb140 simulate`,
    # with the controller built as `irb140 simulate` builds it.
    reference = environment.reference
    config = LoopConfig(measurement=info["sensors"], seed=info["sensor_seed"])
    controller = make_loop_controller(base, reference, config)
    loop = ClosedLoop(controller, reference.joint_path.path, info["plant_params"], config)
    result = simulate(
        loop, reference, info["q0"], info["qd0"], 1, 250.0, 50.0, start_time_s=info["time0_s"]
    )
    assert result.log.q.shape == env_q.shape
    # Same arithmetic in the same order: equal to rounding (the env writes randomised
    # parameters into a compiled model, the runner compiles a fresh one).
    np.testing.assert_allclose(env_q, result.log.q, rtol=0, atol=1e-12)


def test_same_seed_same_episode_and_other_seeds_differ(env):
    _, obs_a, rew_a, _, _ = run_episode(env, seed=3, steps=60)
    _, obs_b, rew_b, _, _ = run_episode(env, seed=3, steps=60)
    _, obs_c, _, _, _ = run_episode(env, seed=4, steps=60)
    np.testing.assert_array_equal(obs_a, obs_b)
    np.testing.assert_array_equal(rew_a, rew_b)
    assert not np.array_equal(obs_a[0], obs_c[0])


def test_observation_is_scaled_and_on_orbit_sync_error_is_zero():
    environment = CircleTrackingEnv(randomization="none", action_mode="gains")
    obs, info = environment.reset(seed=0)
    assert obs.dtype == np.float32 and obs.shape == (21,)
    assert obs[0] ** 2 + obs[1] ** 2 == pytest.approx(1.0, abs=1e-6)
    np.testing.assert_allclose(obs[3:9], 0.0, atol=1e-6)  # started exactly on the orbit
    assert np.all(np.abs(obs[9:15]) <= 1.01)
    for _ in range(300):
        obs, reward, terminated, truncated, info = environment.step(np.zeros(6, np.float32))
    assert not terminated and np.abs(obs).max() < 10
    for key in (
        "path_error_mm",
        "sync_error",
        "theta",
        "lap",
        "torque_saturation",
        "reward_path",
        "reward_effort",
        "reward_gain_change",
        "reward_termination",
    ):
        assert key in info
    assert info["lap"] == 1 and info["path_error_mm"] < 0.5
    assert reward == pytest.approx(info["reward_path"])  # zero action: no penalties


def test_episode_is_truncated_after_the_given_laps():
    environment = irb140_env.make(ENV_ID, randomization="none", laps=1)
    info, _, rewards, _, last = run_episode(environment, seed=1, steps=10_000)
    expected = int(np.ceil(environment.unwrapped.profile.period_s / environment.unwrapped.dt))
    assert len(rewards) == expected == environment.unwrapped.max_steps
    assert "termination_reason" not in last


def test_action_modes_scale_and_clip(env):
    run_episode(env, seed=5, steps=1)
    assert env.action_space.shape == (9,)
    _, _, _, _, info = run_episode(env, seed=5, action=np.full(9, 5.0, np.float32), steps=1)
    np.testing.assert_allclose(info["kp"], 250.0 * 4.0)  # clipped to +1: 4x the gains
    np.testing.assert_allclose(info["kd"], 50.0 * 4.0)
    assert CircleTrackingEnv(action_mode="residual").action_space.shape == (3,)


@pytest.mark.parametrize("bad", [np.nan, np.inf, -np.inf])
def test_non_finite_action_raises(env, bad):
    env.reset(seed=0)
    action = np.zeros(9, np.float32)
    action[2] = bad
    with pytest.raises(ValueError, match="finite"):
        env.step(action)


@pytest.mark.parametrize(
    ("kwargs", "words"),
    [
        ({"randomization": "huge"}, "choose from \\['none', 'paper', 'wide'\\]"),
        ({"action_mode": "torque"}, "action_mode 'torque'; choose from"),
        ({"base_controller": "lqr"}, "base_controller 'lqr'; choose from"),
        ({"init": "random"}, "init 'random'"),
        ({"laps": 0}, "laps"),
        ({"randomization": {"mass": (0.9, 1.1)}}, "unknown randomization key"),
        ({"kp": -1.0}, "kp"),
    ],
)
def test_bad_constructor_arguments_raise(kwargs, words):
    with pytest.raises(ValueError, match=words):
        CircleTrackingEnv(**kwargs)


def test_randomization_presets_write_into_the_compiled_model():
    environment = CircleTrackingEnv(randomization="paper")
    model = environment.model
    masses = []
    for seed in range(5):
        _, info = environment.reset(seed=seed)
        assert environment.model is model  # written in place, not rebuilt
        link3 = info["plant_params"].links[2]
        assert model.body_mass[3] == pytest.approx(link3.mass_kg)
        masses.append(link3.mass_kg)
    nominal = RobotParams.nominal().links[2].mass_kg
    assert np.all(np.abs(np.array(masses) / nominal - 1) <= 0.1 + 1e-12)
    assert len(set(masses)) == 5
    none = CircleTrackingEnv(randomization="none")
    _, info = none.reset(seed=0)
    assert info["plant_params"] == RobotParams.nominal()


def test_divergence_is_a_termination_with_a_reason():
    # A full residual on every joint with zero feedback gains drives the arm off the circle.
    environment = CircleTrackingEnv(
        action_mode="gains+residual", kp=0.0, kd=0.0, randomization="none", residual_fraction=1.0
    )
    environment.reset(seed=0)
    for _ in range(environment.max_steps):
        obs, reward, terminated, truncated, info = environment.step(np.ones(9, np.float32))
        assert np.isfinite(obs).all() and np.isfinite(reward)
        if terminated:
            break
    assert terminated
    reason = info["termination_reason"]
    assert reason in ("path_error", "joint_limit") or reason.startswith("diverged")
    assert info["reward_termination"] < 0


def test_pickles_and_runs_after_unpickling(env):
    clone = pickle.loads(pickle.dumps(env))
    _, obs_a, _, _, _ = run_episode(env, seed=11, steps=20)
    _, obs_b, _, _, _ = run_episode(clone, seed=11, steps=20)
    np.testing.assert_array_equal(obs_a, obs_b)


def test_async_vector_env_and_sb3_subproc():
    envs = gym.make_vec(ENV_ID, num_envs=2, vectorization_mode="async")
    obs, _ = envs.reset(seed=[0, 1])
    for _ in range(5):
        obs, reward, *_ = envs.step(np.zeros((2, 6), np.float32))
    assert obs.shape == (2, 21) and np.isfinite(reward).all()
    envs.close()
    from stable_baselines3.common.env_util import make_vec_env
    from stable_baselines3.common.vec_env import SubprocVecEnv

    # SB3's SubprocVecEnv starts fresh workers by default (forkserver; `irb140 train`
    # forks instead, irb140_agents/training/factory.py): the "module:" prefix makes them import the
    # package, and with it the registration.
    venv = make_vec_env(f"irb140_env:{ENV_ID}", n_envs=2, seed=0, vec_env_cls=SubprocVecEnv)
    venv.reset()
    obs, reward, done, info = venv.step(np.zeros((2, 6), np.float32))
    assert obs.shape == (2, 21) and np.isfinite(reward).all()
    venv.close()


def test_make_works_in_a_fresh_interpreter_without_import():
    code = (
        "import gymnasium as gym; env = gym.make('irb140_env:IRB140/CircleTracking-v0'); "
        "obs, info = env.reset(seed=0); print(obs.shape)"
    )
    result = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True)
    assert result.returncode == 0, result.stderr
    assert "(21,)" in result.stdout


def test_rgb_array_render_headless():
    code = (
        "import numpy as np; from irb140_env.envs import CircleTrackingEnv;"
        "env = CircleTrackingEnv(render_mode='rgb_array', width=160, height=120);"
        "env.reset(seed=0); img = env.render(); env.close();"
        "print(img.shape, int(img.std() > 5), int((img[..., 1] > img[..., 0] + 60).sum() > 5))"
    )
    result = subprocess.run(
        [sys.executable, "-c", code],
        capture_output=True,
        text=True,
        env={**os.environ, "MUJOCO_GL": os.environ.get("MUJOCO_GL", "egl")},
    )
    assert result.returncode == 0, result.stderr
    # The image shows the arm and the green circle drawn into the scene.
    assert result.stdout.split() == ["(120,", "160,", "3)", "1", "1"]


def test_irb140_env_never_imports_torch():
    code = (
        "import sys, irb140_env, irb140_env.envs, irb140_env.cli, gymnasium as gym;"
        "gym.make('IRB140/CircleTracking-v0').reset(seed=0);"
        "print('torch' in sys.modules, 'stable_baselines3' in sys.modules)"
    )
    result = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True)
    assert result.stdout.split() == ["False", "False"], result.stderr


def test_user_dict_of_ranges_and_perturbed_start():
    environment = CircleTrackingEnv(
        randomization={"payload_kg": (2.0, 4.0), "link_mass_scale": (0.95, 1.05)},
        init="perturbed",
        init_error_rad=0.01,
    )
    obs, info = environment.reset(seed=2)
    params = info["plant_params"]
    assert 2.0 <= params.payload.mass_kg <= 4.0
    nominal = RobotParams.nominal()
    for link, reference in zip(params.links, nominal.links, strict=True):
        assert 0.95 - 1e-12 <= link.mass_kg / reference.mass_kg <= 1.05 + 1e-12
    # Off the orbit: the sync error of up to 0.01 rad per joint shows in the observation
    # (scaled by 5e-3 rad), and the true start differs from the orbit point.
    assert np.abs(obs[3:6]).max() > 0.1 and np.abs(obs[3:6]).max() <= 2.0 + 1e-6
    assert info["sync_error"] > 1e-4
