"""The CI smoke test: `irb140 train` for ~4 000 steps of PPO and 2 000 of SAC, the
outputs it promises (TensorBoard's task metrics and final evaluation included), run
folders that are never mixed (refused, --overwrite, --resume), and evaluating the
trained agents."""

import csv
import json
import shutil
import zipfile
from pathlib import Path

import numpy as np
import pytest
import yaml

pytest.importorskip("stable_baselines3")

from irb140_agents.evaluation.evaluate import run_evaluation  # noqa: E402
from irb140_agents.training.config import TrainConfig  # noqa: E402
from irb140_agents.training.telemetry import TASK_TAGS  # noqa: E402
from irb140_agents.training.train import EVAL_COLUMNS, find_checkpoint, learning_curve_figure, train  # noqa: E402
from irb140_env.cli import main  # noqa: E402
from tests.shared import built_once  # noqa: E402

PPO_STEPS = 4096  # 8 rollouts of 2 envs x 256 steps

# Tiny but complete: one-lap episodes (213 steps) so a 2 000-step run sees full episodes
# and the periodic evaluation stays cheap; in-process envs (dummy) to skip subprocess
# start-up; small networks so the SAC updates (one per step) take seconds on 2 cores.
SMOKE = {
    "PPO": {
        "hyperparameters": {"n_steps": 256, "batch_size": 128, "n_epochs": 2},
        "policy_kwargs": {"net_arch": [16, 16]},
    },
    "SAC": {
        "hyperparameters": {"learning_starts": 500, "batch_size": 64, "buffer_size": 5000},
        "policy_kwargs": {"net_arch": [16, 16]},
    },
}


def config_dict(algorithm: str, action_mode: str = "gains") -> dict:
    return {
        "algorithm": algorithm,
        "env_kwargs": {"action_mode": action_mode, "randomization": "paper", "laps": 1},
        "n_envs": 2,
        "vec_env": "dummy",
        "timesteps": PPO_STEPS if algorithm == "PPO" else 2000,
        "seed": 3,
        "eval": {"episodes": 1, "seed": 10_000, "freq": 1000, "laps": 1},
        "checkpoint_freq": 1000,
        **SMOKE[algorithm],
    }


def write_config(folder: Path, algorithm: str, action_mode: str = "gains") -> Path:
    config = config_dict(algorithm, action_mode)
    path = folder / f"{algorithm.lower()}_{action_mode}.yaml"
    path.write_text(yaml.safe_dump(config))
    return path


@pytest.fixture(scope="module")
def trained(tmp_path_factory):
    """PPO (4 096 steps) and SAC (2 000 steps), trained through the CLI, once per test
    run (`tests.shared.built_once`: the tests read these folders, never change them)."""

    def build(root: Path) -> None:
        for algorithm in ("PPO", "SAC"):
            out = root / algorithm
            argv = ["train", "--config", str(write_config(root, algorithm)), "--out", str(out)]
            assert main([*argv, "--no-progress"]) == 0

    root = built_once(tmp_path_factory, "train-ppo-sac", build)
    return {algorithm: root / algorithm for algorithm in ("PPO", "SAC")}


@pytest.mark.parametrize("algorithm", ["PPO", "SAC"])
def test_train_writes_every_promised_output(trained, algorithm):
    out = trained[algorithm]
    for name in (
        "model.zip",
        "vecnormalize.pkl",
        "config.yaml",
        "learning_curve.png",
        "evaluations.csv",
        "summary.json",
        "agent.zip",
    ):
        assert (out / name).is_file(), name
    assert list((out / "checkpoints").glob("rl_model_*_steps.zip"))
    assert list((out / "tb").iterdir()), "no TensorBoard log"
    summary = json.loads((out / "summary.json").read_text())
    assert summary["algorithm"] == algorithm and summary["timesteps"] >= 2000
    # Which code made the run: this work tree's commit (and whether it was dirty).
    from irb140_agents.provenance import provenance

    assert summary["provenance"]["commit"] == provenance()["commit"]
    assert set(summary["provenance"]) >= {"commit", "dirty", "package_version", "machine"}
    # The summary holds this run's own evaluation of its final model: the last row.
    rows = list(csv.DictReader((out / "evaluations.csv").open()))
    assert summary["final_eval"]["timesteps"] == summary["timesteps"]
    assert float(rows[-1]["timesteps"]) == summary["timesteps"]
    assert (
        float(rows[-1]["path_error_rms_mm_mean"]) == summary["final_eval"]["path_error_rms_mm_mean"]
    )
    with zipfile.ZipFile(out / "agent.zip") as bundle:
        assert {"model.zip", "vecnormalize.pkl", "config.yaml", "learning_curve.png"} <= set(
            bundle.namelist()
        )


