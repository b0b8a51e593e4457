"""Can the arm drive the planned lap at all? A per-robot check of the benchmark's robots.

A robot is *feasible* when the motion the score asks for exists within its drives'
limits: along the planned lap at the slowest speed the score's speed rule leaves
unpenalised (`score.MIN_SPEED_RATIO` = 0.99 of the plan), the true robot's flexible-joint
inverse dynamics (`control.flexible.flexible_trajectory`, full order: link inverse
dynamics, gear deflection and its dynamics, rotor inertia) plus its rotor friction need

- motor torques within `TORQUE_MARGIN` (90 %) of τ_max, the rest left to feedback, and
- motor speeds within the drives' speed limits (the clamp sits at q̇_max in link units).

The reference is the plan with its timing rounded by the feed-forward's default 3 ms
Gaussian (a time-optimal profile's acceleration jumps would ask for impulsive motor
torques of any robot). A robot that fails can still be driven around the circle, but
not at the plan's speed: no controller can meet the benchmark's bar on it, so an
evaluation preset should hold (almost) only feasible robots. `preset_feasibility`
gives the share of a preset's draws that pass, with the env's own sampler.

The rule is a value (`FeasibilityRule`): v1's (`RULE_V1`, the description above) and
the next version's (`RULE_V2`), which checks the lap at the plan's *full* speed (its
plan, `planning.PLAN_V2`, carries its own drive speed margin, so a robot should drive
the plan itself, not only the slowest lap the score leaves unpenalised) and leaves the
feedback 1 % of the drives' speed clamp: motor feed-forward speeds within 0.99 q̇_max.
Torques stay within 90 % of τ_max in both.
"""

from __future__ import annotations

import math
import pickle
from dataclasses import dataclass
from functools import lru_cache

import numpy as np

from ..control.flexible_trajectory import DEFAULT_SMOOTHING_S, flexible_trajectory
from ..control.reference import PathReference
from ..planning import Circle, JointPath, PlanSpec
from ..robot.params import RobotParams
from .randomization import Randomization
from .score import MIN_SPEED_RATIO
from .speed import scaled_profile

__all__ = [
    "TORQUE_MARGIN",
    "FeasibilityRule",
    "RULE_V1",
    "RULE_V2",
    "plan_reference",
    "RobotFeasibility",
    "robot_feasibility",
    "slowest_reference",
    "preset_feasibility",
]

TORQUE_MARGIN = 0.9
"""The share of τ_max the lap's feed-forward may take; the rest is the feedback's."""


@dataclass(frozen=True)
class FeasibilityRule:
    """What a feasible robot must manage (module docstring).

    Attributes:
        speed_ratio: the lap is checked at this share of the plan's path speed, in
            (0, 1] (v1: the score's `MIN_SPEED_RATIO` 0.99; v2: 1, the plan itself).
        torque_margin: the feed-forward plus rotor friction within this share of τ_max,
            in (0, 1].
        motor_speed_share: the motors' feed-forward speed within this share of the
            drives' speed limit q̇_max (link units), in (0, 1].
        smoothing_s: σ of the timing law's Gaussian rounding [s], as the feed-forward's.
    """

    speed_ratio: float = MIN_SPEED_RATIO
    torque_margin: float = TORQUE_MARGIN
    motor_speed_share: float = 1.0
    smoothing_s: float = DEFAULT_SMOOTHING_S

    def __post_init__(self) -> None:
        for name in ("speed_ratio", "torque_margin", "motor_speed_share"):
            value = getattr(self, name)
            if isinstance(value, bool) or not (
                isinstance(value, int | float) and math.isfinite(value) and 0 < value <= 1
            ):
                raise ValueError(f"{name} must be a number in (0, 1], got {value!r}")
            object.__setattr__(self, name, float(value))

    def describe(self) -> str:
        """One line for reports."""
        return (
            f"lap at {self.speed_ratio:g} x the plan, feed-forward within "
            f"{self.torque_margin:g} x tau_max and motor speeds within "
            f"{self.motor_speed_share:g} x the drives' speed limits"
        )


RULE_V1 = FeasibilityRule()
"""CircleTracking-v1's rule: the slowest unpenalised lap (0.99), 90 % of τ_max, the full
speed clamp (`irb140_agents/pretrained/feasibility_v1.json`)."""
RULE_V2 = FeasibilityRule(speed_ratio=1.0, motor_speed_share=0.99)
"""The next version's rule: the plan's own speed, 90 % of τ_max, 99 % of the clamp."""


