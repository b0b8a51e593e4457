"""Bad input for every `irb140` subcommand: each must exit with code 2 and one line on stderr.

Runs 212 bad command lines (info, plan, simulate, train, evaluate, demo, sweep) in a scratch
folder, in this process (`irb140_env.cli.main`, fast) or one subprocess each
(`--subprocess`: the console script as pip writes it for this checkout's
`[project.scripts]`, what a user sees, ~1 s a case). A case fails on a traceback (an
exception out of `main`, or "Traceback" on stderr), an exit code other than 2, anything
but one line on stderr, or a run longer than `--timeout` seconds (bad input that started
the work). Exits 1 listing the failures, 0 when there are none.

Run: python scripts/fuzz_cli.py [--subprocess] [--only SUBCOMMAND ...] [--timeout S] [-v]
"""

from __future__ import annotations

import argparse
import contextlib
import io
import os
import signal
import subprocess
import sys
import tempfile
import time
import zipfile
from dataclasses import dataclass
from pathlib import Path

from irb140_env.files import write_text

ROOT = Path(__file__).resolve().parents[1]

# A small, valid training config: a case that wrongly starts training ends in seconds
# (and exits 0, which the fuzz reports) instead of running for hours.
GOOD_CONFIG = """\
algorithm: PPO
env_kwargs: {action_mode: gains, randomization: none, laps: 1}
n_envs: 1
vec_env: dummy
timesteps: 64
policy_kwargs: {net_arch: [8]}
hyperparameters: {n_steps: 64, batch_size: 64, n_epochs: 1}
eval: {episodes: 1, freq: 1000000}
checkpoint_freq: 1000000
"""


def _config(**changes: str) -> str:
    """GOOD_CONFIG with top-level lines replaced or added (`key: value` as YAML text)."""
    lines = {line.split(":", 1)[0]: line for line in GOOD_CONFIG.splitlines()}
    for key, value in changes.items():
        lines[key] = f"{key}: {value}"
    return "\n".join(lines.values()) + "\n"


FIXTURE_FILES = {
    "good.yaml": GOOD_CONFIG,
    "garbage.yaml": "algorithm: [PPO\n  ::: not yaml",
    "empty.yaml": "",
    "list.yaml": "- PPO\n- SAC\n",
    "unknown_key.yaml": _config(learning_rate="0.001"),
    "bad_algorithm.yaml": _config(algorithm="DQN"),
    "bad_env_kwarg.yaml": _config(env_kwargs="{bogus: 1}"),
    "bad_env_value.yaml": _config(env_kwargs="{action_mode: torque}"),
    "bad_hyper.yaml": _config(hyperparameters="{bogus: 1}"),
    "neg_n_steps.yaml": _config(hyperparameters="{n_steps: -64}"),
    "zero_eval_episodes.yaml": _config(eval="{episodes: 0, freq: 1000}"),
    "neg_seed.yaml": _config(seed="-3"),
    "bad_net_arch.yaml": _config(policy_kwargs="{net_arch: [-8]}"),
    "bad_env_id.yaml": _config(env_id="IRB140/Nope-v0"),
    "zero_timesteps.yaml": _config(timesteps="0"),
    "bad_vec_env.yaml": _config(vec_env="threads"),
    "bad_normalize.yaml": _config(normalize="{bogus: true}"),
    "bad_randomization.yaml": _config(env_kwargs="{randomization: {payload_kg: [0, x]}}"),
    "a_file": "not a folder\n",
    "notes.txt": "not a model\n",
    "corrupt.zip": "PK\x03\x04 this is not a zip archive",
    "tuned_not_a_number.yaml": "format: 1\nenv_id: IRB140/CircleTracking-v1\npresets:\n"
    "  paper:\n    best-fixed-gains:\n      env_kwargs: {action_mode: gains}\n"
    "      action: [abc, 0, 0, 0, 0, 0]\n",
}
# Sweeps: the shipped smoke sweep with one thing wrong each.
SMOKE_SWEEP = """\
train_config: ppo_gains.yaml
overrides: {n_envs: 1, vec_env: dummy, env_kwargs.laps: 1}
timesteps: 256
seeds: 2
grid:
  hyperparameters.learning_rate: [0.0003, 0.001]
metric: path_error_rms_mm_mean
resources: {cpu: 1}
"""
FIXTURE_FILES.update(
    {
        "sweep_unknown_key.yaml": SMOKE_SWEEP + "bogus: 1\n",
        "sweep_zero_seeds.yaml": SMOKE_SWEEP.replace("seeds: 2", "seeds: 0"),
        "sweep_empty_grid.yaml": SMOKE_SWEEP.split("grid:")[0] + "grid: {}\n",
        "sweep_bad_train.yaml": SMOKE_SWEEP.replace("ppo_gains.yaml", "missing.yaml"),
        "sweep_bad_path.yaml": SMOKE_SWEEP.replace("learning_rate", "bogus_rate"),
    }
)
LONG_NAME = "x" * 300  # longer than a file name may be


