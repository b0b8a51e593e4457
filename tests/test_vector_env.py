"""The batched env: every robot follows the single env with the same seed, across
autoresets, in every action mode and base controller, with noise, delay and the
velocity filter; Gymnasium's and SB3's vector conventions."""

import gymnasium as gym
import numpy as np
import pytest

import irb140_env  # noqa: F401  (registers the ids)
from irb140_env.envs import CircleTrackingEnv
from irb140_env.envs.vector import CircleTrackingVectorEnv

ENV_ID = "IRB140/CircleTracking-v0"
# Sensors of every kind: noise on every robot, a one-sample delay on about half of
# them, the differentiated-encoder velocity through a 100 Hz filter.
SENSORS = {
    "encoder_noise_rad": (0.0, 2e-5),
    "delay_probability": 0.5,
    "velocity_filter_hz": 100.0,
    "link_mass_scale": (0.9, 1.1),
    "coulomb_scale": (0.5, 1.5),
}


def single_trajectories(kwargs, seed, steps, actions):
    """q after every step of the single env reset(seed), then reset() whenever done."""
    env = CircleTrackingEnv(**kwargs)
    env = gym.wrappers.TimeLimit(env, env.max_steps)  # as gym.make truncates
    env.reset(seed=seed)
    qs, observations, rewards, dones = [], [], [], []
    pending_reset = False
    for k in range(steps):
        if pending_reset:
            obs, _ = env.reset()
            reward, done = 0.0, False
            pending_reset = False
        else:
            obs, reward, terminated, truncated, _ = env.step(actions[k])
            done = terminated or truncated
            pending_reset = done
        qs.append(env.unwrapped.loop.q[0].copy())
        observations.append(obs)
        rewards.append(reward)
        dones.append(done)
    return np.array(qs), np.array(observations), np.array(rewards), np.array(dones)


@pytest.mark.parametrize(
    ("base", "mode", "plant"),
    [
        ("orbital", "gains", {}),
        ("pdplus", "residual", {}),
        ("computed-torque", "gains+residual", {}),
        ("orbital-computed-torque", "gains", {}),
        # Motor-side encoders (quantised), the drives' speed clamp, a two-sample delay.
        ("orbital", "gains+residual", {"plant": "flexible", "delay_steps": 2}),
    ],
)
def test_every_robot_follows_the_single_env_across_autoresets(base, mode, plant):
    # A short lap count so that each robot passes two autoresets within the run; the
    # action sequence is random (the controller sees non-trivial gains and residuals).
    kwargs = {
        "base_controller": base,
        "action_mode": mode,
        "randomization": SENSORS,
        "laps": 1,
        **plant,
    }
    n, seed = 3, 11
    vec = CircleTrackingVectorEnv(num_envs=n, **kwargs)
    steps = 2 * vec.max_steps + 20
    rng = np.random.default_rng(0)
    actions = rng.uniform(-0.5, 0.5, (steps, n, vec.single_action_space.shape[0]))
    vec.reset(seed=seed)
    qs, observations, rewards, dones = [], [], [], []
    clamped = 0
    for k in range(steps):
        obs, reward, terminated, truncated, _ = vec.step(actions[k])
        clamped += vec.loop.last_speed_saturated.sum()
        qs.append(vec.loop.q.copy())
        observations.append(obs)
        rewards.append(reward)
        dones.append(terminated | truncated)
    qs, observations = np.array(qs), np.array(observations)
    assert np.array(dones).sum(axis=0).min() >= 2  # every robot was reset twice
    assert any(s["sensors"].delay_steps for s in vec.starts)
    if plant:  # the speed clamp acted: the batch re-stepped robots one physics step at a time
        assert clamped > 0 and vec.loop.nq == 6
    for i in range(n):
        q, obs, reward, done = single_trajectories(kwargs, seed + i, steps, actions[:, i])
        # Same kernel, same MuJoCo step, same sensor streams: equal up to the rounding of
        # the flange position (FK against MuJoCo's site), far below 1e-9 rad.
        np.testing.assert_allclose(qs[:, i], q, rtol=0, atol=1e-9)
        np.testing.assert_allclose(observations[:, i], obs, rtol=0, atol=1e-4)
        np.testing.assert_allclose(np.array(rewards)[:, i], reward, rtol=1e-9, atol=1e-9)
        np.testing.assert_array_equal(np.array(dones)[:, i], done)
    vec.close()


