"""QA of the `irb140` CLI under faults (issue 25, item 7): the cases that bad command
lines (scripts/fuzz_cli.py) do not reach.

Classes of cases, each a real `irb140 ...` (the console script as pip writes it from
this checkout's `[project.scripts]`) in a scratch folder:

- disk-full: plan, evaluate --explain, evaluate, demo, train, train --resume and sweep with
  their previous outputs in place and a disk with 0 B .. 256 kB left. On a small tmpfs
  when this machine lets us mount one (root), else a per-file size limit
  (RLIMIT_FSIZE: writes beyond it fail with EFBIG, the same OSError path as ENOSPC);
  the report says which. A sweep's Tune state is judged by Tune's readers: what stays in
  tune/ must be whole (a state cut short is set aside as tune.damaged-N).
- signals: SIGINT or SIGTERM at a random moment of a command, in its first second
  included (seeded: the same moments each run); to the whole process group, as a
  terminal's Ctrl-C, in the first 0.2-3 s while the CLI starts (exactly one line); and
  in the middle of an atomic write (a previous file in place, the write held inside).
- corrupted: a training run's agent.zip, model.zip, statistics, config.yaml,
  summary.json, evaluations.csv and checkpoints damaged, then evaluated or resumed; a
  sweep's sweep.json and Tune state damaged, then resumed.
- config-types: values of the wrong type (strings, null, booleans, lists, NaN, huge or
  negative numbers) in every key of a training config and of a sweep config; extreme
  finite numbers (1e30, 10**30, -1e30) in every float setting, which must be refused;
  sweeps over env values the env refuses (every configuration an accepted sweep holds
  is built as an env).

A case is clean when the command exits as documented (0, or 2 with one line, or 130 /
143 after a signal) with no traceback, every file it found is intact (unchanged, or
replaced by a complete one after a success), and it leaves no partial file (no
`.<name>.<random>.tmp`, no JSON / YAML / zip / PNG / CSV that does not parse). It prints
the counts (tried / clean / tracebacks / data lost / partial / other) per class and
exits 1 on any traceback, lost data or partial file, except the KNOWN failures (named
in the report, counted in its last column; `--strict` fails on them too).

Run: python scripts/qa.py [--only CLASS ...] [--quick] [--jobs N] [--no-sweep] [--strict] [-v]
"""

from __future__ import annotations

import argparse
import contextlib
import csv
import hashlib
import io
import json
import math
import os
import random
import resource
import shutil
import signal
import subprocess
import sys
import tempfile
import time
import zipfile
from collections.abc import Callable
from dataclasses import dataclass, field
from pathlib import Path

from irb140_env.files import write_text

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT / "scripts"))
from fuzz_cli import checkout_environment, console_command  # noqa: E402

CLASSES = ("disk-full", "signals", "corrupted", "config-types")
COST_ORDER = ("corrupted", "disk-full", "signals", "config-types")  # costliest first
SEED = 25

# A tiny training run: 128 env steps, checkpoints every 32, two evaluations.
TRAIN_CONFIG = """\
algorithm: PPO
env_kwargs: {action_mode: gains, randomization: none, laps: 1}
n_envs: 1
vec_env: dummy
timesteps: 128
policy_kwargs: {net_arch: [8]}
hyperparameters: {n_steps: 32, batch_size: 32, n_epochs: 1}
eval: {episodes: 1, freq: 64}
checkpoint_freq: 32
"""
SWEEP_CONFIG = """\
train_config: {train}
timesteps: 128
seeds: 1
grid:
  hyperparameters.learning_rate: [0.001]
metric: path_error_rms_mm_mean
resources: {{cpu: 1}}
max_failures: 0
"""
FAST_EVAL = ["--episodes", "1", "--laps", "1", "--no-progress"]


# --- running a command and judging what it left ------------------------------------------


@dataclass
class Ran:
    code: int | None  # None: still running at the timeout (killed)
    stdout: str
    stderr: str
    seconds: float


def irb140(
    argv: list[str],
    cwd: Path,
    timeout_s: float = 300.0,
    signal_after: tuple[int, float | Path] | None = None,
    file_size_limit: int | None = None,
    prelude: str = "",
    group: bool = False,
) -> Ran:
    """`irb140 ARGV` (the console script) in `cwd`, this checkout first on the path;
    `signal_after` (signal, seconds or a file) sends that signal after so many seconds
    or once the file exists (to the whole process group if `group`, as a terminal's
    Ctrl-C does); `file_size_limit` caps every file the command writes (RLIMIT_FSIZE,
    SIGXFSZ ignored: writes past it fail with EFBIG); `prelude`: Python run first in
    the same interpreter (an injected fault)."""
    env = checkout_environment()
    env.setdefault("MPLBACKEND", "Agg")

    def limit() -> None:
        if file_size_limit is not None:
            signal.signal(signal.SIGXFSZ, signal.SIG_IGN)
            resource.setrlimit(resource.RLIMIT_FSIZE, (file_size_limit, file_size_limit))

    command = console_command()
    command[-1] = prelude + command[-1]
    start = time.monotonic()
    child = subprocess.Popen(
        [*command, *argv],
        cwd=cwd,
        env=env,
        stdout=subprocess.PIPE,
        stderr=subprocess.PIPE,
        text=True,
        preexec_fn=limit if file_size_limit is not None else None,
        start_new_session=group,
    )
    if signal_after is not None:
        sig, after = signal_after
        if isinstance(after, Path):
            deadline = time.monotonic() + timeout_s
            while not after.exists() and child.poll() is None and time.monotonic() < deadline:
                time.sleep(0.02)
        else:
            with contextlib.suppress(subprocess.TimeoutExpired):
                child.wait(timeout=after)
        if child.poll() is None:
            if group:
                os.killpg(child.pid, sig)
            else:
                child.send_signal(sig)
    try:
        stdout, stderr = child.communicate(timeout=timeout_s)
        code = child.returncode
    except subprocess.TimeoutExpired:
        child.kill()
        stdout, stderr = child.communicate()
        code = None
    return Ran(code, stdout, stderr, time.monotonic() - start)


class _Timeout(BaseException):
    """SIGALRM in an in-process case (a BaseException: no `except Exception` eats it)."""


