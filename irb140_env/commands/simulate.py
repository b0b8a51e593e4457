"""`irb140 simulate`: one closed-loop run of a paper scenario, its metrics and figures."""

from __future__ import annotations

import argparse
import json
import math
import time

import numpy as np

from ..argtypes import integer, number, output_dir
from ..control.base import DEFAULT_CONTROL_PERIOD_S, PAPER_KD, PAPER_KP
from ..control.factory import CONTROLLER_OPTIONS, CONTROLLERS
from ..control.friction import FRICTION_MODELS
from ..control.reference import make_reference
from ..experiments.scenarios import SCENARIOS, Experiment, run_experiment
from ..planning.planners import PLANNERS
from ..robot.model import PLANTS
from ..robot.params import RobotParams
from ..sim.loop import LoopConfig
from ..sim.measurement import DELAY_STEPS, MeasurementConfig

__all__ = ["add_parser"]


MAX_LAPS = 1000.0
MAX_CONTROL_STEPS = 250_000
"""Control periods one run may log (1000 laps at 4 ms; the log takes ~300 B a step)."""
MAX_PHYSICS_STEPS = 1_000_000
"""Physics steps one run may take (1000 laps at 1 ms: about a minute on one core)."""
MAX_GAIN = 1e8  # as the environment's bound on kp * gain_range

_gain = number(0.0, MAX_GAIN, what=f"a gain in [0, {MAX_GAIN:g}]")
_positive = number(0.0, strict_low=True, what="a number > 0")
_laps = number(1.0, MAX_LAPS, what=f"a number of laps in [1, {MAX_LAPS:g}]")
_control_period = number(0.0, 0.1, strict_low=True, what="a period in (0, 0.1] s")
_physics_step = number(0.0, 0.001, strict_low=True, what="a step in (0, 0.001] s")
_noise = number(0.0, 0.1, what="a standard deviation in [0, 0.1] rad")
_cutoff = number(0.0, strict_low=True, what="a cut-off frequency > 0 Hz")
_variation = number(-100.0, 100.0, True, "a percentage in (-100, 100)", strict_high=True)


def _delay(text: str) -> int:
    value = integer(0, what="a delay of 0, 1 or 2 control samples")(text)
    if value not in DELAY_STEPS:
        raise argparse.ArgumentTypeError(
            f"expected a delay of 0, 1 or 2 control samples, got {text!r}"
        )
    return value


def _options(text: str) -> dict:
    """A JSON object of controller options."""
    try:
        value = json.loads(text)
    except ValueError:
        value = None
    if not isinstance(value, dict):
        raise argparse.ArgumentTypeError(
            f"expected a JSON object such as '{{\"ki\": 500}}', got {text!r}"
        )
    return value


def _bits(text: str) -> int:
    value = integer(8, what="an encoder resolution of 8 to 32 bits")(text)
    if value > 32:
        raise argparse.ArgumentTypeError(
            f"expected an encoder resolution of 8 to 32 bits, got {text!r}"
        )
    return value


def _gains(values: list[float], name: str) -> float | tuple[float, float, float]:
    if len(values) == 1:
        return values[0]
    if len(values) == 3:
        return tuple(values)
    raise ValueError(f"--{name} takes 1 or 3 values, got {len(values)}")


