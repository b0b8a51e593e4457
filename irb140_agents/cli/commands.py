"""The `irb140 train`, `irb140 evaluate` and `irb140 demo` subcommands.

Importing this module imports neither torch nor Stable-Baselines3: the handlers do.
Bad input exits with code 2 and one line (a `ValueError` caught by `irb140_env.cli`).
"""

from __future__ import annotations

import argparse
import json
import signal
import sys
import threading
import time
from pathlib import Path

from irb140_env.argtypes import integer, output_dir, output_file

from ..training.config import MAX_SEED, MAX_TIMESTEPS

__all__ = [
    "add_train_parser",
    "add_evaluate_parser",
    "add_demo_parser",
    "add_sweep_parser",
    "add_benchmark_parser",
    "shipped_agents",
]


_positive_int = integer(1, what="an integer >= 1")
_non_negative_int = integer(0, what="an integer >= 0")
_timesteps = integer(1, f"a number of env steps in [1, {MAX_TIMESTEPS}]", MAX_TIMESTEPS)
_seed = integer(0, f"a seed in [0, {MAX_SEED}]", MAX_SEED)

MAX_LAPS = 1000
MAX_EPISODE_LAPS = 10_000
"""Episodes x laps per policy: ~0.04 s a lap on one core, so at most ~7 min a policy."""
DEMO_LAPS = 3
_laps = integer(1, f"a number of laps in [1, {MAX_LAPS}]", MAX_LAPS)
_episodes = integer(1, f"a number of episodes in [1, {MAX_EPISODE_LAPS}]", MAX_EPISODE_LAPS)


def _check_episode_laps(episodes: int, laps: int) -> None:
    if episodes * laps > MAX_EPISODE_LAPS:
        raise ValueError(
            f"--episodes {episodes} x --laps {laps} = {episodes * laps} laps per policy; at most "
            f"{MAX_EPISODE_LAPS} (about {MAX_EPISODE_LAPS * 0.04 / 60:.0f} min a policy)"
        )


# ----------------------------------------------------------------------------- train
def add_train_parser(subparsers) -> None:
    parser = subparsers.add_parser(
        "train",
        help="train a PPO / SAC / TD3 agent from a YAML config",
        description="Train an agent from a YAML config (a file or a shipped name): vectorised "
        "envs, VecNormalize, TensorBoard logs (OUT/tb), periodic evaluation on fixed unseen "
        "robots, checkpoints (at least every 10 % of the run, at most once a rollout); writes "
        "model.zip, vecnormalize.pkl, config.yaml, learning_curve.png and the bundle agent.zip "
        "into "
        "OUT. A non-empty OUT is refused unless --resume or --overwrite; Ctrl-C saves a "
        "checkpoint and exits 130.",
    )
    parser.add_argument(
        "--config",
        default=None,
        metavar="YAML",
        help="training config: a file, or a shipped name (ppo_gains, ppo_residual, ...); "
        "default with --resume: the run's config.yaml",
    )
    parser.add_argument(
        "--timesteps",
        type=_timesteps,
        default=None,
        metavar="N",
        help="total env steps (default: the config's)",
    )
    parser.add_argument(
        "--seed",
        type=_seed,
        default=None,
        metavar="S",
        help="training seed (default: the config's)",
    )
    parser.add_argument(
        "--out",
        default=None,
        metavar="DIR",
        help="run folder (default runs/<config name>; with --resume the checkpoint's run)",
    )
    group = parser.add_mutually_exclusive_group()
    group.add_argument(
        "--resume",
        default=None,
        metavar="RUN_OR_CHECKPOINT",
        help="continue a run: its folder (latest complete checkpoint) or a checkpoint zip",
    )
    group.add_argument(
        "--overwrite", action="store_true", help="clear a non-empty OUT first (a run folder)"
    )
    parser.add_argument("--no-progress", action="store_true", help="no progress bar")
    parser.set_defaults(handler=_needs_extras(_train, "train"))


