"""Signals and the CLI (issue 25): Ctrl-C or SIGTERM in the first seconds of a command is
one line and exit 130, never a traceback (the console script handles both from its
first instruction); a signal in the middle of an atomic write leaves no temporary file
and the previous file intact; what a killed writer left is cleaned by the next write.

Three subprocesses (about 3-5 s each, under load more), the rest in this process."""

from __future__ import annotations

import os
import signal
import subprocess
import sys
import threading
import time
import tomllib
from pathlib import Path

import pytest

import irb140_env.cli
from irb140_env import files
from irb140_env.cli import INTERRUPTED, main

ROOT = Path(__file__).resolve().parents[1]


def _console_script() -> str:
    """The `irb140` console script as pip writes it for [project.scripts]."""
    scripts = tomllib.loads((ROOT / "pyproject.toml").read_text())["project"]["scripts"]
    module, function = scripts["irb140"].split(":")
    return f"import sys\nfrom {module} import {function}\nsys.exit({function}())\n"


def _environment() -> dict[str, str]:
    path = os.pathsep.join([str(ROOT), os.environ.get("PYTHONPATH", "")])
    return {**os.environ, "PYTHONPATH": path, "MPLBACKEND": "Agg"}


def _before_the_first_instruction(returncode: int, stderr: str) -> bool:
    """Whether the signal came while Python itself started, before the console script's
    first line (under load this can take longer than the first moment): its default
    action (no handler installed yet) or its site module's traceback."""
    return (returncode < 0 and not stderr) or "init_import_site" in stderr


def test_console_script_is_one_line_from_its_first_instruction(tmp_path):
    # Python starts the script in ~0.03 s; the imports before the parser is built take
    # 1-4 s (MuJoCo with its glfw helper process, torch, SB3, numba); 3 s may fall in
    # the simulation. The signal goes to the process group, as a terminal's Ctrl-C does.
    moments = [
        (0.2, signal.SIGINT),
        (0.7, signal.SIGTERM),
        (1.5, signal.SIGINT),
        (3.0, signal.SIGTERM),
    ]
    reached = 0
    for after, signum in moments:
        child = subprocess.Popen(
            [sys.executable, "-c", _console_script(), "simulate", "--laps", "1000"],
            cwd=tmp_path,
            env=_environment(),
            stdout=subprocess.PIPE,
            stderr=subprocess.PIPE,
            text=True,
            start_new_session=True,
        )
        time.sleep(after)
        os.killpg(child.pid, signum)
        _, stderr = child.communicate(timeout=120)
        if _before_the_first_instruction(child.returncode, stderr):
            continue
        reached += 1
        what = "terminated" if signum == signal.SIGTERM else "interrupted"
        assert (child.returncode, stderr) == (INTERRUPTED, f"irb140 simulate: {what}\n"), (
            after,
            stderr[-2000:],
        )
    assert reached >= len(moments) - 1


_WRITER = """
import os, sys, time
marker, argv = sys.argv[1], sys.argv[2:]
fsync = os.fsync

def fsync_then_wait(fd):  # the temporary file is whole, not yet renamed: mid-write
    fsync(fd)
    open(marker, "w").close()
    time.sleep(120)

os.fsync = fsync_then_wait
sys.argv = ["irb140", *argv]
"""


