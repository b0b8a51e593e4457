"""Checks of the flexible plant: the figures of docs/control.md's table "Measured on the
flexible plant", each measured from scratch (orbital PD+ at the paper's gains Kp = 250,
Kd = 50, the time-optimal profile, LAPS laps from the orbit, unless stated).

1. Stiff gears: gear stiffness K x 1e4 and damping D x 100 (the same damping ratio of the
   gear mode), physics step 2e-5 s (RK4 needs omega dt < 2.8 at the ~7 kHz mode),
   encoders not quantised, one lap on the flexible plant against the rigid plant: the
   largest difference of their path errors [mm], with the drives' speed clamp on on both
   plants, off on both, and on with D unchanged.
2. The paper's scenarios, link 3's mass and COM +-10 % (plant only), on the flexible
   plant with a delay of 0, 1 and 2 control samples, 17-bit motor encoders (and 12 bits at
   a delay of 2): the peak motor speed / limit (the rotors, in link units), the fraction
   of control steps the speed clamp acts and of those torque-saturated; PD+ and orbital
   PD+ at delay 0, orbital PD+ at the others.
3. The same runs' peak link speed / limit.
4. The high-gain probe Kp (1e5, 1e5, 2e4), Kd (600, 600, 150), link-3 mass +10 %: the
   steady RMS path error on the rigid plant (link encoders, no delay), the flexible plant
   at delay 0 and at a one-sample delay (with its torque-saturated fraction), and the
   rigid plant at a one-sample delay.
5. The paper's gains on the nominal robot: the steady path error RMS and max on the
   flexible and the rigid plant, and feed-forward alone (Kp = Kd = 0, 1 ms,
   `reproduce_paper.feedforward_error_mm`) on the flexible plant: its max over one lap.
6. `scripts/gain_limits.py`'s study (one joint's gains x m, one-sample delay, three
   robots; `gain_limits.sweep`): its summary, the largest stable and the best multiplier
   per joint and robot.

Nothing is drawn at random (the robots are the nominal one and its link-3 variations; no
sensor noise). The closed loop's real-time factor (`scripts/benchmark_sim.py`) is a
timing and is not measured here. Prints a Markdown table; every figure goes to a JSON
file (default results/control/flexible_plant.json, written atomically, with the command,
the settings, the wall time and the provenance), which `scripts/render_results.py`
renders into docs/control.md. Run:

    python scripts/flexible_plant_checks.py [--laps 3] [--gain-laps 2]
        [--points-per-octave 2] [--json FILE]
"""

from __future__ import annotations

import os

for _name in ("OMP_NUM_THREADS", "OPENBLAS_NUM_THREADS", "MKL_NUM_THREADS"):
    os.environ.setdefault(_name, "1")

import argparse  # noqa: E402
import sys  # noqa: E402
import time  # noqa: E402
from pathlib import Path  # noqa: E402

import numpy as np  # noqa: E402

from irb140_env.control import PAPER_KD, PAPER_KP, make_reference  # noqa: E402
from irb140_env.experiments import Experiment, run_experiment  # noqa: E402
from irb140_env.files import write_json  # noqa: E402
from irb140_env.robot import RobotParams  # noqa: E402
from irb140_env.sim import LoopConfig, MeasurementConfig  # noqa: E402

sys.path.insert(0, str(Path(__file__).resolve().parent))
import gain_limits  # noqa: E402
import reproduce_paper  # noqa: E402

DEFAULT_JSON = Path("results/control/flexible_plant.json")
PLANNER = "topp"
STIFFNESS_FACTOR = 1e4
DAMPING_FACTOR = 100.0
STIFF_TIMESTEP_S = 2e-5
STIFF_LAPS = 1.0
LINK3 = (("link3-mass", -0.1), ("link3-mass", 0.1), ("link3-com", -0.1), ("link3-com", 0.1))
CASES = (
    ("pdplus", 0, 17),
    ("orbital", 0, 17),
    ("orbital", 1, 17),
    ("orbital", 2, 17),
    ("orbital", 2, 12),
)
"""(controller, delay [control samples], encoder bits) of check 2."""
PROBE_KP = (1e5, 1e5, 2e4)
PROBE_KD = (600.0, 600.0, 150.0)
PROBE_VARIATION = 0.1
PROBE_LOOPS = {
    "rigid": {"plant": "rigid", "delay_steps": 0},
    "flexible, delay 0": {"plant": "flexible", "delay_steps": 0},
    "flexible, delay 1": {"plant": "flexible", "delay_steps": 1},
    "rigid, delay 1": {"plant": "rigid", "delay_steps": 1},
}