def _ignore_signals() -> None:
    """The outcome is decided: a late Ctrl-C must not kill the process while it reports
    (or, with Python's handlers reset, during interpreter shutdown)."""
    if threading.current_thread() is threading.main_thread():
        signal.signal(signal.SIGINT, signal.SIG_IGN)
        signal.signal(signal.SIGTERM, signal.SIG_IGN)


def _train(args: argparse.Namespace) -> int:
    try:
        return _train_or_raise(args)
    except KeyboardInterrupt as interrupt:  # TrainingInterrupted, or one before training
        _ignore_signals()
        from ..training.interrupts import TrainingInterrupted

        if isinstance(interrupt, TrainingInterrupted):
            message = str(interrupt)
        else:  # the CLI's `Interrupted` (its text is the signal's name) or a Ctrl-C
            what = (
                "terminated"
                if getattr(interrupt, "signum", None) == signal.SIGTERM
                else "interrupted"
            )
            message = f"{what} before training started; nothing saved"
        print(f"irb140 train: {message}", file=sys.stderr)
        return 130


def _train_or_raise(args: argparse.Namespace) -> int:
    from ..training.config import load_config

    run = None
    if args.resume is not None:
        resume = Path(args.resume)
        if not resume.exists():
            raise ValueError(f"checkpoint not found: {args.resume}")
        if resume.is_dir():
            run = resume.parent if resume.name == "checkpoints" else resume
        elif resume.parent.name == "checkpoints":
            run = resume.parent.parent
    if args.config is not None:
        config_path = Path(args.config)
    elif run is not None and (run / "config.yaml").is_file():
        config_path = run / "config.yaml"
    else:
        raise ValueError("--config YAML is required (with --resume: unless the run has one)")
    if args.out is not None and not args.out.strip():
        raise ValueError("--out must name a folder, got ''")
    config = load_config(config_path)
    if args.out:
        out = Path(args.out)
    elif run is not None:
        out = run
    else:
        out = Path("runs") / config_path.stem
    import warnings

    from irb140_env.files import WriteError

    from ..training.train import CheckpointSkipped, train

    with warnings.catch_warnings():
        default = warnings.showwarning

        def show(message, category, *args, **kwargs) -> None:
            if issubclass(category, CheckpointSkipped):  # one line, as the errors
                print(f"irb140 train: warning: {message}", file=sys.stderr)
            else:
                default(message, category, *args, **kwargs)

        warnings.showwarning = show
        try:
            summary = train(
                config,
                out,
                timesteps=args.timesteps,
                seed=args.seed,
                resume=args.resume,
                overwrite=args.overwrite,
                progress_bar=not args.no_progress,
            )
        except OSError as error:
            if error.filename is not None or isinstance(error, WriteError):
                raise
            # a write inside SB3 or TensorBoard (its log, monitor or event file) that
            # names no file: name the run folder it writes into
            raise ValueError(
                f"cannot write into the run folder {out}: {error.strerror or error} (the "
                f"newest complete checkpoint stays; once that is fixed, --resume {out})"
            ) from error
    _ignore_signals()  # the run is complete
    print(json.dumps(summary, indent=2))
    print(f"wrote {out}/model.zip, vecnormalize.pkl, config.yaml, learning_curve.png, agent.zip")
    return 0


# -------------------------------------------------------------------------- evaluate
def shipped_agents() -> dict[int, list[str]]:
    """The shipped agents' specs (`pretrained:<name>`) per env version, from the zips in
    `irb140_agents/pretrained/` (a name ending in `-v<N>` is of version N, any other of v0)."""
    import re

    from ..resources import PRETRAINED, shipped_folder

    agents: dict[int, list[str]] = {}
    for path in sorted(shipped_folder(PRETRAINED).glob("*.zip")):
        match = re.search(r"-v(\d+)$", path.stem)
        agents.setdefault(int(match.group(1)) if match else 0, []).append(f"pretrained:{path.stem}")
    return dict(sorted(agents.items()))


