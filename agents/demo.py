"""`irb140 demo`: the project's main job in a few minutes on 2 cores.

1. Plans the lap with the three planners (eq. (10) bound, the paper's Bezier, the
   time-optimal toppra profile) and writes the planners' comparison (Figs. 3-5).
2. Evaluates PD+, orbital PD+, computed torque, best-fixed-gains and the shipped agents
   on the same small set of randomised robots never used in training.
3. Prints the table and writes report.json, path_error_distribution.png and
   example_traces.png.
"""

from __future__ import annotations

import time
from pathlib import Path

from irb140_env.files import write_json

from .evaluate import format_table, plot_evaluation, run_evaluation
from .policies import PRETRAINED

__all__ = ["run_demo", "DEMO_POLICIES"]

DEMO_POLICIES = (
    "pdplus",
    "orbital",
    "computed-torque",
    "best-fixed-gains",
    "pretrained:gains",
    "pretrained:residual",
)


def run_demo(
    out: str | Path = "demo_out",
    episodes: int = 10,
    randomization: str = "paper",
    seed: int = 100_000,
    progress: bool = True,
    laps: int = 3,
) -> dict:
    from irb140_env.planning.joint_path import JointPath
    from irb140_env.planning.paths import Circle
    from irb140_env.planning.planners import PLANNERS, plan
    from irb140_env.planning.plots import plot_planning

    out = Path(out)
    out.mkdir(parents=True, exist_ok=True)
    start = time.perf_counter()
    joint_path = JointPath(Circle())
    profiles = {}
    print("1. Planning the lap (r = 0.2 m circle, nominal robot)")
    for name in PLANNERS:
        t0 = time.perf_counter()
        profiles[name] = plan(name, joint_path)
        print(
            f"   {name:<15} lap {profiles[name].period_s:.4f} s  "
            f"(planned in {time.perf_counter() - t0:.2f} s)"
        )
    figures = [str(p) for p in plot_planning(joint_path, list(profiles.values()), out)]

    specs = [
        s
        for s in DEMO_POLICIES
        if not s.startswith("pretrained:") or PRETRAINED[s.split(":")[1]].is_file()
    ]
    missing = sorted(set(DEMO_POLICIES) - set(specs))
    print(
        f"2. Tracking the time-optimal lap on {episodes} unseen {randomization!r} robots "
        f"(seeds {seed}..{seed + episodes - 1})"
    )
    if missing:
        print(f"   (not shipped, skipped: {', '.join(missing)})")
    report, per_policy = run_evaluation(
        specs, episodes, randomization, seed, laps=laps, progress=progress
    )
    print(format_table(report))
    figures += [str(p) for p in plot_evaluation(report, per_policy, out)]
    report["planners"] = {name: {"period_s": p.period_s} for name, p in profiles.items()}
    report["figures"] = figures
    report["wall_time_s"] = round(time.perf_counter() - start, 1)
    write_json(out / "report.json", report)
    print(f"3. Wrote {out}/report.json and the figures:")
    for path in figures:
        print(f"   {path}")
    print(f"   ({report['wall_time_s']:.0f} s)")
    return report
