"""`irb140 sweep` under Ray's faults (issue 25, item 4): a Ray that does not start, a
damaged or deleted Tune experiment state (before `--resume` or in the middle of a sweep),
damaged trial checkpoints and a damaged sweep.json each end in one line saying what to
do, or recover without training a finished trial again; no Ray process is left behind
and no result is lost or mixed."""

import json
import os
import re
import subprocess
import sys
import time
from pathlib import Path

import pytest
import yaml

pytest.importorskip("ray.tune")
pytest.importorskip("stable_baselines3")

from test_sweep import _stamp, search_sweep, tiny_sweep  # noqa: E402

from irb140_agents.sweeps import trial as sweep_trial  # noqa: E402
from irb140_agents.sweeps.config import load_sweep  # noqa: E402
from irb140_agents.sweeps.sweep import connect, run_sweep, run_trial  # noqa: E402
from irb140_env.cli import main  # noqa: E402


def _alive(pid: int) -> bool:
    try:
        state = Path(f"/proc/{pid}/stat").read_text().rpartition(")")[2].split()[0]
    except OSError:
        return False
    return state != "Z"


def ray_processes_of(driver: int) -> list[str]:
    """The live processes of the Ray sessions that the process `driver` started (their
    command lines name the session folder, `session_<time>_<driver pid>`), orphans
    included: Ray's agents outlive a killed raylet as children of init."""
    pattern = re.compile(rf"session_[0-9_-]+_{driver}\b")
    found = []
    for cmdline in Path("/proc").glob("[0-9]*/cmdline"):
        try:
            text = cmdline.read_bytes().replace(b"\0", b" ").decode(errors="replace")
        except OSError:
            continue
        if pattern.search(text) and _alive(int(cmdline.parent.name)):
            found.append(f"{cmdline.parent.name} {text[:80]}")
    return found


def _no_ray_left(driver: int, grace_s: float = 15.0) -> list[str]:
    deadline = time.monotonic() + grace_s
    while (left := ray_processes_of(driver)) and time.monotonic() < deadline:
        time.sleep(0.5)
    return left


def _one_line(capsys) -> str:
    err = capsys.readouterr().err
    assert "Traceback" not in err and len(err.strip().splitlines()) == 1, err
    return err


# --- Ray does not start ---------------------------------------------------------------


def test_a_ray_start_that_times_out_is_one_line_and_leaves_no_process(
    tmp_path, monkeypatch, capsys
):
    """Ray's own "node timed out during startup" is a bare Exception raised after it
    started its GCS: the command says what to do in one line (exit 2), the processes
    the start made are ended, and the sweep folder is not created."""
    import ray

    started = []

    def init_that_times_out(*args, **kwargs):
        # A stand-in for the GCS and raylet that Ray starts before it gives up, and a
        # process of someone else's that the clean-up must leave alone.
        sleep = "import time; time.sleep(60)"
        started.append(subprocess.Popen([sys.executable, "-c", sleep, "ray::gcs_server"]))
        started.append(subprocess.Popen([sys.executable, "-c", sleep, "not-ours"]))
        raise Exception(
            "The current node timed out during startup. This could happen because some "
            "of the raylet failed to startup or the GCS has become overloaded."
        )

    monkeypatch.setattr(ray, "init", init_that_times_out)
    out = tmp_path / "sweep"
    argv = ["sweep", "--config", "sweep_smoke", "--out", str(out), "--quiet"]
    assert main(argv) == 2
    err = _one_line(capsys)
    assert "timed out during startup" in err and "retry" in err and "--address" in err
    ray_child, other = started
    assert ray_child.wait(timeout=10) is not None, "a process the failed start made is alive"
    assert other.poll() is None, "the clean-up ended a process that is not Ray's"
    other.kill()
    other.wait()
    assert not out.exists(), "a sweep that never started left a folder"