def add_parser(subparsers) -> None:
    """Register `simulate` on the `irb140` subparsers."""
    parser = subparsers.add_parser(
        "simulate",
        help="run PD+ or orbital PD+ on the simulated robot and report the path error",
        description="Closed loop on the MuJoCo plant: a controller at the control period "
        "(zero-order hold), physics at 1 ms (RK4), one of the paper's scenarios.",
    )
    parser.add_argument("--controller", choices=CONTROLLERS, default="orbital")
    parser.add_argument(
        "--controller-options",
        type=_options,
        default=None,
        metavar="JSON",
        help="extra settings of pid / orbital-pid ("
        + ", ".join(CONTROLLER_OPTIONS["pid"])
        + ") or adaptive / orbital-adaptive ("
        + ", ".join(CONTROLLER_OPTIONS["adaptive"])
        + "), as a JSON object",
    )
    parser.add_argument("--scenario", choices=SCENARIOS, default="nominal")
    parser.add_argument(
        "--planner", choices=PLANNERS, default="topp", help="velocity profile (default topp)"
    )
    parser.add_argument(
        "--laps",
        type=_laps,
        default=3.0,
        metavar="N",
        help=f"planned laps, 1 to {MAX_LAPS:g} (default 3)",
    )
    parser.add_argument(
        "--kp",
        type=_gain,
        nargs="+",
        default=[PAPER_KP],
        metavar="KP",
        help="Kp, one value or three (diagonal; default the paper's 250)",
    )
    parser.add_argument(
        "--kd",
        type=_gain,
        nargs="+",
        default=[PAPER_KD],
        metavar="KD",
        help="Kd, one value or three (diagonal; default the paper's 50)",
    )
    parser.add_argument(
        "--control-period",
        type=_control_period,
        default=DEFAULT_CONTROL_PERIOD_S,
        metavar="S",
        help="control period [s], a multiple of the physics step (default 0.004)",
    )
    parser.add_argument(
        "--physics-step",
        type=_physics_step,
        default=0.001,
        metavar="S",
        help="physics step [s], <= 0.001 (default 0.001)",
    )
    parser.add_argument(
        "--integrator",
        choices=("rk4", "implicitfast", "euler"),
        default="rk4",
        help="plant integrator (default rk4)",
    )
    parser.add_argument(
        "--variation",
        type=_variation,
        default=10.0,
        metavar="PCT",
        help="link3-mass / link3-com plant change [%%] (default +10)",
    )
    parser.add_argument(
        "--friction",
        choices=FRICTION_MODELS,
        default="simulator",
        help="friction compensation (default simulator: the plant's own model)",
    )
    parser.add_argument(
        "--no-hold-compensation",
        action="store_true",
        help="evaluate the law at the sample instead of over the hold interval",
    )
    parser.add_argument(
        "--encoder-noise",
        type=_noise,
        default=0.0,
        metavar="RAD",
        help="encoder noise standard deviation [rad] (default 0)",
    )
    parser.add_argument(
        "--velocity-filter",
        type=_cutoff,
        default=None,
        metavar="HZ",
        help="estimate q̇ by finite differences through a low-pass at HZ (default: true q̇)",
    )
    parser.add_argument(
        "--delay", action="store_true", help="one-sample delay (= --delay-samples 1)"
    )
    parser.add_argument(
        "--delay-samples",
        type=_delay,
        default=None,
        metavar="K",
        help="computational delay between measurement and torque: 0, 1 or 2 control samples",
    )
    parser.add_argument(
        "--plant",
        choices=PLANTS,
        default="rigid",
        help="rigid (default, the paper's) or flexible (motor + gear spring + link, motor-side "
        "encoders, drive speed clamp)",
    )
    parser.add_argument(
        "--encoder-resolution",
        type=_bits,
        default=None,
        metavar="BITS",
        help="quantise the encoders at BITS per motor turn (8-32; default: the flexible plant "
        "quantises at 17 bits, the rigid plant does not quantise)",
    )
    parser.add_argument(
        "--speed-limits",
        action=argparse.BooleanOptionalAction,
        default=None,
        help="the drives clamp the joint speeds at their limits (default: on for the flexible "
        "plant, off for the rigid one)",
    )
    parser.add_argument("--json", action="store_true", help="print one JSON object")
    parser.add_argument(
        "--plot", type=output_dir, metavar="DIR", help="write task/joint/error figures to DIR"
    )
    parser.set_defaults(handler=_simulate)


def _check_timing(args: argparse.Namespace) -> None:
    """The periods in the user's units, and --delay against --delay-samples, before any
    work."""
    ratio = args.control_period / args.physics_step
    if not math.isfinite(ratio):  # a 1e-320 s step: inf, which round() cannot take
        raise ValueError(
            f"--physics-step {args.physics_step:g} s is {ratio:.3g} physics steps per "
            f"--control-period {args.control_period:g} s; at most {MAX_PHYSICS_STEPS:,}"
        )
    if args.delay and args.delay_samples is not None and args.delay_samples != 1:
        raise ValueError(
            f"--delay (one sample) conflicts with --delay-samples {args.delay_samples}; "
            "give one of them"
        )
    if round(ratio) < 1 or abs(ratio - round(ratio)) > 1e-6:
        raise ValueError(
            f"--control-period {args.control_period:g} s must be a whole multiple of "
            f"--physics-step {args.physics_step:g} s"
        )