def irb140_here(argv: list[str], cwd: Path, timeout_s: float = 300.0) -> Ran:
    """`irb140_env.cli.main(ARGV)` in this process (no interpreter start: 0.1 s a refusal),
    in `cwd`, output captured; an exception out of `main` is reported as its traceback."""
    import traceback

    if str(ROOT) not in sys.path:
        sys.path.insert(0, str(ROOT))
    from irb140_env.cli import main

    def alarm(signum, frame):
        raise _Timeout

    out, err = io.StringIO(), io.StringIO()
    previous = signal.signal(signal.SIGALRM, alarm)
    signal.setitimer(signal.ITIMER_REAL, timeout_s)
    here, start, code = os.getcwd(), time.monotonic(), None
    os.chdir(cwd)
    try:
        with contextlib.redirect_stdout(out), contextlib.redirect_stderr(err):
            code = main(argv)
    except SystemExit as exit_:
        code = exit_.code if isinstance(exit_.code, int) else (0 if exit_.code is None else 1)
    except _Timeout:
        code = None
    except Exception:  # noqa: BLE001 - what a user would see
        err.write(traceback.format_exc())
        code = 1
    finally:
        signal.setitimer(signal.ITIMER_REAL, 0)
        signal.signal(signal.SIGALRM, previous)
        os.chdir(here)
    return Ran(code, out.getvalue(), err.getvalue(), time.monotonic() - start)


def snapshot(
    folder: Path,
    skip: Callable[[Path], bool] = lambda p: False,
    rename: Callable[[str], str] = lambda rel: rel,
) -> dict[str, str]:
    """{relative path: sha256} of every file under `folder` (paths through `rename`)."""
    found = {}
    for path in sorted(folder.rglob("*")):
        if path.is_file() and not path.is_symlink() and not skip(path):
            rel = rename(str(path.relative_to(folder)))
            found[rel] = hashlib.sha256(path.read_bytes()).hexdigest()
    return found


def _tune_file(path: Path) -> bool:
    return any(part == "tune" or part.startswith("tune.damaged-") for part in path.parts)


def _trial_key(rel: str) -> str:
    """`sweep/trials/c0_seed0_<experiment>_<n>/x` -> `sweep/trials/c0_seed0/x`: a sweep
    rebuilt after its Tune state was lost moves each trial folder to a new trial id."""
    parts = rel.split("/")
    if "trials" in parts[:-1]:
        i = parts.index("trials") + 1
        if i < len(parts) - 1:
            parts[i] = parts[i].rsplit("_", 2)[0]
    return "/".join(parts)


def is_temp(path: Path) -> bool:
    return path.name.startswith(".") and path.name.endswith(".tmp")


def broken(path: Path) -> str | None:
    """Why `path` is not a complete file of its kind, else None."""
    try:
        data = path.read_bytes()
        suffix = path.suffix.lower()
        if suffix == ".json":
            json.loads(data)
        elif suffix in (".yaml", ".yml"):
            import yaml

            yaml.safe_load(data)
        elif suffix == ".zip":
            with zipfile.ZipFile(io.BytesIO(data)) as archive:
                bad = archive.testzip()
                if bad is not None:
                    return f"member {bad} damaged"
        elif suffix == ".png":
            if not (data.startswith(b"\x89PNG") and data.rstrip(b"\0").endswith(b"IEND\xaeB`\x82")):
                return "not a whole PNG"
        elif suffix == ".csv":
            lines = [line for line in data.decode().splitlines() if not line.startswith("#")]
            rows = list(csv.reader(lines))
            if rows and any(len(row) != len(rows[0]) for row in rows[1:]):
                return "a row cut short"
            if data and not data.endswith(b"\n"):
                return "last line cut short"
    except Exception as error:  # noqa: BLE001 - any failure to read is the verdict
        return f"{type(error).__name__}"
    return None


KNOWN: dict[str, tuple[str, ...]] = {
    # Failures the QA found in code outside its remit, reported (issue 25) and counted
    # apart: `--strict` fails on them too. Each: (why, strings that all appear on stderr).
    "interpreter start": (
        "Ctrl-C while Python itself starts (its site module, or before it has its "
        "handlers): before any line of the project runs, nothing the project can handle",
        ("init_import_site",),
    ),
}


def known_failure(stderr: str) -> str | None:
    for name, (_, needles) in KNOWN.items():
        if needles and all(needle in stderr for needle in needles):
            return name
    return None


@dataclass
class Verdict:
    klass: str
    name: str
    problems: list[str] = field(default_factory=list)
    traceback: bool = False
    data_lost: bool = False
    partial: bool = False
    seconds: float = 0.0
    known: str | None = None  # a KNOWN failure (then not clean, but counted apart)
    stderr: str = ""
    code: int | None = None

    @property
    def clean(self) -> bool:
        return not (self.problems or self.traceback or self.data_lost or self.partial)

    @property
    def fails(self) -> bool:
        """A traceback, lost data or a partial file that is not a KNOWN failure."""
        return (self.traceback or self.data_lost or self.partial) and self.known is None