def _loop(plant: str, delay_steps: int = 0, **changes) -> LoopConfig:
    return LoopConfig(
        plant=plant, measurement=MeasurementConfig(delay_steps=delay_steps), **changes
    )


def _max(values) -> float | None:
    """The largest of `values` that is not None (None if none is)."""
    known = [v for v in values if v is not None]
    return max(known) if known else None


def _min(values) -> float | None:
    known = [v for v in values if v is not None]
    return min(known) if known else None


# ------------------------------------------------------------------------ 1. stiff gears
def stiff_gears(reference) -> dict:
    """Check 1: one lap on the stiff flexible plant against the rigid plant."""
    nominal = RobotParams.nominal()
    stiff = nominal.gear_stiffness_nm_rad * STIFFNESS_FACTOR
    plants = {
        "damped": nominal.replace(
            gear_stiffness_nm_rad=stiff,
            gear_damping_nm_s_rad=nominal.gear_damping_nm_s_rad * DAMPING_FACTOR,
        ),
        "damping unchanged": nominal.replace(gear_stiffness_nm_rad=stiff),
    }
    runs, errors = {}, {}

    def lap(name: str, plant: str, params: RobotParams | None, clamp: bool) -> None:
        loop = LoopConfig(
            plant=plant,
            physics_timestep_s=STIFF_TIMESTEP_S,
            speed_limits=clamp,
            measurement=MeasurementConfig(encoder_quantization=False),
        )
        result = run_experiment(
            Experiment("orbital", "nominal", STIFF_LAPS, loop=loop, params=params), reference
        )
        errors[name] = result.log.path_error_mm
        runs[name] = {
            "speed_clamped_fraction": result.metrics.speed_saturation,
            "path_error_max_run_mm": result.metrics.path_error_max_run_mm,
            "stopped_reason": result.stopped_reason,
        }

    lap("rigid, clamp on", "rigid", None, True)
    lap("rigid, clamp off", "rigid", None, False)
    lap("flexible, clamp on", "flexible", plants["damped"], True)
    lap("flexible, clamp off", "flexible", plants["damped"], False)
    lap("flexible, D unchanged, clamp on", "flexible", plants["damping unchanged"], True)

    def gap(a: str, b: str) -> float:
        n = min(errors[a].size, errors[b].size)
        return float(np.max(np.abs(errors[a][:n] - errors[b][:n])))

    return {
        "settings": {
            "controller": "orbital",
            "scenario": "nominal",
            "laps": STIFF_LAPS,
            "stiffness_factor": STIFFNESS_FACTOR,
            "damping_factor": DAMPING_FACTOR,
            "gear_stiffness_nm_rad": stiff.tolist(),
            "gear_damping_nm_s_rad": plants["damped"].gear_damping_nm_s_rad.tolist(),
            "physics_timestep_s": STIFF_TIMESTEP_S,
            "encoder_quantization": False,
            "delay_steps": 0,
        },
        "path_error_max_diff_mm": gap("flexible, clamp on", "rigid, clamp on"),
        "path_error_max_diff_no_clamp_mm": gap("flexible, clamp off", "rigid, clamp off"),
        "path_error_max_diff_damping_unchanged_mm": gap(
            "flexible, D unchanged, clamp on", "rigid, clamp on"
        ),
        "runs": runs,
    }


