"""Gymnasium conventions on every id: the registered entry point's TimeLimit truncates
at the env's own length (3 laps of the 0.8508 s lap at 4 ms = 639 steps by default,
following `laps`, `control_period_s`, `planner` through gym.make and gym.make_vec),
render_fps = 1 / dt, the MujocoEnv-style camera arguments, and vector envs whose workers
find the ids."""

import math
import os
import subprocess
import sys
import warnings

import gymnasium as gym
import numpy as np
import pytest
from gymnasium.wrappers import TimeAwareObservation

import irb140_env
from irb140_env.envs import CircleTrackingEnv
from irb140_env.envs.circle_tracking import DEFAULT_MAX_EPISODE_STEPS

IDS = list(irb140_env.ENV_IDS)


def run_to_the_end(env, seed=0, limit=10_000):
    """Zero-action steps until the episode ends: (steps, last obs, terminated, truncated)."""
    obs, _ = env.reset(seed=seed)
    zero = np.zeros(env.action_space.shape, np.float32)
    for steps in range(1, limit + 1):
        obs, _, terminated, truncated, _ = env.step(zero)
        if terminated or truncated:
            return steps, obs, terminated, truncated
    raise AssertionError(f"no episode end within {limit} steps")


# Per version: the default episode (3 laps at 4 ms), 5 laps at 8 ms, 5 laps at 4 ms:
# v0, v1 on the 0.850779 s lap: ceil(638.08) = 639, ceil(531.74) = 532, ceil(1063.47) =
# 1064; v2 on its 0.902988 s lap: ceil(677.24) = 678, ceil(564.37) = 565, ceil(1128.74) = 1129
EPISODE_STEPS = {0: (639, 532, 1064), 1: (639, 532, 1064), 2: (678, 565, 1129)}


@pytest.mark.parametrize("env_id", IDS)
def test_registered_limit_is_the_env_episode_length(env_id):
    env = gym.make(env_id)
    expected = math.ceil(3 * env.unwrapped.profile.period_s / env.unwrapped.dt - 1e-9)
    # no fixed registered number: the entry point's TimeLimit is the env's own length
    assert gym.spec(env_id).max_episode_steps is None
    default_steps = EPISODE_STEPS[irb140_env.env_version(env_id)][0]
    assert env.spec.max_episode_steps == env.unwrapped.max_steps == expected == default_steps
    if irb140_env.env_version(env_id) < 2:  # the 0.8508 s lap of v0 and v1
        assert irb140_env.DEFAULT_MAX_EPISODE_STEPS == DEFAULT_MAX_EPISODE_STEPS == expected
    assert env.metadata["render_fps"] * env.unwrapped.dt == 1
    assert env.metadata["render_fps"] == 250


def test_time_aware_observation_and_episode_length_unchanged():
    env = TimeAwareObservation(gym.make(IDS[0], randomization="none"))
    steps, obs, terminated, truncated = run_to_the_end(env)
    assert (steps, terminated, truncated) == (639, False, True)
    assert obs[-1] == 639  # the elapsed-steps feature TimeAwareObservation appends
    assert env.observation_space.shape == (22,)


def test_the_env_itself_never_truncates_and_warns_past_its_end():
    env = CircleTrackingEnv(randomization="none", laps=1)
    env.reset(seed=0)
    zero = np.zeros(6, np.float32)
    for _ in range(env.max_steps):
        assert env.step(zero)[3] is False
    with pytest.warns(UserWarning, match="max_episode_steps=213"):
        _, reward, terminated, truncated, info = env.step(zero)
    assert not terminated and not truncated and info["reward_termination"] == 0.0
    with warnings.catch_warnings():
        warnings.simplefilter("error")  # once per env
        env.step(zero)