def make_fixtures(folder: Path) -> None:
    """The files and folders the cases refer to, inside `folder`."""
    for name, text in FIXTURE_FILES.items():
        write_text(folder / name, text)
    (folder / "a_dir").mkdir()
    (folder / "empty_run").mkdir()
    with zipfile.ZipFile(folder / "no_config.zip", "w") as archive:
        archive.writestr("model.zip", b"not a model")
    with zipfile.ZipFile(folder / "bad_model.zip", "w") as archive:
        archive.writestr("config.yaml", GOOD_CONFIG)
        archive.writestr("model.zip", b"not a model")
    (folder / "loop").symlink_to("loop")  # a link to itself
    (folder / "dangling.json").symlink_to("gone/report.json")  # a link to nothing


def _cases() -> list[list[str]]:
    cases: list[list[str]] = [[], ["bogus"], ["--bogus"], ["info", "--bogus"]]
    # info
    cases += [
        ["info", "--payload", v] for v in ("-1", "abc", "nan", "inf", "-inf", "1e6", "1e400", "")
    ]
    cases += [["info", "--payload"], ["info", "--json", "extra"]]
    # plan
    plan = [
        ["--planner", "foo"],
        ["--constraints", "foo"],
        ["--radius", "0"],
        ["--radius", "-1"],
        ["--radius", "0.001"],
        ["--radius", "5"],
        ["--radius", "nan"],
        ["--radius", "1e400"],
        ["--center", "1", "2"],
        ["--center", "a", "b", "c"],
        ["--center", "5", "5", "5"],
        ["--center", "0", "0", "0"],
        ["--center", "0.65", "0", "inf"],
        ["--payload", "-1"],
        ["--payload", "30"],
        ["--payload", "1e9"],
        ["--torque-margin", "0"],
        ["--torque-margin", "1.5"],
        ["--torque-margin", "0.01"],
        ["--torque-margin", "-0.5"],
        ["--planner", "bezier", "--payload", "2"],
        ["--planner", "velocity-bound", "--torque-margin", "0.5"],
        ["--plot", "a_file"],
        ["--plot", "a_file/sub"],
        ["--plot", ""],
        ["--plot", "loop/sub"],
        ["--plot", LONG_NAME],
        ["--json", "extra"],
        ["--radius", "1e308"],
        ["--center", "1e308", "0", "0"],
        ["--constraints", "velocity", "--payload", "5"],
        ["--constraints", "velocity", "--torque-margin", "0.5"],
    ]
    cases += [["plan", *c] for c in plan]
    # simulate
    simulate = [
        ["--controller", "foo"],
        ["--scenario", "foo"],
        ["--planner", "foo"],
        ["--friction", "foo"],
        ["--integrator", "foo"],
        *(["--laps", v] for v in ("0", "0.5", "-1", "1e9", "nan", "abc", "inf")),
        ["--kp", "1", "2"],
        ["--kp", "-1"],
        ["--kp", "1e300"],
        ["--kp"],
        ["--kd", "1", "2", "3", "4"],
        ["--kd", "nan"],
        *(["--control-period", v] for v in ("0", "0.0045", "10", "-0.004", "abc")),
        *(["--physics-step", v] for v in ("0.002", "0", "1e-9", "0.0003", "-1")),
        ["--variation", "100"],
        ["--variation", "-150"],
        ["--variation", "abc"],
        ["--scenario", "link3-mass", "--variation", "-100"],
        ["--encoder-noise", "-1"],
        ["--encoder-noise", "nan"],
        ["--velocity-filter", "0"],
        ["--velocity-filter", "-5"],
        ["--plot", "a_file"],
        ["--plot", "a_file/sub"],
        ["--plot", "loop"],
        ["--laps", "1000", "--control-period", "0.001"],
        ["--laps", "1000", "--physics-step", "0.0005"],
        ["--delay", "extra"],
        ["--physics-step", "1e-320"],
        ["--delay", "--delay-samples", "0"],
        ["--controller", "pid", "--controller-options", '{"ki": true}'],
        ["--controller", "pid", "--controller-options", '{"ki": ["abc"]}'],
    ]
    cases += [["simulate", *c] for c in simulate]
    # train (validation of configs and runs: see issue 14, items 1-2)
    train = [
        [],
        ["--config"],
        ["--config", "missing.yaml"],
        ["--config", "a_dir"],
        ["--config", "garbage.yaml"],
        ["--config", "notes.txt"],
        ["--config", "corrupt.zip"],
        *(
            ["--config", name]
            for name in FIXTURE_FILES
            if name.endswith(".yaml") and name not in ("good.yaml", "garbage.yaml")
        ),
        ["--config", "good.yaml", "--timesteps", "0"],
        ["--config", "good.yaml", "--timesteps", "-5"],
        ["--config", "good.yaml", "--timesteps", "abc"],
        ["--config", "good.yaml", "--seed", "-1"],
        ["--config", "good.yaml", "--resume", "missing.zip"],
        ["--config", "good.yaml", "--resume", "corrupt.zip", "--out", "run_resume"],
        ["--config", "good.yaml", "--resume", "notes.txt", "--out", "run_resume2"],
        ["--config", "good.yaml", "--out", "a_file"],
        ["--config", "good.yaml", "--out", "a_file/sub"],
        ["--config", "good.yaml", "--out", ""],
    ]
    cases += [["train", *c] for c in train]
    # evaluate
    evaluate = [
        [],
        ["--policy"],
        ["--policy", "foo"],
        ["--policy", "pretrained:foo"],
        ["--policy", "missing.zip"],
        ["--policy", "runs/missing"],
        ["--policy", "corrupt.zip"],
        ["--policy", "no_config.zip"],
        ["--policy", "bad_model.zip"],
        ["--policy", "notes.txt"],
        ["--policy", "empty_run"],
        ["--policy", "orbital", "--policy", "foo"],
        *(["--policy", "orbital", "--episodes", v] for v in ("0", "-1", "1e3", "100000", "x")),
        *(["--policy", "orbital", "--laps", v] for v in ("0", "100000", "1.5", "-2")),
        ["--policy", "orbital", "--episodes", "5000", "--laps", "3"],
        ["--policy", "orbital", "--randomization", "foo"],
        ["--policy", "orbital", "--seed", "-1"],
        ["--policy", "orbital", "--json", "a_dir"],
        ["--policy", "orbital", "--json", "a_dir/"],
        ["--policy", "orbital", "--json", "a_file/report.json"],
        ["--policy", "orbital", "--json", ""],
        ["--policy", "orbital", "--json", LONG_NAME],
        ["--policy", "orbital", "--plot", "a_file"],
        ["--policy", "orbital", "--plot", "a_file/sub"],
        # env versions, their presets and the tuned baselines
        ["--policy", "orbital", "--env-id", "IRB140/Nope-v0"],
        ["--policy", "orbital", "--env-id", ""],
        ["--policy", "orbital", "--randomization", "industrial-ish"],
        [
            "--policy",
            "orbital",
            "--env-id",
            "IRB140/CircleTracking-v0",
            "--randomization",
            "held-out",
        ],
        ["--policy", "best-fixed-gains:huge"],
        ["--policy", "best-fixed-gains:"],
        ["--policy", "orbital", "--tuned", "missing.yaml"],
        ["--policy", "orbital", "--tuned", "a_dir"],
        ["--policy", "pid", "--tuned", "empty.yaml"],
        ["--policy", "computed-torque", "--tuned", "garbage.yaml"],
        ["--policy", "best-fixed-gains:paper", "--tuned", "list.yaml"],
        ["--policy", "best-fixed-gains:paper", "--tuned", "tuned_not_a_number.yaml"],
        ["--policy", "orbital", "--plot", "x.png"],
        ["--policy", "orbital", "--json", "dangling.json"],
        ["--policy", "pretrained:gains-v1", "--env-id", "IRB140/CircleTrackingResidual-v1"],
        # --explain
        ["--explain"],
        ["--explain", "foo"],
        ["--explain", "pretrained:residual"],
        ["--explain", "orbital", "--policy", "pdplus"],
        ["--explain", "orbital", "--plot", "a_file"],
        ["--explain", "orbital", "--plot", "a_dir", "--laps", "0"],
        ["--explain", "orbital", "--episodes", "0"],
        ["--explain", "orbital", "--randomization", "foo"],
    ]
    cases += [["evaluate", *c] for c in evaluate]
    # demo
    demo = [
        *(["--episodes", v] for v in ("0", "-3", "100000", "5000", "abc")),
        ["--randomization", "foo"],
        ["--seed", "-1"],
        ["--seed", "abc"],
        ["--out", "a_file"],
        ["--out", "a_file/sub"],
        ["--out", ""],
        ["--out", "loop/sub"],
        ["extra"],
    ]
    cases += [["demo", *c] for c in demo]
    # sweep (a case it wrongly accepts starts Ray Tune: the timeout reports it)
    sweep = [
        [],
        ["--config", "missing.yaml"],
        ["--config", "garbage.yaml"],
        ["--config", "list.yaml"],
        *(["--config", name] for name in FIXTURE_FILES if name.startswith("sweep_")),
        ["--config", "sweep_smoke", "--timesteps", "0"],
        ["--config", "sweep_smoke", "--json", "a_dir"],
        ["--config", "sweep_smoke", "--json", "a_file/report.json"],
        ["--config", "sweep_smoke", "--out", "a_file"],
        ["--config", "sweep_smoke", "--out", ""],
    ]
    cases += [["sweep", *c] for c in sweep]
    return cases