# ------------------------------------------------------------- 2, 3. link-3 scenarios
def link3_scenarios(reference, laps: float) -> list[dict]:
    """Checks 2 and 3: per (controller, delay, bits) case, the four link-3 runs and their
    extremes."""
    cases = []
    for controller, delay, bits in CASES:
        params = RobotParams.nominal().replace(encoder_resolution_bits=bits)
        runs = []
        for scenario, variation in LINK3:
            experiment = Experiment(
                controller,
                scenario,
                laps,
                variation=variation,
                loop=_loop("flexible", delay),
                params=params,
            )
            m = run_experiment(experiment, reference).metrics
            runs.append(
                {
                    "scenario": scenario,
                    "variation": variation,
                    "drive_speed_ratio_max": m.drive_speed_ratio_max,
                    "link_speed_ratio_max": m.joint_speed_ratio_max,
                    "speed_clamped_fraction": m.speed_saturation,
                    "torque_saturated_fraction": m.torque_saturation,
                    "path_error_rms_mm": m.path_error_rms_mm,
                    "stopped_reason": m.stopped_reason,
                }
            )
        cases.append(
            {
                "controller": controller,
                "delay_steps": delay,
                "encoder_bits": bits,
                "drive_speed_ratio_max": _max(r["drive_speed_ratio_max"] for r in runs),
                "link_speed_ratio_max": _max(r["link_speed_ratio_max"] for r in runs),
                "speed_clamped_fraction_min": min(r["speed_clamped_fraction"] for r in runs),
                "speed_clamped_fraction_max": max(r["speed_clamped_fraction"] for r in runs),
                "torque_saturated_fraction_min": min(r["torque_saturated_fraction"] for r in runs),
                "torque_saturated_fraction_max": max(r["torque_saturated_fraction"] for r in runs),
                "stopped": sum(r["stopped_reason"] is not None for r in runs),
                "runs": runs,
            }
        )
    return cases


# ------------------------------------------------------------------ 4. high-gain probe
def high_gain_probe(reference, laps: float) -> dict:
    """Check 4: the high-gain probe on the rigid and flexible plants, with and without a
    one-sample delay."""
    probe = Experiment(
        "orbital", "link3-mass", laps, kp=PROBE_KP, kd=PROBE_KD, variation=PROBE_VARIATION
    )
    runs = {}
    for name, options in PROBE_LOOPS.items():
        m = run_experiment(probe.with_(loop=_loop(**options)), reference).metrics
        runs[name] = {
            **options,
            "path_error_rms_mm": m.path_error_rms_mm,
            "path_error_max_mm": m.path_error_max_mm,
            "torque_saturated_fraction": m.torque_saturation,
            "stopped_reason": m.stopped_reason,
        }
    rigid, delayed = (runs[k]["path_error_rms_mm"] for k in ("rigid", "flexible, delay 1"))
    return {
        "settings": {
            "controller": "orbital",
            "scenario": "link3-mass",
            "variation": PROBE_VARIATION,
            "kp": list(PROBE_KP),
            "kd": list(PROBE_KD),
            "laps": laps,
        },
        "runs": runs,
        "rms_ratio_flexible_delay_1_to_rigid": (
            None if rigid is None or delayed is None else delayed / rigid
        ),
    }


# ----------------------------------------------------------- 5. paper gains, nominal
def paper_gains_nominal(reference, laps: float) -> dict:
    """Check 5: the nominal robot at the paper's gains on both plants, and feed-forward
    alone on the flexible plant."""
    figures = {}
    for plant in ("flexible", "rigid"):
        experiment = Experiment("orbital", "nominal", laps, loop=_loop(plant))
        m = run_experiment(experiment, reference).metrics
        figures[plant] = {
            "path_error_rms_mm": m.path_error_rms_mm,
            "path_error_max_mm": m.path_error_max_mm,
            "stopped_reason": m.stopped_reason,
        }
    return {
        "settings": {"controller": "orbital", "scenario": "nominal", "laps": laps},
        **figures,
        "feedforward_flexible_path_error_max_mm": reproduce_paper.feedforward_error_mm(
            "orbital", reference, "flexible"
        ),
        "feedforward_settings": {"control_period_s": 0.001, "laps": 1.0, "kp": 0.0, "kd": 0.0},
    }