def test_the_periodic_evaluation_scores_as_irb140_evaluate_does(trained):
    """The column sweeps rank by (`score_mm_mean`) is the benchmark's one score: the
    final row equals `irb140 evaluate`'s score of the same model on the same robots
    (the run's preset, reset seeds eval.seed..), to the CSV's float precision."""
    out = trained["PPO"]
    final = json.loads((out / "summary.json").read_text())["final_eval"]
    report, _ = run_evaluation(
        [str(out / "model.zip")], episodes=1, randomization="paper", seed=10_000, laps=1,
        traces=0, progress=False, reference=None,
    )  # fmt: skip
    (entry,) = report["policies"]
    assert final["score_mm_mean"] == pytest.approx(entry["score_mm_mean"], rel=1e-9)
    assert final["path_error_rms_mm_mean"] == pytest.approx(
        entry["path_error_rms_mm_mean"], rel=1e-9
    )
    # Charges only add to the RMS error (the score is computed from the summary's
    # per-episode errors, rounded to 1e-6 mm).
    rows = list(csv.DictReader((out / "evaluations.csv").open()))
    assert all(float(r["score_mm_mean"]) >= float(r["path_error_rms_mm_mean"]) - 1e-6 for r in rows)


def test_trained_agents_evaluate_on_the_same_robots(trained):
    specs = [str(trained["PPO"] / "agent.zip"), str(trained["SAC"]), "orbital"]
    report, per_policy = run_evaluation(specs, episodes=2, laps=1, progress=False)
    assert [e["policy"] for e in report["policies"]] == specs
    seeds = {tuple(m.seed for m in metrics) for metrics in per_policy.values()}
    assert seeds == {(100_000, 100_001)}
    for entry in report["policies"]:
        # 2 000 steps teach little; the bar is that the agents run whole episodes
        # safely: gains in [1/4, 4]x of orbital PD+ keep "paper" robots within ~10 mm.
        assert entry["termination_rate"] == 0.0
        assert entry["path_error_rms_mm_mean"] < 30.0
        assert entry["torque_max_ratio_worst"] <= 1.0 + 1e-9


def test_resume_continues_from_a_checkpoint(trained, tmp_path):
    checkpoint = sorted((trained["PPO"] / "checkpoints").glob("rl_model_*_steps.zip"))[0]
    config = trained["PPO"] / "config.yaml"
    out = tmp_path / "resumed"
    argv = ["train", "--config", str(config), "--out", str(out), "--resume", str(checkpoint)]
    assert main([*argv, "--timesteps", str(PPO_STEPS + 600), "--no-progress"]) == 0
    summary = json.loads((out / "summary.json").read_text())
    assert summary["timesteps"] >= PPO_STEPS + 600
    assert summary["resumed_from"]["checkpoint"] == str(checkpoint)
    # The history up to the checkpoint came along: its evaluation rows, its monitor files.
    steps = int(checkpoint.stem.split("_")[2])
    source = list(csv.DictReader((trained["PPO"] / "evaluations.csv").open()))
    rows = list(csv.DictReader((out / "evaluations.csv").open()))
    kept = [r for r in source if float(r["timesteps"]) <= steps]
    assert rows[: len(kept)] == kept and len(rows) > len(kept)
    assert (out / "monitor" / "0.1.monitor.csv").read_text() == (
        trained["PPO"] / "monitor" / "0.monitor.csv"
    ).read_text()


def run_folder(trained, tmp_path, name="run") -> Path:
    """A copy of the trained PPO run folder (the fixture's stays untouched)."""
    out = tmp_path / name
    shutil.copytree(trained["PPO"], out)
    return out


