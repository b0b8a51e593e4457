"""Ctrl-C (SIGINT) or SIGTERM at a random moment of `irb140 train`: the process exits 130
with one line; whenever it got far enough to have a run, a complete checkpoint exists,
`--resume` finishes the run, and the learning-curve history (monitor files, evaluation
rows) is complete across the interrupt.

The default suite interrupts one run at a fixed moment (after two rounds of training
episodes) and resumes it; `pytest -m slow` runs 8 trials at random moments, start-up
included."""

import csv
import json
import random
import signal
import subprocess
import sys
import time
from pathlib import Path

import pytest
import yaml

pytest.importorskip("stable_baselines3")

from stable_baselines3.common.monitor import load_results  # noqa: E402

from irb140_agents.training.train import find_checkpoint  # noqa: E402

IRB140 = Path(sys.executable).with_name("irb140")
TIMESTEPS = 2000
FREQ = 500
N_ENVS = 2
EPISODE_STEPS = 213  # one lap of the planned period at the 4 ms control step

TINY = {
    "algorithm": "PPO",
    "env_kwargs": {"action_mode": "gains", "randomization": "paper", "laps": 1},
    "n_envs": N_ENVS,
    "vec_env": "dummy",
    "timesteps": TIMESTEPS,
    "seed": 1,
    "eval": {"episodes": 1, "seed": 10_000, "freq": FREQ, "laps": 1},
    "hyperparameters": {"n_steps": 64, "batch_size": 64, "n_epochs": 1},
    "policy_kwargs": {"net_arch": [8]},
}


STARTUP_LINES = ("irb140 train: interrupted", "irb140 train: terminated")
"""What the console script prints for SIGINT / SIGTERM while the CLI loads."""


def _train(args, **kwargs):
    return subprocess.run(
        [str(IRB140), "train", *args, "--no-progress"],
        capture_output=True,
        text=True,
        timeout=300,
        **kwargs,
    )


def _monitor_rows(folder: Path) -> dict[str, list[str]]:
    return {f.name: f.read_text().splitlines() for f in sorted(folder.glob("*.monitor.csv"))}


@pytest.fixture(scope="module")
def tiny_config(tmp_path_factory) -> Path:
    if not IRB140.is_file():
        pytest.skip("the irb140 console script is not installed beside this Python")
    path = tmp_path_factory.mktemp("interrupt") / "tiny.yaml"
    path.write_text(yaml.safe_dump(TINY))
    return path


@pytest.fixture(scope="module")
def run_s(tiny_config) -> float:
    """The time of a whole run from its start (config.yaml written) to its end, to spread
    the random signals over it whatever the interpreter's start-up costs on a loaded
    machine."""
    out = tiny_config.parent / "reference"
    process = _start(tiny_config, out)
    started = _wait_for_start(process, out)
    assert process.wait(timeout=300) == 0
    return time.perf_counter() - started


def _start(config: Path, out: Path) -> subprocess.Popen:
    return subprocess.Popen(
        [str(IRB140), "train", "--config", str(config), "--out", str(out), "--no-progress"],
        stdout=subprocess.DEVNULL,
        stderr=subprocess.PIPE,
        text=True,
    )


def _wait_for_start(process: subprocess.Popen, out: Path) -> float:
    while not (out / "config.yaml").is_file() and process.poll() is None:
        time.sleep(0.01)
    return time.perf_counter()


def _finished_steps(out: Path) -> int:
    """Env steps of the training episodes finished so far (SB3's Monitor flushes a row
    at every episode end)."""
    steps = 0
    for file in (out / "monitor").glob("*.monitor.csv"):
        for row in file.read_text().splitlines()[2:]:
            parts = row.split(",")
            if len(parts) >= 2 and parts[1].isdigit():
                steps += int(parts[1])
    return steps


