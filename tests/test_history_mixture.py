"""v1's preset mixtures (`randomization="paper+wide+industrial"`) and observation history
(`history_steps`): what an agent that must identify its robot is trained on and sees."""

from __future__ import annotations

import numpy as np
import pytest

import irb140_env
from irb140_env.envs.episode import HISTORY_FRAME_SIZE
from irb140_env.envs.randomization import (
    PRESETS_V1,
    RandomizationMixture,
    make_randomization,
)
from irb140_env.envs.vector import CircleTrackingVectorEnvV1

ENV_ID = "IRB140/CircleTracking-v1"


def test_mixture_draws_each_preset_with_its_weight():
    mixture = make_randomization({"mixture": {"paper": 1, "industrial": 3}}, PRESETS_V1)
    assert isinstance(mixture, RandomizationMixture)
    rng = np.random.default_rng(0)
    names = [mixture.draw(rng)[0] for _ in range(1200)]
    share = names.count("industrial") / len(names)
    # binomial(1200, 0.75): sd 0.0125; 4 sd
    assert abs(share - 0.75) < 0.05
    equal = make_randomization("paper+wide+industrial", PRESETS_V1)
    names = [equal.draw(rng)[0] for _ in range(1200)]
    for name in ("paper", "wide", "industrial"):
        assert abs(names.count(name) / 1200 - 1 / 3) < 0.055  # 4 sd of binomial(1200, 1/3)


def test_mixture_robot_is_its_presets_robot():
    """After the one uniform that picks the preset, the stream is the preset's own."""
    mixture = make_randomization("wide+industrial", PRESETS_V1)
    rng = np.random.default_rng(3)
    params, sensors = mixture.sample(rng, extended=True)
    replay = np.random.default_rng(3)
    name, preset = mixture.draw(replay)
    expected, expected_sensors = preset.sample(replay, extended=True)
    assert params == expected
    np.testing.assert_array_equal(params.gear_stiffness_nm_rad, expected.gear_stiffness_nm_rad)
    assert sensors == expected_sensors


def test_env_reports_the_drawn_preset_and_its_ranges():
    env = irb140_env.make(ENV_ID, randomization="paper+industrial", laps=1)
    seen = set()
    for seed in range(12):
        _, info = env.reset(seed=seed)
        seen.add(info["preset"])
        if info["preset"] == "paper":  # paper: no payload, nominal gears, delay 1
            assert info["plant_params"].payload.mass_kg == 0.0
            assert info["sensors"].delay_steps == 1
    assert seen == {"paper", "industrial"}
    _, info = irb140_env.make(ENV_ID, randomization="wide", laps=1).reset(seed=0)
    assert info["preset"] == "wide"


@pytest.mark.parametrize(
    ("spec", "message"),
    [
        ("paper+bogus", "bogus"),
        ("paper+paper", "twice"),
        ({"mixture": {"paper": 1}}, "at least two"),
        ({"mixture": {"paper": 1, "wide": 0}}, "weight"),
        ({"mixture": {"paper": 1, "wide": -1.0}}, "weight"),
        ({"mixture": ["paper", "wide"]}, "mixture"),
    ],
)
def test_bad_mixture_is_one_line_value_error(spec, message):
    with pytest.raises(ValueError, match=message) as error:
        irb140_env.make(ENV_ID, randomization=spec)
    assert "\n" not in str(error.value)


def test_training_config_refuses_evaluation_only_preset():
    from irb140_agents.training.config import TrainConfig

    for spec in ("held-out", "industrial+held-out", {"mixture": {"paper": 1, "held-out": 1}}):
        with pytest.raises(ValueError, match="evaluation-only"):
            TrainConfig.from_dict(
                {"algorithm": "PPO", "env_id": ENV_ID, "env_kwargs": {"randomization": spec}}
            )


@pytest.mark.parametrize("bad", [-1, 65, 1.5, "3", None])
def test_bad_history_steps(bad):
    with pytest.raises(ValueError, match="history_steps") as error:
        irb140_env.make(ENV_ID, history_steps=bad)
    assert "\n" not in str(error.value)


def test_history_frames_shift_and_hold_torque():
    k = 3
    env = irb140_env.make(ENV_ID, base_controller="pid", history_steps=k, laps=1)
    base = env.unwrapped.base_observation_size
    assert env.observation_space.shape == (base + HISTORY_FRAME_SIZE * k,)
    obs, info = env.reset(seed=1)
    frames = obs[base:].reshape(k, HISTORY_FRAME_SIZE)
    # at the start: every frame the first state's, with zero torque
    np.testing.assert_array_equal(frames, np.repeat(frames[:1], k, axis=0))
    np.testing.assert_array_equal(frames[0, :6], obs[3:9])
    assert not frames[:, 6:].any()
    tau_max = info["plant_params"].tau_max_nm
    previous = frames
    for _ in range(4):
        obs, _, _, _, info = env.step(env.action_space.sample() * 0.1)
        frames = obs[base:].reshape(k, HISTORY_FRAME_SIZE)
        np.testing.assert_array_equal(frames[1:], previous[:-1])  # older frames shift
        np.testing.assert_array_equal(frames[0, :6], obs[3:9])  # newest: this state
        np.testing.assert_allclose(frames[0, 6:], info["torque_nm"] / tau_max, rtol=1e-6)
        previous = frames
    assert np.abs(frames[:, 6:]).max() > 0  # the torques are there


def test_batched_history_and_mixture_follow_single_env_across_autoresets():
    kw = {"randomization": "paper+wide+industrial", "history_steps": 4, "base_controller": "pid"}
    kw["laps"] = 1
    n = 3
    vec = CircleTrackingVectorEnvV1(num_envs=n, autoreset_mode="next_step", **kw)
    singles = [irb140_env.make(ENV_ID, **kw) for _ in range(n)]
    observation, info = vec.reset(seed=5)
    for i, env in enumerate(singles):
        single, single_info = env.reset(seed=5 + i)
        np.testing.assert_array_equal(single, observation[i])
        assert single_info["preset"] == info["starts"][i]["preset"]
    rng = np.random.default_rng(0)
    pending = [False] * n
    resets = 0
    for _ in range(2 * singles[0].unwrapped.max_steps + 10):
        actions = rng.uniform(-0.3, 0.3, (n, 6)).astype(np.float32)
        observation, *_ = vec.step(actions)
        for i, env in enumerate(singles):
            if pending[i]:  # next-step autoreset: this step resets robot i
                single, _ = env.reset()
                pending[i] = False
                resets += 1
            else:
                single, _, terminated, truncated, _ = env.step(actions[i])
                pending[i] = terminated or truncated
            np.testing.assert_array_equal(single, observation[i])
    assert resets >= n
