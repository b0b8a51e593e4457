"""Where physics bounds the gains: orbital PD+ on the nominal flexible plant with a
one-sample computational delay.

For each joint j, its gains are scaled by a multiplier m on a log grid from 1/16x to
64x of the paper's (Kp = 250, Kd = 50: Kd scaled with Kp at the paper's ratio
Kd / Kp = 0.2 s), the other joints at the paper's gains, and the orbital PD+ lap is run
on three robots: nominal, link-3 mass -10 % and +10 % (plant only; the controller keeps
the nominal model, the motor-side encoders and the drives' limits are the flexible
plant's defaults). Reported per joint and robot:

- the path error (steady-state RMS, the laps after the first) along the grid;
- the largest stable multiplier: the largest m up to which every grid point from the
  paper's gains (1x) up is stable, unstable meaning the run diverged (stopped, with its
  reason) or the drives hold it in a limit cycle at the torque limits (more than half of
  the control steps torque-saturated); below 1x a run may also end by leaving the path
  (gains too soft), which is not counted as instability;
- the best multiplier (least path error among the stable points).

Writes --out (default out/gain_limits): gain_limits.md (the tables), gain_limits.json
(every run), gain_limits.png (path error against multiplier). Run:
python scripts/gain_limits.py [--out DIR] [--laps N] [--points-per-octave K]
"""

from __future__ import annotations

import argparse
import sys
import time
from pathlib import Path

import numpy as np

from irb140_env.control import PAPER_KD, PAPER_KP, make_reference
from irb140_env.experiments import Experiment, run_experiment
from irb140_env.files import save_figure, write_json, write_text
from irb140_env.sim import LoopConfig, MeasurementConfig

ROBOTS = {"nominal": ("nominal", 0.0), "link3 -10 %": ("link3-mass", -0.1)}
ROBOTS["link3 +10 %"] = ("link3-mass", 0.1)
SATURATED_LIMIT = 0.5
"""A run whose steady-state steps are torque-saturated more often than this is a limit
cycle held by the torque limits: unstable."""


def grid(points_per_octave: int) -> np.ndarray:
    """Multipliers 2^k / points_per_octave from 1/16 to 64 (both included)."""
    return 2.0 ** (np.arange(-4 * points_per_octave, 6 * points_per_octave + 1) / points_per_octave)


def run(
    robot: str, joint: int, multiplier: float, laps: float, reference, loop: LoopConfig
) -> dict:
    scenario, variation = ROBOTS[robot]
    scale = np.ones(3)
    scale[joint] = multiplier
    kp, kd = tuple(PAPER_KP * scale), tuple(PAPER_KD * scale)
    experiment = Experiment("orbital", scenario, laps, kp=kp, kd=kd, variation=variation, loop=loop)
    m = run_experiment(experiment, reference).metrics
    steady = m.torque_saturation  # over the run; a limit cycle saturates from lap 1 on
    reason = m.stopped_reason
    if reason is None and steady > SATURATED_LIMIT:
        reason = f"limit cycle at the torque limits ({steady:.0%} of the steps saturated)"
    return {
        "robot": robot,
        "joint": joint + 1,
        "multiplier": float(multiplier),
        "kp": list(kp),
        "kd": list(kd),
        "path_error_rms_mm": m.path_error_rms_mm,
        "path_error_max_mm": m.path_error_max_mm,
        "torque_saturation": m.torque_saturation,
        "speed_saturation": m.speed_saturation,
        "stable": reason is None and m.path_error_rms_mm is not None,
        "unstable_reason": reason,
    }


def summarise(runs: list[dict], multipliers: np.ndarray) -> dict:
    """Per robot and joint: the largest stable multiplier and the best one."""
    summary: dict = {}
    for robot in ROBOTS:
        for joint in (1, 2, 3):
            rows = [r for r in runs if r["robot"] == robot and r["joint"] == joint]
            rows.sort(key=lambda r: r["multiplier"])
            largest = None
            first_unstable = None
            for r in rows:
                if r["multiplier"] < 1.0:
                    continue
                if not r["stable"]:
                    first_unstable = r
                    break
                largest = r["multiplier"]
            stable = [r for r in rows if r["stable"]]
            best = min(stable, key=lambda r: r["path_error_rms_mm"]) if stable else None
            summary[f"{robot}/{joint}"] = {
                "largest_stable": largest,
                "first_unstable_reason": None
                if first_unstable is None
                else first_unstable["unstable_reason"],
                "best": None if best is None else best["multiplier"],
                "best_path_error_rms_mm": None if best is None else best["path_error_rms_mm"],
                "best_inside_grid": bool(
                    best is not None and multipliers[0] < best["multiplier"] < multipliers[-1]
                ),
            }
    return summary


