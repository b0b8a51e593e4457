"""Tune the analytic baselines of one env version on each preset's training robots
(Optuna CMA-ES, `irb140_agents.baselines.tuning`) and write the tuned file the baseline names read.

For every preset (default: the version's tuning presets, `irb140_agents.env_versions`) and
baseline (default: every one in `irb140_agents.baselines.tuning.SEARCH_SPACES` whose base controller
the env has), `--trials` candidates, each `--robots` training robots (reset seeds
`--first-seed` ... + robots - 1, below the evaluation seeds >= 100000) of `--laps` laps,
run as one batch. Each result is merged into `--out` as soon as it is done (default:
the shipped `irb140_agents/configs/baselines_v<N>.yaml`; several processes, e.g. one a preset,
may write the same file). `best-fixed-gains` must end strictly inside the action range:
at a bound it is not written and the script exits 1 naming it.

`--measure` instead times one candidate evaluation (the start point of each baseline)
on `--robots` robots: one batch against one single env, episode after episode, each
with the env's construction (what a candidate with new constructor gains costs) and
without (a reused env, as best-fixed-gains' constant actions run), and prints the
ratio.

Run: python scripts/tune_baselines.py [--env-id ID] [--preset P ...] [--baseline B ...]
     [--trials N] [--patience N] [--robots N] [--laps N] [--sampler-seed S] [--env-kwargs JSON]
     [--out FILE] [--skip-done] [--measure]
"""

from __future__ import annotations

import argparse
import json
import sys
import time
from pathlib import Path

import numpy as np


def _supported(env_id: str, baselines: list[str]) -> tuple[list[str], dict[str, str]]:
    """The baselines whose base controller `env_id` has, and why the others are not."""
    from irb140_agents.baselines.tuning import SEARCH_SPACES
    from irb140_agents.evaluation.loop import make_env

    kept, skipped = [], {}
    for name in baselines:
        try:
            make_env(
                {"base_controller": SEARCH_SPACES[name].base_controller, "laps": 1},
                env_id=env_id,
            )
            kept.append(name)
        except ValueError as error:
            skipped[name] = str(error)
    return kept, skipped


def measure(
    env_id: str, baselines: list[str], robots: int, laps: int, preset: str, repeats: int = 3
) -> None:
    from irb140_agents.baselines.analytic import ConstantPolicy
    from irb140_agents.baselines.tuning import SEARCH_SPACES, training_seeds
    from irb140_agents.env_versions import per_joint_gains
    from irb140_agents.evaluation.loop import RobotRunner

    seeds = training_seeds(robots)
    per_joint = per_joint_gains(env_id)
    print(f"{env_id}, preset {preset!r}: one candidate = {robots} robots x {laps} laps")
    print(f"{'baseline':<26}{'batch':>9}{'single':>9}{'ratio':>7}{'batch+build':>13}"
          f"{'single+build':>14}{'ratio':>7}{'µs/step':>9}{'µs/step':>9}")  # fmt: skip
    for name in baselines:
        space = SEARCH_SPACES[name]
        kwargs, action = space.candidate(space.values(space.start(per_joint), per_joint))
        policy = ConstantPolicy(name, action, {"action_mode": "gains", **kwargs}, env_id)
        run_kwargs = {**policy.env_kwargs, "randomization": preset, "laps": laps}
        row = []
        for batch in (True, False):
            runner = RobotRunner(env_id, batch=batch)
            started = time.perf_counter()
            episodes, _ = runner.run(policy, seeds, run_kwargs)  # builds the env
            with_build = time.perf_counter() - started
            reused = np.inf
            for _ in range(repeats):  # the least of a few: other jobs share the cores
                started = time.perf_counter()
                runner.run(policy, seeds, run_kwargs)  # reuses it
                reused = min(reused, time.perf_counter() - started)
            runner.close()
            row.append((reused, with_build))
        (b, bb), (s, sb) = row
        steps = sum(e.steps for e in episodes)
        print(
            f"{name:<26}{b:>8.2f}s{s:>8.2f}s{s / b:>6.1f}x{bb:>12.2f}s{sb:>13.2f}s{sb / bb:>6.1f}x"
            f"{1e6 * b / steps:>9.0f}{1e6 * s / steps:>9.0f}  {steps} robot-steps, "
            f"{sum(e.terminated for e in episodes)} terminated"
        )