def test_make_vec_uses_the_batched_env_and_its_spaces():
    vec = gym.make_vec(ENV_ID, num_envs=4, vectorization_mode="vector_entry_point")
    assert isinstance(vec.unwrapped, CircleTrackingVectorEnv)
    single = gym.make(ENV_ID)
    assert vec.single_observation_space == single.observation_space
    assert vec.single_action_space == single.action_space
    assert vec.metadata["autoreset_mode"] == gym.vector.AutoresetMode.NEXT_STEP
    obs, info = vec.reset(seed=0)
    assert obs.shape == (4, 21) and obs.dtype == np.float32
    obs, reward, terminated, truncated, info = vec.step(np.zeros((4, 6), np.float32))
    assert reward.shape == (4,) and info["path_error_mm"].shape == (4,)
    with pytest.raises(ValueError, match="shape"):
        vec.step(np.zeros((3, 6)))
    with pytest.raises(ValueError, match="finite"):
        vec.step(np.full((4, 6), np.nan))
    vec.close()


def test_same_step_autoreset_reports_the_final_observation():
    vec = CircleTrackingVectorEnv(num_envs=2, autoreset_mode="same_step", laps=1)
    vec.reset(seed=3)
    for _ in range(vec.max_steps - 1):
        _, _, _, truncated, info = vec.step(np.zeros((2, 6)))
        assert not truncated.any()
    obs, reward, terminated, truncated, info = vec.step(np.zeros((2, 6)))
    assert truncated.all() and info["_final_obs"].all()
    assert not np.array_equal(info["final_obs"], obs)  # obs is the new episode's first
    np.testing.assert_array_equal(obs[:, 15:], 0.0)


@pytest.mark.parametrize("bad", [{"num_envs": 0}, {"autoreset_mode": "later"}, {"laps": 0}])
def test_bad_arguments_raise(bad):
    with pytest.raises(ValueError):
        CircleTrackingVectorEnv(**{"num_envs": 2, **bad})


def test_sb3_adapter_terminal_observations_and_time_limit(tmp_path):
    from irb140_agents.training.config import TrainConfig
    from irb140_agents.training.factory import make_vec_env

    config = TrainConfig.from_dict(
        {"algorithm": "PPO", "vec_env": "batched", "n_envs": 2, "env_kwargs": {"laps": 1}}
    )
    venv = make_vec_env(config, seed=5, monitor_dir=str(tmp_path))
    first = venv.reset()
    again = make_vec_env(config, seed=5)
    np.testing.assert_array_equal(again.reset(), first)  # seeds seed, seed + 1
    steps = CircleTrackingEnv(laps=1).max_steps
    for _ in range(steps):
        obs, reward, dones, infos = venv.step(np.zeros((2, 6), np.float32))
    assert dones.all()
    for i in range(2):
        assert infos[i]["TimeLimit.truncated"] is True
        assert infos[i]["terminal_observation"].shape == (21,)
        assert infos[i]["episode"]["l"] == steps  # VecMonitor's episode statistics
    assert list(tmp_path.glob("*.monitor.csv"))
    venv.close()


def test_physics_threads_change_nothing():
    """12 v1 robots (flexible plant, speed clamp, delay, quantised encoders, autoresets)
    stepped on the calling thread and on a pool of 3 threads (blocks of 4 robots each):
    the same observations, rewards and ends to the bit."""
    results = []
    for nthread in (0, 3):
        vec = gym.make_vec(
            "IRB140/CircleTracking-v1",
            num_envs=12,
            vectorization_mode="vector_entry_point",
            nthread=nthread,
            laps=1,
        )
        assert vec.unwrapped.loop.physics.nthread == max(nthread, 1)
        vec.action_space.seed(3)
        actions = [vec.action_space.sample() for _ in range(400)]
        trace = [vec.reset(seed=50)[0]]
        for action in actions:
            observation, reward, terminated, truncated, _ = vec.step(action)
            trace += [observation, reward, terminated, truncated]
        vec.close()
        results.append(trace)
    for a, b in zip(*results, strict=True):
        np.testing.assert_array_equal(a, b)
