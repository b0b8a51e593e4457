"""Runs end whole or not at all (issue 25, items 3-4): a run that fails after training
keeps its previous bundle whole; `--resume` skips a truncated checkpoint; a refused
train or resume leaves the file system as it found it."""

import hashlib
import json
import re
import shutil
import zipfile
from pathlib import Path

import pytest
import yaml

pytest.importorskip("stable_baselines3")

from irb140_agents.training.config import TrainConfig  # noqa: E402
from irb140_agents.training.train import CheckpointSkipped, find_checkpoint, train  # noqa: E402
from irb140_env.cli import main  # noqa: E402
from irb140_env.files import is_temp_file  # noqa: E402

# 2 envs x 64 steps a rollout, an evaluation every 128 steps.
TINY = {
    "algorithm": "PPO",
    "env_kwargs": {"action_mode": "gains", "randomization": "paper", "laps": 1},
    "n_envs": 2,
    "vec_env": "dummy",
    "timesteps": 256,
    "seed": 1,
    "eval": {"episodes": 1, "seed": 10_000, "freq": 128, "laps": 1},
    "checkpoint_freq": 128,
    "hyperparameters": {"n_steps": 64, "batch_size": 64, "n_epochs": 1},
    "policy_kwargs": {"net_arch": [8]},
}
BUNDLE = ("model.zip", "vecnormalize.pkl", "summary.json", "learning_curve.png", "agent.zip")


def _config_file(folder: Path, **changes) -> Path:
    path = folder / f"tiny_{len(list(folder.glob('tiny_*.yaml')))}.yaml"
    path.write_text(yaml.safe_dump({**TINY, **changes}))
    return path


def _snapshot(folder: Path) -> dict[str, tuple]:
    """Every entry under `folder`: its content's hash and mtime (a rewrite shows)."""
    entries = {}
    for path in sorted(folder.rglob("*")):
        key = str(path.relative_to(folder))
        if path.is_dir():
            entries[key] = ("dir",)
        else:
            digest = hashlib.sha256(path.read_bytes()).hexdigest()
            entries[key] = (digest, path.stat().st_mtime_ns)
    return entries


def _cli(argv, capsys) -> tuple[int, list[str]]:
    try:
        code = main([*argv, "--no-progress"])
    except SystemExit as exit_:  # argparse's errors
        code = exit_.code
    return code, capsys.readouterr().err.strip().splitlines()


@pytest.fixture(scope="module")
def finished(tmp_path_factory) -> Path:
    """A complete run of 256 steps (a checkpoint every 26: 10 % of the run)."""
    out = tmp_path_factory.mktemp("whole") / "run"
    train(TrainConfig.from_dict(dict(TINY)), out, progress_bar=False)
    return out


def _copy(run: Path, tmp_path: Path) -> Path:
    out = tmp_path / "run"
    shutil.copytree(run, out)
    return out


def _temp_entries(folder: Path) -> list[Path]:
    return [p for p in folder.rglob("*") if is_temp_file(p)]


# ------------------------------------------------------------- 3. runs end whole
def test_a_run_failing_after_training_keeps_its_previous_bundle_whole(finished, tmp_path):
    out = _copy(finished, tmp_path)
    before = {name: (out / name).read_bytes() for name in BUNDLE}
    monitor = sorted((out / "monitor").glob("*.monitor.csv"))[0]
    good = monitor.read_bytes()

    def damage_the_monitor(row):  # after the final evaluation, before the bundle
        if row["timesteps"] >= 512:
            monitor.write_bytes(b"not a monitor file\n")

    config = TrainConfig.from_dict(dict(TINY))
    with pytest.raises(ValueError, match="monitor") as error:
        train(config, out, timesteps=512, resume=out, on_evaluation=damage_the_monitor)
    assert f"--resume {out}" in str(error.value)
    # The previous bundle, whole: model, statistics, summary and agent.zip of 256 steps.
    assert {name: (out / name).read_bytes() for name in BUNDLE} == before
    assert json.loads((out / "summary.json").read_text())["timesteps"] == 256
    assert not _temp_entries(out)
    assert find_checkpoint(out).steps == 512  # training itself is kept
    # Repaired, the run finishes: a bundle of 512 steps, all of a piece.
    monitor.write_bytes(good)
    summary = train(config, out, timesteps=512, resume=out, progress_bar=False)
    assert summary["timesteps"] == 512
    with zipfile.ZipFile(out / "agent.zip") as bundle:
        assert json.loads(bundle.read("summary.json"))["timesteps"] == 512
        assert bundle.read("model.zip") == (out / "model.zip").read_bytes()
    assert not _temp_entries(out)