def test_training_twice_into_one_folder_is_refused(trained, tmp_path, capsys):
    out = run_folder(trained, tmp_path)
    before = {p: p.stat().st_mtime_ns for p in out.rglob("*")}
    config = str(out / "config.yaml")
    assert main(["train", "--config", config, "--out", str(out), "--no-progress"]) == 2
    err = capsys.readouterr().err.strip()
    assert len(err.splitlines()) == 1 and "--resume" in err and "--overwrite" in err
    assert {p: p.stat().st_mtime_ns for p in out.rglob("*")} == before  # nothing touched
    argv = ["train", "--config", config, "--out", str(out), "--resume", str(out), "--overwrite"]
    with pytest.raises(SystemExit) as exit_:  # argparse: not both
        main(argv)
    assert exit_.value.code == 2
    assert "not allowed with" in capsys.readouterr().err


def test_overwrite_gives_a_clean_run_with_its_own_evaluation(trained, tmp_path):
    out = run_folder(trained, tmp_path)
    stale = out / "checkpoints" / "rl_model_999999_steps.zip"
    shutil.copy(out / "model.zip", stale)
    shutil.copy(
        out / "vecnormalize.pkl", out / "checkpoints" / "rl_model_vecnormalize_999999_steps.pkl"
    )
    config = TrainConfig.from_dict(config_dict("PPO"))
    seen = []
    summary = train(
        config, out, timesteps=1200, overwrite=True, progress_bar=False, on_evaluation=seen.append
    )
    assert not stale.exists()
    assert summary["timesteps"] == 1536 and summary["final_eval"]["timesteps"] == 1536
    rows = [
        {k: float(v) for k, v in r.items()}
        for r in csv.DictReader((out / "evaluations.csv").open())
    ]
    assert [r["timesteps"] for r in rows] == [1000.0, 1536.0]  # none of the earlier run's
    assert seen == rows and list(seen[0]) == list(EVAL_COLUMNS)
    assert summary["final_eval"] == rows[-1]
    assert len(list((out / "tb").iterdir())) == 1
    # A folder that is not a run folder is never cleared.
    (out / "notes.txt").write_text("mine")
    with pytest.raises(ValueError, match="notes.txt"):
        train(config, out, timesteps=1200, overwrite=True, progress_bar=False)
    assert (out / "notes.txt").is_file()


def test_resume_refuses_another_config_or_spaces_in_one_line(trained, tmp_path, capsys):
    out = run_folder(trained, tmp_path)
    residual = write_config(tmp_path, "PPO", action_mode="residual")
    # Resuming the run folder with another action mode: the run's config says so ...
    assert main(["train", "--config", str(residual), "--resume", str(out)]) == 2
    err = capsys.readouterr().err.strip()
    assert len(err.splitlines()) == 1 and "env_kwargs" in err and "another config" in err
    # ... and a bare checkpoint (no run config beside it) by its spaces.
    loose = tmp_path / "loose"
    loose.mkdir()
    latest = find_checkpoint(out)
    shutil.copy(latest.model, loose / latest.model.name)
    shutil.copy(latest.vecnormalize, loose / latest.vecnormalize.name)
    argv = ["train", "--config", str(residual), "--resume", str(loose / latest.model.name)]
    assert main([*argv, "--out", str(tmp_path / "new"), "--no-progress"]) == 2
    err = capsys.readouterr().err.strip()
    assert len(err.splitlines()) == 1 and "action space has shape (6,)" in err and "(3,)" in err
    # --timesteps below the checkpoint's.
    assert main(["train", "--resume", str(out), "--timesteps", "1000"]) == 2
    err = capsys.readouterr().err.strip()
    assert len(err.splitlines()) == 1 and f"at {latest.steps} steps" in err


def test_resuming_past_the_timesteps_finishes_the_run(trained, tmp_path):
    """PPO stops at the first rollout boundary past --timesteps: a run of 1 200 steps
    ends at 1 536; interrupted in its final evaluation, resuming it just finishes it."""
    out = run_folder(trained, tmp_path)
    config = TrainConfig.from_dict(config_dict("PPO"))
    train(config, out, timesteps=1200, overwrite=True, progress_bar=False)
    (out / "summary.json").unlink()
    assert main(["train", "--resume", str(out), "--no-progress"]) == 0
    summary = json.loads((out / "summary.json").read_text())
    assert summary["timesteps"] == summary["final_eval"]["timesteps"] == 1536