def _trial(config: Path, out: Path, delay_s: float, signum: int, after_steps: int | None) -> str:
    """Signal `delay_s` after launching, or, with `after_steps`, `delay_s` after the
    training episodes have reached that many steps: a moment of the run whatever the
    machine's load (a fixed delay lands before or after the run when the load changes)."""
    process = _start(config, out)
    if after_steps is not None:
        _wait_for_start(process, out)
        while _finished_steps(out) < after_steps and process.poll() is None:
            time.sleep(0.01)
    time.sleep(delay_s)
    process.send_signal(signum)
    _, stderr = process.communicate(timeout=300)
    if process.returncode == 0:
        return "finished before the signal"
    lines = stderr.strip().splitlines()
    # A signal in the interpreter's first ~30 ms, before the console script has installed
    # its handling, can only kill it: then nothing may have been written.
    if process.returncode == -signum:
        written = sorted(p.name for p in out.iterdir()) if out.is_dir() else []
        assert not written, (process.returncode, stderr, written)
        return "killed during start-up"
    assert process.returncode == 130, stderr
    assert len(lines) == 1 and ("interrupted" in lines[0] or "terminated" in lines[0]), stderr
    try:
        checkpoint = find_checkpoint(out)
    except ValueError:
        # Before `irb140 train` had a run: while the CLI loaded (`irb140 train:
        # interrupted`) or while the run was being set up ("... nothing saved").
        assert "nothing saved" in lines[0] or lines[0] in STARTUP_LINES, stderr
        assert not out.exists() or not any(out.iterdir())
        return "interrupted before the run existed"
    assert f"continue with --resume {out}" in lines[0]
    assert f"saved to {checkpoint.model}" in lines[0]
    assert f"interrupted at {checkpoint.steps} steps" in lines[0]

    before = _monitor_rows(out / "monitor")
    resumed = _train(["--resume", str(out)])
    assert resumed.returncode == 0, resumed.stderr
    after = _monitor_rows(out / "monitor")
    # Every episode that finished before the interrupt is still there, verbatim (the
    # interrupted run's files are kept as <i>.1.monitor.csv) ...
    assert before and set(before) == {f"{i}.monitor.csv" for i in range(N_ENVS)}
    for name, rows in before.items():
        assert after[name.replace(".monitor.csv", ".1.monitor.csv")] == rows, name
    # ... and the history covers the whole run: only the episodes in progress at the
    # interrupt and at the end (one per env each) are missing.
    episodes = load_results(str(out / "monitor"))
    total = json.loads((out / "summary.json").read_text())["timesteps"]
    assert total >= TIMESTEPS
    missing = total - int(episodes["l"].sum())
    assert 0 <= missing <= 2 * N_ENVS * EPISODE_STEPS, missing
    # One evaluation row per FREQ steps across the interrupt, and the final one.
    with (out / "evaluations.csv").open() as f:
        steps = [float(r["timesteps"]) for r in csv.DictReader(f)]
    assert steps == sorted(steps) and steps[-1] == total
    for k in range(1, TIMESTEPS // FREQ + 1):
        assert any(k * FREQ <= s < (k + 1) * FREQ for s in steps), (k, steps)
    return "interrupted and resumed"


def _run_trials(config: Path, run_s: float, tmp_path: Path, trials: int) -> list[str]:
    rng = random.Random(14)
    outcomes = []
    for index in range(trials):
        signum = signal.SIGTERM if index % 4 == 3 else signal.SIGINT
        # Every fifth trial: a moment of the start-up (imports, config); else of the run.
        early = index % 5 == 4
        if early:
            delay, after_steps = rng.uniform(0.05, 2.0), None
        else:  # anywhere in the run: after 0-4 rounds of episodes, plus up to 1/4 round
            delay = rng.uniform(0.0, 0.25 * run_s * EPISODE_STEPS * N_ENVS / TIMESTEPS)
            after_steps = EPISODE_STEPS * N_ENVS * rng.randrange(0, 5)
        trial = _trial(config, tmp_path / f"trial{index}", delay, signum, after_steps)
        outcomes.append(trial)
    print({o: outcomes.count(o) for o in set(outcomes)})
    assert outcomes.count("interrupted and resumed") >= (trials + 1) // 2, outcomes
    return outcomes


def test_interrupt_mid_run_then_resume_keeps_the_whole_history(tiny_config, tmp_path):
    after_steps = 2 * EPISODE_STEPS * N_ENVS  # two rounds of episodes: past the first
    outcome = _trial(tiny_config, tmp_path / "mid_run", 0.0, signal.SIGINT, after_steps)
    assert outcome == "interrupted and resumed"


@pytest.mark.slow
def test_interrupt_then_resume_at_random_moments(tiny_config, run_s, tmp_path):
    """8 trials (~40 s each on a loaded 2-core machine): SIGTERM in trials 3 and 7, the
    start-up in trial 4, else SIGINT mid-run; the QA script adds its own random moments."""
    _run_trials(tiny_config, run_s, tmp_path, 8)


def test_a_second_signal_stops_at_once(tiny_config, tmp_path):
    """Two Ctrl-C during training: one line, exit 130, and the latest checkpoint that
    resuming would pick is complete (its statistics beside it, a loadable model)."""
    from stable_baselines3 import PPO

    out = tmp_path / "twice"
    process = _start(tiny_config, out)
    deadline = time.monotonic() + 120
    while not list((out / "checkpoints").glob("rl_model_*_steps.zip")):
        assert time.monotonic() < deadline and process.poll() is None
        time.sleep(0.05)
    process.send_signal(signal.SIGINT)
    time.sleep(0.05)
    process.send_signal(signal.SIGINT)
    _, stderr = process.communicate(timeout=300)
    assert process.returncode == 130, stderr
    assert len(stderr.strip().splitlines()) == 1, stderr
    checkpoint = find_checkpoint(out)
    assert checkpoint.vecnormalize.is_file()
    assert PPO.load(checkpoint.model, device="cpu").num_timesteps == checkpoint.steps


@pytest.mark.parametrize(
    "signum, what", [(signal.SIGINT, "interrupted"), (signal.SIGTERM, "terminated")]
)
def test_a_signal_before_training_names_itself_in_words(signum, what, monkeypatch, capsys):
    """The CLI turns a signal that arrives while `train` still loads torch or its config
    into `Interrupted`, whose text is the signal's name: the line must say what happened
    ("irb140 train: SIGINT" was the line once the start-up got fast enough for the
    random-moments trials to land there)."""
    from irb140_agents.cli import commands
    from irb140_env.cli import Interrupted

    def interrupted(args):
        raise Interrupted(signum)

    monkeypatch.setattr(commands, "_train_or_raise", interrupted)
    monkeypatch.setattr(commands, "_ignore_signals", lambda: None)
    assert commands._train(None) == 130
    assert (
        capsys.readouterr().err == f"irb140 train: {what} before training started; nothing saved\n"
    )
