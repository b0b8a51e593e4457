"""rl-zoo3 end to end: the shipped hyperparameter files (rl-zoo3's own per-algorithm
format), raw `python -m rl_zoo3.train --conf-file` on them,
`python -m irb140_agents.training.zoo train`, rl-zoo3's own `enjoy` on the trained runs, the run
folders evaluated by `irb140 evaluate`; slow: record_video, a small --optimize with sqlite storage,
SAC and TD3."""

import inspect
import os
import subprocess
import sys
from pathlib import Path

import pytest
import yaml

pytest.importorskip("rl_zoo3")

import irb140_env  # noqa: E402
from irb140_agents.evaluation.evaluate import run_evaluation  # noqa: E402
from irb140_agents.policies import resolve_policy  # noqa: E402
from irb140_agents.training.zoo import ZOO_FILES, hyperparams, is_zoo_run, main, zoo_run_members  # noqa: E402
from tests.shared import built_once  # noqa: E402

ENV_ID = "IRB140/CircleTracking-v0"
V1_ID = "IRB140/CircleTrackingGainsResidual-v1"
# rl-zoo3's own keys (ExperimentManager._preprocess_hyperparams pops them); every other
# key must be a constructor argument of the SB3 algorithm.
ZOO_KEYS = {"n_envs", "n_timesteps", "normalize", "noise_type", "noise_std", "env_kwargs"}


def zoo(*args, cwd, timeout=600, module="irb140_agents.training.zoo"):
    env = {**os.environ, "MUJOCO_GL": os.environ.get("MUJOCO_GL", "egl")}
    return subprocess.run(
        [sys.executable, "-m", module, *args],
        cwd=cwd,
        capture_output=True,
        text=True,
        timeout=timeout,
        env=env,
    )


def train_args(algo, folder, steps, *extra):
    return [
        "train",
        "--algo",
        algo,
        "--env",
        ENV_ID,
        "-n",
        str(steps),
        "-f",
        str(folder),
        "--eval-freq",
        "-1",
        "--seed",
        "0",
        "--num-threads",
        "1",
        *extra,
    ]


@pytest.mark.parametrize("algo", ["ppo", "sac", "td3"])
def test_shipped_hyperparameters_cover_every_id_with_valid_keys(algo):
    from stable_baselines3 import PPO, SAC, TD3

    cls = {"ppo": PPO, "sac": SAC, "td3": TD3}[algo]
    allowed = set(inspect.signature(cls.__init__).parameters) | ZOO_KEYS
    settings = hyperparams(algo)
    assert set(settings) == set(irb140_env.ENV_IDS)
    for env_id, values in settings.items():
        assert set(values) <= allowed, (env_id, set(values) - allowed)
    with pytest.raises(ValueError, match="shipped: \\['ppo', 'sac', 'td3'\\]"):
        hyperparams("a2c")


@pytest.fixture(scope="module")
def ppo_run(tmp_path_factory):
    """A 4 096-step PPO trained by rl-zoo3 with the shipped PPO settings (2 envs), once
    per test run (`tests.shared.built_once`: the tests read it, never write into it)."""

    def build(folder):
        result = zoo(*train_args("ppo", "logs", 4096, "--hyperparams", "n_envs:2"), cwd=folder)
        assert result.returncode == 0, result.stderr[-3000:]

    folder = built_once(tmp_path_factory, "zoo-ppo", build)
    (run,) = (folder / "logs" / "ppo").glob("IRB140-CircleTracking-v0_*")
    return folder, run


def test_zoo_train_writes_rl_zoo3_run_folder(ppo_run):
    folder, run = ppo_run
    assert (run / "IRB140-CircleTracking-v0.zip").is_file()
    params = run / "IRB140-CircleTracking-v0"
    for name in ("args.yml", "config.yml", "vecnormalize.pkl"):
        assert (params / name).is_file(), name
    # the shipped PPO file itself, passed as --conf-file
    args = yaml.load((params / "args.yml").read_text(), Loader=yaml.UnsafeLoader)
    assert args["conf_file"] == str(ZOO_FILES["ppo"])
    assert not (folder / "logs" / "zoo_ppo.yml").exists()
    assert is_zoo_run(run) and not is_zoo_run(folder)


def test_rl_zoo3_enjoy_runs_a_whole_episode(ppo_run):
    folder, _ = ppo_run
    args = ["--algo", "ppo", "--env", ENV_ID, "--gym-packages", "irb140_env", "-f", "logs"]
    result = zoo(*args, "--no-render", "-n", "639", cwd=folder, module="rl_zoo3.enjoy")
    assert result.returncode == 0, result.stderr[-3000:]
    assert "Episode Length 639" in result.stdout  # the registered TimeLimit ended it