def sweep(
    laps: float = 2.0, points_per_octave: int = 2, reference=None
) -> tuple[np.ndarray, list[dict], dict]:
    """The whole study: (the multipliers, every run as `run`'s dict, `summarise`'s
    summary), on the nominal flexible plant with a one-sample delay (`reference`: the
    time-optimal profile if None)."""
    reference = reference if reference is not None else make_reference("topp")
    loop = LoopConfig(plant="flexible", measurement=MeasurementConfig(delay_steps=1))
    multipliers = grid(points_per_octave)
    runs = [
        run(robot, joint, float(m), laps, reference, loop)
        for robot in ROBOTS
        for joint in range(3)
        for m in multipliers
    ]
    return multipliers, runs, summarise(runs, multipliers)


def format_multiplier(value: float | None) -> str:
    if value is None:
        return "—"
    return f"{value:.3g}×" if value >= 1 else f"1/{1 / value:.3g}×"


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--out", default="out/gain_limits", help="output directory")
    parser.add_argument("--laps", type=float, default=2.0, help="laps per run (default 2)")
    parser.add_argument("--points-per-octave", type=int, default=2, help="grid density (default 2)")
    args = parser.parse_args()
    out = Path(args.out)
    out.mkdir(parents=True, exist_ok=True)
    start = time.perf_counter()
    multipliers, runs, summary = sweep(args.laps, args.points_per_octave)

    md = [
        "# Gain limits of orbital PD+ on the flexible plant (one-sample delay)",
        "",
        f"Multipliers of the paper's gains (Kp = {PAPER_KP:g}, Kd = {PAPER_KD:g}, scaled "
        f"together) on one joint at a time, {multipliers.size} points from 1/16× to 64×; "
        f"steady-state RMS path error over {args.laps:g} laps. Unstable: diverged, or a "
        f"limit cycle with more than {SATURATED_LIMIT:.0%} of the steps torque-saturated.",
        "",
        "| robot | joint | largest stable | first unstable because | best | path RMS at best "
        "[mm] | best inside the grid |",
        "|---|---|---|---|---|---|---|",
    ]
    for key, s in summary.items():
        robot, joint = key.rsplit("/", 1)
        md.append(
            f"| {robot} | {joint} | {format_multiplier(s['largest_stable'])} | "
            f"{s['first_unstable_reason'] or '—'} | {format_multiplier(s['best'])} | "
            + (f"{s['best_path_error_rms_mm']:.3f}" if s["best"] is not None else "—")
            + f" | {'yes' if s['best_inside_grid'] else 'no'} |"
        )
    md += ["", "## Path error [mm] along the grid", ""]
    header = "| robot | joint | " + " | ".join(format_multiplier(m) for m in multipliers) + " |"
    md += [header, "|---|---|" + "---|" * multipliers.size]
    for robot in ROBOTS:
        for joint in (1, 2, 3):
            rows = sorted(
                (r for r in runs if r["robot"] == robot and r["joint"] == joint),
                key=lambda r: r["multiplier"],
            )
            cells = [f"{r['path_error_rms_mm']:.2f}" if r["stable"] else "unstable" for r in rows]
            md.append(f"| {robot} | {joint} | " + " | ".join(cells) + " |")
    md += ["", f"Generated by scripts/gain_limits.py in {time.perf_counter() - start:.0f} s."]

    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fig, axes = plt.subplots(1, 3, figsize=(13, 4), sharey=True)
    for joint, ax in zip((1, 2, 3), axes, strict=True):
        for robot in ROBOTS:
            rows = sorted(
                (r for r in runs if r["robot"] == robot and r["joint"] == joint),
                key=lambda r: r["multiplier"],
            )
            x = [r["multiplier"] for r in rows if r["stable"]]
            y = [r["path_error_rms_mm"] for r in rows if r["stable"]]
            ax.loglog(x, y, "o-", label=robot, markersize=3)
            best = summary[f"{robot}/{joint}"]["best"]
            if best is not None:
                ax.axvline(best, color=ax.lines[-1].get_color(), linestyle=":", linewidth=1)
        ax.set_title(f"joint {joint} gains × m (others at the paper's)")
        ax.set_xlabel("multiplier m")
        ax.grid(True, which="both", alpha=0.3)
    axes[0].set_ylabel("steady-state RMS path error [mm]")
    axes[0].legend()
    fig.suptitle("Orbital PD+, flexible plant, one-sample delay (unstable points left out)")
    fig.tight_layout()
    save_figure(fig, out / "gain_limits.png", dpi=120)
    plt.close(fig)

    write_text(out / "gain_limits.md", "\n".join(md) + "\n")
    write_json(out / "gain_limits.json", {"runs": runs, "summary": summary})
    print("\n".join(md))
    print(f"wrote {out}/gain_limits.md, gain_limits.json, gain_limits.png")
    return 0


if __name__ == "__main__":
    sys.exit(main())