def judge(
    klass: str,
    name: str,
    ran: Ran,
    folder: Path,
    before: dict[str, str],
    allowed: set[int | None],
    protected: set[str] = frozenset(),
    skip: Callable[[Path], bool] = lambda p: False,
    rename: Callable[[str], str] = lambda rel: rel,
) -> Verdict:
    """The verdict on one command that ran in `folder`, which held `before`.

    Data lost: a file that was there is gone or no longer whole, or (after a failure) a
    `protected` file changed. Partial: a temporary file or a new file that is not whole.
    """
    verdict = Verdict(klass, name, seconds=ran.seconds, stderr=ran.stderr, code=ran.code)
    if "Traceback (most recent call last)" in ran.stderr or "Fatal Python error" in ran.stderr:
        verdict.traceback = True
        verdict.known = known_failure(ran.stderr)
        verdict.problems.append("traceback: " + ran.stderr.strip().splitlines()[-1][:200])
    if ran.code not in allowed:
        what = "still running" if ran.code is None else f"exit {ran.code}"
        verdict.problems.append(f"{what}, expected one of {sorted(map(str, allowed))}")
    lines = ran.stderr.strip().splitlines()
    if ran.code == 2 and len(lines) != 1 and not verdict.traceback:
        verdict.problems.append(f"{len(lines)} lines on stderr: {ran.stderr.strip()[:200]!r}")
    after = snapshot(folder, skip, rename)
    where = {rename(str(p.relative_to(folder))): p for p in folder.rglob("*") if p.is_file()}
    for rel in before:
        path = where.get(rel, folder / rel)
        if rel not in after:
            if not is_temp(path):
                verdict.data_lost = True
                verdict.problems.append(f"{rel} is gone")
            continue
        if after[rel] != before[rel]:
            why = broken(path)
            if why:
                verdict.data_lost = True
                verdict.problems.append(f"{rel} damaged ({why})")
            elif ran.code != 0 and rel in protected:
                verdict.data_lost = True
                verdict.problems.append(f"{rel} changed by a command that failed")
    for rel in sorted(set(after) - set(before)):
        path = where.get(rel, folder / rel)
        why = "temporary file left" if is_temp(path) else broken(path)
        if why:
            verdict.partial = True
            verdict.problems.append(f"new {rel}: {why}")
    return verdict


# --- a disk that is full -----------------------------------------------------------------


class Disk:
    """A small tmpfs mounted at `path` (root only), else nothing mounted and a per-file
    size limit stands in for the free space."""

    def __init__(self, path: Path, size_mb: int = 48, tmpfs: bool = True) -> None:
        self.path = path
        path.mkdir(parents=True, exist_ok=True)
        reason = "--no-tmpfs"
        if tmpfs:
            result = subprocess.run(
                ["mount", "-t", "tmpfs", "-o", f"size={size_mb}m", "irb140_qa", str(path)],
                capture_output=True,
                text=True,
            )
            reason = (
                "mount not permitted: " + ((result.stderr.strip().splitlines() or ["?"])[-1][:80])
            )
            tmpfs = result.returncode == 0
        self.tmpfs = tmpfs
        self.how = (
            f"a {size_mb} MB tmpfs (ENOSPC)"
            if self.tmpfs
            else f"RLIMIT_FSIZE per file (EFBIG; {reason})"
        )
        self.filler = path / "zz_filler"

    def fill(self, leave: int) -> int | None:
        """Leave `leave` bytes free; returns the file size limit to use instead (rlimit)."""
        if not self.tmpfs:
            return leave
        self.empty()
        stat = os.statvfs(self.path)
        free = stat.f_bavail * stat.f_frsize
        with open(self.filler, "wb") as f:
            with contextlib.suppress(OSError):
                os.posix_fallocate(f.fileno(), 0, max(free - leave, 0))
        return None

    def empty(self) -> None:
        with contextlib.suppress(FileNotFoundError):
            self.filler.unlink()

    def close(self) -> None:
        self.empty()
        if self.tmpfs:
            subprocess.run(["umount", str(self.path)], capture_output=True)


def disk_full_cases(scratch: Path, quick: bool, tmpfs: bool = True) -> list[Verdict]:
    """Each command with its previous outputs in place, then run again on a full disk."""
    disk = Disk(scratch / "disk", tmpfs=tmpfs)
    print(f"disk-full: {disk.how}", flush=True)
    verdicts = []
    try:
        work = disk.path
        write_text(work / "train.yaml", TRAIN_CONFIG)
        write_text(work / "sweep.yaml", SWEEP_CONFIG.format(train=work / "train.yaml"))
        # The previous outputs, made on a disk with room (the run folder trains for real).
        ran = irb140(["train", "--config", "train.yaml", "--out", "run", "--no-progress"], work)
        if ran.code != 0:
            raise RuntimeError(f"the tiny training run failed: {ran.stderr[-500:]}")
        previous = {
            "explain.json": '{"previous": true}\n',
            "report.json": '{"previous": true}\n',
            "demo/report.json": '{"previous": true}\n',
            "sweep.json": '{"previous": true}\n',
        }
        for rel, text in previous.items():
            (work / rel).parent.mkdir(parents=True, exist_ok=True)
            write_text(work / rel, text)
        commands = {
            "plan --plot": ["plan", "--plot", "plan_plots"],
            "explain --json": [
                "evaluate",
                "--explain",
                "orbital",
                *FAST_EVAL,
                "--json",
                "explain.json",
            ],
            "explain --plot": [
                "evaluate",
                "--explain",
                "orbital",
                *FAST_EVAL,
                "--plot",
                "explain_plots",
            ],
            "evaluate --json": [
                "evaluate",
                "--policy",
                "orbital",
                *FAST_EVAL,
                "--json",
                "report.json",
            ],
            "demo --out": ["demo", "--episodes", "1", "--out", "demo", "--no-progress"],
            "train new run": ["train", "--config", "train.yaml", "--out", "run2", "--no-progress"],
            "train --resume": ["train", "--resume", "run", "--timesteps", "192", "--no-progress"],
            "sweep --json": [
                "sweep",
                "--config",
                "sweep.yaml",
                "--out",
                "sweep_run",
                "--json",
                "sweep.json",
                "--quiet",
            ],
        }
        if quick:
            commands = {
                k: v for k, v in commands.items() if k not in ("demo --out", "evaluate --json")
            }
        leaves = (0, 16_384) if quick else (0, 4_096, 65_536)
        # An accepted resume that fails later may move the run on (config.yaml, new
        # checkpoints), but must leave it resumable with whole files (checked below).
        protected = set(previous)
        skip = lambda p: p == disk.filler  # noqa: E731
        # Tune's own files are judged by Tune's readers (_sweep_state_left), not by their
        # suffix (basic-variant-state-*.json is a pickle); a damaged state set aside
        # (tune.damaged-N) is kept as it was found, by design.
        skip_tune = lambda p: skip(p) or _tune_file(p)  # noqa: E731
        for name, argv in commands.items():
            for leave in leaves:
                case_skip = skip_tune if name == "sweep --json" else skip
                before = snapshot(work, case_skip)
                limit = disk.fill(leave)
                ran = irb140(argv, work, timeout_s=600, file_size_limit=limit)
                disk.empty()
                verdict = judge(
                    "disk-full",
                    f"{name}, {leave} B left",
                    ran,
                    work,
                    before,
                    {0, 1, 2},
                    protected,
                    case_skip,
                )
                if ran.code == 2 and "cannot write" not in ran.stderr:  # files.WriteError
                    verdict.problems.append(
                        f"the error names no file: {ran.stderr.strip()[:160]!r}"
                    )
                if ran.code == 1:
                    verdict.problems.append(f"exit 1: {ran.stderr.strip()[-160:]!r}")
                if name == "train --resume":
                    problem = _resumable(work / "run")
                    if problem:
                        verdict.data_lost = True
                        verdict.problems.append(problem)
                if name == "sweep --json":
                    problem = _sweep_state_left(work / "sweep_run")
                    if problem:
                        verdict.partial = True
                        verdict.problems.append(problem)
                verdicts.append(verdict)
                # A resumed run that succeeded moves on: keep the folder as it is now.
                shutil.rmtree(work / "run2", ignore_errors=True)
                shutil.rmtree(work / "sweep_run", ignore_errors=True)
    finally:
        disk.close()
    return verdicts


