"""The paper's simulation study (Sec. III-C/D), end to end: figures and a Markdown table.

For PD+ (eq. 11) and orbital PD+ (eq. 16), with the paper's gains Kp = 250, Kd = 50, on
the time-optimal profile, the MuJoCo plant (RK4, 1 ms) and the control at 4 ms:

1. nominal, start on the orbit, at control periods 1 ms and 4 ms;
2. feed-forward alone (perfect estimates, zero gains, control = physics step), one lap;
3. initial error q(0) = q*(0) + ε₁, q̇(0) = 0: convergence times and Figs. 6-9;
4. link 3 mass and COM changed on the plant by −10, −5, 0, +5, +10 %: path errors and
   ‖Y‖ (Fig. 10);
5. a push on the flange during lap 2: time back within 1 mm.

Writes into --out (default out/paper): results.md (the tables), results.json (every
metric), and PNG figures. Run: python scripts/reproduce_paper.py [--out DIR] [--laps N]
"""

from __future__ import annotations

import argparse
import json
import sys
import time
from pathlib import Path

from irb140_env.control import PAPER_KD, PAPER_KP
from irb140_env.robot import RobotParams
from irb140_env.sim import (
    SWEEP_VARIATIONS,
    ClosedLoop,
    Experiment,
    LoopConfig,
    make_controller,
    make_reference,
    run_experiment,
    simulate,
)
from irb140_env.sim.plots import plot_run, plot_sync_error_sweep
from irb140_env.sim.scenarios import DEFAULT_INITIAL_ERROR_RAD

CONTROLLERS = ("pdplus", "orbital")
NAMES = {"pdplus": "PD+ (11)", "orbital": "orbital PD+ (16)"}


def _fmt(value, digits: int = 3) -> str:
    if value is None:
        return "—"
    if isinstance(value, float):
        return f"{value:.{digits}f}"
    return str(value)


