"""The closed loop's configuration: timing, plant, sensors, safety limits and an optional
external push on the flange."""

from __future__ import annotations

import math
from dataclasses import dataclass, field

import numpy as np

from ..control.base import DEFAULT_CONTROL_PERIOD_S
from ..robot.model import DEFAULT_TIMESTEP_S, INTEGRATORS, MAX_TIMESTEP_S, PLANTS, check_integrator
from .measurement import MeasurementConfig

__all__ = ["Push", "LoopConfig", "DEFAULT_CONTROL_PERIOD_S", "INTEGRATORS"]


@dataclass(frozen=True)
class Push:
    """An external force on the flange point during [start_s, start_s + duration_s).

    Attributes:
        start_s: start time [s], >= 0.
        duration_s: length of the push [s], > 0.
        force_n: force in world axes [N], shape (3,).
    """

    start_s: float
    duration_s: float
    force_n: tuple[float, float, float]

    def __post_init__(self) -> None:
        if not (math.isfinite(self.start_s) and self.start_s >= 0):
            raise ValueError(f"push start_s must be >= 0, got {self.start_s}")
        if not (math.isfinite(self.duration_s) and self.duration_s > 0):
            raise ValueError(f"push duration_s must be > 0, got {self.duration_s}")
        force = np.asarray(self.force_n, dtype=float)
        if force.shape != (3,) or not np.isfinite(force).all():
            raise ValueError(f"push force_n must be 3 finite numbers, got {self.force_n!r}")

    @property
    def end_s(self) -> float:
        return self.start_s + self.duration_s

    def active(self, time_s: float) -> bool:
        return self.start_s <= time_s < self.end_s


@dataclass(frozen=True)
class LoopConfig:
    """Timing, sensors and safety limits of the closed loop.

    Attributes:
        control_period_s: T [s]; an integer multiple of the physics step.
        physics_timestep_s: dt [s], in (0, MAX_TIMESTEP_S] (4 ms) and at most the
            control period.
        integrator: MuJoCo integrator of the plant, one of `INTEGRATORS` ("rk4",
            "implicitfast", "implicit", "euler"). RK4 by default, which every env
            version so far runs (their figures depend on it bit for bit); the measured
            accuracy and cost of the others are in docs/physics.md
            (`scripts/integrator_study.py`).
        measurement: sensor model (noise, velocity estimation, delay).
        push: optional external push on the flange.
        seed: seed of the sensor noise.
        max_speed_rad_s: a joint faster than this ends the run as divergent [rad/s].
        max_path_error_m: a flange further than this from the path ends the run [m].
        plant: "rigid" (default, the paper's) or "flexible" (see `sim.loop`).
        speed_limits: the drives' speed clamp at the joint speed limits (motor limit / N);
            None: on for the flexible plant, off for the rigid one (the paper's
            reproduction).
    """

    control_period_s: float = DEFAULT_CONTROL_PERIOD_S
    physics_timestep_s: float = DEFAULT_TIMESTEP_S
    integrator: str = "rk4"
    measurement: MeasurementConfig = field(default_factory=MeasurementConfig)
    push: Push | None = None
    seed: int = 0
    max_speed_rad_s: float = 30.0
    max_path_error_m: float = 0.3
    plant: str = "rigid"
    speed_limits: bool | None = None

    def __post_init__(self) -> None:
        if self.plant not in PLANTS:
            raise ValueError(f"unknown plant {self.plant!r}; choose from {list(PLANTS)}")
        if self.speed_limits not in (None, True, False):
            raise ValueError(f"speed_limits must be True, False or None, got {self.speed_limits!r}")
        dt, period = self.physics_timestep_s, self.control_period_s
        check_integrator(self.integrator)
        if not (math.isfinite(dt) and 0 < dt <= MAX_TIMESTEP_S):
            raise ValueError(f"physics_timestep_s must be in (0, {MAX_TIMESTEP_S}] s, got {dt!r}")
        if not (math.isfinite(period) and period > 0):
            raise ValueError(f"control_period_s must be > 0, got {period}")
        ratio = period / dt
        if round(ratio) < 1 or abs(ratio - round(ratio)) > 1e-6:
            raise ValueError(
                f"control_period_s = {period} must be an integer multiple of "
                f"physics_timestep_s = {dt}"
            )

    @property
    def substeps(self) -> int:
        """Physics steps per control period."""
        return int(round(self.control_period_s / self.physics_timestep_s))

    @property
    def flexible(self) -> bool:
        return self.plant == "flexible"

    @property
    def limits_speed(self) -> bool:
        """Whether the drives clamp the speed (resolves the None default)."""
        return self.flexible if self.speed_limits is None else bool(self.speed_limits)