# --------------------------------------------------------------------- 6. gain limits
def gain_limit_summary(reference, laps: float, points_per_octave: int) -> dict:
    """Check 6: `scripts/gain_limits.py`'s study and its summary, condensed per joint."""
    started = time.perf_counter()
    multipliers, runs, summary = gain_limits.sweep(laps, points_per_octave, reference)
    per_joint = {}
    for joint in (1, 2, 3):
        rows = {robot: summary[f"{robot}/{joint}"] for robot in gain_limits.ROBOTS}
        largest = [r["largest_stable"] for r in rows.values()]
        per_joint[str(joint)] = {
            "largest_stable_min": _min(largest),
            "largest_stable_max": _max(largest),
            "best": {robot: r["best"] for robot, r in rows.items()},
        }
    return {
        "settings": {
            "controller": "orbital",
            "robots": list(gain_limits.ROBOTS),
            "delay_steps": 1,
            "laps": laps,
            "points_per_octave": points_per_octave,
            "multipliers": multipliers.tolist(),
            "saturated_limit": gain_limits.SATURATED_LIMIT,
        },
        "runs": len(runs),
        "unstable_runs": sum(not r["stable"] for r in runs),
        "best_inside_grid_everywhere": all(s["best_inside_grid"] for s in summary.values()),
        "per_joint": per_joint,
        "summary": summary,
        "wall_time_s": round(time.perf_counter() - started, 1),
    }


# ---------------------------------------------------------------------------- report
def _f(value: float | None, digits: int) -> str:
    return "—" if value is None else f"{value:.{digits}f}"


def _range(low, high, fmt) -> str:
    return fmt(low) if low == high else f"{fmt(low)}–{fmt(high)}"


def _percent(digits: int):
    return lambda value: "—" if value is None else f"{value:.{digits}%}"


