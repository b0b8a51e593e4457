"""Integral action with anti-windup: PD+ becomes PID (`pid`, and `orbital-pid` on the
synchronisation error y).

    τ = τ_PD+(e, ė) − Ki z,   z(t) = ∫ e dt   (z [rad s], Ki [N m/(rad s)], per joint)

with e the error the kernel law used (q̂ − q* at the predicted state, or y for the
orbital re-design) and z advanced by T e once per control period, after the torque.
A constant load d that the model does not know leaves PD+ with e = −d / Kp; the integral
removes it (z → d / Ki), and removes the slow part of a load that changes along the lap.

Anti-windup (`anti_windup`), for a torque beyond the controller's torque limits τ_max:

- "conditional" (default): joint j does not integrate while its torque is saturated
  and the error would drive it further into saturation (|τ_j| >= τ_max,j and τ_j e_j < 0);
- "back-calculation": ż = e + (τ − sat(τ)) / (Ki T_t), which bleeds the integral off
  at the rate 1 / T_t while saturated (`tracking_time_s` = T_t);
- "none": plain integration (for comparison).

In every mode the integral torque is clamped, |Ki z_j| <= `integral_limit_nm`_j.
The controller sees its own torque, not the residual an agent adds nor the drive's
speed clamp: its saturation test uses the model's torque limits.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Any

import numpy as np

from .law_state import LawState, check_options, number_array

__all__ = [
    "ANTI_WINDUP",
    "PID_OPTIONS",
    "DEFAULT_KI",
    "DEFAULT_INTEGRAL_LIMIT_FRACTION",
    "IntegralOptions",
    "IntegralAction",
]

ANTI_WINDUP = ("conditional", "back-calculation", "none")
PID_OPTIONS = ("ki", "anti_windup", "integral_limit_nm", "tracking_time_s")
"""The `controller_options` keys of `pid` and `orbital-pid`."""
DEFAULT_KI = 300.0
"""Ki [N m/(rad s)] on every joint. With the paper's Kp = 250, Kd = 50 the integral's
corner Ki / Kp = 1.2 rad/s sits well below the lap frequency (7.4 rad/s), and the rigid
joint's third-order loop M s³ + Kd s² + Kp s + Ki is stable for M < Kd Kp / Ki ≈ 42
kg m² (the arm's largest inertia, joint 1, is about 4 kg m² on the circle). Measured
(3 laps, paper gains): 300 beat 1000 and 2000 with a 5 kg unknown payload on the rigid
plant and on the flexible plant with a one-sample delay (README)."""
DEFAULT_INTEGRAL_LIMIT_FRACTION = 0.3
"""The integral torque's clamp as a fraction of the torque limits (75, 120, 36 N m on
the nominal arm): more than a 6 kg payload's gravity torque (~30 N m on joint 3)."""
DEFAULT_TRACKING_TIME_S = 0.05


def _per_joint(name: str, value: Any, allow_inf: bool = False) -> np.ndarray:
    array = number_array(value, (1, 3))
    if array is None:
        raise ValueError(f"{name} must be one number or 3 (per joint), got {value!r}")
    array = np.broadcast_to(array.reshape(-1), (3,)).copy()
    finite = np.isfinite(array) | (allow_inf & (array == np.inf))
    if not (finite.all() and (array >= 0).all()):
        raise ValueError(f"{name} must be >= 0 and finite, got {value!r}")
    return array