@pytest.mark.slow  # Ray waits 30 s for its raylet before it gives up
def test_the_real_startup_timeout_leaves_no_ray_process(tmp_path):
    """Ray's startup timeout itself (its raylet never registers: `get_node` fails), in a
    fresh interpreter: one line, exit 2, and not one of the processes Ray started (GCS,
    raylet, agents) outlives the failed start."""
    script = f"""
import os, sys
import ray._private.services as services
def fail(*args, **kwargs):
    raise RuntimeError("node info not available")
services.get_node = fail
from irb140_agents.sweeps.ray_connect import _child_pids
from irb140_env.cli import main
rc = main(["sweep", "--config", "sweep_smoke", "--out", {str(tmp_path / "s")!r}, "--quiet"])
print("LEFT", sorted(_child_pids()))
sys.exit(rc)
"""
    child = subprocess.Popen(
        [sys.executable, "-c", script], stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True
    )
    stdout, stderr = child.communicate(timeout=300)
    assert child.returncode == 2, stderr[-3000:]
    assert "Traceback" not in stderr
    assert "timed out during startup" in stderr.strip().splitlines()[-1]
    assert "LEFT []" in stdout, stdout
    assert not _no_ray_left(child.pid), "Ray processes outlived the failed start"


@pytest.mark.parametrize(
    "address", ["127.0.0.1:" + "9" * 30, "127.0.0.1:0", "127.0.0.1:65536", "host:²"]
)
def test_a_port_out_of_range_is_one_line(address, tmp_path, capsys):
    out = tmp_path / "sweep"
    argv = ["sweep", "--config", "sweep_smoke", "--out", str(out), "--address", address]
    assert main(argv) == 2
    assert "1..65535" in _one_line(capsys)
    assert not out.exists()


# --- damaged sweep.json, lost state of a search ---------------------------------------


@pytest.mark.parametrize("text", ["[]", "{garbage", "", '{"name": 1}', "null"])
def test_a_damaged_sweep_json_is_named_and_nothing_changes(text, tmp_path, capsys):
    out = tmp_path / "sweep"
    (out / "trials").mkdir(parents=True)
    (out / "sweep.json").write_text(text)
    argv = ["sweep", "--config", "sweep_smoke", "--out", str(out), "--resume", "--quiet"]
    assert main(argv) == 2
    err = _one_line(capsys)
    assert f"{out / 'sweep.json'} is damaged" in err and "another --out" in err
    assert sorted(p.name for p in out.iterdir()) == ["sweep.json", "trials"]
    assert (out / "sweep.json").read_text() == text


def test_a_search_whose_tune_state_is_lost_is_refused_before_ray_starts(
    tmp_path, monkeypatch, capsys
):
    """Optuna's proposals live only in Tune's state: without it a search cannot continue
    (a fresh one would propose other configurations and orphan the trained trials)."""
    import ray

    monkeypatch.setattr(ray, "init", lambda *a, **k: pytest.fail("Ray started"))
    path = search_sweep(tmp_path)
    out = tmp_path / "sweep"
    (out / "trials" / "s1234abcd_seed0_00000").mkdir(parents=True)
    (out / "sweep.json").write_text(json.dumps(load_sweep(path).to_dict()))
    argv = ["sweep", "--config", str(path), "--out", str(out), "--resume", "--quiet"]
    for damage in ("missing", "truncated"):
        if damage == "truncated":
            (out / "tune").mkdir()
            (out / "tune" / "tuner.pkl").write_bytes(b"\x80\x05garbage")
        before = sorted(str(p.relative_to(out)) for p in out.rglob("*"))
        assert main(argv) == 2
        err = _one_line(capsys)
        assert "a search cannot continue" in err and "another --out" in err, err
        assert sorted(str(p.relative_to(out)) for p in out.rglob("*")) == before


# --- grids: a lost or damaged state is rebuilt from the trial folders -----------------


@pytest.fixture(scope="module")
def ray_local():
    import ray

    connect(None)
    yield
    ray.shutdown()


def _damage_state(experiment: Path, how: str) -> None:
    if how == "deleted":
        import shutil

        shutil.rmtree(experiment)
    elif how == "truncated state":
        (state,) = experiment.glob("experiment_state-*.json")
        state.write_bytes(state.read_bytes()[:300])
    elif how == "empty tuner.pkl":
        (experiment / "tuner.pkl").write_bytes(b"")
    elif how == "garbled generator":
        for state in experiment.glob("basic-variant-state-*.json"):
            state.write_text("{")


def _key(folder: Path) -> str:
    """`c0_seed0` of a trial folder `c0_seed0_<experiment>_<n>` (the trial id changes
    when the experiment is rebuilt)."""
    return folder.name.rsplit("_", 2)[0]