def test_evaluate_reads_the_rl_zoo3_run_folder(ppo_run):
    _, run = ppo_run
    members = zoo_run_members(run)
    config = yaml.safe_load(members["config.yaml"])
    assert config["algorithm"] == "PPO" and config["env_kwargs"] == {}
    assert config["normalize"]["norm_obs"] is True
    policy = resolve_policy(str(run))
    assert policy.obs_rms is not None  # rl-zoo3's vecnormalize.pkl
    report, _ = run_evaluation([str(run)], episodes=1, laps=1, progress=False)
    (entry,) = report["policies"]
    # 4 096 steps teach little; gains within [1/4, 4]x keep a paper robot on the circle
    assert entry["termination_rate"] == 0.0 and entry["path_error_rms_mm_mean"] < 30.0


def test_launcher_rejects_bad_commands(capsys):
    assert main([]) == 2
    assert main(["enjoy2"]) == 2
    assert "train,enjoy,record_video" in capsys.readouterr().err
    assert main(["hyperparams", "--algo", "dqn"]) == 2
    assert "dqn" in capsys.readouterr().err
    assert main(["hyperparams", "--algo", "sac"]) == 0
    assert yaml.safe_load(capsys.readouterr().out) == hyperparams("sac")


@pytest.mark.slow
def test_record_video_at_the_env_frame_rate(ppo_run, tmp_path):
    import imageio_ffmpeg

    folder, _ = ppo_run
    args = ["record_video", "--algo", "ppo", "--env", ENV_ID, "-f", "logs", "-n", "100"]
    result = zoo(*args, "-o", str(tmp_path / "videos"), cwd=folder)  # not into the shared run
    assert result.returncode == 0, result.stderr[-3000:]
    (video,) = (tmp_path / "videos").glob("*.mp4")
    reader = imageio_ffmpeg.read_frames(str(video))
    meta = next(reader)
    assert meta["fps"] == pytest.approx(250)  # real time: 1 / 0.004 s
    assert sum(1 for _ in reader) == 101  # the reset frame and 100 steps


@pytest.mark.slow
def test_optimize_with_sqlite_storage(tmp_path):
    import optuna

    storage = f"sqlite:///{tmp_path / 'optuna.db'}"
    extra = ["-optimize", "--n-trials", "2", "--n-jobs", "1", "--sampler", "random"]
    extra += ["--pruner", "none", "--eval-episodes", "1", "--n-evaluations", "1"]
    extra += ["--storage", storage, "--study-name", "irb140-ppo", "--no-optim-plots"]
    extra += ["--hyperparams", "n_envs:2"]
    result = zoo(*train_args("ppo", "logs", 2048, *extra), cwd=tmp_path)
    assert result.returncode == 0, result.stderr[-3000:]
    study = optuna.load_study(study_name="irb140-ppo", storage=storage)
    finished = [t for t in study.trials if t.state == optuna.trial.TrialState.COMPLETE]
    assert len(finished) == 2
    assert list((tmp_path / "logs" / "ppo").glob("report_*.csv"))  # pandas wrote it


@pytest.mark.slow
@pytest.mark.parametrize("algo", ["sac", "td3"])
def test_sac_and_td3_train_and_evaluate(algo, tmp_path):
    extra = ["--hyperparams", "learning_starts:200", "buffer_size:2000", "batch_size:64"]
    result = zoo(*train_args(algo, "logs", 1000, *extra), cwd=tmp_path)
    assert result.returncode == 0, result.stderr[-3000:]
    (run,) = (tmp_path / "logs" / algo).glob("IRB140-CircleTracking-v0_*")
    policy = resolve_policy(str(run))
    assert policy.config.algorithm == algo.upper()
    report, _ = run_evaluation([str(run)], episodes=1, laps=1, progress=False)
    assert report["policies"][0]["path_error_rms_mm_mean"] > 0


def test_zoo_run_for_another_env_is_refused(tmp_path):
    params = tmp_path / "run" / "Pendulum-v1"
    params.mkdir(parents=True)
    (params / "args.yml").write_text(yaml.safe_dump({"algo": "ppo", "env": "Pendulum-v1"}))
    (params / "config.yml").write_text(yaml.safe_dump({"normalize": False}))
    with pytest.raises(ValueError, match="trained on 'Pendulum-v1'"):
        zoo_run_members(tmp_path / "run")
    assert Path(tmp_path / "run").is_dir()