def add_evaluate_parser(subparsers) -> None:
    import irb140_env

    from ..baselines.analytic import FIXED_BASELINES, TUNED_BASELINES
    from ..env_versions import PRESETS_BY_VERSION, latest_env_id
    from ..training.config import EVALUATE_SEED

    presets = "; ".join(f"v{v}: {', '.join(names)}" for v, names in PRESETS_BY_VERSION.items())
    agents = "; ".join(f"v{v}: {', '.join(names)}" for v, names in shipped_agents().items())
    parser = subparsers.add_parser(
        "evaluate",
        help="evaluate policies on the same seeded randomised robots",
        description="Evaluate each --policy on the robots reset(seed=S+i), i < N, of one env "
        f"version, as one batch per policy. SPEC: {', '.join(FIXED_BASELINES)}, "
        f"{', '.join(TUNED_BASELINES)}, best-fixed-gains:<preset> (tuned baselines read "
        "configs/baselines_v<N>.yaml, or --tuned), a shipped agent "
        f"({agents}), or a path to a trained agent (training folder, rl-zoo3 run folder "
        "logs/<algo>/<env>_<n>, agent.zip bundle or SB3 model zip). Each is ranked by the "
        "benchmark's score against a reference evaluated on the same robots (/ref): on v1 "
        "and later the preset's best tuned baseline (every tuned baseline but the oracle runs "
        "to find it), on v0 orbital PD+. --explain SPEC instead "
        "reports how a gain-scheduling policy's gains vary along the lap, between the robots "
        "and with the robots' parameters.",
    )
    parser.add_argument(
        "--policy",
        action="append",
        default=None,
        metavar="SPEC",
        help="a policy (repeat for several)",
    )
    parser.add_argument(
        "--explain",
        default=None,
        metavar="SPEC",
        help="instead of comparing policies: does this gain-scheduling policy (action mode "
        "gains or gains+residual) schedule? Its Kp, Kd per lap position, between robots, "
        "and their correlation with payload, link-3 mass, gear stiffness and delay "
        "(--json: everything, per robot; --plot DIR or FILE.png: a figure)",
    )
    parser.add_argument(
        "--env-id",
        choices=list(irb140_env.ENV_IDS),
        default=None,
        metavar="ID",
        help="the env (its version fixes the presets and tuned baselines); default: the "
        "version the trained agents were trained on, else the latest "
        f"({latest_env_id()}); choose from {', '.join(irb140_env.ENV_IDS)}",
    )
    parser.add_argument(
        "--episodes",
        type=_episodes,
        default=50,
        metavar="N",
        help="robots (episodes) per policy (default 50)",
    )
    parser.add_argument(
        "--randomization",
        default="paper",
        metavar="PRESET",
        help=f"robot randomisation preset of the env's version ({presets}; default paper)",
    )
    parser.add_argument(
        "--seed",
        type=_seed,
        default=EVALUATE_SEED,
        metavar="S",
        help=f"first robot seed (default {EVALUATE_SEED}, disjoint from training and tuning)",
    )
    parser.add_argument(
        "--laps", type=_laps, default=3, help=f"laps per episode, 1 to {MAX_LAPS} (default 3)"
    )
    parser.add_argument(
        "--tuned",
        type=_existing_file,
        default=None,
        metavar="FILE",
        help="tuned baselines file (default: configs/baselines_v<N>.yaml of the version)",
    )
    parser.add_argument(
        "--json", type=output_file, default=None, metavar="FILE", help="write the report here"
    )
    parser.add_argument(
        "--plot",
        type=_plot_path,
        default=None,
        metavar="DIR",
        help="write the path-error distribution and example traces here (--explain: a "
        "figure, DIR/explain.png or a FILE ending .png, .pdf or .svg)",
    )
    parser.add_argument(
        "--reference",
        default=None,
        metavar="SPEC",
        help="compare with this policy instead (default: the best tuned baseline on v1 and later, "
        "orbital PD+ on v0; a given SPEC skips evaluating the other tuned baselines)",
    )
    parser.add_argument("--no-progress", action="store_true", help="no progress bar")
    parser.set_defaults(handler=_needs_extras(_evaluate, "demo"))