# --- signals -------------------------------------------------------------------------------


def signal_cases(scratch: Path, quick: bool) -> list[Verdict]:
    """SIGINT / SIGTERM at seeded random moments; the first second included. Afterwards the
    outputs are whole or absent, and an interrupted resume leaves its run resumable."""
    rng = random.Random(SEED)
    work = scratch / "signals"
    work.mkdir()
    write_text(work / "train.yaml", TRAIN_CONFIG)
    ran = irb140(["train", "--config", "train.yaml", "--out", "run", "--no-progress"], work)
    if ran.code != 0:
        raise RuntimeError(f"the tiny training run failed: {ran.stderr[-500:]}")
    commands = [
        ["plan", "--plot", "plan_plots"],
        ["evaluate", "--explain", "orbital", *FAST_EVAL, "--json", "explain.json"],
        ["evaluate", "--policy", "orbital", *FAST_EVAL, "--json", "report.json"],
        ["train", "--config", "train.yaml", "--out", "fresh", "--overwrite", "--no-progress"],
        ["train", "--resume", "run", "--timesteps", "10000", "--no-progress"],
        ["simulate", "--laps", "1", "--plot", "sim_plots"],
    ]
    if quick:
        commands = [c for c in commands if c[:2] != ["evaluate", "--policy"]]
    verdicts = []
    for argv in commands:
        moments = [rng.uniform(0.0, 1.0), rng.uniform(1.0, 8.0)]
        if not quick:
            moments.append(rng.uniform(0.0, 0.3))
        for after in moments:
            sig = rng.choice([signal.SIGINT, signal.SIGTERM])
            before = snapshot(work)
            ran = irb140(argv, work, timeout_s=600, signal_after=(sig, after))
            name = f"{signal.Signals(sig).name} at {after:.2f} s: {' '.join(argv[:3])}"
            allowed = {0, 130, 143, -signal.SIGTERM, -signal.SIGINT}
            verdict = judge("signals", name, ran, work, before, allowed)
            lines = ran.stderr.strip().splitlines()
            if ran.code in (130, 143) and len(lines) > 2:
                verdict.problems.append(f"{len(lines)} lines on stderr after {name}")
            if argv[:2] == ["train", "--resume"]:
                problem = _resumable(work / "run")
                if problem:
                    verdict.data_lost = True
                    verdict.problems.append(problem)
            verdicts.append(verdict)
    verdicts += _startup_cases(work, rng, quick)
    verdicts += _mid_write_cases(work, quick)
    return verdicts


def _one_interruption_line(verdict: Verdict, ran: Ran, command: str) -> None:
    """A signal the command saw: exit 130 and exactly `irb140 CMD: interrupted` (or
    `terminated`) on stderr."""
    expected = {f"{command}: interrupted", f"{command}: terminated"}
    if ran.code == 130 and ran.stderr.strip() not in expected:
        verdict.problems.append(f"stderr is not one line: {ran.stderr.strip()[-200:]!r}")


def _startup_cases(work: Path, rng: random.Random, quick: bool) -> list[Verdict]:
    """SIGINT / SIGTERM to the process group (a terminal's Ctrl-C reaches the helper
    processes too) while the CLI starts: its imports take 1-4 s. Exactly one line."""
    simulate = ["simulate", "--laps", "1000"]  # 40 s of work: never done before the signal
    moments = [
        (simulate, 0.2, signal.SIGINT),
        (simulate, 0.6, signal.SIGTERM),
        (simulate, 1.2, signal.SIGINT),
        (simulate, 2.5, signal.SIGTERM),
    ]
    if not quick:
        train = [
            "train",
            "--config",
            "train.yaml",
            "--out",
            "fresh",
            "--overwrite",
            "--no-progress",
        ]
        evaluate = ["evaluate", "--explain", "orbital", *FAST_EVAL, "--json", "explain.json"]
        for argv in (simulate, train, evaluate, simulate, train, evaluate):
            moments.append(
                (argv, rng.uniform(0.2, 3.0), rng.choice([signal.SIGINT, signal.SIGTERM]))
            )
    verdicts = []
    for argv, after, sig in moments:
        before = snapshot(work)
        ran = irb140(argv, work, timeout_s=600, signal_after=(sig, after), group=True)
        name = f"{signal.Signals(sig).name} to the group at {after:.2f} s: {' '.join(argv[:3])}"
        verdict = judge("signals", name, ran, work, before, {130})
        if ran.code in (-signal.SIGINT, -signal.SIGTERM) and not ran.stderr:
            verdict.known = "interpreter start"  # killed before Python had its handlers
        _one_interruption_line(verdict, ran, f"irb140 {argv[0]}")
        verdicts.append(verdict)
    return verdicts


# Run before the console script: the first fsync (of an atomic write's temporary file,
# whole but not yet renamed) marks the file MARKER and waits, so that the signal comes
# in the middle of the write.
_HOLD_THE_WRITE = """\
import os as _os, time as _time
_fsync = _os.fsync
def _held(fd, _marker={marker!r}):
    _fsync(fd)
    open(_marker, "w").close()
    _time.sleep(300)
_os.fsync = _held
"""


