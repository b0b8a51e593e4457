"""The shipped agents (irb140_agents/pretrained/*.zip) load, fit their envs and beat orbital PD+
on unseen robots. The 50-robot acceptance run is `slow`; a 4-robot check runs always."""

import zipfile

import numpy as np
import pytest

pytest.importorskip("stable_baselines3")

from irb140_agents.evaluation.evaluate import run_evaluation  # noqa: E402
from irb140_agents.policies import PRETRAINED, PRETRAINED_V0, PRETRAINED_V1, resolve_policy  # noqa: E402

SHIPPED = [f"pretrained:{name}" for name in PRETRAINED_V0 if PRETRAINED[name].is_file()]
SHIPPED_V1 = [f"pretrained:{name}" for name in PRETRAINED_V1 if PRETRAINED[name].is_file()]


def test_every_agent_is_shipped_with_config_stats_curve_and_card():
    assert SHIPPED == ["pretrained:gains", "pretrained:residual"]
    assert SHIPPED_V1 == [f"pretrained:{name}" for name in PRETRAINED_V1]
    for name in PRETRAINED_V1:
        card = PRETRAINED[name].with_suffix(".md")
        assert card.is_file(), card
        assert (PRETRAINED[name].parent / f"evaluation_{name}.json").is_file()
    for path in PRETRAINED.values():
        assert path.stat().st_size < 1_000_000  # "small zips"
        with zipfile.ZipFile(path) as bundle:
            names = set(bundle.namelist())
        assert {"model.zip", "vecnormalize.pkl", "config.yaml", "learning_curve.png"} <= names


@pytest.mark.parametrize(
    "spec, mode", [("pretrained:gains", "gains"), ("pretrained:residual", "residual")]
)
def test_shipped_agent_env(spec, mode):
    policy = resolve_policy(spec)
    assert policy.env_kwargs["action_mode"] == mode
    assert policy.env_kwargs.get("base_controller", "orbital") == "orbital"


@pytest.mark.parametrize(
    "spec, mode, base",
    [
        ("pretrained:gains-v1", "gains", "computed-torque"),
        ("pretrained:residual-v1", "residual", "pid"),
        ("pretrained:gains-residual-v1", "gains+residual", "computed-torque"),
    ],
)
def test_shipped_v1_agent_env(spec, mode, base):
    policy = resolve_policy(spec)
    assert policy.config.env_id == "IRB140/CircleTracking-v1"
    assert policy.env_kwargs["action_mode"] == mode
    assert policy.env_kwargs["base_controller"] == base
    assert policy.env_kwargs["history_steps"] > 0


def test_shipped_v1_agents_beat_their_base_on_a_few_unseen_robots():
    """The zero action of every v1 agent is its base controller with its env's gains (a
    tuned baseline: PID tuned on `wide`, or computed torque tuned on `industrial`). On
    `paper` robots those bases track at 6.4-6.9 mm and every shipped v1 agent at
    0.9-2.1 mm on the 50 evaluation robots (model cards): a ratio below 0.35, so 4 other
    robots (seeds no training or tuning used) leave a wide margin at 0.8."""
    from irb140_agents.baselines.analytic import ConstantPolicy
    from irb140_agents.evaluation.loop import evaluate_policy

    seeds = range(200_000, 200_004)
    for spec in SHIPPED_V1:
        agent = resolve_policy(spec)
        n_actions = agent.model.action_space.shape[0]
        base = ConstantPolicy("base", np.zeros(n_actions), agent.env_kwargs, agent.config.env_id)
        reference, _ = evaluate_policy(base, seeds, "paper", laps=1)
        summary, _ = evaluate_policy(agent, seeds, "paper", laps=1)
        assert summary["termination_rate"] == 0.0, spec
        ratio = summary["path_error_rms_mm_mean"] / reference["path_error_rms_mm_mean"]
        assert ratio < 0.8, (spec, ratio)


def test_shipped_agents_beat_orbital_on_a_few_unseen_robots():
    # Measured on 50 robots: both agents are far more than 30 % better than orbital PD+
    # (see README); on 4 robots the spread of orbital's error (its std ~ 60 % of the mean)
    # leaves the 30 % bar with a wide margin, so this is not flaky.
    report, _ = run_evaluation(SHIPPED, episodes=4, laps=1, seed=200_000, progress=False)
    for entry in report["policies"]:
        assert entry["improvement_vs_orbital"] > 0.30, entry["policy"]
        assert entry["termination_rate"] == 0.0
        # The applied torque is clipped at the limits, so "within the limits" means the
        # policy never asked for more: no saturated step on these `paper` robots.
        assert entry["torque_saturation_mean"] == 0.0


@pytest.mark.slow
@pytest.mark.parametrize("randomization", ["paper", "wide"])
def test_acceptance_50_unseen_robots(randomization):
    """Issue 6: >= 30 % below orbital PD+, termination no higher, torques within limits."""
    specs = ["orbital", *SHIPPED]
    report, _ = run_evaluation(
        specs, episodes=50, randomization=randomization, seed=100_000, progress=False
    )
    orbital = report["policies"][0]
    for entry in report["policies"][1:]:
        assert entry["improvement_vs_orbital"] >= 0.30, entry
        assert entry["termination_rate"] <= orbital["termination_rate"]
        if randomization == "paper":  # on `wide` every policy, orbital too, saturates
            assert entry["torque_saturation_mean"] == 0.0