def _results(run) -> dict:
    return {
        (t.config_id, t.seed): (t.status, t.metric, t.timesteps, len(t.curve)) for t in run.trials
    }


@pytest.mark.slow  # a sweep and several resumes: > 30 s (scripts/qa.py runs one in CI)
def test_a_grid_with_a_lost_or_damaged_tune_state_resumes_from_its_trial_folders(
    tmp_path, ray_local, capsys
):
    """Tune itself restarts every trial on a damaged experiment state (and a fresh Tuner
    would when tune/ is gone), orphaning the trained folders. Instead: one line saying
    the state is rebuilt, the damaged one kept aside, every trial takes over its folder;
    the finished trials are reported again with the same metric and curve, not
    trained again, and no folder is orphaned."""
    spec = load_sweep(tiny_sweep(tmp_path, seeds=2, cpu=1.0))
    out = tmp_path / "sweep"
    first = run_sweep(spec, out, verbose=0)
    assert len(first.finished) == 2
    expected = _results(first)
    stamps = {_key(p): _stamp(p) for p in (out / "trials").iterdir()}
    capsys.readouterr()
    for n, how in enumerate(
        ("deleted", "truncated state", "empty tuner.pkl", "garbled generator"), start=1
    ):
        _damage_state(out / "tune", how)
        run = run_sweep(spec, out, resume=True, verbose=0)
        err = capsys.readouterr().err
        assert "rebuilding the sweep" in err and len(err.strip().splitlines()) == 1, (how, err)
        assert _results(run) == expected, how
        folders = sorted((out / "trials").iterdir())
        assert len(folders) == 2, (how, folders)  # none orphaned
        assert {t.folder for t in run.trials} == {str(f) for f in folders}
        for folder in folders:
            assert _stamp(folder) == stamps[_key(folder)], f"{how}: {folder.name} trained again"
        if how != "deleted":
            assert (out / f"tune.damaged-{n - 1}").is_dir(), how
    # And the rebuilt state is a normal one: the next --resume restores it quietly.
    run = run_sweep(spec, out, resume=True, verbose=0)
    assert "rebuilding" not in capsys.readouterr().err and _results(run) == expected
    report = json.loads((out / "sweep.json").read_text())
    assert report == json.loads(json.dumps(spec.to_dict()))


@pytest.mark.slow  # a sweep and several resumes: > 30 s (scripts/qa.py runs one in CI)
def test_tune_deleted_mid_sweep_then_resume_keeps_every_result(tmp_path, ray_local, capsys):
    """tune/ deleted while the first of 2 sequential trials trains: the sweep still
    finishes with both results, and a later --resume (Tune's tuner.pkl is gone with the
    folder) rebuilds instead of training both trials again."""
    marker = tmp_path / "deleted"
    out = tmp_path / "sweep"

    def deleting(config, context):
        import shutil

        if not marker.exists():
            marker.touch()
            shutil.rmtree(Path(context.out) / "tune", ignore_errors=True)
        run_trial(config, context)

    spec = load_sweep(tiny_sweep(tmp_path, seeds=2, cpu=2.0))  # one trial at a time
    run = run_sweep(spec, out, verbose=0, trainable=deleting)
    assert marker.exists() and len(run.finished) == 2
    expected = _results(run)
    stamps = {_key(p): _stamp(p) for p in (out / "trials").iterdir()}
    capsys.readouterr()
    run = run_sweep(spec, out, resume=True, verbose=0)
    assert _results(run) == expected
    folders = list((out / "trials").iterdir())
    assert len(folders) == 2
    assert {_key(p): _stamp(p) for p in folders} == stamps, "a finished trial was trained again"