def test_resuming_a_finished_run_runs_its_final_evaluation(trained, tmp_path):
    out = run_folder(trained, tmp_path)
    (out / "summary.json").unlink()
    assert main(["train", "--resume", str(out), "--no-progress"]) == 0
    summary = json.loads((out / "summary.json").read_text())
    assert summary["timesteps"] == summary["final_eval"]["timesteps"] == PPO_STEPS
    steps = [float(r["timesteps"]) for r in csv.DictReader((out / "evaluations.csv").open())]
    assert steps.count(float(PPO_STEPS)) == 1  # recomputed, not duplicated


def test_a_half_written_checkpoint_is_never_picked(trained, tmp_path):
    out = run_folder(trained, tmp_path)
    latest = find_checkpoint(out)
    # A model without its statistics (what SB3's CheckpointCallback leaves when
    # interrupted between its two saves) and a temporary file of an interrupted write.
    shutil.copy(latest.model, out / "checkpoints" / "rl_model_999999_steps.zip")
    (out / "checkpoints" / ".rl_model_1999999_steps.zip.tmp").write_bytes(b"PK")
    assert find_checkpoint(out).model == latest.model


def test_an_interrupted_checkpoint_write_leaves_no_checkpoint(tmp_path):
    from irb140_agents.training.train import _save_checkpoint

    class Model:
        num_timesteps = 512

        def save(self, file):
            file.write(b"PK half a zip")
            raise KeyboardInterrupt

    class Stats:
        def save(self, path):
            Path(path).write_bytes(b"stats")

    with pytest.raises(KeyboardInterrupt):
        _save_checkpoint(Model(), Stats(), tmp_path)
    assert not list(tmp_path.glob("rl_model_*_steps.zip"))
    with pytest.raises(ValueError, match="no complete checkpoint"):
        find_checkpoint(tmp_path)


def test_tensorboard_holds_the_task_metrics_and_the_final_evaluation(trained):
    from tensorboard.backend.event_processing.event_accumulator import EventAccumulator

    out = trained["PPO"]
    (run,) = (out / "tb").iterdir()
    events = EventAccumulator(str(run))
    events.Reload()
    tags = set(events.Tags()["scalars"])
    assert set(TASK_TAGS) <= tags
    summary = json.loads((out / "summary.json").read_text())
    (final,) = events.Scalars("final_eval/path_error_rms_mm_mean")
    assert final.step == summary["timesteps"]
    assert final.value == pytest.approx(summary["final_eval"]["path_error_rms_mm_mean"], rel=1e-6)
    rows = list(csv.DictReader((out / "evaluations.csv").open()))
    periodic = events.Scalars("eval/path_error_rms_mm_mean")
    assert [e.step for e in periodic] == [int(float(r["timesteps"])) for r in rows]
    # Telemetry within what the env allows: gains in [1/4, 4] x the base (gain_range 4),
    # path errors below the 100 mm termination bound, rates in [0, 1]; one point per rollout.
    path = events.Scalars("task/path_error_mm")
    assert len(path) == PPO_STEPS // 512 and all(0 < e.value < 100 for e in path)
    for tag in TASK_TAGS:
        values = np.array([e.value for e in events.Scalars(tag)])
        if "multiplier" in tag:
            assert np.all((values >= 0.25 - 1e-6) & (values <= 4 + 1e-6)), tag
        elif "rate" in tag or "saturation" in tag:
            assert np.all((values >= 0) & (values <= 1)), tag
    # The agent's gains do move: not all multipliers stay at exactly 1.
    assert any(abs(e.value - 1) > 1e-3 for e in events.Scalars("task/kp_multiplier_j1"))


def test_learning_curve_says_when_no_episode_finished(tmp_path):
    (tmp_path / "monitor").mkdir()
    (tmp_path / "monitor" / "0.monitor.csv").write_text('#{"t_start": 0, "env_id": null}\nr,l,t\n')
    figure = learning_curve_figure(tmp_path, "PPO")
    assert [t.get_text() for t in figure.axes[0].texts] == ["no finished episode yet"]
    assert [t.get_text() for t in figure.axes[1].texts] == ["no evaluation yet"]


