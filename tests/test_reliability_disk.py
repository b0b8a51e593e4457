"""A sweep on a full disk (issue 25): ENOSPC inside a trial (the project's writes or a
library's), in Tune's own writes, or cutting Tune's state short ends in one line naming
the sweep folder (exit 2), Ray's traceback kept off stderr; a state cut short is set
aside (`tune.damaged-N`) so that `--resume` rebuilds rather than trips on it; the
previous report is kept. scripts/qa.py runs the real thing on a small tmpfs."""

from __future__ import annotations

import errno
import json
import logging
import os
import pickle
import sys

import pytest

pytest.importorskip("ray.tune")
pytest.importorskip("stable_baselines3")

from test_sweep import tiny_sweep  # noqa: E402

from irb140_agents.sweeps import disk as sweep_disk  # noqa: E402
from irb140_agents.sweeps import state as sweep_state  # noqa: E402
from irb140_agents.sweeps import sweep  # noqa: E402
from irb140_agents.sweeps.config import load_sweep  # noqa: E402
from irb140_env.cli import main  # noqa: E402
from irb140_env.files import WriteError  # noqa: E402

FULL = os.strerror(errno.ENOSPC)


def _full_disk_error(kind: str) -> BaseException:
    if kind == "OSError":  # a library's write (SB3's monitor, TensorBoard): no file named
        return OSError(errno.ENOSPC, FULL)
    if kind == "WriteError":  # the project's atomic writes
        return WriteError("checkpoints/rl_model_32_steps.zip", errno.ENOSPC, FULL)
    # a cause that arrives only as text (as a Ray error that could not send it whole)
    return RuntimeError(f"training failed: [Errno 28] {FULL}")


@pytest.fixture(scope="module")
def ray_local():
    """One embedded Ray for the module (`run_sweep` reuses a running Ray)."""
    import ray

    sweep.connect(None)
    yield
    ray.shutdown()


@pytest.mark.parametrize("kind", ["OSError", "WriteError"])
def test_a_trial_on_a_full_disk_is_one_line_naming_the_sweep_folder(
    kind, tmp_path, monkeypatch, capsys, ray_local
):
    """The trial raises ENOSPC at once (max_failures 0): exit 2, one line on stderr that
    names the sweep folder, the full disk and how to continue; no Ray traceback; the
    previous --json report is untouched and Tune's state left is whole (or set aside)."""

    error = _full_disk_error(kind)  # captured by value: Ray's workers cannot import tests

    def on_a_full_disk(config, context):
        raise error

    monkeypatch.setattr(sweep, "run_trial", on_a_full_disk)
    previous = tmp_path / "sweep.json"
    previous.write_text('{"previous": true}\n')
    out = tmp_path / "sweep"
    config = tiny_sweep(tmp_path, seeds=1, max_failures=0)
    argv = ["sweep", "--config", str(config), "--out", str(out), "--json", str(previous)]
    assert main([*argv, "--quiet"]) == 2
    err = capsys.readouterr().err
    assert "Traceback" not in err and len(err.strip().splitlines()) == 1, err
    assert err.startswith(f"irb140 sweep: error: cannot write into the sweep folder {out}: ")
    assert FULL in err and "--resume" in err, err
    assert previous.read_text() == '{"previous": true}\n'
    assert json.loads((out / "sweep.json").read_text())["name"] == load_sweep(config).name
    if (out / "tune").exists():
        assert sweep_state._tune_state_problem(out / "tune") is None
        assert sweep_state._trial_files_problem(out / "tune") is None
    else:
        assert "set aside" in err and (out / "tune.damaged-1").is_dir()
    assert not (out / "results.json").exists()


@pytest.mark.parametrize("kind", ["OSError", "WriteError", "text"])
def test_a_full_disk_is_found_in_the_cause_chain(kind):
    cause = _full_disk_error(kind)

    class RayTaskErrorLike(Exception):  # ray.exceptions.RayTaskError keeps it in .cause
        def __init__(self, cause):
            super().__init__("ray::ImplicitFunc.train() failed")
            self.cause = cause

    try:
        try:
            raise cause
        except Exception as error:
            raise RuntimeError("Tune: trial failed") from RayTaskErrorLike(error)
    except RuntimeError as wrapped:
        found = sweep_disk._disk_full(wrapped)
    assert found is not None and found.errno == errno.ENOSPC
    text = sweep_disk._disk_full(f"Traceback ...\nOSError: [Errno 28] {FULL}")  # error.txt's
    assert text is not None and text.errno == errno.ENOSPC
    assert sweep_disk._disk_full(EOFError("Ran out of input")) is None
    assert sweep_disk._disk_full(OSError(errno.EACCES, "Permission denied")) is None


def test_rays_records_of_a_full_disk_are_kept_off_stderr(capsys):
    """Ray's records before the full disk pass; its record of it (a traceback in
    exc_info) and all after it are dropped; the filter leaves with the block."""
    logger = logging.getLogger("ray.tune.test_disk")
    handler = logging.StreamHandler(sys.stderr)
    ray_logger = logging.getLogger("ray")
    ray_logger.addHandler(handler)
    try:
        with sweep_disk._disk_full_logs() as logs:
            logger.error("before")
            try:
                raise OSError(errno.ENOSPC, FULL)
            except OSError:
                logger.exception("Trial task failed")
            logger.error("Trials did not complete")
        assert logs.error is not None and logs.error.errno == errno.ENOSPC
        logger.error("after the block")
    finally:
        ray_logger.removeHandler(handler)
    err = capsys.readouterr().err
    assert "before" in err and "after the block" in err
    assert "Trial task failed" not in err and "did not complete" not in err
    assert "Traceback" not in err


def test_a_state_cut_short_is_set_aside_and_a_whole_one_kept(tmp_path):
    """What `run_sweep` does once the disk filled: Tune's state cut short (a 0-byte
    tuner.pkl, a trial's result row cut) is moved to tune.damaged-N, nothing deleted;
    the error says where, and for a search that it cannot continue."""
    spec = load_sweep(tiny_sweep(tmp_path, seeds=1))
    out = tmp_path / "sweep"
    experiment = out / "tune"
    (experiment / "c0_seed0_aaaaa_00000").mkdir(parents=True)
    (experiment / "tuner.pkl").write_bytes(b"")
    error = OSError(errno.ENOSPC, FULL)
    failure = sweep_disk._out_of_room(spec, out, experiment, error)
    assert isinstance(failure, sweep.SweepDiskFull) and failure.errno == errno.ENOSPC
    assert failure.aside == out / "tune.damaged-1" and failure.aside.is_dir()
    assert not experiment.exists() and (failure.aside / "tuner.pkl").is_file()
    text = str(failure)
    assert text.startswith(f"cannot write into the sweep folder {out}: {FULL} (")
    assert "set aside as" in text and "tuner.pkl" in text and "\n" not in text
    assert pickle.loads(pickle.dumps(failure)).aside == failure.aside

    trial = experiment / "c0_seed0_aaaaa_00000"
    trial.mkdir(parents=True)
    (trial / "params.json").write_text("{}")
    (trial / "result.json").write_text('{"timesteps": 768}\n{"timest')
    assert "result.json is damaged" in sweep_state._trial_files_problem(experiment)
    (trial / "result.json").write_text('{"timesteps": 768}\n')
    (trial / "error.pkl").write_bytes(b"")
    assert "error.pkl is damaged" in sweep_state._trial_files_problem(experiment)
    (trial / "error.pkl").unlink()
    assert sweep_state._trial_files_problem(experiment) is None