CASES = _cases()
SUBCOMMANDS = ("info", "plan", "simulate", "train", "evaluate", "demo", "sweep")


@dataclass
class Outcome:
    argv: list[str]
    code: int | None
    stderr: str
    traceback: str | None = None
    seconds: float = 0.0

    @property
    def problem(self) -> str | None:
        """What is wrong with this outcome (None: exit 2 and one line on stderr)."""
        if self.traceback is not None:
            return f"traceback: {self.traceback}"
        if "Traceback" in self.stderr:
            return "traceback on stderr"
        if self.code != 2:
            return f"exit code {self.code}, expected 2"
        lines = self.stderr.strip().splitlines()
        if len(lines) != 1:
            return f"{len(lines)} lines on stderr, expected 1"
        return None


class _Timeout(BaseException):
    """Raised in the case by SIGALRM (a BaseException: no `except Exception` eats it)."""


def run_in_process(argv: list[str], timeout_s: float) -> Outcome:
    """`irb140_env.cli.main(argv)` with stdout and stderr captured."""
    from irb140_env.cli import main

    def alarm(signum, frame):
        raise _Timeout

    out, err = io.StringIO(), io.StringIO()
    previous = signal.signal(signal.SIGALRM, alarm)
    signal.setitimer(signal.ITIMER_REAL, timeout_s)
    start = time.perf_counter()
    code, trace = None, None
    try:
        with contextlib.redirect_stdout(out), contextlib.redirect_stderr(err):
            code = main(argv)
    except SystemExit as exit_:
        code = exit_.code if isinstance(exit_.code, int) else (0 if exit_.code is None else 1)
    except _Timeout:
        trace = f"still running after {timeout_s:g} s (bad input started the work)"
    except Exception as error:  # what the user would see as a traceback
        trace = f"{type(error).__name__}: {error}"
    finally:
        signal.setitimer(signal.ITIMER_REAL, 0)
        signal.signal(signal.SIGALRM, previous)
    return Outcome(argv, code, err.getvalue(), trace, time.perf_counter() - start)