def test_train_bad_input_exits_2(tmp_path, capsys):
    assert main(["train", "--config", str(tmp_path / "missing.yaml")]) == 2
    assert "missing.yaml" in capsys.readouterr().err
    bad = tmp_path / "bad.yaml"
    bad.write_text("algorithm: A2C\n")
    assert main(["train", "--config", str(bad)]) == 2
    err = capsys.readouterr().err
    assert "A2C" in err and "PPO" in err and len(err.strip().splitlines()) == 1
    good = write_config(tmp_path, "PPO")
    assert main(["train", "--config", str(good), "--resume", str(tmp_path / "no.zip")]) == 2
    assert "no.zip" in capsys.readouterr().err
    # An --out that cannot be a folder: refused in one line before any training.
    (tmp_path / "file").write_text("")
    for out in (tmp_path / "file", tmp_path / "file" / "run"):
        assert main(["train", "--config", str(good), "--out", str(out)]) == 2
        err = capsys.readouterr().err.strip()
        assert len(err.splitlines()) == 1 and str(tmp_path / "file") in err
    # An empty --out is not the default folder in disguise.
    assert main(["train", "--config", str(good), "--out", ""]) == 2
    assert "--out" in capsys.readouterr().err
    assert not Path("runs").exists() or not (Path("runs") / good.stem).exists()


@pytest.mark.parametrize("vec_env", ["dummy", "subproc"])
def test_training_envs_draw_their_robots_from_streams_seed_to_seed_plus_n(vec_env):
    """SB3's make_vec_env, seeded as the shipped agents were trained: env i is reset with
    seed + i at construction, and learning starts on that stream's next robot."""
    import gymnasium as gym

    from irb140_agents.training.factory import make_vec_env

    config = TrainConfig.from_dict(
        {"algorithm": "PPO", "n_envs": 2, "vec_env": vec_env, "seed": 7, "env_kwargs": {"laps": 1}}
    )
    venv = make_vec_env(config)
    first = venv.reset()
    venv.close()
    for i in range(2):
        env = gym.make(config.env_id, **config.env_kwargs)
        env.reset(seed=7 + i)
        np.testing.assert_array_equal(first[i], env.reset()[0])
        env.close()


def test_batched_training_logs_task_metrics_and_resumes_with_its_history(tmp_path):
    """`vec_env: batched` (the shipped configs'): the same telemetry, and a resume keeps
    its single monitor file (batched.monitor.csv) beside the new one."""
    from tensorboard.backend.event_processing.event_accumulator import EventAccumulator

    data = {**config_dict("PPO"), "vec_env": "batched", "timesteps": 1024}
    out = tmp_path / "batched"
    train(TrainConfig.from_dict(data), out, progress_bar=False)
    first = (out / "monitor" / "batched.monitor.csv").read_text()
    assert len(first.splitlines()) > 2  # episodes of 213 steps finished
    train(TrainConfig.from_dict(data), out, timesteps=1536, resume=out, progress_bar=False)
    assert (out / "monitor" / "batched.1.monitor.csv").read_text() == first
    (run,) = (out / "tb").iterdir()
    events = EventAccumulator(str(run))
    events.Reload()
    assert set(TASK_TAGS) <= set(events.Tags()["scalars"])
    # Each session ends with its final evaluation, in the same (continued) TensorBoard run.
    assert [e.step for e in events.Scalars("final_eval/path_error_rms_mm_mean")] == [1024, 1536]


def lr_config(timesteps: int) -> dict:
    data = config_dict("PPO")  # rollouts of 2 envs x 256 steps = 512 env steps
    data["hyperparameters"] = {
        **data["hyperparameters"],
        "learning_rate": "lin_0.001",
        "clip_range": "lin_0.2",
    }
    data["timesteps"] = timesteps
    data["eval"] = {**data["eval"], "freq": 10**6}
    return data


def rate(path: Path) -> float:
    from stable_baselines3 import PPO

    return PPO.load(path, device="cpu").policy.optimizer.param_groups[0]["lr"]