def _mid_write_cases(work: Path, quick: bool) -> list[Verdict]:
    """SIGTERM / SIGINT in the middle of an atomic write with the previous file in place:
    no temporary file may stay and the previous file must be intact (exit 130, one line)."""
    (work / "mid_plots").mkdir(exist_ok=True)
    write_text(work / "mid_plots" / "fig3_joint_path.png", "the previous figure")
    write_text(work / "mid.json", '{"previous": true}\n')
    cases = [
        (["plan", "--plot", "mid_plots"], "mid_plots/fig3_joint_path.png", signal.SIGTERM),
        (["plan", "--plot", "mid_plots"], "mid_plots/fig3_joint_path.png", signal.SIGINT),
    ]
    if not quick:
        explain = ["evaluate", "--explain", "orbital", *FAST_EVAL, "--json", "mid.json"]
        cases.append((explain, "mid.json", signal.SIGTERM))
    verdicts = []
    for argv, previous, sig in cases:
        marker = work.parent / "inside-the-write"
        marker.unlink(missing_ok=True)
        before = snapshot(work)
        ran = irb140(
            argv,
            work,
            timeout_s=600,
            signal_after=(sig, marker),
            prelude=_HOLD_THE_WRITE.format(marker=str(marker)),
        )
        name = f"{signal.Signals(sig).name} mid-write of {previous}: {' '.join(argv[:3])}"
        verdict = judge("signals", name, ran, work, before, {130}, protected={previous})
        if not marker.exists():
            verdict.problems.append("the command wrote nothing: no write to interrupt")
        _one_interruption_line(verdict, ran, f"irb140 {argv[0]}")
        verdicts.append(verdict)
    return verdicts


def _resumable(run: Path) -> str | None:
    """Why `run` can no longer be resumed (or lost evaluation rows), else None."""
    sys.path.insert(0, str(ROOT))
    try:
        from irb140_agents.training.train import find_checkpoint

        with contextlib.redirect_stderr(io.StringIO()):
            find_checkpoint(run, normalize=False)
    except ValueError as error:
        return f"{run.name} not resumable: {error}"
    rows = list(csv.DictReader((run / "evaluations.csv").read_text().splitlines()))
    if not rows:
        return f"{run.name}/evaluations.csv lost its rows"
    return None


def _sweep_state_left(sweep: Path) -> str | None:
    """Why the Tune state that a sweep left in `sweep`/tune would trip its `--resume` or
    its results (a file Tune reads back cut short, not set aside), else None."""
    tune = sweep / "tune"
    if not tune.exists():
        return None
    sys.path.insert(0, str(ROOT))
    from irb140_agents.sweeps.state import _trial_files_problem, _tune_state_problem

    problem = _tune_state_problem(tune) or _trial_files_problem(tune)
    return None if problem is None else f"Tune's state left cut short: {problem}"


# --- corrupted artefacts -------------------------------------------------------------------


def _truncate(path: Path, keep: float = 0.5) -> None:
    data = path.read_bytes()
    path.write_bytes(data[: int(len(data) * keep)])


def _garble(path: Path) -> None:
    path.write_bytes(b"\x00garbage\xff" * 8)