@pytest.mark.parametrize(
    "damaged", ["rl_model_256_steps.zip", "rl_model_vecnormalize_256_steps.pkl"]
)
def test_resume_skips_a_truncated_latest_checkpoint(finished, tmp_path, capsys, damaged):
    out = _copy(finished, tmp_path)
    (out / "summary.json").unlink()  # as if stopped in its final evaluation
    steps = sorted(
        int(p.name.split("_")[2]) for p in (out / "checkpoints").glob("rl_model_*_steps.zip")
    )
    file = out / "checkpoints" / damaged
    file.write_bytes(file.read_bytes()[: file.stat().st_size // 2])
    skipped = "skipped rl_model_256_steps.zip (truncated or damaged); resuming from "
    with pytest.warns(CheckpointSkipped, match=re.escape(skipped)):
        found = find_checkpoint(out)
    assert steps[-1] == 256 and found.steps == steps[-2]  # the newest complete one
    code, err = _cli(["train", "--resume", str(out)], capsys)
    assert code == 0, err
    assert [line for line in err if "skipped" in line] == [
        f"irb140 train: warning: {out / 'checkpoints'}: {skipped}{found.model.name}"
    ]
    summary = json.loads((out / "summary.json").read_text())
    assert summary["resumed_from"]["timesteps"] == found.steps and summary["timesteps"] >= 256


def test_only_truncated_checkpoints_are_refused_in_one_line(tmp_path):
    folder = tmp_path / "checkpoints"
    folder.mkdir()
    for steps in (128, 256):
        (folder / f"rl_model_{steps}_steps.zip").write_bytes(b"PK\x03\x04 cut")
        (folder / f"rl_model_vecnormalize_{steps}_steps.pkl").write_bytes(b"\x80")
    import warnings

    with warnings.catch_warnings():
        warnings.simplefilter("error")  # the refusal is the one line, no warning before it
        with pytest.raises(ValueError, match="no complete checkpoint .*truncated or damaged"):
            find_checkpoint(tmp_path)


# --------------------------------------------------------- 4. refusals leave nothing
def test_a_train_refused_by_its_config_creates_nothing(tmp_path, capsys):
    out = tmp_path / "deeper" / "run"
    bad = _config_file(tmp_path, env_kwargs={**TINY["env_kwargs"], "laps": -1})
    code, err = _cli(["train", "--config", str(bad), "--out", str(out)], capsys)
    assert code == 2 and len(err) == 1 and "laps" in err[0], err
    assert not (tmp_path / "deeper").exists()
    # The corrected command is not refused with "already holds a run".
    code, err = _cli(["train", "--config", str(_config_file(tmp_path)), "--out", str(out)], capsys)
    assert code == 0, err
    assert (out / "agent.zip").is_file()


def test_a_refused_overwrite_keeps_the_run(finished, tmp_path, capsys):
    out = _copy(finished, tmp_path)
    before = _snapshot(out)
    bad = _config_file(tmp_path, env_kwargs={**TINY["env_kwargs"], "laps": -1})
    code, err = _cli(["train", "--config", str(bad), "--out", str(out), "--overwrite"], capsys)
    assert code == 2 and len(err) == 1, err
    assert _snapshot(out) == before


def test_a_refused_resume_changes_nothing(finished, tmp_path, capsys):
    out = _copy(finished, tmp_path)
    (out / "config.yaml").unlink()  # so that the spaces are what refuses
    before = _snapshot(out)
    other = _config_file(tmp_path, env_kwargs={**TINY["env_kwargs"], "action_mode": "residual"})
    code, err = _cli(["train", "--config", str(other), "--resume", str(out)], capsys)
    assert code == 2 and len(err) == 1 and "action space has shape" in err[0], err
    assert _snapshot(out) == before  # monitor files not renamed, no config.yaml written


def test_leftover_temp_files_do_not_block_overwrite(finished, tmp_path, capsys):
    out = _copy(finished, tmp_path)
    (out / ".summary.json.0123abcd.tmp").write_text("{")
    (out / "checkpoints" / ".rl_model_256_steps.zip.tmp").write_bytes(b"PK")
    code, err = _cli(
        ["train", "--config", str(_config_file(tmp_path)), "--out", str(out), "--overwrite"],
        capsys,
    )
    assert code == 0, err
    assert not _temp_entries(out)


def test_a_seed_beyond_32_bits_is_refused_in_one_line(tmp_path, capsys):
    config = str(_config_file(tmp_path))
    out = tmp_path / "run"
    code, err = _cli(
        ["train", "--config", config, "--out", str(out), "--seed", "4294967296"], capsys
    )
    assert code == 2 and len(err) == 1 and "--seed" in err[0] and "4294967295" in err[0], err
    with pytest.raises(ValueError, match="seed must be an integer in \\[0, 4294967295\\]"):
        train(TrainConfig.from_dict(dict(TINY)), out, seed=2**32)
    with pytest.raises(ValueError, match="seed"):
        TrainConfig.from_dict({**TINY, "seed": 2**32})
    assert not out.exists()


def test_a_full_disk_inside_sb3_names_the_run_folder(tmp_path, capsys, monkeypatch):
    """A write that fails without a file name (SB3's monitor or TensorBoard's event file
    on a full disk) is reported as one line naming the run folder and how to go on."""
    import errno

    import irb140_agents.training.train

    def full_disk(*args, **kwargs):
        raise OSError(errno.ENOSPC, "No space left on device")

    monkeypatch.setattr(irb140_agents.training.train, "train", full_disk)
    out = tmp_path / "run"
    code, err = _cli(["train", "--config", str(_config_file(tmp_path)), "--out", str(out)], capsys)
    assert code == 2 and len(err) == 1
    assert err[0].startswith(f"irb140 train: error: cannot write into the run folder {out}")
    assert "No space left on device" in err[0] and "--resume" in err[0]