def main(argv: list[str] | None = None) -> int:
    from irb140_agents.baselines.tuning import (
        SEARCH_SPACES,
        BoundaryOptimum,
        check_interior,
        store_result,
        tuned_file_for,
    )
    from irb140_agents.baselines.tuning_table import (
        TuningJob,
        TuningSettings,
        run_table,
        stored_entry,
    )
    from irb140_agents.env_versions import latest_env_id, tuning_presets_for

    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--env-id", default=None, help="default: the latest version")
    parser.add_argument("--preset", action="append", default=None)
    parser.add_argument("--baseline", action="append", default=None, choices=list(SEARCH_SPACES))
    parser.add_argument("--trials", type=int, default=200, help="candidates per baseline")
    parser.add_argument(
        "--patience",
        type=int,
        default=None,
        help="stop a search once its best has not improved for this many trials",
    )
    parser.add_argument("--robots", type=int, default=16, help="training robots")
    parser.add_argument("--first-seed", type=int, default=0)
    parser.add_argument("--laps", type=int, default=3)
    parser.add_argument("--sampler-seed", type=int, default=0)
    parser.add_argument("--env-kwargs", type=json.loads, default={}, help="fixed env kwargs (JSON)")
    parser.add_argument(
        "--out", default=None, help="default: irb140_agents/configs/baselines_v<N>.yaml"
    )
    parser.add_argument("--no-batch", action="store_true", help="one episode after the other")
    parser.add_argument("--measure", action="store_true", help="time one candidate and exit")
    parser.add_argument("--quiet", action="store_true", help="no line per trial")
    parser.add_argument(
        "--skip-done",
        action="store_true",
        help="skip a baseline whose tuning on the preset is in --out already (a table run "
        "that resumes where it stopped)",
    )
    parser.add_argument(
        "--warm-file",
        action="append",
        default=[],
        metavar="FILE",
        help="tuned files to read a warm start from (besides --out), e.g. spong's for "
        "spong-adaptive",
    )
    parser.add_argument(
        "--warm-self",
        action="store_true",
        help="warm-start each baseline from its own earlier tuning in --warm-file (a "
        "re-tuning that can only match or improve on it)",
    )
    parser.add_argument(
        "--jobs",
        type=int,
        default=1,
        metavar="N",
        help="tunings side by side as Ray tasks of one CPU each, at most N at once (default "
        "1: one after another in this process); a job starts once the tunings its warm "
        "start reads are done (irb140_agents.baselines.tuning_table)",
    )
    parser.add_argument(
        "--address",
        default=None,
        metavar="ADDR",
        help="run the tasks on the Ray cluster at HOST:PORT or auto (as irb140 sweep)",
    )
    args = parser.parse_args(argv)
    if args.jobs < 1:
        parser.error(f"--jobs {args.jobs}: must be >= 1")
    env_id = args.env_id or latest_env_id()
    presets = args.preset or list(tuning_presets_for(env_id))
    baselines, skipped = _supported(env_id, args.baseline or list(SEARCH_SPACES))
    for name, why in skipped.items():
        print(f"skipped {name}: {why}")
    if args.measure:
        measure(env_id, baselines, args.robots, args.laps, presets[0])
        return 0
    out = Path(args.out) if args.out else tuned_file_for(env_id)
    jobs = []
    for preset in presets:
        for name in baselines:
            if args.skip_done and stored_entry([out], preset, name) is not None:
                print(f"{name} on {preset}: in {out} already (--skip-done)")
                continue
            jobs.append(TuningJob(preset, name))
    settings = TuningSettings(
        env_id=env_id,
        trials=args.trials,
        patience=args.patience,
        robots=args.robots,
        first_seed=args.first_seed,
        laps=args.laps,
        sampler_seed=args.sampler_seed,
        env_kwargs=args.env_kwargs,
        batch=not args.no_batch,
    )
    boundary: list[str] = []

    def on_result(job: TuningJob, result: dict) -> bool:
        training, interior = result["training"], result["interior"]
        print(
            f"{job}: objective {training['objective_mm_mean']:.4f} mm "
            f"(start {training['start_objective_mm_mean']:.4f} mm), RMS "
            f"{training['path_error_rms_mm_mean']:.4f} mm at speed/plan "
            f"{training['path_speed_ratio_mean']:.3f}, values "
            f"{json.dumps(result['values'])}, margin {interior['margin']:.3f}, "
            f"{result['search']['wall_time_s']:.0f} s",
            flush=True,
        )
        try:
            check_interior(result)
        except BoundaryOptimum as error:
            print(f"NOT WRITTEN: {error}", file=sys.stderr)
            boundary.append(str(error))
            return False
        store_result(out, result)
        print(f"wrote {job} into {out}", flush=True)
        return True

    started = time.perf_counter()
    try:
        failures = run_table(
            jobs,
            settings,
            out,
            on_result=on_result,
            warm_files=[Path(f) for f in args.warm_file],
            warm_self=args.warm_self,
            parallel=args.jobs,
            address=args.address,
            log=None if args.quiet and args.jobs == 1 and args.address is None else print,
        )
    except ValueError as error:
        print(f"tune_baselines.py: error: {error}", file=sys.stderr)
        return 2
    print(f"total {time.perf_counter() - started:.0f} s")
    failed = [f"{job}: {why}" for job, why in failures.items() if why != "not stored"]
    for line in failed:
        print(f"FAILED {line}", file=sys.stderr)
    if boundary or failed:
        print(
            f"{len(boundary)} optimum(s) at a bound, not written; {len(failed)} job(s) failed",
            file=sys.stderr,
        )
        return 1
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