def _table(header: list[str], rows: list[list]) -> list[str]:
    lines = ["| " + " | ".join(header) + " |", "|" + "---|" * len(header)]
    lines += ["| " + " | ".join(str(c) for c in row) + " |" for row in rows]
    return lines + [""]


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--out", default="out/paper", help="output directory")
    parser.add_argument("--laps", type=float, default=3.0, help="laps per run (default 3)")
    parser.add_argument("--planner", default="topp", help="velocity profile (default topp)")
    args = parser.parse_args()
    out = Path(args.out)
    out.mkdir(parents=True, exist_ok=True)
    start = time.perf_counter()
    reference = make_reference(args.planner)
    results: dict[str, dict] = {}
    md = [
        "# The paper's simulation study, reproduced",
        "",
        f"Profile: {args.planner}, lap {reference.period_s:.4f} s. Gains Kp = {PAPER_KP:g}, "
        f"Kd = {PAPER_KD:g} (paper). Plant: MuJoCo, RK4 at 1 ms, nominal parameters unless "
        "stated; controller: nominal M̂, Ĉ, Ĝ, the simulator's friction model as friction "
        "compensation, hold compensation. Path errors are steady state (all laps after the "
        f"first) over {args.laps:g} laps; ‖Y‖ in rad; peak speed / limit = max over the run of "
        "|q̇_i| / q̇_i,max (the time-optimal lap runs at the speed limits).",
        "",
    ]

    def run(controller: str, scenario: str, **changes):
        experiment = Experiment(controller, scenario, args.laps, **changes)
        result = run_experiment(experiment, reference)
        return result

    # 1. nominal ------------------------------------------------------------------------
    rows = []
    for period in (0.001, 0.004):
        for controller in CONTROLLERS:
            m = run(controller, "nominal", loop=LoopConfig(control_period_s=period)).metrics
            results[f"nominal/{controller}/{period}"] = m.to_dict()
            rows.append(
                [
                    NAMES[controller],
                    f"{period * 1e3:g} ms",
                    _fmt(m.path_error_rms_mm, 4),
                    _fmt(m.path_error_max_mm, 4),
                    f"{m.sync_error_max:.2e}",
                    _fmt(m.lap_period_s, 4),
                    _fmt(m.torque_saturation),
                ]
            )
    md += ["## Nominal model, start on the orbit", ""]
    md += _table(
        [
            "controller",
            "control period",
            "path RMS [mm]",
            "path max [mm]",
            "max ‖Y‖",
            "lap [s]",
            "saturation",
        ],
        rows,
    )

    # 2. feed-forward alone ---------------------------------------------------------------
    rows = []
    nominal = RobotParams.nominal()
    for controller in CONTROLLERS:
        ctrl = make_controller(controller, reference, 0.001, "simulator", nominal)
        loop = ClosedLoop(
            ctrl, reference.joint_path.path, nominal, LoopConfig(control_period_s=0.001)
        )
        s = reference.at_time(0.0)
        result = simulate(loop, reference, s.q, s.qd, 1.0, 0.0, 0.0)
        worst = float(result.log.path_error_mm.max())
        results[f"feedforward/{controller}"] = {"path_error_max_mm": worst}
        rows.append([NAMES[controller], _fmt(worst, 4)])
    md += ["## Feed-forward alone (perfect estimates, Kp = Kd = 0, 1 ms), one lap", ""]
    md += _table(["controller", "max path error over the lap [mm]"], rows)

    # 3. initial error ----------------------------------------------------------------------
    rows = []
    for controller in CONTROLLERS:
        result = run(controller, "initial-error")
        m = result.metrics
        results[f"initial-error/{controller}"] = m.to_dict()
        plot_run(
            result.log,
            out,
            f"{controller}_initial-error",
            f"{NAMES[controller]}, q(0) = q*(0) + ε₁, q̇(0) = 0",
        )
        rows.append(
            [
                NAMES[controller],
                _fmt(m.convergence_time_s),
                _fmt(m.path_error_rms_mm),
                _fmt(m.path_error_max_mm),
                _fmt(m.path_error_max_run_mm, 1),
                f"{m.sync_error_max_run:.3f}",
                _fmt(m.torque_saturation),
            ]
        )
    md += [f"## Initial error ε₁ = {DEFAULT_INITIAL_ERROR_RAD} rad, q̇(0) = 0 (Figs. 6-9)", ""]
    md += _table(
        [
            "controller",
            "convergence to 1 mm [s]",
            "path RMS [mm]",
            "path max [mm]",
            "max over run [mm]",
            "max ‖Y‖ over run",
            "saturation",
        ],
        rows,
    )

    # 4. link 3 sweeps -------------------------------------------------------------------
    for scenario, what in (("link3-mass", "mass"), ("link3-com", "COM")):
        rows = []
        for controller in CONTROLLERS:
            logs, labels = [], []
            for variation in SWEEP_VARIATIONS:
                result = run(controller, scenario, variation=variation)
                m = result.metrics
                results[f"{scenario}/{controller}/{variation:+.2f}"] = m.to_dict()
                logs.append(result.log)
                labels.append(f"{variation * 100:+.0f} %")
                rows.append(
                    [
                        NAMES[controller],
                        f"{variation * 100:+.0f} %",
                        _fmt(m.path_error_rms_mm),
                        _fmt(m.path_error_max_mm),
                        _fmt(m.sync_error_max, 4),
                        _fmt(m.sync_error_max_run, 4),
                        _fmt(m.lap_period_s, 4),
                        _fmt(m.joint_speed_ratio_max),
                    ]
                )
            plot_sync_error_sweep(
                logs,
                labels,
                out / f"{controller}_{scenario}_sync.png",
                f"{NAMES[controller]}: ‖Y‖ with link 3 {what} changed (Fig. 10)",
            )
        md += [f"## Link 3 {what} on the plant changed (Fig. 10)", ""]
        md += _table(
            [
                "controller",
                "change",
                "path RMS [mm]",
                "path max [mm]",
                "max ‖Y‖ (steady)",
                "max ‖Y‖ (run)",
                "lap [s]",
                "peak speed / limit",
            ],
            rows,
        )

    # 5. push ------------------------------------------------------------------------------
    rows = []
    for controller in CONTROLLERS:
        result = run(controller, "push")
        m = result.metrics
        results[f"push/{controller}"] = m.to_dict()
        plot_run(result.log, out, f"{controller}_push", f"{NAMES[controller]}, push in lap 2")
        rows.append(
            [
                NAMES[controller],
                _fmt(m.path_error_max_run_mm, 1),
                _fmt(m.push_recovery_s),
                _fmt(m.lap_period_s, 4),
                _fmt(m.joint_speed_ratio_max),
            ]
        )
    md += ["## Push on the flange in lap 2 (150 N down for 50 ms)", ""]
    md += _table(
        [
            "controller",
            "peak path error [mm]",
            "back within 1 mm after the push [s]",
            "lap [s]",
            "peak speed / limit",
        ],
        rows,
    )

    md.append(f"Generated by scripts/reproduce_paper.py in {time.perf_counter() - start:.0f} s.")
    (out / "results.md").write_text("\n".join(md) + "\n")
    (out / "results.json").write_text(json.dumps(results, indent=2))
    print("\n".join(md))
    print(f"wrote {out}/results.md, results.json and the figures")
    return 0


if __name__ == "__main__":
    sys.exit(main())
