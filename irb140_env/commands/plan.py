"""`irb140 plan`: plan a velocity profile along a circle and report its feasibility."""

from __future__ import annotations

import argparse
import json
import time

import numpy as np

from ..argtypes import MAX_PAYLOAD_KG, number, output_dir
from ..planning.feasibility import feasibility_report
from ..planning.joint_path import JointPath
from ..planning.paths import Circle
from ..planning.planners import PLANNERS, plan
from ..planning.topp import CONSTRAINTS, DEFAULT_TORQUE_MARGIN
from ..robot.dynamics import Dynamics
from ..robot.params import RobotParams

__all__ = ["add_parser"]


MIN_RADIUS_M = 5e-3  # topp finds no profile on a 1 mm circle (numerics)
MAX_RADIUS_M = 1.0
"""The flange reaches at most 0.805 m from axis 2, 0.875 m from axis 1: no horizontal
circle of a larger radius is reachable. Bounding it here keeps 1e308 from overflowing
the inverse kinematics (a page of RuntimeWarnings before the error)."""
MAX_CENTER_M = 2.0
"""|x0|, |y0|, |z0| [m]: beyond the reach by far, but no overflow."""

_fraction = number(0.0, 1.0, strict_low=True, what="a fraction in (0, 1]")
_coordinate = number(
    -MAX_CENTER_M, MAX_CENTER_M, what=f"a coordinate in [-{MAX_CENTER_M:g}, {MAX_CENTER_M:g}] m"
)
_radius = number(
    MIN_RADIUS_M, MAX_RADIUS_M, what=f"a radius in [{MIN_RADIUS_M:g}, {MAX_RADIUS_M:g}] m"
)
_payload = number(0.0, MAX_PAYLOAD_KG, what=f"a payload in [0, {MAX_PAYLOAD_KG:g}] kg")


def add_parser(subparsers) -> None:
    parser = subparsers.add_parser(
        "plan",
        help="plan the velocity profile along a circle and check its feasibility",
        description="Plan theta_dot = h(theta) along a horizontal circle of the flange and "
        "report its lap time and its worst speed and torque ratios (resampled 10x finer).",
    )
    parser.add_argument(
        "--planner",
        choices=PLANNERS,
        default="topp",
        help="velocity-bound (eq. 10), bezier (the paper's) or topp (time-optimal; default)",
    )
    parser.add_argument(
        "--constraints",
        choices=CONSTRAINTS,
        default=None,
        help="limits the planner respects (topp default: velocity+torque)",
    )
    parser.add_argument(
        "--radius", type=_radius, default=0.2, metavar="R", help="circle radius [m] (default 0.2)"
    )
    parser.add_argument(
        "--center",
        type=_coordinate,
        nargs=3,
        default=(0.65, 0.0, 0.3),
        metavar=("X", "Y", "Z"),
        help="circle centre [m] (default 0.65 0 0.3)",
    )
    parser.add_argument(
        "--payload",
        type=_payload,
        default=0.0,
        metavar="KG",
        help="payload the topp planner assumes [kg] (default 0)",
    )
    parser.add_argument(
        "--torque-margin",
        type=_fraction,
        default=None,
        metavar="F",
        help="fraction of the torque limits topp plans against (default 0.9)",
    )
    parser.add_argument("--json", action="store_true", help="print one JSON object")
    parser.add_argument(
        "--plot",
        type=output_dir,
        metavar="DIR",
        default=None,
        help="write Figs. 3-5 (all planners) as PNGs into DIR",
    )
    parser.set_defaults(handler=run)


def _why(args: argparse.Namespace, joint_path: JointPath) -> str:
    """Why topp found no profile, when gravity alone takes the torque it may use."""
    if args.planner != "topp" or args.constraints == "velocity":
        return ""
    margin = DEFAULT_TORQUE_MARGIN if args.torque_margin is None else args.torque_margin
    params = RobotParams.nominal().with_payload(args.payload) if args.payload else None
    theta = np.linspace(-np.pi, np.pi, 721)
    gravity = np.abs(Dynamics(params).gravity(joint_path.phi(theta)))
    allowed = margin * RobotParams.nominal().tau_max_nm
    ratio = gravity.max(axis=0) / allowed
    axis = int(np.argmax(ratio))
    if ratio[axis] < 1.0:
        return ""
    return (
        f" (with {args.payload:g} kg, gravity alone needs {gravity[:, axis].max():.0f} N m on "
        f"axis {axis + 1}, {ratio[axis]:.0%} of the {margin:g} x {allowed[axis] / margin:g} N m "
        "it may use; the IRB 140 is rated for 6 kg)"
    )


def run(args: argparse.Namespace) -> int:
    circle = Circle(args.radius, args.center)
    joint_path = JointPath(circle)
    start = time.perf_counter()
    try:
        profile = plan(
            args.planner,
            joint_path,
            args.constraints,
            payload_kg=args.payload,
            torque_margin=args.torque_margin,
        )
    except RuntimeError as error:
        why = _why(args, joint_path)
        raise RuntimeError(f"{args.planner} along {circle!r}: {error}{why}") from None
    compute_time_s = time.perf_counter() - start
    planned_robot = RobotParams.nominal().with_payload(args.payload)
    report = feasibility_report(profile, planned_robot, payload_kg=6.0 - min(args.payload, 6.0))
    result = {
        "planner": args.planner,
        "constraints": getattr(profile, "constraints", "velocity"),
        "circle": {"radius_m": circle.radius_m, "center_m": circle.center_m.tolist()},
        "payload_kg": args.payload,
        "torque_margin": getattr(profile, "torque_margin", None),
        "period_s": profile.period_s,
        "grid_points": int(profile.grid_theta.size - 1),
        "max_velocity_ratio": report.max_velocity_ratio,
        "max_torque_ratio": report.max_torque_ratio,
        "max_torque_ratio_6kg": report.max_torque_ratio_payload,  # with 6 kg in all
        "velocity_ratio": report.velocity_ratio.tolist(),
        "torque_ratio": report.torque_ratio.tolist(),
        "torque_ratio_6kg": report.torque_ratio_payload.tolist(),
        "max_acceleration_rad_s2": report.max_acceleration_rad_s2.tolist(),
        "feasible": report.feasible(),
        "compute_time_s": compute_time_s,
    }
    if args.plot:
        from ..planning.plots import plot_planning

        others = [plan(name, joint_path) for name in PLANNERS if name != args.planner]
        result["figures"] = [
            str(p) for p in plot_planning(joint_path, [profile, *others], args.plot)
        ]
    if args.json:
        print(json.dumps(result, indent=2))
        return 0
    print(f"{args.planner} along {circle!r} ({result['constraints']} limits)")
    print(
        f"  lap time              {profile.period_s:.4f} s   (computed in "
        f"{compute_time_s:.2f} s on {result['grid_points']} grid segments)"
    )
    print(f"  max speed ratio       {np.round(report.velocity_ratio, 4).tolist()}")
    print(
        f"  max torque ratio      {np.round(report.torque_ratio, 4).tolist()} "
        f"({args.payload:g} kg payload, as planned)"
    )
    print(f"{'':24}{np.round(report.torque_ratio_payload, 4).tolist()} (6 kg payload)")
    print(f"  max |q''| [rad/s^2]   {np.round(report.max_acceleration_rad_s2, 1).tolist()}")
    print(f"  feasible              {result['feasible']}")
    for path in result.get("figures", []):
        print(f"  wrote {path}")
    return 0