@pytest.mark.slow  # a Ray sweep with a fault and a resume (90-140 s on 2 cores)
def test_damaged_trial_checkpoints_and_results_fall_back_to_a_complete_checkpoint(
    tmp_path, ray_local
):
    """A trial that failed at its final evaluation (before its bundle), whose newest
    checkpoint is then truncated and whose summary is garbled: --resume continues it from
    its newest complete checkpoint to the full budget (one result per step); with every
    checkpoint truncated, it trains afresh in its emptied folder."""
    marker = tmp_path / "failed_once"

    def failing_once(config, context):
        import irb140_agents.training.train

        real_train = irb140_agents.training.train.train

        def train(*args, on_evaluation, **kwargs):
            def report(row):
                on_evaluation(row)
                if not marker.exists() and row["timesteps"] >= 1536:
                    marker.touch()
                    raise RuntimeError("injected failure at the final evaluation")

            return real_train(*args, on_evaluation=report, **kwargs)

        irb140_agents.training.train.train = train
        try:
            run_trial(config, context)
        finally:
            irb140_agents.training.train.train = real_train

    spec = load_sweep(tiny_sweep(tmp_path, seeds=1, max_failures=0))
    out = tmp_path / "sweep"
    run = run_sweep(spec, out, verbose=0, trainable=failing_once)
    assert [t.status for t in run.trials] == ["ERROR"]
    (folder,) = (out / "trials").iterdir()
    checkpoints = sorted(
        folder.glob("checkpoints/rl_model_*_steps.zip"), key=lambda p: int(p.stem.split("_")[2])
    )
    assert len(checkpoints) >= 2, checkpoints
    newest = checkpoints[-1]
    newest.write_bytes(newest.read_bytes()[:500])
    (folder / "summary.json").write_text("{trunc")
    # The same trainable (Tune restores only its own); the failure is not injected again.
    run = run_sweep(spec, out, resume=True, verbose=0, trainable=failing_once)
    (trial,) = run.trials
    assert trial.status == "TERMINATED" and trial.timesteps >= 1536
    steps = [s for s, _ in trial.curve]
    assert steps == sorted(set(steps)) and steps[-1] >= 1536
    rows = [json.loads(line) for line in next((out / "tune").glob("c0_*/result.json")).open()]
    assert 0 < rows[-1]["resumed_from_timesteps"] < int(newest.stem.split("_")[2])
    assert (folder / "agent.zip").is_file()


def test_the_folder_of_another_config_is_not_taken_over(tmp_path):
    """Rebuilding takes over only a folder trained with the trial's own config."""
    from irb140_agents.training.config import TrainConfig

    spec = load_sweep(tiny_sweep(tmp_path, seeds=1))
    trials = tmp_path / "trials"
    old = trials / "c0_seed0_aaaaa_00000"
    old.mkdir(parents=True)
    other = spec.train_config({"hyperparameters.learning_rate": 0.5}).to_dict()
    (old / "config.yaml").write_text(yaml.safe_dump(other))
    config = TrainConfig.from_dict(spec.base)
    new = trials / "c0_seed0_bbbbb_00000"
    assert not sweep_trial._adopt_folder(new, "c0", 0, config)
    assert old.is_dir() and not new.exists()
    (old / "config.yaml").write_text(yaml.safe_dump(config.to_dict()))
    assert sweep_trial._adopt_folder(new, "c0", 0, config)
    assert new.is_dir() and not old.exists()
    assert not sweep_trial._adopt_folder(trials / "c0_seed100_ccccc_00000", "c0", 100, config)


@pytest.mark.slow  # a one-trial sweep in a fresh interpreter (~40 s)
def test_no_ray_process_outlives_a_sweep_command(tmp_path):
    """After an `irb140 sweep` that was refused or finished, none of Ray's processes of
    that command remain (they are the command's children: checked by parent id)."""
    out = tmp_path / "s"
    script = f"""
import sys
from irb140_agents.sweeps.ray_connect import _child_pids
from irb140_env.cli import main
rc = main(["sweep", "--config", {str(tiny_sweep(tmp_path, seeds=1))!r}, "--out", {str(out)!r},
           "--quiet", "--timesteps", "256"])
time_left = __import__("time").monotonic() + 20
while _child_pids() and __import__("time").monotonic() < time_left:
    __import__("time").sleep(0.5)
print("LEFT", sorted(_child_pids()))
sys.exit(rc)
"""
    env = {**os.environ, "PYTHONPATH": str(Path(__file__).resolve().parents[1])}
    start = time.monotonic()
    child = subprocess.Popen(
        [sys.executable, "-c", script],
        stdout=subprocess.PIPE,
        stderr=subprocess.PIPE,
        text=True,
        env=env,
    )
    stdout, stderr = child.communicate(timeout=600)
    assert child.returncode == 0, stderr[-3000:]
    assert "LEFT []" in stdout, stdout
    assert not _no_ray_left(child.pid), "Ray processes outlived the sweep"
    print(f"one-trial sweep in a subprocess: {time.monotonic() - start:.0f} s")
