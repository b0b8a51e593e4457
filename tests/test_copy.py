"""pickle and copy.deepcopy of an env mid-episode: the copy continues bit-identically
(same observations, rewards, infos), from the single env, through gym.make's wrappers,
across episodes; the batched env refuses to be copied, in one line."""

import copy
import pickle

import gymnasium as gym
import numpy as np
import pytest

from irb140_env.envs import CircleTrackingEnv, CircleTrackingEnvV1
from irb140_env.envs.vector import CircleTrackingVectorEnvV1

ROUND_TRIPS = {
    "pickle": lambda env: pickle.loads(pickle.dumps(env)),
    "deepcopy": copy.deepcopy,
}


def random_steps(env, steps, seed):
    """`steps` steps of uniform random actions drawn from `seed`: [(obs, reward,
    terminated, truncated, info)]."""
    rng = np.random.default_rng(seed)
    shape = env.action_space.shape
    return [env.step(rng.uniform(-1, 1, shape).astype(np.float32)) for _ in range(steps)]


def assert_identical(steps_a, steps_b):
    assert len(steps_a) == len(steps_b)
    for (obs_a, rew_a, term_a, trunc_a, info_a), (obs_b, rew_b, term_b, trunc_b, info_b) in zip(
        steps_a, steps_b, strict=True
    ):
        np.testing.assert_array_equal(obs_a, obs_b)
        assert (rew_a, term_a, trunc_a) == (rew_b, term_b, trunc_b)
        assert info_a.keys() == info_b.keys()
        for key in info_a:
            np.testing.assert_array_equal(np.asarray(info_a[key]), np.asarray(info_b[key]), key)


@pytest.mark.parametrize("how", list(ROUND_TRIPS))
@pytest.mark.parametrize(
    ("env_class", "kwargs"),
    [
        (CircleTrackingEnv, {"action_mode": "gains+residual", "randomization": "wide"}),
        (
            CircleTrackingEnvV1,
            {"action_mode": "gains+residual", "randomization": "industrial", "history_steps": 2},
        ),
    ],
    ids=["v0", "v1"],
)
def test_a_copy_mid_episode_continues_bit_identically(env_class, kwargs, how):
    env = env_class(init="perturbed", **kwargs)
    env.reset(seed=4)
    random_steps(env, 40, seed=0)
    twin = ROUND_TRIPS[how](env)
    assert twin.episodes.steps[0] == env.episodes.steps[0] == 40
    assert_identical(random_steps(env, 60, seed=1), random_steps(twin, 60, seed=1))
    # the next episode draws the same robot from the same generator
    obs_a, info_a = env.reset()
    obs_b, info_b = twin.reset()
    np.testing.assert_array_equal(obs_a, obs_b)
    assert info_a["plant_params"] == info_b["plant_params"]
    assert_identical(random_steps(env, 20, seed=2), random_steps(twin, 20, seed=2))


def test_a_copy_of_a_made_env_keeps_its_time_limit_and_episode():
    """Through gym.make's wrappers, in the second episode of an unseeded-continued stream:
    the copy truncates at the same step (the TimeLimit's count is kept too)."""
    env = gym.make("IRB140/CircleTrackingGainsResidual-v1", laps=1, randomization="industrial")
    env.reset(seed=2)
    random_steps(env, 30, seed=0)
    env.reset()
    random_steps(env, 150, seed=1)
    twin = pickle.loads(pickle.dumps(env))
    rest_a, rest_b = random_steps(env, 63, seed=3), random_steps(twin, 63, seed=3)
    assert_identical(rest_a, rest_b)
    # 150 + 63 = 213 steps: the copy's TimeLimit ends the episode where the original's does
    assert rest_a[-1][3] and rest_b[-1][3] and not any(step[3] for step in rest_b[:-1])


def test_a_copy_before_any_reset_still_needs_one():
    twin = copy.deepcopy(CircleTrackingEnvV1())
    with pytest.raises(gym.error.ResetNeeded):
        twin.step(np.zeros(6, np.float32))


@pytest.mark.parametrize("how", list(ROUND_TRIPS))
def test_the_batched_env_refuses_to_be_copied(how):
    envs = CircleTrackingVectorEnvV1(num_envs=2)
    envs.reset(seed=0)
    with pytest.raises(TypeError, match="cannot be pickled or copied .* gym.make_vec"):
        ROUND_TRIPS[how](envs)
    envs.close()
