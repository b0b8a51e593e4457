"""The analytic baselines on `paper` robots: PD+ / orbital PD+ at the paper's gains
against `pid`, `adaptive` and their orbital versions, on the flexible plant with a
one-sample delay (motor-side encoders, drive limits), 3 laps from the orbit.

Prints the mean RMS path error of each controller and, for the adaptive ones, each
robot's link-3 mass estimate at the start and the end against the true mass; also the
"oracle" (orbital PD+ whose model is the robot's own true rigid model), the best any
link-3 parameter estimate could do with these gains.

    python scripts/baseline_controllers.py [--robots 10] [--seed 1000] [--plant flexible]
"""

from __future__ import annotations

import argparse
import time

import numpy as np

from irb140_env.control import make_controller, make_reference
from irb140_env.envs.randomization import make_randomization
from irb140_env.experiments import simulate
from irb140_env.experiments.scenarios import make_scenario
from irb140_env.robot import RobotParams
from irb140_env.robot.regressor import link3_parameters
from irb140_env.sim import ClosedLoop, LoopConfig, MeasurementConfig, make_loop_controller

RUNS = (
    ("pdplus", None),
    ("pid", None),
    ("orbital", None),
    ("orbital-pid", None),
    ("adaptive", None),
    ("orbital-adaptive", None),
    ("orbital-adaptive", {"form": "slotine-li"}),
)


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--robots", type=int, default=10)
    parser.add_argument("--seed", type=int, default=1000, help="robot i: default_rng(seed + i)")
    parser.add_argument("--plant", choices=("flexible", "rigid"), default="flexible")
    parser.add_argument("--kp", type=float, default=250.0)
    parser.add_argument("--kd", type=float, default=50.0)
    args = parser.parse_args()
    reference = make_reference("topp")
    config = LoopConfig(plant=args.plant, measurement=MeasurementConfig(delay_steps=1))
    preset = make_randomization("paper")
    robots = [preset.sample(np.random.default_rng(args.seed + i))[0] for i in range(args.robots)]
    start = make_scenario("nominal", reference)
    nominal_kg = link3_parameters(RobotParams.nominal())[0]
    true_kg = np.array([link3_parameters(p)[0] for p in robots])

    def run(controller, plant):
        loop = ClosedLoop(controller, reference.joint_path.path, plant, config)
        return simulate(loop, reference, start.q0, start.qd0, 3, args.kp, args.kd, qdd0=start.qdd0)

    print(
        f"{args.robots} paper robots (seeds {args.seed}..), {args.plant} plant, one-sample "
        f"delay, Kp {args.kp:g}, Kd {args.kd:g}, 3 laps"
    )
    rms_of = {}
    oracle = []
    for plant in robots:
        controller = make_controller(
            "orbital", reference, 0.004, estimator_params=plant, delay_s=0.004
        )
        oracle.append(run(controller, plant).metrics.path_error_rms_mm)
    rms_of["orbital (true model: oracle)"] = np.array(oracle)
    masses = {}
    for name, options in RUNS:
        label = name if options is None else f"{name} {options}"
        started = time.perf_counter()
        rms, ends = [], []
        for plant in robots:
            result = run(make_loop_controller(name, reference, config, options=options), plant)
            rms.append(
                result.metrics.path_error_rms_mm if result.stopped_reason is None else np.nan
            )
            ends.append(result.controller_state.get("link3_mass_estimate_kg", np.nan))
        rms_of[label] = np.array(rms)
        if "adaptive" in name:
            masses[label] = np.array(ends)
        print(f"  ({label}: {time.perf_counter() - started:.0f} s)", flush=True)
    reference_rms = rms_of["orbital"]
    print("\n| controller | mean RMS path error [mm] | vs orbital PD+ (paired mean) | stopped |")
    print("|---|---|---|---|")
    for label, rms in rms_of.items():
        change = np.nanmean((rms - reference_rms) / reference_rms) * 100
        print(f"| {label} | {np.nanmean(rms):.2f} | {change:+.1f} % | {int(np.isnan(rms).sum())} |")
    for label, ends in masses.items():
        toward = np.abs(ends - true_kg) < np.abs(nominal_kg - true_kg)
        print(f"\n{label}: link-3 mass [kg], start {nominal_kg:.2f} (nominal) for every robot")
        print("| robot | true | end | moved toward the truth |")
        print("|---|---|---|---|")
        for i, (truth, end) in enumerate(zip(true_kg, ends, strict=True)):
            print(f"| {i} | {truth:.2f} | {end:.2f} | {'yes' if toward[i] else 'no'} |")
        print(f"toward the truth: {int(toward.sum())}/{len(toward)}")


if __name__ == "__main__":
    main()
