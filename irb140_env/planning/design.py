"""The benchmark's lap plans as values: which robot the lap is planned for, with which margins.

A `PlanSpec` names everything the time-optimal planner (`topp.topp_profile`) is told
beyond the path: the *design robot* (the nominal arm, optionally carrying a payload with
its COM offset in the flange frame) and two margins,

- `torque_margin`: the share of τ_max the design robot's rigid inverse dynamics (with
  friction) may take along the lap;
- `speed_margin` m: the lap is planned against the joint speed limits × (1 − m), so
  that the drives' speed clamp, which sits at the full limit, leaves the motor room to
  outrun the link while the gear deflection grows, and the feedback room to correct.

`PLAN_V1` is the lap of `CircleTracking-v0/v1` (the unloaded nominal arm at the full
speed limits, 90 % of τ_max: 0.8508 s); `PLAN_V2` the lap of the benchmark's next version:
the nominal arm carrying ABB's rated 6 kg payload with its COM 0.10 m along the tool
axis (the farthest COM of the training presets), planned within 78 % of τ_max and
3 % below the joint speed limits (0.9030 s, +6.1 %; see docs/bar.md, "v2"). Why those
numbers: the torque margin is the largest (fastest lap) at which every v2 training
preset keeps >= 95 % of its draws feasible under `envs.feasibility.RULE_V2`
(a 200-draw share of 0.97 on `wide`, the widest link spread; 0.79 gives 0.94); the speed
margin is the smallest whole percent that keeps the motors' feed-forward speed of the
softest `held-out` gears below 99 % of the clamp at full plan speed (measured 0.983;
with 2 % it is 0.993 and half of the `held-out` draws fail).
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from ..robot.params import RobotParams
from .joint_path import JointPath
from .profiles import SampledProfile
from .topp import DEFAULT_TORQUE_MARGIN, MAX_SPEED_MARGIN, topp_profile

__all__ = ["PlanSpec", "PLAN_V1", "PLAN_V2", "MAX_DESIGN_PAYLOAD_KG", "MAX_DESIGN_COM_M"]

MAX_DESIGN_PAYLOAD_KG = 100.0
"""Bound on the design robot's payload [kg], as the CLI's --payload (16 x the rated 6 kg)."""
MAX_DESIGN_COM_M = 1.0
"""Bound on |payload COM| per flange axis [m], as the randomisation's `MAX_PAYLOAD_COM_M`."""


@dataclass(frozen=True)
class PlanSpec:
    """A time-optimal lap plan: design robot and margins (module docstring).

    Attributes:
        speed_margin: plan against the joint speed limits × (1 − speed_margin), in
            [0, 0.5).
        torque_margin: share of τ_max the design robot may take, in (0, 1].
        payload_kg: the design robot's payload at the flange [kg], in [0, 100].
        payload_com_m: its COM (x, y, z) in the flange frame [m] (z along the tool), each
            within ±1 m.
    """

    speed_margin: float = 0.0
    torque_margin: float = DEFAULT_TORQUE_MARGIN
    payload_kg: float = 0.0
    payload_com_m: tuple[float, float, float] = (0.0, 0.0, 0.0)

    def __post_init__(self) -> None:
        _check("speed_margin", self.speed_margin, 0.0, MAX_SPEED_MARGIN, high_open=True)
        _check("torque_margin", self.torque_margin, 0.0, 1.0, low_open=True)
        _check("payload_kg", self.payload_kg, 0.0, MAX_DESIGN_PAYLOAD_KG)
        com = self.payload_com_m
        if not isinstance(com, list | tuple | np.ndarray) or len(com) != 3:
            raise ValueError(f"payload_com_m must be 3 numbers (x, y, z) [m], got {com!r}")
        for axis, value in zip("xyz", com, strict=True):
            _check(f"payload_com_m {axis}", value, -MAX_DESIGN_COM_M, MAX_DESIGN_COM_M)
        object.__setattr__(self, "payload_com_m", tuple(float(v) for v in com))
        for name in ("speed_margin", "torque_margin", "payload_kg"):
            object.__setattr__(self, name, float(getattr(self, name)))

    def design_robot(self, nominal: RobotParams | None = None) -> RobotParams:
        """The robot the lap is planned for: `nominal` (the project's nominal arm if None)
        with the design payload added to whatever it already carries (at the stated COM)."""
        nominal = nominal or RobotParams.nominal()
        if not self.payload_kg:
            return nominal
        if nominal.payload.mass_kg:
            raise ValueError(
                f"the nominal robot already carries {nominal.payload.mass_kg:g} kg; a PlanSpec "
                f"with payload_kg {self.payload_kg:g} needs an unloaded nominal robot"
            )
        return nominal.with_payload(self.payload_kg, np.array(self.payload_com_m))

    def profile(self, joint_path: JointPath, nominal: RobotParams | None = None) -> SampledProfile:
        """The periodic time-optimal profile along `joint_path` for `design_robot(nominal)`
        (`nominal` defaults to the path's own robot), speed and torque limits; the
        profile's joint path stays `joint_path` (the kinematics do not change with a
        payload)."""
        robot = self.design_robot(nominal or joint_path.params)
        profile = topp_profile(
            joint_path,
            "velocity+torque",
            params=robot,
            torque_margin=self.torque_margin,
            speed_margin=self.speed_margin,
        )
        profile.payload_kg = self.payload_kg  # the design payload, for reports
        profile.plan_spec = self
        return profile

    def describe(self) -> str:
        """One line for reports."""
        payload = (
            "the unloaded nominal arm"
            if not self.payload_kg
            else f"the nominal arm carrying {self.payload_kg:g} kg at COM "
            f"({', '.join(f'{v:g}' for v in self.payload_com_m)}) m in the flange frame"
        )
        return (
            f"time-optimal lap for {payload}, within {self.torque_margin:g} x tau_max and "
            f"{1 - self.speed_margin:g} x the joint speed limits"
        )


def _check(
    name: str,
    value: object,
    low: float,
    high: float,
    low_open: bool = False,
    high_open: bool = False,
) -> None:
    """A real number in [low, high] (open ends as flagged), else a one-line ValueError."""
    ok = (
        not isinstance(value, bool)
        and isinstance(value, int | float | np.floating | np.integer)
        and math.isfinite(value)
        and (value > low if low_open else value >= low)
        and (value < high if high_open else value <= high)
    )
    if not ok:
        interval = f"{'(' if low_open else '['}{low:g}, {high:g}{')' if high_open else ']'}"
        raise ValueError(f"{name} must be a number in {interval}, got {value!r}")


PLAN_V1 = PlanSpec()
"""CircleTracking-v0/v1's lap (= `make_reference("topp")`): 0.8508 s."""
PLAN_V2 = PlanSpec(
    speed_margin=0.03, torque_margin=0.78, payload_kg=6.0, payload_com_m=(0.0, 0.0, 0.10)
)
"""The next version's lap (module docstring): 0.9030 s."""
