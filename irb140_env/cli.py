"""The `irb140` command line: one subcommand per job.

`info`, `plan` and `simulate` are this package's; other installed packages contribute
subcommands through the entry-point group `irb140.commands` (`irb140_agents`: `train`,
`evaluate`, `demo`), each an `add_parser(subparsers)` function.

Bad arguments exit with code 2 and one line on stderr, as argparse does, without the
usage block. Ctrl-C and SIGTERM exit 130 with one line, at any moment: the console
script (`irb140_launcher`) handles them from its first instruction, while this module
and the subcommands load; once the arguments are parsed they raise `Interrupted` inside
the command, so that its clean-ups run (an atomic write removes its temporary file).
"""

from __future__ import annotations

import argparse
import json
import os
import signal
import sys
import threading
import zipfile
from collections.abc import Callable, Sequence
from typing import Any

import numpy as np

from .argtypes import MAX_PAYLOAD_KG, number

__all__ = ["main", "build_parser", "ENTRY_POINT_GROUP", "INTERRUPTED", "Interrupted"]

INTERRUPTED = 130
"""The exit code after Ctrl-C or SIGTERM (= `irb140_launcher.INTERRUPTED`)."""


class _Parser(argparse.ArgumentParser):
    """An ArgumentParser whose errors are a single line: `irb140 <cmd>: error: ...`."""

    def error(self, message: str) -> None:  # type: ignore[override]
        self.exit(2, f"{self.prog}: error: {message}\n")


def _info(args: argparse.Namespace) -> int:
    from .robot import ASSUMPTIONS, FACTS, Dynamics, RobotParams, build_model

    params = RobotParams.nominal()
    if args.payload:
        params = params.with_payload(args.payload)
    model = build_model(params)
    link3 = params.link3_with_payload()
    stretched = np.array([0.0, np.pi / 2, -np.pi / 2])
    gravity_nm = Dynamics(params).gravity(stretched)
    report = {
        "dh_a_d_alpha_offset": params.dh.round(6).tolist(),
        "q_min_rad": params.q_min_rad.tolist(),
        "q_max_rad": params.q_max_rad.tolist(),
        "qd_max_rad_s": params.qd_max_rad_s.tolist(),
        "tau_max_nm": params.tau_max_nm.tolist(),
        "coulomb_nm": params.coulomb_nm.tolist(),
        "viscous_nm_s_rad": params.viscous_nm_s_rad.tolist(),
        "armature_kg_m2": params.armature_kg_m2.tolist(),
        "link_masses_kg": [round(b.mass_kg, 4) for b in params.body_inertials()],
        "link3_lumped_mass_kg": round(link3.mass_kg, 4),
        "link3_lumped_com_m": link3.com_m.round(5).tolist(),
        "payload_kg": params.payload.mass_kg,
        "moving_mass_kg": round(params.moving_mass_kg, 4),
        "stretched_pose_rad": stretched.round(4).tolist(),
        "gravity_torque_stretched_nm": gravity_nm.round(3).tolist(),
        "physics_timestep_s": model.opt.timestep,
        "facts": FACTS,
        "assumptions": ASSUMPTIONS,
    }
    if args.json:
        print(json.dumps(report, indent=2))
        return 0
    width = max(len(k) for k in report)
    print("ABB IRB 140, axes 1-3 (wrist locked at zero)")
    for key, value in report.items():
        if key in ("facts", "assumptions"):
            continue
        print(f"  {key:<{width}}  {value}")
    print("Facts (source):")
    for key, source in FACTS.items():
        print(f"  {key}: {source}")
    print("Assumptions (configurable in RobotParams):")
    for key, reason in ASSUMPTIONS.items():
        print(f"  {key}: {reason}")
    return 0


def _add_info(subparsers) -> None:
    parser = subparsers.add_parser(
        "info", help="print the robot's parameters, facts and assumptions"
    )
    parser.add_argument(
        "--payload",
        type=_non_negative_float,
        default=0.0,
        metavar="KG",
        help="payload at the flange [kg] (default 0)",
    )
    parser.add_argument("--json", action="store_true", help="print one JSON object")
    parser.set_defaults(handler=_info)


_non_negative_float = number(0.0, MAX_PAYLOAD_KG, what=f"a payload in [0, {MAX_PAYLOAD_KG:g}] kg")


def _add_plan(subparsers) -> None:
    from .commands.plan import add_parser

    add_parser(subparsers)


def _add_simulate(subparsers) -> None:
    from .commands.simulate import add_parser

    add_parser(subparsers)


ENTRY_POINT_GROUP = "irb140.commands"

# irb140_env's own subcommands; other packages (irb140_agents: train, evaluate, demo, ...) add
# theirs through the entry-point group ENTRY_POINT_GROUP, so that this layer never
# imports them.
_COMMANDS: list[Callable] = [_add_info, _add_plan, _add_simulate]