@pytest.mark.parametrize(
    "env_id, config",
    [
        ("IRB140/CircleTracking-v1", "ppo_gains_v1"),
        ("IRB140/CircleTrackingGains-v1", "ppo_gains_v1"),
        ("IRB140/CircleTrackingResidual-v1", "ppo_residual_v1"),
        ("IRB140/CircleTrackingGainsResidual-v1", "ppo_gains_residual_v1"),
    ],
)
def test_zoo_v1_hyperparameters_are_the_shipped_configs(env_id, config):
    """rl-zoo3 users get the settings and the env the shipped v1 agents were trained with."""
    from irb140_agents.resources import CONFIGS, shipped_file
    from irb140_agents.training.config import load_config

    zoo = hyperparams("ppo")[env_id]
    shipped = load_config(shipped_file(CONFIGS, f"{config}.yaml"))
    # the registered id's action mode (the plain id's: the default, gains) and the file's
    # env_kwargs: the config's whole env
    env_kwargs = {"action_mode": "gains", **irb140_env.ENV_IDS[env_id], **zoo["env_kwargs"]}
    assert env_kwargs == shipped.env_constructor_kwargs()
    assert zoo["n_envs"] == shipped.n_envs
    assert zoo["n_timesteps"] == shipped.timesteps
    for name, value in shipped.hyperparameters.items():
        if isinstance(value, str):  # "lin_0.0003" in ours, "lin_3e-4" in rl-zoo3's file
            prefix, number = value.split("_")
            assert zoo[name].startswith(prefix + "_") and float(zoo[name][4:]) == float(number)
        else:
            assert zoo[name] == value, name
    # rl-zoo3 evaluates this string itself
    policy_kwargs = eval(zoo["policy_kwargs"], {"__builtins__": {}}, {"dict": dict})  # noqa: S307
    assert policy_kwargs == shipped.policy_kwargs


def test_shipped_files_are_in_rl_zoo3_format():
    """One file per algorithm, env id -> hyperparameters, as rl-zoo3's own
    hyperparams/<algo>.yml: the keys rl-zoo3 looks the --env up by."""
    for algo, path in ZOO_FILES.items():
        assert path.name == f"zoo_{algo}.yml" and path.is_file()
        settings = yaml.safe_load(path.read_text())
        assert set(settings) == set(irb140_env.ENV_IDS)
        for values in settings.values():
            assert isinstance(values["policy_kwargs"], str)  # rl-zoo3 evals the string
            assert isinstance(values["normalize"], str) and "n_timesteps" in values


@pytest.fixture(scope="module")
def raw_zoo_run(tmp_path_factory):
    """rl-zoo3's own train on the shipped PPO file, untouched (64 robots, one 4 096-step
    rollout): the v1 gains+residual agent's env and settings."""
    args = ["--algo", "ppo", "--env", V1_ID, "--gym-packages", "irb140_env"]
    args += ["--conf-file", str(ZOO_FILES["ppo"]), "-n", "2048", "-f", "logs", "--seed", "0"]

    def build(folder):
        result = zoo(*args, "--num-threads", "1", cwd=folder, module="rl_zoo3.train")
        assert result.returncode == 0, result.stderr[-3000:]

    folder = built_once(tmp_path_factory, "zoo-raw", build)
    (run,) = (folder / "logs" / "ppo").glob("IRB140-CircleTrackingGainsResidual-v1_*")
    return folder, run


def test_raw_rl_zoo3_train_reads_the_shipped_file_and_builds_the_v1_env(raw_zoo_run):
    _, run = raw_zoo_run
    assert (run / "IRB140-CircleTrackingGainsResidual-v1.zip").is_file()
    policy = resolve_policy(str(run))  # the env of the file's env_kwargs: spaces checked
    assert policy.model.observation_space.shape == (97,)  # 25 + 8 frames x 9
    assert policy.model.n_envs == 64 and policy.model.n_steps == 64
    assert policy.env_kwargs["base_controller"] == "computed-torque"
    assert policy.env_kwargs["history_steps"] == 8


def test_raw_rl_zoo3_enjoy_plays_the_run(raw_zoo_run):
    folder, _ = raw_zoo_run
    args = ["--algo", "ppo", "--env", V1_ID, "--gym-packages", "irb140_env", "-f", "logs"]
    result = zoo(*args, "--no-render", "-n", "639", cwd=folder, module="rl_zoo3.enjoy")
    assert result.returncode == 0, result.stderr[-3000:]
    assert "Episode Length 639" in result.stdout


def test_launcher_gives_the_eval_env_the_file_env_kwargs(tmp_path):
    """rl-zoo3 2.9.2 alone builds its evaluation env without the file's env_kwargs (25
    observations against the agent's 97: a crash at the first evaluation)."""
    args = ["train", "--algo", "ppo", "--env", V1_ID, "-n", "2048", "-f", "logs"]
    args += ["--seed", "0", "--num-threads", "1", "--eval-freq", "2048", "--eval-episodes", "1"]
    args += ["--hyperparams", "n_envs:2", "n_steps:64", "batch_size:64"]
    result = zoo(*args, cwd=tmp_path)
    assert result.returncode == 0, result.stderr[-3000:]
    assert "Eval num_timesteps=" in result.stdout  # evaluated, on the agent's env
