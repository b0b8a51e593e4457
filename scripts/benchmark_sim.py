"""Real-time factor of the closed loop on one core: simulated seconds per wall second.

The loop is the one `irb140 simulate` runs: the controller at 4 ms (zero-order hold,
hold and friction compensation on), the MuJoCo plant at 1 ms (RK4), logging every
control step. Each controller runs the nominal scenario for LAPS time-optimal laps on
the rigid plant and on the flexible plant (6 dof, motor-side quantised encoders, the
drives' speed clamp stepped per physics step), in the same run; the best of REPEATS
runs is reported. The process is pinned to one CPU and BLAS to one thread. Run:
python scripts/benchmark_sim.py [--laps N] [--control-period S]
[--integrator rk4|implicitfast|implicit|euler] [--min-factor F] [--min-flexible-factor F]
(exit code 1 below either; defaults 20 and 15).
"""

from __future__ import annotations

import os

for _name in ("OMP_NUM_THREADS", "OPENBLAS_NUM_THREADS", "MKL_NUM_THREADS"):
    os.environ.setdefault(_name, "1")

import argparse  # noqa: E402
import sys  # noqa: E402
import time  # noqa: E402

from irb140_env.control import CONTROLLERS, make_reference  # noqa: E402
from irb140_env.experiments import Experiment, run_experiment  # noqa: E402
from irb140_env.robot.model import INTEGRATORS  # noqa: E402
from irb140_env.sim import LoopConfig  # noqa: E402

REPEATS = 3


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--laps", type=float, default=10.0)
    parser.add_argument("--control-period", type=float, default=0.004)
    parser.add_argument("--integrator", default="rk4", choices=sorted(INTEGRATORS))
    parser.add_argument("--min-factor", type=float, default=20.0)
    parser.add_argument("--min-flexible-factor", type=float, default=15.0)
    args = parser.parse_args()
    if hasattr(os, "sched_setaffinity"):
        os.sched_setaffinity(0, {sorted(os.sched_getaffinity(0))[0]})
    reference = make_reference("topp")
    print(
        f"closed loop, {args.laps:g} laps of {reference.period_s:.4f} s, control "
        f"{args.control_period * 1e3:g} ms, physics 1 ms ({args.integrator}), one core"
    )
    print(
        f"{'plant':<10}{'controller':<26}{'simulated s':>12}{'wall s':>9}{'real-time factor':>19}"
    )
    worst = {"rigid": float("inf"), "flexible": float("inf")}
    for plant in worst:
        loop = LoopConfig(
            control_period_s=args.control_period, integrator=args.integrator, plant=plant
        )
        for controller in CONTROLLERS:
            experiment = Experiment(controller, "nominal", args.laps, loop=loop)
            run_experiment(experiment.with_(laps=0.1), reference)  # compile, warm caches
            best_wall = float("inf")
            for _ in range(REPEATS):
                start = time.perf_counter()
                result = run_experiment(experiment, reference)
                best_wall = min(best_wall, time.perf_counter() - start)
            simulated = result.metrics.simulated_s
            factor = simulated / best_wall
            worst[plant] = min(worst[plant], factor)
            stopped = result.metrics.stopped_reason
            print(
                f"{plant:<10}{controller:<26}{simulated:>12.3f}{best_wall:>9.3f}{factor:>18.1f}x"
                + (f"  (stopped early: {stopped})" if stopped else "")
            )
    ok = True
    for plant, required in (("rigid", args.min_factor), ("flexible", args.min_flexible_factor)):
        status = "ok" if worst[plant] >= required else "BELOW"
        ok &= worst[plant] >= required
        print(
            f"slowest real-time factor, {plant} plant: {worst[plant]:.1f}x "
            f"(required >= {required:g}x: {status})"
        )
    print(f"flexible / rigid: {worst['flexible'] / worst['rigid']:.2f}")
    return 0 if ok else 1


if __name__ == "__main__":
    sys.exit(main())