@pytest.mark.parametrize("signum", [signal.SIGTERM])
def test_a_signal_mid_write_leaves_no_temporary_file(tmp_path, signum):
    plots = tmp_path / "plots"
    plots.mkdir()
    previous = plots / "fig3_joint_path.png"  # the first figure `plan --plot` writes
    previous.write_bytes(b"the previous figure")
    marker = tmp_path / "inside-the-write"
    child = subprocess.Popen(
        [sys.executable, "-c", _WRITER + _console_script(), str(marker), "plan", "--plot", "plots"],
        cwd=tmp_path,
        env=_environment(),
        stdout=subprocess.PIPE,
        stderr=subprocess.PIPE,
        text=True,
    )
    deadline = time.monotonic() + 120
    while not marker.exists() and child.poll() is None and time.monotonic() < deadline:
        time.sleep(0.02)
    assert marker.exists(), child.communicate()[1][-2000:]
    assert [p.name for p in plots.iterdir() if files.is_temp_file(p)], "not mid-write"
    child.send_signal(signum)
    _, stderr = child.communicate(timeout=60)
    assert (child.returncode, stderr) == (INTERRUPTED, "irb140 plan: terminated\n"), stderr
    assert sorted(p.name for p in plots.iterdir()) == [previous.name]
    assert previous.read_bytes() == b"the previous figure"


def _dead_pid() -> int:
    finished = subprocess.run(
        [sys.executable, "-c", "import os; print(os.getpid())"],
        capture_output=True,
        text=True,
        check=True,
    )
    return int(finished.stdout)


def test_leftovers_of_killed_writers_are_removed_by_the_next_write(tmp_path):
    path = tmp_path / "report.json"
    name = f".report.json.{files._HOST}-{{pid}}.0123abcd.tmp"
    dead = tmp_path / name.format(pid=_dead_pid())
    alive = tmp_path / name.format(pid=os.getppid())  # a writer that still runs
    other_host = tmp_path / f".report.json.elsewhere-{_dead_pid()}.0123abcd.tmp"
    old_scheme = tmp_path / ".report.json.0123abcd.tmp"
    other_file = tmp_path / dead.name.replace("report.json", "other.json")
    for leftover in (dead, alive, other_host, old_scheme, other_file):
        leftover.write_text("{")
    files.write_json(path, {"new": True})
    assert path.read_text() == '{\n  "new": true\n}'
    assert not dead.exists()
    assert alive.exists() and other_host.exists() and old_scheme.exists() and other_file.exists()
    assert all(files.is_temp_file(p) for p in (alive, other_host, old_scheme, other_file))


def test_a_signal_held_back_while_starting_is_one_line_in_the_command(capsys):
    # The console script blocks SIGINT while the CLI starts; one that came meanwhile is
    # delivered when the startup ends, inside the command, as an interruption.
    class Startup:
        def end(self) -> None:
            signal.pthread_sigmask(signal.SIG_UNBLOCK, {signal.SIGINT})

    previous = signal.getsignal(signal.SIGINT), signal.getsignal(signal.SIGTERM)
    signal.pthread_sigmask(signal.SIG_BLOCK, {signal.SIGINT})
    try:
        signal.pthread_kill(threading.get_ident(), signal.SIGINT)  # pending here, blocked
        assert main(["info"], startup=Startup(), console=False) == INTERRUPTED
    finally:
        signal.pthread_sigmask(signal.SIG_UNBLOCK, {signal.SIGINT})
        signal.signal(signal.SIGINT, previous[0])
        signal.signal(signal.SIGTERM, previous[1])
    assert capsys.readouterr().err == "irb140 info: interrupted\n"


def test_an_import_error_caused_by_a_signal_is_an_interruption(capsys, monkeypatch):
    # A Ctrl-C inside a C extension's initialisation surfaces as ImportError: once a
    # signal came, whatever the command raises is reported as the interruption.
    def handler(args):
        try:
            os.kill(os.getpid(), signal.SIGTERM)
            time.sleep(5)
        except KeyboardInterrupt:
            raise ImportError("initialization failed") from None
        return 0

    monkeypatch.setattr(irb140_env.cli, "_info", handler)
    previous = signal.getsignal(signal.SIGTERM)
    try:
        assert main(["info"]) == INTERRUPTED
    finally:
        signal.signal(signal.SIGTERM, previous)
    assert capsys.readouterr().err == "irb140 info: terminated\n"
    assert signal.getsignal(signal.SIGTERM) == previous  # called from Python: restored