def _plot_path(value: str) -> str:
    """A folder, or (for --explain) a figure file
    (`irb140_agents.evaluation.explain.FIGURE_SUFFIXES`)."""
    from ..evaluation.explain import FIGURE_SUFFIXES

    if Path(value).suffix.lower() in FIGURE_SUFFIXES:
        return output_file(value)
    return output_dir(value)


def _existing_file(value: str) -> str:
    if not Path(value).is_file():
        raise argparse.ArgumentTypeError(f"not a file: {value!r}")
    return value


def _evaluate(args: argparse.Namespace) -> int:
    _check_episode_laps(args.episodes, args.laps)
    if args.explain is not None:
        return _explain(args)
    if not args.policy:
        raise ValueError("give --policy SPEC (repeat for several) or --explain SPEC")
    if args.plot and Path(args.plot).is_file():
        raise ValueError(f"--plot: expected a folder, got {args.plot!r} (an existing file)")
    from ..evaluation.explain import FIGURE_SUFFIXES

    if args.plot and Path(args.plot).suffix.lower() in FIGURE_SUFFIXES:
        raise ValueError(
            f"--plot: expected a folder, got {args.plot!r} (a figure file is for --explain; "
            "without it --plot writes several figures into a folder)"
        )
    from ..baselines.analytic import is_baseline
    from ..env_versions import check_preset, latest_env_id

    if args.env_id is not None or all(is_baseline(spec) for spec in args.policy):
        check_preset(args.env_id or latest_env_id(), args.randomization)  # before any work
    from ..evaluation.evaluate import (
        BEST_TUNED,
        format_table,
        plot_evaluation,
        run_evaluation,
        write_json,
    )

    report, per_policy = run_evaluation(
        args.policy,
        args.episodes,
        args.randomization,
        args.seed,
        laps=args.laps,
        traces=1 if args.plot else 0,  # a traced robot runs in the single env
        progress=not args.no_progress,
        env_id=args.env_id,
        tuned_file=args.tuned,
        reference=BEST_TUNED if args.reference is None else args.reference,
    )
    print(format_table(report))
    if args.json:
        write_json(report, args.json)
        print(f"wrote {args.json}")
    if args.plot:
        for path in plot_evaluation(report, per_policy, args.plot):
            print(f"wrote {path}")
    return 0


def _explain(args: argparse.Namespace) -> int:
    if args.reference is not None:
        raise ValueError(f"--explain explains one policy; leave out --reference {args.reference}")
    if args.policy:
        raise ValueError(
            f"--explain {args.explain} explains one policy; leave out --policy "
            f"{' --policy '.join(args.policy)}"
        )
    from ..env_versions import check_preset

    if args.env_id is not None:
        check_preset(args.env_id, args.randomization)  # before loading a model
    from ..evaluation.explain import (
        explain_policy,
        format_explanation,
        plot_explanation,
        write_explanation,
    )

    began = time.perf_counter()
    report = explain_policy(
        args.explain,
        args.episodes,
        args.randomization,
        args.seed,
        laps=args.laps,
        env_id=args.env_id,
        tuned_file=args.tuned,
    )
    print(format_explanation(report))
    if args.json:
        report["wall_time_s"] = round(time.perf_counter() - began, 1)
        write_explanation(report, args.json)
        print(f"wrote {args.json}")
    if args.plot:
        print(f"wrote {plot_explanation(report, args.plot)}")
    return 0