def test_a_linear_learning_rate_decays_over_the_whole_run_also_when_resumed(tmp_path):
    """`lin_<x>` (rl-zoo3's convention) falls linearly to 0 at the run's `timesteps` T,
    each update at the line's value at its rollout's start: the update after n steps
    learns at x (1 - (n - 512) / T). A run resumed from a checkpoint continues the same
    line; checkpoints come at rollout starts (after the update), once a rollout at most
    although checkpoint_every() is 205 steps."""
    config = TrainConfig.from_dict(lr_config(2048))
    assert config.checkpoint_every() == 205
    straight, resumed = tmp_path / "straight", tmp_path / "resumed"
    train(config, straight, progress_bar=False)
    steps = sorted(int(c.stem.split("_")[2]) for c in (straight / "checkpoints").glob("*.zip"))
    assert steps == [512, 1024, 1536, 2048]
    middle = find_checkpoint(straight / "checkpoints" / "rl_model_1024_steps.zip")
    train(config, resumed, resume=middle.model, progress_bar=False)
    for n in steps:
        expected = 1e-3 * (1 - (n - 512) / 2048)
        assert rate(straight / "checkpoints" / f"rl_model_{n}_steps.zip") == pytest.approx(expected)
        if n > 1024:  # the resumed run's own (it keeps no copy of the earlier ones)
            assert rate(resumed / "checkpoints" / f"rl_model_{n}_steps.zip") == pytest.approx(
                expected
            )
    assert rate(straight / "model.zip") == rate(resumed / "model.zip") == pytest.approx(2.5e-4)
    # Resumed with more timesteps: the line now runs to 0 at the new total.
    longer = tmp_path / "longer"
    train(config, longer, timesteps=3072, resume=middle.model, progress_bar=False)
    assert rate(longer / "checkpoints" / "rl_model_1536_steps.zip") == pytest.approx(
        1e-3 * (1 - 1024 / 3072)
    )
    assert rate(longer / "model.zip") == pytest.approx(1e-3 * 512 / 3072)


def test_a_one_rollout_run_learns_at_the_schedules_start(tmp_path):
    """A smoke run of one rollout (as `--timesteps` of one rollout of a shipped config)
    learns at the full rate and clip range, and writes only its final checkpoint."""
    from stable_baselines3 import PPO

    out = tmp_path / "smoke"
    train(TrainConfig.from_dict(lr_config(4096)), out, timesteps=512, progress_bar=False)
    assert rate(out / "model.zip") == pytest.approx(1e-3)
    model = PPO.load(out / "model.zip", device="cpu")
    assert model.clip_range(model._current_progress_remaining) == pytest.approx(0.2)
    assert [c.name for c in (out / "checkpoints").glob("*.zip")] == ["rl_model_512_steps.zip"]


@pytest.mark.parametrize("vec_env", ["batched", "dummy"])
def test_v1_training_logs_lag_reward_terms_and_speed_clamp_share(tmp_path, vec_env):
    """On v1 `task/*` also holds the lag behind the plan [mm], each reward term and the
    share of steps at the drives' speed clamp, from the batched env as from single envs."""
    from tensorboard.backend.event_processing.event_accumulator import EventAccumulator

    from irb140_agents.training.telemetry import OPTIONAL_TAGS

    data = {
        **config_dict("PPO"),
        "env_id": "IRB140/CircleTracking-v1",
        "vec_env": vec_env,
        "timesteps": 1024,
    }
    data["eval"] = {**data["eval"], "freq": 10**6}
    out = tmp_path / vec_env
    train(TrainConfig.from_dict(data), out, progress_bar=False)
    (run,) = (out / "tb").iterdir()
    events = EventAccumulator(str(run))
    events.Reload()
    assert set(TASK_TAGS) | set(OPTIONAL_TAGS) <= set(events.Tags()["scalars"])

    def values(tag: str) -> np.ndarray:
        found = np.array([e.value for e in events.Scalars(tag)])
        assert len(found) == 2, tag  # one a rollout
        return found

    lag = values("task/lag_mm")  # orbital PD+ (v1's default base) does not hold the clock
    assert np.all(np.isfinite(lag)) and np.any(lag != 0)
    for term in ("reward_path", "reward_lag"):  # v1: 1 / (1 + error / scale) in (0, 1]
        assert np.all((values(f"task/{term}") > 0) & (values(f"task/{term}") <= 1)), term
    for term in ("reward_effort", "reward_gain_change", "reward_termination"):
        assert np.all(values(f"task/{term}") <= 0), term
    assert np.all((values("task/speed_saturation") >= 0) & (values("task/speed_saturation") <= 1))