def console_command(root: Path = ROOT) -> list[str]:
    """The `irb140` console script of the checkout `root`, as pip writes it from its
    `[project.scripts]` entry, as a command line: `python -c SCRIPT` (append ARGV)."""
    import tomllib

    entry = tomllib.loads((root / "pyproject.toml").read_text())["project"]["scripts"]["irb140"]
    module, function = entry.split(":")
    script = f"import sys\nfrom {module} import {function}\nsys.exit({function}())\n"
    return [sys.executable, "-c", script]


def checkout_environment(root: Path = ROOT) -> dict[str, str]:
    """This process's environment with the checkout `root` first on the module path."""
    path = os.pathsep.join([str(root), os.environ.get("PYTHONPATH", "")])
    return {**os.environ, "PYTHONPATH": path}


def run_in_subprocess(argv: list[str], timeout_s: float) -> Outcome:
    """`irb140 ARGV` through the console script, as a user runs it."""
    start = time.perf_counter()
    try:
        result = subprocess.run(
            [*console_command(), *argv],
            capture_output=True,
            text=True,
            timeout=timeout_s,
            env=checkout_environment(),
        )
    except subprocess.TimeoutExpired:
        trace = f"still running after {timeout_s:g} s (bad input started the work)"
        return Outcome(argv, None, "", trace, time.perf_counter() - start)
    return Outcome(argv, result.returncode, result.stderr, None, time.perf_counter() - start)


