"""The batched env's contract equals the single env's (issue 25, item 9): the same checks
of arguments, seeds and actions and the same exceptions; randomisation within physical
bounds."""

import gymnasium as gym
import numpy as np
import pytest
from gymnasium.error import ClosedEnvironmentError, ResetNeeded

import irb140_env
from irb140_env.envs import CircleTrackingEnv
from irb140_env.envs.randomization import PRESETS, PRESETS_V1, Randomization, make_randomization
from irb140_env.envs.vector import CircleTrackingVectorEnv

KW = {"randomization": "none", "laps": 1}


@pytest.fixture(scope="module")
def vec():
    env = CircleTrackingVectorEnv(num_envs=2, **KW)
    yield env
    env.close()


@pytest.mark.parametrize(
    ("kwargs", "name"),
    [
        ({"num_envs": True}, "num_envs"),
        ({"num_envs": None}, "num_envs"),
        ({"num_envs": float("inf")}, "num_envs"),
        ({"num_envs": float("nan")}, "num_envs"),
        ({"num_envs": 0}, "num_envs"),
        ({"nthread": -1}, "nthread"),
        ({"nthread": "2"}, "nthread"),
        ({"nthread": 10**6}, "nthread"),
        ({"max_episode_steps": 2.5}, "max_episode_steps"),
        ({"autoreset_mode": ["next_step"]}, "autoreset_mode"),
        ({"bogus": 1}, "bogus"),
    ],
)
def test_batch_arguments_are_refused_with_a_value_error_naming_them(kwargs, name):
    with pytest.raises(ValueError, match=name):
        CircleTrackingVectorEnv(**{"num_envs": 1, **KW, **kwargs})


def test_an_unknown_argument_is_a_value_error_through_gym_make_too():
    with pytest.raises(ValueError, match=r"unknown argument\(s\) \['bogus'\]"):
        gym.make("irb140_env:IRB140/CircleTracking-v0", bogus=1)


def test_stepping_before_reset_or_after_close_needs_a_reset():
    env = CircleTrackingVectorEnv(num_envs=1, **KW)
    action = np.zeros(env.action_space.shape)
    with pytest.raises(ResetNeeded):
        env.step(action)
    env.reset(seed=0)
    env.step(action)
    env.close()
    with pytest.raises(ResetNeeded):
        env.step(action)
    with pytest.raises(ClosedEnvironmentError):
        env.reset(seed=0)


@pytest.mark.parametrize("seed", [1.5, True, -1, "3", [0, 1.0]])
def test_both_envs_refuse_the_same_seeds(vec, seed):
    single = CircleTrackingEnv(**KW)
    if not isinstance(seed, list):
        with pytest.raises(ValueError, match="seed"):
            single.reset(seed=seed)
    with pytest.raises(ValueError, match="seed"):
        vec.reset(seed=seed)


def test_both_envs_take_numpy_integer_seeds_alike(vec):
    single = CircleTrackingEnv(**KW)
    observation, _ = single.reset(seed=np.int64(7))
    batch, _ = vec.reset(seed=np.int64(7))
    np.testing.assert_allclose(batch[0], observation)


@pytest.mark.parametrize("kind", ["complex", "string"])
def test_the_batch_refuses_the_actions_the_single_env_refuses(vec, kind):
    vec.reset(seed=0)
    shape = vec.action_space.shape
    actions = np.zeros(shape, dtype=complex) if kind == "complex" else np.full(shape, "0")
    with pytest.raises(ValueError, match="action"):
        vec.step(actions)
    with pytest.raises(ValueError, match="action"):
        vec.step(np.zeros((shape[0] + 1, shape[1])))


@pytest.mark.parametrize(
    ("ranges", "words"),
    [
        ({"payload_kg": (0, 1e9)}, "payload_kg (a (low, high) pair) must be a finite real"),
        ({"encoder_noise_rad": (0, 100)}, "<= 0.01"),
        ({"armature_scale": (0, 0)}, ">= 0.001"),
        ({"link_com_scale": (1, 1e9)}, "<= 10"),
        ({"link_mass_scale": (1, 11)}, "<= 10"),
        ({"coulomb_scale": (1, 20)}, "<= 10"),
        ({"gear_stiffness_scale": (0.5, 1e3)}, "<= 10"),
    ],
)
def test_randomisation_ranges_are_physically_bounded(ranges, words):
    with pytest.raises(ValueError, match=next(iter(ranges))) as error:
        make_randomization(ranges)
    assert words in str(error.value)


def test_every_shipped_preset_is_within_the_bounds():
    for preset in [*PRESETS.values(), *PRESETS_V1.values()]:
        fields = {name: getattr(preset, name) for name in Randomization.__dataclass_fields__}
        assert Randomization(**fields) == preset
    assert set(irb140_env.ENV_IDS)
