"""The analytic baselines on `paper` robots: PD+ / orbital PD+ at the paper's gains
against `pid`, `adaptive` and their orbital versions, on the flexible plant with a
one-sample delay (motor-side encoders, drive limits), 3 laps from the orbit.

Prints the mean RMS path error of each controller and, for the adaptive ones, each
robot's link-3 mass estimate at the start and the end against the true mass; also the
"oracle" (orbital PD+ whose model is the robot's own true rigid model), the best any
link-3 parameter estimate could do with these gains. Every figure also goes to a JSON
file (default results/control/baseline_controllers.json, written atomically, with the
commit, machine and wall time), which `scripts/render_results.py` renders into
docs/control.md.

    python scripts/baseline_controllers.py [--robots 10] [--seed 1000] [--plant flexible]
"""

from __future__ import annotations

import argparse
import sys
import time
from pathlib import Path

import numpy as np

from irb140_env.control import make_controller, make_reference
from irb140_env.envs.randomization import make_randomization
from irb140_env.experiments import simulate
from irb140_env.experiments.scenarios import make_scenario
from irb140_env.files import write_json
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


DEFAULT_JSON = Path("results/control/baseline_controllers.json")
ORACLE = "orbital (true model: oracle)"


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--robots", type=int, default=10)
    parser.add_argument("--seed", type=int, default=1000, help="robot i: default_rng(seed + i)")
    parser.add_argument("--plant", choices=("flexible", "rigid"), default="flexible")
    parser.add_argument("--kp", type=float, default=250.0)
    parser.add_argument("--kd", type=float, default=50.0)
    parser.add_argument("--json", default=str(DEFAULT_JSON), metavar="FILE")
    args = parser.parse_args(argv)
    from irb140_agents.provenance import provenance

    began = time.perf_counter()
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
    rms_of[ORACLE] = np.array(oracle)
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
    rows = []
    print("\n| controller | mean RMS path error [mm] | vs orbital PD+ (paired mean) | stopped |")
    print("|---|---|---|---|")
    for label, rms in rms_of.items():
        change = np.nanmean((rms - reference_rms) / reference_rms) * 100
        print(f"| {label} | {np.nanmean(rms):.2f} | {change:+.1f} % | {int(np.isnan(rms).sum())} |")
        rows.append(
            {
                "controller": label,
                "path_error_rms_mm_mean": float(np.nanmean(rms)),
                "change_vs_orbital_percent": float(change),
                "stopped": int(np.isnan(rms).sum()),
                "path_error_rms_mm": [None if np.isnan(v) else float(v) for v in rms],
            }
        )
    estimates = {}
    for label, ends in masses.items():
        toward = np.abs(ends - true_kg) < np.abs(nominal_kg - true_kg)
        print(f"\n{label}: link-3 mass [kg], start {nominal_kg:.2f} (nominal) for every robot")
        print("| robot | true | end | moved toward the truth |")
        print("|---|---|---|---|")
        for i, (truth, end) in enumerate(zip(true_kg, ends, strict=True)):
            print(f"| {i} | {truth:.2f} | {end:.2f} | {'yes' if toward[i] else 'no'} |")
        print(f"toward the truth: {int(toward.sum())}/{len(toward)}")
        estimates[label] = {
            "end_kg": [float(v) for v in ends],
            "toward_truth": int(toward.sum()),
        }
    Path(args.json).parent.mkdir(parents=True, exist_ok=True)
    write_json(
        args.json,
        {
            "command": "python scripts/baseline_controllers.py "
            + " ".join(argv if argv is not None else sys.argv[1:]),
            "robots": args.robots,
            "seeds": [args.seed, args.seed + args.robots - 1],
            "plant": args.plant,
            "kp": args.kp,
            "kd": args.kd,
            "rows": rows,
            "link3_mass_kg": {"nominal": float(nominal_kg), "true": [float(v) for v in true_kg]},
            "estimates": estimates,
            "wall_time_s": round(time.perf_counter() - began, 1),
            "provenance": provenance(),
        },
    )
    print(f"wrote {args.json}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