def _flip(path: Path) -> None:
    data = bytearray(path.read_bytes())
    for i in range(len(data) // 3, len(data) // 3 + 64):
        data[i] ^= 0xFF
    path.write_bytes(bytes(data))


def _newest_checkpoint(run: Path) -> Path:
    return max(
        run.glob("checkpoints/rl_model_*_steps.zip"), key=lambda p: int(p.stem.split("_")[2])
    )


RUN_DAMAGE: dict[str, Callable[[Path], None]] = {
    "agent.zip truncated": lambda r: _truncate(r / "agent.zip"),
    "agent.zip garbage": lambda r: _garble(r / "agent.zip"),
    "agent.zip bits flipped": lambda r: _flip(r / "agent.zip"),
    "model.zip truncated": lambda r: _truncate(r / "model.zip"),
    "vecnormalize.pkl garbage": lambda r: _garble(r / "vecnormalize.pkl"),
    "config.yaml garbage": lambda r: (r / "config.yaml").write_text("algorithm: [PPO\n ::"),
    "config.yaml wrong types": lambda r: (r / "config.yaml").write_text(
        (r / "config.yaml").read_text().replace("n_epochs: 1", "n_epochs: abc")
    ),
    "summary.json truncated": lambda r: _truncate(r / "summary.json"),
    "evaluations.csv garbage": lambda r: (r / "evaluations.csv").write_text("timesteps,x\nabc,\n"),
    "newest checkpoint truncated": lambda r: _truncate(_newest_checkpoint(r)),
    "every checkpoint truncated": lambda r: [
        _truncate(p) for p in r.glob("checkpoints/rl_model_*_steps.zip")
    ],
    "checkpoint statistics garbage": lambda r: [
        _garble(p) for p in r.glob("checkpoints/rl_model_vecnormalize_*_steps.pkl")
    ],
}


def corrupted_cases(scratch: Path, quick: bool, sweep: bool) -> list[Verdict]:
    work = scratch / "corrupted"
    work.mkdir()
    write_text(work / "train.yaml", TRAIN_CONFIG)
    ran = irb140(["train", "--config", "train.yaml", "--out", "good", "--no-progress"], work)
    if ran.code != 0:
        raise RuntimeError(f"the tiny training run failed: {ran.stderr[-500:]}")
    verdicts = []
    damages = list(RUN_DAMAGE.items())
    if quick:
        damages = damages[::2]
    for name, damage in damages:
        for command in ("evaluate", "resume"):
            run = work / "run"
            shutil.rmtree(run, ignore_errors=True)
            shutil.copytree(work / "good", run)
            damage(run)
            if command == "evaluate":  # the bundle, or the run folder (model + statistics)
                policy = "run/agent.zip" if "agent.zip" in name else "run"
                argv = ["evaluate", "--explain", policy, *FAST_EVAL]
            else:
                argv = ["train", "--resume", "run", "--timesteps", "192", "--no-progress"]
            before = snapshot(work)
            ran = irb140_here(argv, work, timeout_s=600)
            verdict = judge(
                "corrupted",
                f"{name}, {command}",
                ran,
                work,
                before,
                {0, 2},
                protected={str(p.relative_to(work)) for p in run.rglob("*") if p.is_file()}
                if command == "evaluate"
                else set(),
            )
            # A damaged file the command found is allowed to stay damaged: only what it
            # changed counts (judge compares against the damaged state).
            verdicts.append(verdict)
    if sweep:
        verdicts += _sweep_state_cases(work, quick)
    return verdicts


def _sweep_state_cases(work: Path, quick: bool) -> list[Verdict]:
    """A finished one-trial sweep whose sweep.json or Tune state is damaged, resumed: one
    line, or rebuilt with the finished trial kept (not trained again, same result)."""
    write_text(work / "sweep.yaml", SWEEP_CONFIG.format(train=work / "train.yaml"))
    argv = ["sweep", "--config", "sweep.yaml", "--out", "good_sweep", "--quiet"]
    ran = irb140(argv, work, timeout_s=600)
    if ran.code != 0:
        return [
            Verdict(
                "corrupted",
                "sweep: the tiny sweep",
                [f"exit {ran.code}: {ran.stderr[-300:]}"],
                traceback="Traceback" in ran.stderr,
                seconds=ran.seconds,
            )
        ]
    good = json.loads((work / "good_sweep" / "results.json").read_text())
    damages: dict[str, Callable[[Path], None]] = {
        "sweep.json []": lambda s: (s / "sweep.json").write_text("[]"),
        "sweep.json garbage": lambda s: (s / "sweep.json").write_text("{garbage"),
        "tune/ deleted": lambda s: shutil.rmtree(s / "tune"),
        "experiment state truncated": lambda s: [
            _truncate(p, 0.3) for p in (s / "tune").glob("experiment_state-*.json")
        ],
        "tuner.pkl truncated": lambda s: _truncate(s / "tune" / "tuner.pkl"),
        "trial summary truncated": lambda s: [
            _truncate(p) for p in (s / "trials").glob("*/summary.json")
        ],
    }
    if quick:
        damages = {k: damages[k] for k in ("sweep.json []", "experiment state truncated")}
    verdicts = []
    for name, damage in damages.items():
        sweep = work / "sweep"
        shutil.rmtree(sweep, ignore_errors=True)
        shutil.copytree(work / "good_sweep", sweep)
        damage(sweep)
        # Tune's own files (tune/, a damaged one set aside) are not results: the trial
        # folders and results.json are (compared below).
        before = snapshot(work, _tune_file, _trial_key)
        ran = irb140(
            ["sweep", "--config", "sweep.yaml", "--out", "sweep", "--resume", "--quiet"], work
        )
        verdict = judge(
            "corrupted",
            f"sweep {name}, resume",
            ran,
            work,
            before,
            {0, 2},
            set(),
            _tune_file,
            _trial_key,
        )
        if ran.code == 0:
            report = json.loads((sweep / "results.json").read_text())
            if [r["per_seed"] for r in report["rows"]] != [r["per_seed"] for r in good["rows"]]:
                verdict.data_lost = True
                verdict.problems.append(
                    "the resumed sweep's results differ from the finished one's"
                )
            if len(list((sweep / "trials").iterdir())) != 1:
                verdict.data_lost = True
                verdict.problems.append("the trial was trained again into a new folder (orphans)")
        verdicts.append(verdict)
    return verdicts


# --- config types --------------------------------------------------------------------------

WRONG_VALUES = [
    "abc",
    None,
    True,
    [],
    {},
    [1, 2],
    float("nan"),
    float("inf"),
    -1,
    0,
    1e30,
    10**30,
    "1e-3",
    0.5,
]


def _yaml(value) -> str:
    if isinstance(value, float) and math.isnan(value):
        return ".nan"
    if isinstance(value, float) and math.isinf(value):
        return ".inf"
    return json.dumps(value)


def config_type_cases(scratch: Path, quick: bool, sweep: bool) -> list[Verdict]:
    """Every key of the tiny training config (and of its hyperparameters, policy kwargs,
    eval and env kwargs), then of the sweep config, set to a seeded sample of wrong
    values. A refusal must be one line and leave no folder; an accepted value must train
    (it was valid) or be refused: never a traceback."""
    import yaml

    rng = random.Random(SEED)
    work = scratch / "config-types"
    work.mkdir()
    base = yaml.safe_load(TRAIN_CONFIG)
    targets: list[tuple[str, ...]] = [(k,) for k in base if not isinstance(base[k], dict)]
    for section in ("hyperparameters", "policy_kwargs", "eval", "env_kwargs"):
        targets += [(section, k) for k in base[section]]
    targets += [
        ("hyperparameters", k)
        for k in (
            "learning_rate",
            "gamma",
            "ent_coef",
            "vf_coef",
            "clip_range",
            "target_kl",
            "normalize_advantage",
            "max_grad_norm",
            "gae_lambda",
        )
    ]
    targets += [("policy_kwargs", k) for k in ("log_std_init", "ortho_init", "activation_fn")]
    targets += [("env_kwargs", k) for k in ("base_controller", "randomization")]
    per_key = 2 if quick else 4
    verdicts = []
    for n, target in enumerate(targets):
        for value in rng.sample(WRONG_VALUES, per_key):
            data = json.loads(json.dumps(base))
            node = data
            for part in target[:-1]:
                node = node[part]
            node[target[-1]] = value
            path = work / f"c{n}.yaml"
            write_text(path, _dump(data))
            out = work / f"run_{n}"
            before = snapshot(work)
            argv = ["train", "--config", path.name, "--out", out.name, "--timesteps", "64"]
            ran = irb140_here([*argv, "--no-progress"], work, timeout_s=120)
            name = f"train {'.'.join(target)}: {_yaml(value)}"
            verdict = judge("config-types", name, ran, work, before, {0, 2})
            if ran.code == 2 and out.exists():
                verdict.problems.append(f"a refused config left {out.name}/")
            shutil.rmtree(out, ignore_errors=True)
            verdicts.append(verdict)
    verdicts += _extreme_value_cases(work, base, quick)
    if sweep:
        verdicts += _sweep_type_cases(work, rng, quick)
    return verdicts


EXTREME_VALUES = [1e30, 10**30, -1e30]
"""Finite numbers no float setting can mean (10**30: an integer, which torch cannot
convert)."""
FLOAT_SETTINGS = [
    *(
        ("hyperparameters", key)
        for key in (
            "learning_rate",
            "gamma",
            "gae_lambda",
            "ent_coef",
            "vf_coef",
            "clip_range",
            "clip_range_vf",
            "max_grad_norm",
            "target_kl",
        )
    ),
    ("policy_kwargs", "log_std_init"),
    ("normalize", "clip_obs"),
    ("normalize", "clip_reward"),
    ("normalize", "epsilon"),
]


def _extreme_value_cases(work: Path, base: dict, quick: bool) -> list[Verdict]:
    """Every float setting of the tiny PPO config at extreme finite values: refused in
    one line naming the key, before any folder (training on them is a failure too)."""
    verdicts = []
    for n, (section, key) in enumerate(FLOAT_SETTINGS):
        values = [EXTREME_VALUES[n % len(EXTREME_VALUES)]] if quick else EXTREME_VALUES
        for value in values:
            data = json.loads(json.dumps(base))
            data.setdefault(section, {})[key] = value
            path = work / f"x{n}.yaml"
            write_text(path, _dump(data))
            out = work / f"run_x{n}"
            before = snapshot(work)
            argv = ["train", "--config", path.name, "--out", out.name, "--timesteps", "64"]
            ran = irb140_here([*argv, "--no-progress"], work, timeout_s=120)
            name = f"train {section}.{key}: {value!r} (extreme)"
            verdict = judge("config-types", name, ran, work, before, {2})
            if ran.code == 0:
                verdict.problems.append(f"accepted {section}.{key} = {value!r} and trained on it")
            elif ran.code == 2 and f"{section}.{key}" not in ran.stderr:
                verdict.problems.append(f"the refusal names no key: {ran.stderr.strip()[:160]!r}")
            if out.exists():
                verdict.problems.append(f"left {out.name}/")
            shutil.rmtree(out, ignore_errors=True)
            verdicts.append(verdict)
    return verdicts


def _dump(data) -> str:
    """YAML with NaN and infinities as YAML writes them (json.dumps writes NaN)."""
    import yaml

    class Dumper(yaml.SafeDumper):
        pass

    return yaml.dump(data, Dumper=Dumper, sort_keys=False)


def _sweep_type_cases(work: Path, rng: random.Random, quick: bool) -> list[Verdict]:
    """Wrong values in a sweep config, checked by `load_sweep` in this process (a sweep
    that it accepts would start Ray): a ValueError, or a spec whose every configuration
    and resource is valid; anything else is a traceback the CLI would show."""
    import yaml

    sys.path.insert(0, str(ROOT))
    from irb140_agents.sweeps.config import load_sweep

    write_text(work / "train.yaml", TRAIN_CONFIG)
    base = yaml.safe_load(SWEEP_CONFIG.format(train="train.yaml"))
    base["scheduler"] = {"asha": {"grace_period": 64, "reduction_factor": 2}}
    targets = [
        ("timesteps",),
        ("seeds",),
        ("first_seed",),
        ("metric",),
        ("max_failures",),
        ("resources", "cpu"),
        ("resources", "gpu"),
        ("scheduler", "asha", "grace_period"),
        ("scheduler", "asha", "reduction_factor"),
        ("description",),
        ("overrides",),
    ]
    grid_values = [
        [1, 0],
        [0.001, "abc"],
        [0.001, None],
        [0.001, float("nan")],
        [True],
        [[]],
        "abc",
        [],
    ]
    search_spaces = [
        {"hyperparameters.gamma": {"choice": [0.99, 5.0]}},
        {"hyperparameters.n_epochs": {"uniform": [1, 5]}},
        {"hyperparameters.learning_rate": {"loguniform": [0, 1]}},
        {"hyperparameters.learning_rate": {"choice": []}},
        {"env_kwargs.laps": {"randint": [0, 3]}},
        {"hyperparameters.n_steps": {"choice": [32, "abc"]}},
        {"env_kwargs.randomization": {"choice": ["none", "nosuch"]}},
        {"env_kwargs.control_period_s": {"uniform": [0.004, 1e30]}},
    ]
    env_grids = [  # a grid over env values the env refuses (the second of each)
        {"env_kwargs.laps": [1, 0]},
        {"env_kwargs.randomization": ["none", "nosuch"]},
        {"env_kwargs.path_error_scale_mm": [5.0, -1.0]},
    ]
    verdicts = []
    cases = []
    for target in targets:
        for value in rng.sample(WRONG_VALUES, 2 if quick else 4):
            cases.append((".".join(target), target, value))
    for values in grid_values:
        cases.append((f"grid: {values!r}", ("grid", "hyperparameters.learning_rate"), values))
    for space in search_spaces:
        cases.append((f"search: {space!r}", None, space))
    for grid in env_grids:
        cases.append((f"grid: {grid!r}", ("grid",), grid))
    for name, target, value in cases:
        data = json.loads(json.dumps(base))
        if target is None:
            data.pop("grid")
            data["search"] = {"num_samples": 2, "seed": 0, "space": value}
        else:
            node = data
            for part in target[:-1]:
                node = node.setdefault(part, {})
            node[target[-1]] = value
        path = work / "sweep.yaml"
        write_text(path, _dump(data))
        verdict = Verdict("config-types", f"sweep {name} = {value!r}"[:120])
        try:
            with contextlib.redirect_stderr(io.StringIO()):
                spec = load_sweep(path)
        except ValueError as error:
            if len(str(error).splitlines()) != 1:
                verdict.problems.append(f"{len(str(error).splitlines())} lines")
        except Exception as error:  # noqa: BLE001 - what the CLI would show as a traceback
            verdict.traceback = True
            verdict.problems.append(f"traceback: {type(error).__name__}: {error}"[:200])
        else:
            problem = _sweep_accepted_bad(spec)
            if problem:
                verdict.problems.append(f"accepted: {problem}")
        verdicts.append(verdict)
    return verdicts


def _sweep_accepted_bad(spec) -> str | None:
    """What an accepted sweep spec holds that no trial can use, else None: a resource
    that is not finite, or a configuration (every grid combination; every choice and
    bound of a search, each key alone) whose training config is invalid or whose env
    cannot be built (for configurations that set env values: the env is the judge)."""
    for key, value in spec.resources.items():
        if not math.isfinite(value):
            return f"resources.{key} = {value}"
    if spec.search is not None:
        for key, domain in spec.search["space"].items():
            ((kind, args),) = domain.items()
            what = "choice" if kind == "choice" else f"{kind} bound"
            for value in args:
                problem = _unusable(spec, {key: value})
                if problem:
                    return f"{key} {what} {value!r} {problem}"
        return None
    for variant in spec.variants():
        problem = _unusable(spec, variant.values)
        if problem:
            return f"grid configuration {variant.values} {problem}"
    return None


def _unusable(spec, values: dict) -> str | None:
    """Why a trial with `values` would fail at its start, else None."""
    try:
        config = spec.train_config(values)
    except ValueError:
        return "makes an invalid config"
    if any(str(key).startswith("env_kwargs.") for key in values):
        import irb140_env

        env_id = str(config.env_id).removeprefix("irb140_env:")
        try:
            irb140_env.env_class(env_id)(**config.env_constructor_kwargs()).close()
        except (ValueError, TypeError) as error:
            return f"makes an env the env refuses ({type(error).__name__}: {error})"[:200]
    return None


# --- the report ---------------------------------------------------------------------------


def run_class(klass: str, scratch: Path, args: argparse.Namespace) -> tuple[list[Verdict], float]:
    """The cases of one class in its own folder of `scratch`: (verdicts, wall time [s])."""
    t0 = time.monotonic()
    if klass == "disk-full":
        found = disk_full_cases(scratch, args.quick, args.tmpfs)
    elif klass == "signals":
        found = signal_cases(scratch, args.quick)
    elif klass == "corrupted":
        found = corrupted_cases(scratch, args.quick, args.sweep)
    else:
        found = config_type_cases(scratch, args.quick, args.sweep)
    return found, time.monotonic() - t0


def _print_class(klass: str, found: list[Verdict], seconds: float, verbose: bool) -> None:
    for v in found:
        if verbose or not v.clean:
            mark = "ok   " if v.clean else "KNOWN" if v.known else "FAIL "
            last = (v.stderr.strip().splitlines() or [""])[-1][:120]
            print(
                f"{mark} {v.seconds:5.1f} s  [{v.klass}] {v.name}  (exit {v.code}) {last}",
                flush=True,
            )
            for problem in v.problems:
                print(f"            {problem[:300]}", flush=True)
            if v.traceback and not v.known:  # the context, for a log of a CI run
                for line in v.stderr.strip().splitlines()[-12:]:
                    print(f"            | {line[:200]}", flush=True)
    print(f"  {klass}: {len(found)} cases in {seconds:.0f} s", flush=True)


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--only", nargs="+", choices=CLASSES, help="these classes")
    parser.add_argument("--quick", action="store_true", help="fewer cases a class (CI)")
    parser.add_argument(
        "--sweep",
        action=argparse.BooleanOptionalAction,
        default=True,
        help="include the sweep cases (Ray; default: yes)",
    )
    parser.add_argument("--strict", action="store_true", help="fail on the KNOWN failures too")
    parser.add_argument(
        "--tmpfs",
        action=argparse.BooleanOptionalAction,
        default=True,
        help="a full disk on a small tmpfs where root may mount one (default), else "
        "(--no-tmpfs) a per-file size limit",
    )
    parser.add_argument(
        "--jobs",
        type=int,
        default=1,
        help="classes run side by side in this many processes (default 1; each class's "
        "cases stay in order, in a folder of their own)",
    )
    parser.add_argument("-v", "--verbose", action="store_true", help="print every case")
    args = parser.parse_args()
    if args.jobs < 1:
        parser.error(f"--jobs must be >= 1, got {args.jobs}")
    classes = args.only or list(CLASSES)
    start = time.monotonic()
    verdicts: list[Verdict] = []
    with tempfile.TemporaryDirectory(prefix="irb140_qa_") as folder:
        scratch = Path(folder)
        if args.jobs == 1 or len(classes) == 1:
            for klass in classes:
                found, seconds = run_class(klass, scratch, args)
                _print_class(klass, found, seconds, args.verbose)
                verdicts += found
        else:
            # Forked workers (the script starts no thread before), the costliest class
            # first (CLASSES is in that order) so that the pool ends together.
            import multiprocessing
            from concurrent.futures import ProcessPoolExecutor

            context = multiprocessing.get_context("fork")
            with ProcessPoolExecutor(min(args.jobs, len(classes)), mp_context=context) as pool:
                futures = {
                    klass: pool.submit(run_class, klass, scratch, args)
                    for klass in sorted(classes, key=COST_ORDER.index)
                }
                for klass in classes:
                    found, seconds = futures[klass].result()
                    _print_class(klass, found, seconds, args.verbose)
                    verdicts += found
    print(
        f"\n{'class':<14} {'tried':>6} {'clean':>6} {'tracebacks':>11} {'data lost':>10} "
        f"{'partial':>8} {'other':>6} {'(known)':>8}"
    )
    for klass in [*classes, "all"]:
        chosen = [v for v in verdicts if klass in ("all", v.klass)]
        other = sum(
            1 for v in chosen if not v.clean and not (v.traceback or v.data_lost or v.partial)
        )
        print(
            f"{klass:<14} {len(chosen):>6} {sum(v.clean for v in chosen):>6} "
            f"{sum(v.traceback for v in chosen):>11} {sum(v.data_lost for v in chosen):>10} "
            f"{sum(v.partial for v in chosen):>8} {other:>6} "
            f"{sum(v.known is not None for v in chosen):>8}"
        )
    for name in sorted({v.known for v in verdicts if v.known}):
        print(f"(known) {name}: {KNOWN[name][0]}")
    print(f"{time.monotonic() - start:.0f} s")
    failing = [v for v in verdicts if v.fails or (args.strict and v.known)]
    return 1 if failing else 0


if __name__ == "__main__":
    sys.exit(main())