@pytest.mark.parametrize("name", PRETRAINED_V1)
def test_load_pretrained_gives_the_agent_and_its_evaluated_env(name):
    import json

    from irb140_agents import load_pretrained

    model, env = load_pretrained(name)
    evaluation = json.loads((PRETRAINED[name].parent / f"evaluation_{name}.json").read_text())
    built = json.loads(json.dumps(env.unwrapped._ezpickle_kwargs, default=list))
    assert built == evaluation["env_arguments"]  # every argument, as evaluated
    assert env.spec.max_episode_steps == 639
    assert model.normalizer is not None  # the training's VecNormalize statistics
    obs, _ = env.reset(seed=100_000)
    action, _ = model.predict(obs)
    assert action.shape == env.action_space.shape and np.abs(action).max() <= 1.0
    _, reward, terminated, _, info = env.step(action)
    assert 0.0 <= reward <= 1.0 and not terminated and info["path_error_mm"] < 10.0
    env.close()


def test_load_pretrained_overrides_env_arguments_and_refuses_bad_ones():
    from irb140_agents import load_pretrained

    _, env = load_pretrained("pretrained:gains-v1", randomization="industrial", laps=1)
    assert env.unwrapped.randomization_name == "industrial"
    assert env.spec.max_episode_steps == 213
    with pytest.raises(ValueError, match="unknown pretrained agent 'gains-v2'; choose from"):
        load_pretrained("gains-v2")
    with pytest.raises(ValueError, match="observes with shape \\(94,\\) but env_kwargs"):
        load_pretrained("gains-v1", history_steps=0)


def test_the_shipped_v2_agents_list():
    from irb140_agents.policies import PRETRAINED_V2

    assert PRETRAINED_V2 == ("gains-residual-v2", "residual-v2")


@pytest.mark.parametrize(
    ("name", "action_mode", "path_scale_mm"),
    [("gains-residual-v2", "gains+residual", 5.0), ("residual-v2", "residual", 1.0)],
)
def test_shipped_v2_agent_over_the_v2_bar(name, action_mode, path_scale_mm):
    """The v2 agents: gains and residual, or the residual alone, over spong-adaptive with
    its tuned v2 values (the validation robots' choice); each card and evaluation against
    benchmark_v2.json, over at least 5 training seeds, holding the bar on every preset."""
    import json

    from irb140_agents import load_pretrained

    policy = resolve_policy(f"pretrained:{name}")
    assert policy.config.env_id == "IRB140/CircleTracking-v2"
    assert policy.env_kwargs["action_mode"] == action_mode
    assert policy.env_kwargs["base_controller"] == "spong-adaptive"
    assert policy.env_kwargs["path_error_scale_mm"] == path_scale_mm
    evaluation = json.loads((PRETRAINED[name].parent / f"evaluation_{name}.json").read_text())
    assert set(evaluation["evaluation"]["baseline_files"].values()) == {
        "irb140_agents/pretrained/benchmark_v2.json"
    }
    assert len(evaluation["runs"]) >= 5
    for preset, figures in evaluation["presets"].items():
        agent = figures["agent"]
        assert agent["ratio"] <= 0.75, preset
        assert agent["termination_rate"] <= figures["best_baseline"]["termination_rate"], preset
        assert agent["path_speed_ratio_mean"] >= 0.99, preset
    model, env = load_pretrained(name)
    assert env.spec.max_episode_steps == 678  # 3 laps of v2's 0.9030 s at 4 ms
    obs, _ = env.reset(seed=100_000)
    action, _ = model.predict(obs)
    _, _, terminated, _, info = env.step(action)
    assert not terminated and info["path_error_mm"] < 10.0
    env.close()


def test_a_model_whose_schedule_module_is_gone_still_loads(tmp_path, monkeypatch):
    """SB3 pickles a model's schedule objects, which name the module that defined them:
    a model saved while the package had another name (the v2 agent's runs, trained as
    `agents`) failed to load with ModuleNotFoundError. The loaders stand constants in
    for them (`factory.schedule_placeholders`); a resumed run gets its config's back."""
    import sys
    import types

    from stable_baselines3 import PPO

    from irb140_agents.training.factory import schedule_placeholders

    module = types.ModuleType("vanished_schedules")
    exec("def rate(progress):\n    return 3e-4 * progress\n", module.__dict__)
    monkeypatch.setitem(sys.modules, "vanished_schedules", module)
    env = gym_env()
    model = PPO("MlpPolicy", env, learning_rate=module.rate, n_steps=16, batch_size=16)
    model.save(tmp_path / "model.zip")
    monkeypatch.delitem(sys.modules, "vanished_schedules")
    with pytest.raises(ModuleNotFoundError):
        PPO.load(tmp_path / "model.zip", device="cpu")
    loaded = PPO.load(tmp_path / "model.zip", device="cpu", custom_objects=schedule_placeholders())
    obs, _ = env.reset(seed=0)
    np.testing.assert_array_equal(
        loaded.predict(obs, deterministic=True)[0], model.predict(obs, deterministic=True)[0]
    )


def gym_env():
    import gymnasium as gym

    return gym.make("Pendulum-v1")