def table(checks: dict) -> list[str]:
    """The Markdown table of the checks, a row per row of docs/control.md's table (check
    2 and 3 a row per case)."""
    stiff, nominal = checks["stiff_gears"], checks["paper_gains_nominal"]
    probe, limits = checks["high_gain_probe"], checks["gain_limits"]
    multiplier = gain_limits.format_multiplier
    rows = [
        (
            "K × 1e4 (D × 100; 2e-5 s step), one lap vs the rigid plant",
            f"largest path-error difference {_f(stiff['path_error_max_diff_mm'], 4)} mm "
            f"(clamp off: {_f(stiff['path_error_max_diff_no_clamp_mm'], 4)} mm; D unchanged: "
            f"{_f(stiff['path_error_max_diff_damping_unchanged_mm'], 3)} mm)",
        )
    ]
    for c in checks["link3_scenarios"]:
        name = "PD+" if c["controller"] == "pdplus" else "orbital PD+"
        clamped = _range(
            c["speed_clamped_fraction_min"], c["speed_clamped_fraction_max"], _percent(0)
        )
        saturated = _range(
            c["torque_saturated_fraction_min"], c["torque_saturated_fraction_max"], _percent(1)
        )
        rows.append(
            (
                f"±10 % link-3 mass and COM, {name}, delay {c['delay_steps']}, "
                f"{c['encoder_bits']} bits",
                f"peak motor speed / limit {_f(c['drive_speed_ratio_max'], 4)}, link speed / "
                f"limit {_f(c['link_speed_ratio_max'], 3)}; the clamp acts in {clamped} of the "
                f"steps, torque saturation {saturated}"
                + (f" ({c['stopped']} stopped)" if c["stopped"] else ""),
            )
        )
    probe_runs = [
        f"{name}: {_f(r['path_error_rms_mm'], 3)} mm RMS, "
        f"{_percent(1)(r['torque_saturated_fraction'])} torque-saturated"
        + (f" (stopped: {r['stopped_reason']})" if r["stopped_reason"] else "")
        for name, r in probe["runs"].items()
    ]
    ratio = _f(probe["rms_ratio_flexible_delay_1_to_rigid"], 0)
    rows.append(
        (
            "high-gain probe Kp (1e5, 1e5, 2e4), Kd (600, 600, 150), +10 % link-3 mass",
            "; ".join(probe_runs) + f"; flexible delay 1 / rigid: {ratio}×",
        )
    )
    rows.append(
        (
            "paper gains, nominal robot: steady path RMS / max",
            f"flexible {_f(nominal['flexible']['path_error_rms_mm'], 2)} / "
            f"{_f(nominal['flexible']['path_error_max_mm'], 2)} mm, rigid "
            f"{_f(nominal['rigid']['path_error_rms_mm'], 3)} / "
            f"{_f(nominal['rigid']['path_error_max_mm'], 3)} mm; feed-forward alone (flexible): "
            f"{_f(nominal['feedforward_flexible_path_error_max_mm'], 1)} mm max",
        )
    )
    joints = limits["per_joint"].items()
    largest = ", ".join(
        f"{_range(j['largest_stable_min'], j['largest_stable_max'], multiplier)} (joint {k})"
        for k, j in joints
    )
    best = ", ".join(
        f"joint {k} " + " / ".join(multiplier(b) for b in j["best"].values()) for k, j in joints
    )
    inside = "yes" if limits["best_inside_grid_everywhere"] else "no"
    rows.append(
        (
            "`scripts/gain_limits.py` (one-sample delay, one joint's gains × m)",
            f"largest stable multiplier {largest}; best {best} ({' / '.join(gain_limits.ROBOTS)});"
            f" best inside the grid everywhere: {inside}; {limits['runs']} runs",
        )
    )
    return ["| check | result |", "|---|---|", *(f"| {a} | {b} |" for a, b in rows)]


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--laps", type=float, default=3.0, help="laps of checks 2-5")
    parser.add_argument(
        "--gain-laps", type=float, default=2.0, help="laps of gain_limits' runs (its default)"
    )
    parser.add_argument(
        "--points-per-octave", type=int, default=2, help="gain_limits' grid (its default)"
    )
    parser.add_argument(
        "--json", default=str(DEFAULT_JSON), metavar="FILE", help=f"default {DEFAULT_JSON}"
    )
    args = parser.parse_args(argv)
    from irb140_agents.provenance import provenance

    began = time.perf_counter()
    reference = make_reference(PLANNER)
    checks = {}
    for name, measure in (
        ("stiff_gears", lambda: stiff_gears(reference)),
        ("link3_scenarios", lambda: link3_scenarios(reference, args.laps)),
        ("high_gain_probe", lambda: high_gain_probe(reference, args.laps)),
        ("paper_gains_nominal", lambda: paper_gains_nominal(reference, args.laps)),
        (
            "gain_limits",
            lambda: gain_limit_summary(reference, args.gain_laps, args.points_per_octave),
        ),
    ):
        started = time.perf_counter()
        checks[name] = measure()
        print(f"  ({name}: {time.perf_counter() - started:.0f} s)", file=sys.stderr, flush=True)
    print("\n".join(table(checks)))
    nominal = RobotParams.nominal()
    Path(args.json).parent.mkdir(parents=True, exist_ok=True)
    write_json(
        args.json,
        {
            "command": (
                "python scripts/flexible_plant_checks.py "
                + " ".join(argv if argv is not None else sys.argv[1:])
            ).strip(),
            "settings": {
                "controller": "orbital",
                "planner": PLANNER,
                "lap_period_s": reference.period_s,
                "laps": args.laps,
                "gain_laps": args.gain_laps,
                "points_per_octave": args.points_per_octave,
                "kp": PAPER_KP,
                "kd": PAPER_KD,
                "plant": "flexible",
                "control_period_s": LoopConfig().control_period_s,
                "physics_timestep_s": LoopConfig().physics_timestep_s,
                "integrator": LoopConfig().integrator,
                "delay_steps": 0,
                "encoder_bits": nominal.encoder_resolution_bits,
                "robots": ["nominal", *(f"{s} {v:+.0%}" for s, v in LINK3)],
                "loop_seed": LoopConfig().seed,
                "encoder_noise_rad": MeasurementConfig().encoder_noise_rad,
            },
            "checks": checks,
            "wall_time_s": round(time.perf_counter() - began, 1),
            "provenance": provenance(),
        },
    )
    print(f"wrote {args.json}")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
