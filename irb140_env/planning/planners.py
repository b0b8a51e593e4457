"""One entry point for every planner: `plan(name, joint_path, ...)` -> VelocityProfile."""

from __future__ import annotations

from ..robot.params import RobotParams
from .bezier import bezier_profile
from .joint_path import JointPath
from .profiles import VelocityProfile, velocity_bound_profile
from .topp import CONSTRAINTS, DEFAULT_TORQUE_MARGIN, topp_profile

__all__ = ["PLANNERS", "plan"]

PLANNERS = ("velocity-bound", "bezier", "topp")


def plan(
    name: str,
    joint_path: JointPath,
    constraints: str | None = None,
    params: RobotParams | None = None,
    payload_kg: float = 0.0,
    torque_margin: float | None = None,
    grid_points: int | None = None,
    speed_margin: float = 0.0,
) -> VelocityProfile:
    """Plan a velocity profile along `joint_path`.

    Args:
        name: "velocity-bound" (eq. 10, speed limits alone), "bezier" (the paper's order-10
            Bezier, speed limits) or "topp" (time-optimal, speed and torque limits).
        constraints: "velocity" or "velocity+torque"; only "topp" takes torque limits
            (its default), the other two are velocity-only by definition.
        params: the planner's robot (nominal if None).
        payload_kg: payload the planner assumes [kg] (topp only).
        torque_margin: fraction of the torque limits planned against (topp only; default
            `DEFAULT_TORQUE_MARGIN`).
        grid_points: grid segments (default: the planner's own; topp refines until the
            period changes by < 0.1 %).
        speed_margin: drive speed margin m: plan against the joint speed limits
            × (1 − m), in [0, 0.5) (topp only; default 0, the limits themselves).

    Raises:
        ValueError: unknown planner or constraints, or a combination that makes no sense.
    """
    if name not in PLANNERS:
        raise ValueError(f"unknown planner {name!r}; choose from {list(PLANNERS)}")
    if constraints is not None and constraints not in CONSTRAINTS:
        raise ValueError(f"unknown constraints {constraints!r}; choose from {list(CONSTRAINTS)}")
    if params is not None:
        joint_path = JointPath(joint_path.path, params)
    if name == "topp" and constraints == "velocity" and (torque_margin is not None or payload_kg):
        given = ", ".join(
            f"{key} {value:g}"
            for key, value in (("payload_kg", payload_kg), ("torque_margin", torque_margin))
            if value
        )
        raise ValueError(
            f"topp with constraints 'velocity' takes no torque limits, got {given}: "
            "payload_kg (--payload) and torque_margin (--torque-margin) need constraints "
            "'velocity+torque'"
        )
    if name == "topp":
        return topp_profile(
            joint_path,
            constraints or "velocity+torque",
            payload_kg=payload_kg,
            torque_margin=DEFAULT_TORQUE_MARGIN if torque_margin is None else torque_margin,
            grid_points=grid_points,
            speed_margin=speed_margin,
        )
    if speed_margin:
        raise ValueError(
            f"planner {name!r} takes no speed_margin (got {speed_margin:g}): topp only"
        )
    if constraints == "velocity+torque":
        raise ValueError(
            f"planner {name!r} takes joint speed limits only; use --planner topp for torque limits"
        )
    if torque_margin is not None or payload_kg:
        raise ValueError(
            f"planner {name!r} ignores torque limits: torque_margin and payload_kg "
            "apply to topp only"
        )
    if name == "bezier":
        return (
            bezier_profile(joint_path)
            if grid_points is None
            else bezier_profile(joint_path, grid_points)
        )
    return (
        velocity_bound_profile(joint_path)
        if grid_points is None
        else velocity_bound_profile(joint_path, grid_points)
    )