@pytest.mark.parametrize(
    ("kwargs", "steps"),
    [
        ({"laps": 1}, 213),  # ceil(0.850779 / 0.004)
        ({"laps": 2, "control_period_s": 0.002}, 851),  # ceil(2 x 0.850779 / 0.002)
        ({"planner": "bezier", "laps": 1}, 228),  # ceil(0.910945 / 0.004)
    ],
)
@pytest.mark.parametrize("maker", [irb140_env.make, gym.make], ids=["irb140_env", "gym"])
def test_make_fits_the_time_limit_to_laps_period_and_planner(kwargs, steps, maker):
    env = maker(IDS[0], randomization="none", **kwargs)
    assert env.spec.max_episode_steps == env.unwrapped.max_steps == steps
    length, _, terminated, truncated = run_to_the_end(env)
    assert (length, terminated, truncated) == (steps, False, True)
    assert env.metadata["render_fps"] * env.unwrapped.dt == pytest.approx(1.0)


@pytest.mark.parametrize("env_id", ["IRB140/CircleTracking-v0", "IRB140/CircleTracking-v1"])
def test_gym_make_runs_five_laps_to_the_end(env_id):
    """gym.make(id, laps=5) used to stop silently at the registered 639 steps."""
    env = gym.make(env_id, laps=5, randomization="none" if "-v0" in env_id else "nominal")
    # ceil(5 laps x 0.850779 s / 0.004 s) = ceil(1063.47) = 1064
    assert env.spec.max_episode_steps == env.unwrapped.max_steps == 1064
    length, _, terminated, truncated = run_to_the_end(env)
    assert (length, terminated, truncated) == (1064, False, True)


@pytest.mark.parametrize("env_id", IDS)
def test_every_id_fits_its_time_limit_through_gym_make_and_make_vec(env_id):
    """Each id (v0, v1, v2; Gains, Residual, GainsResidual): the limit follows laps and
    control_period_s in gym.make and in all three gym.make_vec modes."""
    default, slow, five = EPISODE_STEPS[irb140_env.env_version(env_id)]
    assert gym.make(env_id).spec.max_episode_steps == default
    kwargs = {"laps": 5, "control_period_s": 0.008}
    assert gym.make(env_id, **kwargs).spec.max_episode_steps == slow
    batched = gym.make_vec(env_id, num_envs=2, **kwargs)  # the vector_entry_point
    assert batched.max_steps == slow
    batched.close()
    synced = gym.make_vec(env_id, num_envs=1, vectorization_mode="sync", laps=5)
    assert synced.envs[0].spec.max_episode_steps == five
    synced.close()


def test_speed_scale_keeps_the_planned_length_and_an_explicit_limit_shortens():
    env = gym.make(IDS[4], laps=5, speed_scale=0.5)  # v1: the planned lap counts
    assert env.spec.max_episode_steps == env.unwrapped.max_steps == 1064
    short = gym.make(IDS[0], randomization="none", max_episode_steps=50)
    assert short.spec.max_episode_steps == 50 and run_to_the_end(short)[0] == 50


@pytest.mark.parametrize("mode", ["vector_entry_point", "sync"])
def test_gym_make_vec_runs_five_laps_to_the_end(mode):
    envs = gym.make_vec(IDS[4], num_envs=1, vectorization_mode=mode, laps=5)
    try:
        envs.reset(seed=0)
        zero = np.zeros(envs.action_space.shape, np.float32)
        steps, terminated, truncated = 0, [False], [False]
        while not (terminated[0] or truncated[0]) and steps < 2000:
            _, _, terminated, truncated, _ = envs.step(zero)
            steps += 1
        assert (steps, terminated[0], truncated[0]) == (1064, False, True)
    finally:
        envs.close()


def test_make_keeps_an_explicit_limit_and_rejects_foreign_ids():
    assert irb140_env.make(IDS[2], max_episode_steps=50).spec.max_episode_steps == 50
    assert irb140_env.make(IDS[2]).unwrapped.action_mode == "residual"
    assert irb140_env.importable_id(IDS[1]) == "irb140_env:" + IDS[1]
    assert irb140_env.importable_id("irb140_env:" + IDS[1]) == "irb140_env:" + IDS[1]
    with pytest.raises(ValueError, match="unknown env id 'Reacher-v5'; choose from"):
        irb140_env.make("Reacher-v5")
    with pytest.raises(ValueError, match="vectorization_mode 'threads'"):
        irb140_env.make_vec_env(IDS[0], 2, vectorization_mode="threads")