def run_cases(
    cases: list[list[str]], subprocesses: bool = False, timeout_s: float = 60.0, log=None
) -> list[Outcome]:
    """Run `cases` in a scratch folder with the fixtures (the working directory is
    restored afterwards)."""
    run = run_in_subprocess if subprocesses else run_in_process
    outcomes = []
    cwd = os.getcwd()
    with tempfile.TemporaryDirectory(prefix="irb140_fuzz_") as folder:
        make_fixtures(Path(folder))
        os.chdir(folder)
        try:
            for argv in cases:
                outcome = run(argv, timeout_s)
                outcomes.append(outcome)
                if log is not None:
                    log(outcome)
        finally:
            os.chdir(cwd)
    return outcomes


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--subprocess", action="store_true", help="one subprocess a case")
    parser.add_argument("--only", nargs="+", choices=SUBCOMMANDS, help="these subcommands")
    parser.add_argument("--timeout", type=float, default=60.0, help="seconds a case (60)")
    parser.add_argument("-v", "--verbose", action="store_true", help="print every case")
    args = parser.parse_args()
    cases = [c for c in CASES if not args.only or (c and c[0] in args.only)]

    def log(outcome: Outcome) -> None:
        if args.verbose or outcome.problem:
            mark = "FAIL" if outcome.problem else "ok  "
            detail = outcome.problem or outcome.stderr.strip()
            print(
                f"{mark} {outcome.seconds:5.1f} s  irb140 {' '.join(outcome.argv)}\n"
                f"            {detail[:300]}",
                flush=True,
            )

    start = time.perf_counter()
    outcomes = run_cases(cases, args.subprocess, args.timeout, log)
    failures = [o for o in outcomes if o.problem]
    tracebacks = sum(o.traceback is not None or "Traceback" in o.stderr for o in failures)
    per_command = {name: sum(o.argv[:1] == [name] for o in outcomes) for name in SUBCOMMANDS}
    print(
        f"{len(outcomes)} bad command lines ({per_command}) in "
        f"{time.perf_counter() - start:.1f} s: {len(failures)} failed, {tracebacks} tracebacks"
    )
    for outcome in failures:
        print(f"  FAIL irb140 {' '.join(outcome.argv)}: {outcome.problem}")
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