def _check_budget(args: argparse.Namespace, lap_s: float) -> None:
    """Refuse a run that would exhaust memory (the log) or time (the physics)."""
    simulated_s = args.laps * lap_s
    for steps, limit, option, step_s in (
        (
            simulated_s / args.control_period,
            MAX_CONTROL_STEPS,
            "--control-period",
            args.control_period,
        ),
        (simulated_s / args.physics_step, MAX_PHYSICS_STEPS, "--physics-step", args.physics_step),
    ):
        if steps > limit:
            raise ValueError(
                f"--laps {args.laps:g} at {option} {step_s:g} s is {steps:,.0f} steps of "
                f"{lap_s:.3f} s laps; at most {limit:,} (fewer laps or a longer step)"
            )


def _simulate(args: argparse.Namespace) -> int:
    _check_timing(args)
    kp, kd = _gains(args.kp, "kp"), _gains(args.kd, "kd")
    delay = args.delay_samples if args.delay_samples is not None else int(args.delay)
    params = RobotParams.nominal()
    if args.encoder_resolution is not None:
        params = params.replace(encoder_resolution_bits=args.encoder_resolution)
    loop = LoopConfig(
        control_period_s=args.control_period,
        physics_timestep_s=args.physics_step,
        integrator=args.integrator,
        measurement=MeasurementConfig(
            encoder_noise_rad=args.encoder_noise,
            velocity_filter_hz=args.velocity_filter,
            delay_steps=delay,
            encoder_quantization=True if args.encoder_resolution is not None else None,
        ),
        plant=args.plant,
        speed_limits=args.speed_limits,
    )
    experiment = Experiment(
        controller=args.controller,
        scenario=args.scenario,
        laps=args.laps,
        kp=kp,
        kd=kd,
        friction=args.friction,
        hold_compensation=not args.no_hold_compensation,
        variation=args.variation / 100.0,
        loop=loop,
        params=params,
        controller_options=args.controller_options,
    )
    reference = make_reference(args.planner)
    _check_budget(args, reference.period_s)
    start = time.perf_counter()
    result = run_experiment(experiment, reference)
    wall_s = time.perf_counter() - start
    metrics = result.metrics
    report = {
        "controller": args.controller,
        "scenario": args.scenario,
        "planner": args.planner,
        "plant": args.plant,
        "delay_samples": delay,
        "encoder_resolution_bits": (
            params.encoder_resolution_bits if loop.measurement.quantizes(loop.flexible) else None
        ),
        "speed_limits": loop.limits_speed,
        "period_s": metrics.lap_period_s,  # the achieved lap period (planned: see below)
        "control_period_s": args.control_period,
        "physics_timestep_s": args.physics_step,
        "laps": args.laps,
        "kp": experiment.kp,
        "kd": experiment.kd,
        "friction": args.friction,
        "hold_compensation": experiment.hold_compensation,
        "variation_pct": args.variation if args.scenario.startswith("link3") else 0.0,
        **metrics.to_dict(),
        "real_time_factor": metrics.simulated_s / wall_s if wall_s > 0 else None,
    }
    if args.controller_options is not None:
        report["controller_options"] = args.controller_options
    for key, value in result.controller_state.items():  # the end state: integral, estimate
        report[key] = np.asarray(value).tolist()
    if args.plot:
        stem = f"{args.controller}_{args.scenario}"
        title = f"{args.controller}, {args.scenario}, T = {args.control_period * 1e3:g} ms"
        from ..experiments.plots import plot_run

        report["figures"] = [str(p) for p in plot_run(result.log, args.plot, stem, title)]
    if args.json:
        print(json.dumps(report, indent=2))
        return 0
    print(
        f"{args.controller} on {args.scenario} ({args.planner}, {args.plant} plant, "
        f"T = {args.control_period} s)"
    )
    for key, value in report.items():
        if key in ("controller", "scenario", "planner", "plant"):
            continue
        if isinstance(value, float):
            value = f"{value:.6g}"
        elif isinstance(value, list) and value and isinstance(value[0], float):
            value = "[" + ", ".join(f"{v:.4g}" for v in value) + "]"
        print(f"  {key:<24} {value}")
    return 0