def _plugin_commands() -> list[Callable]:
    """The `add_parser(subparsers)` functions registered under ENTRY_POINT_GROUP by the
    installed distributions, sorted by subcommand name (entry points have no order)."""
    from importlib.metadata import entry_points

    found = sorted(entry_points(group=ENTRY_POINT_GROUP), key=lambda point: point.name)
    return [point.load() for point in found]


def build_parser() -> argparse.ArgumentParser:
    parser = _Parser(prog="irb140", description=__doc__.splitlines()[0])
    subparsers = parser.add_subparsers(dest="command", required=True, parser_class=_Parser)
    for add in [*_COMMANDS, *_plugin_commands()]:
        add(subparsers)
    return parser


# Failures a user can cause: bad values argparse could not see (a circle out of reach),
# a planner that finds no profile, a path that cannot be written, a damaged model file.
EXPECTED_ERRORS = (ValueError, RuntimeError, OSError, EOFError, MemoryError, zipfile.BadZipFile)


class Interrupted(KeyboardInterrupt):
    """SIGINT or SIGTERM during a command (`signum`): a KeyboardInterrupt, so that the
    command's `finally` blocks and `except KeyboardInterrupt` clean-ups run (an atomic
    write removes its temporary file, a training saves a checkpoint) rather than the
    process dying inside a write, as SIGTERM's default action does."""

    def __init__(self, signum: int) -> None:
        super().__init__(signal.Signals(signum).name)
        self.signum = signum


class _CommandSignals:
    """While a command runs (in the main thread): SIGINT and SIGTERM raise `Interrupted`
    and are remembered in `signum`, so that whatever a late import or a library turns
    the interruption into (an ImportError from inside a C extension, say) still ends as
    an interruption. A command may install its own handlers meanwhile (`train` does).

    On leaving: `console` (the process ends next) ignores both signals, since the
    outcome is decided and a late Ctrl-C must not add a traceback while Python shuts
    down; otherwise (`main` called from Python) the previous handlers come back."""

    def __init__(self, console: bool) -> None:
        self.console = console
        self.signum: int | None = None
        self._previous: dict[int, Any] = {}

    def _handle(self, signum: int, frame: object) -> None:
        self.signum = signum
        raise Interrupted(signum)

    def __enter__(self) -> _CommandSignals:
        if threading.current_thread() is threading.main_thread():
            for signum in (signal.SIGINT, signal.SIGTERM):
                self._previous[signum] = signal.signal(signum, self._handle)
        return self

    def __exit__(self, *exc: object) -> None:
        for signum, previous in self._previous.items():
            if self.console:
                previous = signal.SIG_IGN
            signal.signal(signum, signal.SIG_DFL if previous is None else previous)


def main(
    argv: Sequence[str] | None = None, *, startup: Any = None, console: bool | None = None
) -> int:
    """Run `irb140 ARGV`. Returns the exit code: 0, or 2 with one line on stderr for any
    expected failure (never a traceback), 130 with one line on Ctrl-C or SIGTERM.

    `startup`: the console script's `irb140_launcher.Startup`, which has handled both
    signals from the process's first instruction, while the subcommands' modules load
    (torch, SB3, MuJoCo: seconds); it is ended once the arguments are parsed, and from
    then on the signals raise `Interrupted` inside the command, whose clean-ups run.
    `console` (default: whether `startup` or no `argv` is given, as by a console script
    or `python -m irb140_env.cli`): the process ends after this call (see
    `_CommandSignals`). Called from Python, a KeyboardInterrupt while the parser is
    built is one line too."""
    if console is None:
        console = startup is not None or argv is None
    argv = sys.argv[1:] if argv is None else list(argv)
    command = next((word for word in argv if not word.startswith("-")), None)
    prefix = f"irb140 {command}" if command else "irb140"
    signals = _CommandSignals(console)
    try:
        args = build_parser().parse_args(argv)
        prefix = f"irb140 {args.command}"
        with signals:
            if startup is not None:
                startup.end()  # a signal it held back is delivered here, to `signals`
            return args.handler(args)
    except BrokenPipeError:  # `irb140 info | head`: the reader left, not an error of ours
        devnull = os.open(os.devnull, os.O_WRONLY)
        os.dup2(devnull, sys.stdout.fileno())
        return 1
    except BaseException as error:
        if isinstance(error, KeyboardInterrupt) or signals.signum is not None:
            what = "terminated" if signals.signum == signal.SIGTERM else "interrupted"
            print(f"{prefix}: {what}", file=sys.stderr)
            return INTERRUPTED
        if isinstance(error, EXPECTED_ERRORS):
            print(f"{prefix}: error: {_one_line(error)}", file=sys.stderr)
            return 2
        raise


def _one_line(error: BaseException) -> str:
    if isinstance(error, OSError) and error.strerror and error.filename is not None:
        return f"{error.strerror}: {error.filename!r}"
    if isinstance(error, MemoryError):
        return "out of memory (ask for fewer laps, episodes or steps)"
    text = " ".join(str(error).split())
    return text or type(error).__name__


if __name__ == "__main__":
    sys.exit(main())