def plan_reference(
    spec: PlanSpec, nominal: RobotParams | None = None, segments: int = 4096
) -> PathReference:
    """The paper's circle planned by `spec` for `nominal` (the nominal arm if None),
    tabulated as the env's reference (`PathReference`, `segments` table segments);
    cached, as `make_reference` caches (a plan takes ~0.5 s). For `planning.PLAN_V1`
    this is `make_reference("topp", nominal)`'s lap, knot for knot."""
    nominal = nominal or RobotParams.nominal()
    return _plan_reference(spec, pickle.dumps(nominal), int(segments))


@lru_cache(maxsize=8)
def _plan_reference(spec: PlanSpec, nominal_pickle: bytes, segments: int) -> PathReference:
    nominal = pickle.loads(nominal_pickle)  # the key: RobotParams holds arrays, no hash
    return PathReference(spec.profile(JointPath(Circle(), nominal)), segments)


@dataclass(frozen=True)
class RobotFeasibility:
    """One robot's worst cases over the lap, per joint (3,).

    Attributes:
        torque_ratio: max |u_ff + friction| / τ_max.
        speed_ratio: max |θ̇_motor| / q̇_max (link units).
        feasible: torque_ratio <= the torque margin and speed_ratio <= the motor speed
            share on every joint (v1: 0.9 and 1).
    """

    torque_ratio: np.ndarray
    speed_ratio: np.ndarray
    feasible: bool


def slowest_reference(plan: PathReference, speed_ratio: float = MIN_SPEED_RATIO) -> PathReference:
    """The plan at `speed_ratio` x its path speed (the slowest lap the score allows)."""
    return PathReference(scaled_profile(plan.profile, speed_ratio), plan.segments)


def robot_feasibility(
    params: RobotParams,
    reference: PathReference,
    *,
    smoothing_s: float = DEFAULT_SMOOTHING_S,
    torque_margin: float = TORQUE_MARGIN,
    motor_speed_share: float = 1.0,
) -> RobotFeasibility:
    """The check of the module docstring for the true robot `params` along `reference`
    (`slowest_reference(plan, rule.speed_ratio)` for a rule): feasible when the torque
    ratios are <= `torque_margin` and the motor speed ratios <= `motor_speed_share`."""
    trajectory = flexible_trajectory(reference, params, order="full", smoothing_s=smoothing_s)
    motor_qd = trajectory.motor_qd
    friction = params.coulomb_nm * np.sign(motor_qd) + params.viscous_nm_s_rad * motor_qd
    torque = np.abs(trajectory.motor_torque_nm + friction).max(axis=0) / params.tau_max_nm
    speed = np.abs(motor_qd).max(axis=0) / params.qd_max_rad_s
    feasible = bool((torque <= torque_margin).all() and (speed <= motor_speed_share).all())
    return RobotFeasibility(torque, speed, feasible)


def preset_feasibility(
    randomization: Randomization,
    plan: PathReference,
    robots: int = 200,
    seed: int = 0,
    nominal: RobotParams | None = None,
    rule: FeasibilityRule = RULE_V1,
) -> dict[str, object]:
    """The share of `robots` draws of `randomization` (the v1 sampler, `extended`; a
    fresh `default_rng(seed)`) that are feasible under `rule` along `plan`, with the
    worst joint ratios.

    Returns:
        {"robots", "feasible_share", "torque_infeasible_share", "speed_infeasible_share",
        "torque_ratio_max" (3,), "speed_ratio_max" (3,)}.
    """
    if isinstance(robots, bool) or int(robots) != robots or robots < 1:
        raise ValueError(f"robots must be an integer >= 1, got {robots!r}")
    nominal = nominal or RobotParams.nominal()
    reference = slowest_reference(plan, rule.speed_ratio)
    rng = np.random.default_rng(seed)
    results = []
    for _ in range(int(robots)):
        params, _ = randomization.sample(rng, nominal, extended=True)
        results.append(
            robot_feasibility(
                params,
                reference,
                smoothing_s=rule.smoothing_s,
                torque_margin=rule.torque_margin,
                motor_speed_share=rule.motor_speed_share,
            )
        )
    torque = np.array([r.torque_ratio for r in results])
    speed = np.array([r.speed_ratio for r in results])
    return {
        "robots": int(robots),
        "feasible_share": float(np.mean([r.feasible for r in results])),
        "torque_infeasible_share": float(np.mean((torque > rule.torque_margin).any(axis=1))),
        "speed_infeasible_share": float(np.mean((speed > rule.motor_speed_share).any(axis=1))),
        "torque_ratio_max": torque.max(axis=0).round(4).tolist(),
        "speed_ratio_max": speed.max(axis=0).round(4).tolist(),
    }
