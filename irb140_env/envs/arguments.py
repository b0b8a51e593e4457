"""The constructor arguments of the circle-tracking envs, checked once for every version
and driver: `check_arguments(version, args)` -> the values the task keeps."""

from __future__ import annotations

from typing import TYPE_CHECKING, Any

import numpy as np

from ..control.factory import CONTROLLERS
from ..planning.planners import PLANNERS
from ..robot.model import PLANTS
from ..sim.measurement import DELAY_STEPS
from .validation import check_choice, check_gains, check_integer, check_real

if TYPE_CHECKING:
    from .version import EnvVersion

__all__ = [
    "ACTION_MODES",
    "BASE_CONTROLLERS",
    "INITS",
    "MAX_CONTROL_PERIOD_S",
    "MAX_GAIN",
    "MAX_HISTORY_STEPS",
    "MAX_LAPS",
    "check_arguments",
    "check_bounded_reward",
]

BASE_CONTROLLERS = CONTROLLERS  # orbital PD+, PD+, computed torque, PID, adaptive, ...
ACTION_MODES = ("gains", "residual", "gains+residual")
INITS = ("orbit", "perturbed")

MAX_GAIN = 1e8
"""Bound on kp · gain_range [N m/rad] and kd · gain_range [N m s/rad]: at 1e8 N m/rad one
microradian of error already asks for more than every torque limit (<= 400 N m)."""
MAX_CONTROL_PERIOD_S = 0.1
"""25 x the IRC5's 4 ms, an eighth of the lap: a step longer than that only costs time."""
MAX_HISTORY_STEPS = 64
"""Bound on `history_steps`: 64 frames are 0.26 s, 30 % of a lap."""
MAX_LAPS = 10_000
"""Bound on `laps`: 10 000 laps are 2.4 h of simulated motion (hours of computing) in one
episode; a larger number is a mistake (1e30 overflowed the episode length)."""


def check_arguments(version: EnvVersion, args: dict[str, Any]) -> dict[str, Any]:
    """The task's arguments of env `version` checked (the class docstrings say what each
    means): the numbers as floats / ints, kp and kd as (3,) arrays, `gain_range` in the
    version's form, and the version's own (`EnvVersion.check_arguments`). The rendering
    arguments are the single env's (`envs.rendering.check_render_arguments`).

    Raises:
        ValueError: naming the first bad argument and what is allowed.
    """
    check_choice("base_controller", args["base_controller"], BASE_CONTROLLERS)
    check_choice("action_mode", args["action_mode"], ACTION_MODES)
    check_choice("init", args["init"], INITS)
    check_choice("planner", args["planner"], PLANNERS)
    checked = {
        "laps": check_integer("laps", args["laps"], low=1, high=MAX_LAPS),
        "init_error_rad": check_real("init_error_rad", args["init_error_rad"], 0.0, unit="rad"),
        "kp": check_gains("kp", args["kp"], unit="N m/rad"),
        "kd": check_gains("kd", args["kd"], unit="N m s/rad"),
        "residual_fraction": check_real("residual_fraction", args["residual_fraction"], 0.0, 1.0),
        "effort_weight": check_real("effort_weight", args["effort_weight"], 0.0),
        "gain_change_weight": check_real("gain_change_weight", args["gain_change_weight"], 0.0),
        "path_error_scale_mm": check_real(
            "path_error_scale_mm", args["path_error_scale_mm"], 0.0, strict_low=True, unit="mm"
        ),
        "path_error_limit_mm": check_real(
            "path_error_limit_mm", args["path_error_limit_mm"], 0.0, strict_low=True, unit="mm"
        ),
        "control_period_s": check_real(
            "control_period_s",
            args["control_period_s"],
            0.0,
            MAX_CONTROL_PERIOD_S,
            strict_low=True,
            unit="s",
        ),
    }
    check_choice("plant", args["plant"], PLANTS)
    if args["speed_limits"] is not None and not isinstance(args["speed_limits"], bool | np.bool_):
        raise ValueError(f"speed_limits must be True, False or None, got {args['speed_limits']!r}")
    if args["delay_steps"] is not None:
        check_integer("delay_steps", args["delay_steps"], min(DELAY_STEPS), max(DELAY_STEPS))
    checked.update(version.check_arguments(checked, args))
    gain_range = checked["gain_range"]  # (low, high), or v0's g: multipliers in [1/g, g]
    if isinstance(gain_range, tuple):
        high, factor = gain_range[1], "gain_range[1]"
    else:
        high, factor = gain_range, "gain_range"
    for gain in ("kp", "kd"):
        base = float(checked[gain].max())
        largest = base * high
        if largest > MAX_GAIN:
            raise ValueError(
                f"{gain} * {factor} must be <= {MAX_GAIN:g}, got {base:g} * {high:g} = {largest:g}"
            )
    return checked


def check_bounded_reward(checked: dict[str, Any], version_name: str) -> None:
    """The effort and gain-change penalties scale the tracking quality by
    1 - effort - gain_change, which must stay >= 0 (a step's reward is never negative)."""
    total = checked["effort_weight"] + checked["gain_change_weight"]
    if total > 1.0:
        raise ValueError(
            f"effort_weight + gain_change_weight must be <= 1 in {version_name}, got "
            f"{checked['effort_weight']:g} + {checked['gain_change_weight']:g} = {total:g}"
        )