def test_vector_env_workers_import_the_package_whatever_the_start_method():
    """forkserver workers never import irb140_env on their own (pytest's __main__ does
    not): the workers get `irb140_env.make` by reference, which imports it."""
    envs = irb140_env.make_vec_env(IDS[0], num_envs=2, env_kwargs={"laps": 1}, context="forkserver")
    try:
        obs, _ = envs.reset(seed=[0, 1])
        obs, reward, *_ = envs.step(np.zeros((2, 6), np.float32))
        assert obs.shape == (2, 21) and np.isfinite(reward).all()
        assert envs.get_attr("max_steps") == (213, 213)
    finally:
        envs.close()


@pytest.mark.slow  # SB3's workers import torch: ~15 s on 2 cores
def test_sb3_subproc_vec_env_with_make_as_the_env_id():
    from stable_baselines3.common.env_util import make_vec_env
    from stable_baselines3.common.vec_env import SubprocVecEnv

    venv = make_vec_env(
        irb140_env.make,
        n_envs=2,
        seed=0,
        env_kwargs={"env_id": IDS[3], "laps": 1},
        vec_env_cls=SubprocVecEnv,
        vec_env_kwargs={"start_method": "forkserver"},
    )
    try:
        venv.reset()
        obs, reward, _, _ = venv.step(np.zeros((2, 9), np.float32))
        assert obs.shape == (2, 24) and np.isfinite(reward).all()
        assert venv.get_attr("spec")[0].max_episode_steps == 213
    finally:
        venv.close()


@pytest.mark.parametrize(
    ("kwargs", "words"),
    [
        ({"camera_id": 0, "camera_name": "top"}, "not both"),
        ({"camera_name": "top"}, "unknown camera_name 'top'; the model has \\[\\]"),
        ({"camera_id": 3}, "camera_id must be -1 \\(free camera\\)"),
        ({"default_camera_config": {"zoom": 2}}, "unknown default_camera_config key\\(s\\)"),
    ],
)
def test_bad_camera_arguments_raise_at_construction(kwargs, words):
    with pytest.raises(ValueError, match=words):
        CircleTrackingEnv(render_mode="rgb_array", **kwargs)


def test_rgb_array_camera_and_circle_headless():
    code = (
        "import numpy as np, gymnasium as gym, irb140_env\n"
        "def frame(**kw):\n"
        "    env = gym.make('IRB140/CircleTracking-v0', render_mode='rgb_array', width=160,"
        " height=120, **kw)\n"
        "    env.reset(seed=0); img = env.render(); env.close(); return img\n"
        "a, b = frame(), frame(camera_id=-1)\n"
        "far = frame(default_camera_config={'distance': 6.0})\n"
        "shadow = frame(render_shadows=True)\n"
        "green = lambda img: int((img[..., 1] > img[..., 0] + 60).sum())\n"
        "print(a.shape, int(np.array_equal(a, b)), int(np.array_equal(a, far)),"
        " int(np.array_equal(a, shadow)), int(green(a) > 20), int(green(far) < green(a)))\n"
    )
    result = subprocess.run(
        [sys.executable, "-c", code],
        capture_output=True,
        text=True,
        env={**os.environ, "MUJOCO_GL": os.environ.get("MUJOCO_GL", "egl")},
        timeout=300,
    )
    assert result.returncode == 0, result.stderr
    # default == camera_id -1; a farther free camera and shadows change the image; the
    # circle (green lines) shows, smaller from farther away.
    assert result.stdout.split() == ["(120,", "160,", "3)", "1", "0", "0", "1", "1"]


def test_batched_vector_env_episodes_follow_laps():
    """gym.make_vec would hand the batched env the registered 639 whatever `laps`;
    make_vec_env keeps the env's own length."""
    envs = irb140_env.make_vec_env(
        IDS[0], 2, vectorization_mode="vector_entry_point", env_kwargs={"laps": 1}
    )
    try:
        assert envs.max_steps == 213
    finally:
        envs.close()
    registered = gym.make_vec(IDS[0], 2, vectorization_mode="vector_entry_point")
    assert registered.max_steps == 639
    registered.close()