# ------------------------------------------------------------------------------ demo
def add_demo_parser(subparsers) -> None:
    from ..env_versions import PRESETS_BY_VERSION
    from ..evaluation.demo import DEMO_EPISODES, DEMO_PRESETS, default_demo_env_id, demo_env_ids

    presets = "; ".join(f"v{v}: {', '.join(names)}" for v, names in PRESETS_BY_VERSION.items())
    defaults = "; ".join(f"v{v}: {', '.join(names)}" for v, names in DEMO_PRESETS.items())
    parser = subparsers.add_parser(
        "demo",
        help="plan the time-optimal lap, compare the best tuned baseline, orbital PD+ and "
        "the shipped agents",
        description="Plan the time-optimal lap (and the paper's Bezier and the eq. (10) bound), "
        "then, on each preset's unseen robots, evaluate orbital PD+ at the paper's gains and "
        "the shipped agents of the env's version against the preset's best tuned baseline "
        "(v1 and later; on v0: PD+, orbital PD+, computed torque, best-fixed-gains and the v0 "
        "agents, against orbital PD+); print one table a preset and write the figures and "
        "report.json.",
    )
    parser.add_argument(
        "--out",
        type=output_dir,
        default="demo_out",
        metavar="DIR",
        help="folder for the figures and report (default demo_out)",
    )
    parser.add_argument(
        "--env-id",
        default=None,
        metavar="ID",
        help=f"the version to run: {', '.join(demo_env_ids())} (default "
        f"{default_demo_env_id()}: the newest whose tuned baselines and agents both ship)",
    )
    parser.add_argument(
        "--episodes",
        type=_episodes,
        default=DEMO_EPISODES,
        metavar="N",
        help=f"robots per policy and preset (default {DEMO_EPISODES})",
    )
    parser.add_argument(
        "--randomization",
        action="append",
        default=None,
        metavar="PRESET",
        help=f"a preset of the env's version ({presets}); repeat for several (default {defaults})",
    )
    parser.add_argument("--seed", type=_non_negative_int, default=100_000, metavar="S")
    parser.add_argument("--no-progress", action="store_true", help="no progress bar")
    parser.set_defaults(handler=_needs_extras(_demo, "demo"))


def _demo(args: argparse.Namespace) -> int:
    from ..evaluation.demo import demo_env_id, demo_presets, run_demo

    _check_episode_laps(args.episodes, DEMO_LAPS)
    env_id = demo_env_id(args.env_id)
    presets = demo_presets(env_id, args.randomization)  # before any work
    run_demo(
        args.out,
        args.episodes,
        presets,
        args.seed,
        progress=not args.no_progress,
        laps=DEMO_LAPS,
        env_id=env_id,
    )
    return 0


# ------------------------------------------------------------------------ extras
def _needs_extras(handler, extra: str):
    """`handler`, run once the modules of `extra` are found
    (`irb140_agents.resources.require_extra`), with any other missing optional module
    (`irb140_agents.resources.EXTRAS`) turned into one line naming the extra to install too (a
    RuntimeError: exit 2, no traceback)."""
    import functools

    @functools.wraps(handler)
    def run(args: argparse.Namespace) -> int:
        from ..resources import missing_extra, require_extra

        require_extra(extra)
        try:
            return handler(args)
        except ImportError as error:
            one_line = missing_extra(error)
            if one_line is None:
                raise
            raise one_line from None

    return run


def _wrap_handler(subparsers, name: str, extra: str) -> None:
    parser = subparsers.choices[name]
    parser.set_defaults(handler=_needs_extras(parser.get_default("handler"), extra))


def add_sweep_parser(subparsers) -> None:
    """`irb140 sweep` (`irb140_agents.cli.sweep`), its missing extras one line."""
    from .sweep import add_sweep_parser as add

    add(subparsers)
    _wrap_handler(subparsers, "sweep", "sweep")


def add_benchmark_parser(subparsers) -> None:
    """`irb140 benchmark` (`irb140_agents.evaluation.benchmark`), its missing extras one line."""
    from ..evaluation.benchmark import add_benchmark_parser as add

    add(subparsers)
    _wrap_handler(subparsers, "benchmark", "demo")
