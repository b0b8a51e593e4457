"""The `irb140 sweep` subcommand: seeds x hyperparameters x env variants on Ray Tune.

Importing this module imports neither Ray, torch nor Stable-Baselines3: the handler does.
Bad input exits with code 2 and one line (a `ValueError` caught by `irb140_env.cli`); an
interrupted sweep exits with 130 and the command that continues it; a sweep with failed
trials exits with 1; a full disk exits with 2 and one line naming the sweep folder, what
became of Tune's state and how to continue once there is room.
"""

from __future__ import annotations

import argparse
import shlex
import sys
from pathlib import Path

from irb140_env.argtypes import integer, output_dir, output_file

__all__ = ["add_sweep_parser"]

_positive_int = integer(1, what="an integer >= 1")


def add_sweep_parser(subparsers) -> None:
    parser = subparsers.add_parser(
        "sweep",
        help="train seeds x hyperparameters x env variants on Ray Tune (local or a cluster)",
        description="Run the sweep described by a sweep YAML (configs/sweep_<name>.yaml) on "
        "Ray Tune: every trial is one `irb140 train` run in its own folder under "
        "OUT/trials/; grids and seed sweeps on Tune's grid, searches with Optuna, ASHA early "
        "stopping. Prints the table (IQM of the metric across seeds with a 95% bootstrap "
        "CI, median, min/max, best trial) and writes OUT/results.json and "
        "OUT/learning_curves.png.",
    )
    parser.add_argument("--config", required=True, metavar="SWEEP.yaml", help="sweep YAML")
    parser.add_argument(
        "--address",
        default=None,
        metavar="ADDR",
        help="join the Ray cluster at HOST:PORT (ray start --head), ray://HOST:PORT or auto "
        "(default: an embedded Ray with this machine's CPUs)",
    )
    parser.add_argument(
        "--out",
        type=output_dir,
        default=None,
        metavar="DIR",
        help="sweep folder (default runs/sweeps/<name>)",
    )
    parser.add_argument(
        "--resume",
        action="store_true",
        help="continue the interrupted sweep in --out (finished trials are kept)",
    )
    parser.add_argument(
        "--json", type=output_file, default=None, metavar="FILE", help="also write the report here"
    )
    parser.add_argument(
        "--timesteps",
        type=_positive_int,
        default=None,
        metavar="N",
        help="env steps per trial (default: the sweep's)",
    )
    parser.add_argument(
        "--quiet", action="store_true", help="no Tune progress output, only the table"
    )
    parser.set_defaults(handler=_sweep)


def _sweep(args: argparse.Namespace) -> int:
    from ..sweeps.config import load_sweep

    spec = load_sweep(args.config)
    if args.timesteps is not None:
        spec = spec.with_timesteps(args.timesteps)
    out = Path(args.out) if args.out else Path("runs") / "sweeps" / spec.name

    from ..sweeps.results import format_table, plot_learning_curves, summarize, write_json
    from ..sweeps.sweep import SweepDiskFull, run_sweep

    try:
        run = run_sweep(
            spec, out, address=args.address, resume=args.resume, verbose=0 if args.quiet else 1
        )
    except KeyboardInterrupt:  # before or after Tune's own Ctrl-C handling
        print(f"irb140 sweep: interrupted; continue with: {_resume_command(args)}", file=sys.stderr)
        return 130
    except SweepDiskFull as error:  # one line (exit 2), as `irb140 train` on a full disk
        if error.aside is not None and spec.search is not None:
            then = "start it afresh with another --out"
        else:
            then = f"continue with: {_resume_command(args)}"
        trials = error.out / "trials"
        kept = f"; the trained trials stay in {trials}" if trials.is_dir() else ""
        raise ValueError(f"{error}{kept}; once there is room, {then}") from None
    report = summarize(run)
    write_json(report, run.out / "results.json")
    figure = plot_learning_curves(run, run.out / "learning_curves.png")
    print(format_table(report))
    print(f"wrote {run.out / 'results.json'}, {figure}")
    if args.json:
        write_json(report, args.json)
        print(f"wrote {args.json}")
    if run.interrupted:
        done = len(run.finished)
        print(
            f"irb140 sweep: interrupted with {done}/{spec.n_trials()} trials finished; "
            f"continue with: {_resume_command(args)}",
            file=sys.stderr,
        )
        return 130
    if run.errored:
        ids = ", ".join(t.trial_id for t in run.errored)
        print(
            f"irb140 sweep: {len(run.errored)} trial(s) failed after {spec.max_failures} "
            f"retries ({ids}); see {run.out / 'tune'}/<trial>/error.txt, rerun them with "
            f"{_resume_command(args)}",
            file=sys.stderr,
        )
        return 1
    return 0


def _resume_command(args: argparse.Namespace) -> str:
    words = ["irb140", "sweep", "--config", args.config]
    out = args.out or str(Path("runs") / "sweeps" / Path(args.config).stem)
    words += ["--out", out]
    if args.address:
        words += ["--address", args.address]
    if args.timesteps is not None:
        words += ["--timesteps", str(args.timesteps)]
    return shlex.join([*words, "--resume"])