@dataclass(frozen=True)
class IntegralOptions:
    """Settings of the integral action (see the module docstring).

    Attributes:
        ki: Ki per joint [N m/(rad s)], (3,).
        anti_windup: one of ANTI_WINDUP.
        integral_limit_nm: clamp on |Ki z| per joint [N m], (3,) (inf: none).
        tracking_time_s: T_t of "back-calculation" [s], > 0.
    """

    ki: np.ndarray
    anti_windup: str
    integral_limit_nm: np.ndarray
    tracking_time_s: float

    @classmethod
    def from_dict(
        cls, options: dict[str, Any] | None, tau_max_nm: np.ndarray, controller: str = "pid"
    ) -> IntegralOptions:
        """From `controller_options` (keys PID_OPTIONS, all optional); the clamp defaults
        to DEFAULT_INTEGRAL_LIMIT_FRACTION x `tau_max_nm`.

        Raises:
            ValueError: an unknown key (listing the allowed ones) or a bad value.
        """
        options = check_options(controller, options, PID_OPTIONS)
        anti_windup = options.get("anti_windup", "conditional")
        if anti_windup not in ANTI_WINDUP:
            raise ValueError(
                f"unknown anti_windup {anti_windup!r}; choose from {list(ANTI_WINDUP)}"
            )
        limit = options.get("integral_limit_nm")
        limit = (
            DEFAULT_INTEGRAL_LIMIT_FRACTION * np.asarray(tau_max_nm, dtype=float)
            if limit is None
            else _per_joint("integral_limit_nm", limit, allow_inf=True)
        )
        tracking = options.get("tracking_time_s", DEFAULT_TRACKING_TIME_S)
        if isinstance(tracking, bool) or not isinstance(tracking, int | float):
            raise ValueError(f"tracking_time_s must be a number > 0 [s], got {tracking!r}")
        if not (math.isfinite(tracking) and tracking > 0):
            raise ValueError(f"tracking_time_s must be a number > 0 [s], got {tracking!r}")
        return cls(
            _per_joint("ki", options.get("ki", DEFAULT_KI)), anti_windup, limit, float(tracking)
        )


class IntegralAction(LawState):
    """z = ∫ e dt per robot and joint, and the torque −Ki z (see the module docstring).

    Args:
        options: the settings.
        tau_max_nm: the torque limits of the saturation test [N m], (3,).
        period_s: the control period T [s].
        n: number of robots.
    """

    def __init__(
        self, options: IntegralOptions, tau_max_nm: np.ndarray, period_s: float, n: int = 1
    ) -> None:
        if not (math.isfinite(period_s) and period_s > 0):
            raise ValueError(f"period_s must be > 0, got {period_s}")
        self.options = options
        self.tau_max_nm = np.asarray(tau_max_nm, dtype=float).copy()
        self.period_s = float(period_s)
        self.n = int(n)
        self.integral = np.zeros((self.n, 3))
        ki = options.ki
        with np.errstate(divide="ignore", invalid="ignore"):
            self._z_limit = np.where(ki > 0, options.integral_limit_nm / ki, 0.0)
            self._bleed = np.where(ki > 0, 1.0 / (ki * options.tracking_time_s), 0.0)
        self._torque = np.zeros((self.n, 3))

    def resized(self, n: int) -> IntegralAction:
        return IntegralAction(self.options, self.tau_max_nm, self.period_s, n)

    def reset(self, rows=None) -> None:
        self.integral[slice(None) if rows is None else rows] = 0.0

    def apply(self, kernel_out, tau, kp, kd, active=None) -> None:
        np.multiply(self.options.ki, self.integral, out=self._torque)
        tau -= self._torque
        error = kernel_out["q_hat"] - kernel_out["q_ref"]
        mode = self.options.anti_windup
        if mode == "conditional":
            pushing = (np.abs(tau) >= self.tau_max_nm) & (tau * error < 0.0)
            rate = np.where(pushing, 0.0, error)
        elif mode == "back-calculation":
            excess = tau - np.clip(tau, -self.tau_max_nm, self.tau_max_nm)
            rate = error + self._bleed * excess
        else:
            rate = error
        step = self.period_s * rate
        rows = np.isfinite(step).all(axis=1)
        if active is not None:
            rows &= active
        updated = np.clip(self.integral + step, -self._z_limit, self._z_limit)
        self.integral[rows] = updated[rows]

    def info(self) -> dict[str, np.ndarray]:
        """integral_torque_nm: Ki z, (N, 3) [N m] (the torque −Ki z is subtracted)."""
        return {"integral_torque_nm": self.options.ki * self.integral}
