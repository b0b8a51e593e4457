"""Flexible-joint control: PD (or PID) on the motor side around the motor reference
and feed-forward that make the *link* follow the path on the two-mass plant
(`control.flexible_trajectory` computes them, the module docstring there says how).

The trajectory is tabulated against the phase θ* of the reference the kernel evaluates
(the predicted time's θ*(t̂) for time-based tracking, the projection Pr(q̂) for the
orbital re-design), `TABLE_SAMPLES` points a lap, linearly interpolated. The law is
then, with q̂, q̂̇ the kernel's delay- and hold-predicted motor state,

    u = u_ff(θ) − Kp (q̂ − θ_d(θ)) − Kd (q̂̇ − θ̇_d(θ)) [− Ki ∫ (q̂ − θ_d) dt] + friction,

run as the kernel's plain PD law (`Law.PD`) around the path reference plus this
module's `FlexibleFeedforward` law state, which adds u_ff + Kp δ + Kd δ̇ (δ = θ_d − q*,
δ̇ = θ̇_d − q̇*) and hands the motor reference on to an optional integral action.

The model is the estimator's (nominal unless told otherwise); `FlexibleFeedforward.
set_robot_params` gives one robot its own model (the oracle baseline knows every robot).
"""

from __future__ import annotations

import math
from typing import Any

import numpy as np

from ..robot.params import RobotParams
from .flexible_trajectory import flexible_trajectory
from .law_state import LawState
from .reference import PathReference

__all__ = [
    "ADAPTED_PARAMETERS",
    "DEFAULT_ADAPTATION_RATE",
    "FLEXIBLE_OPTIONS",
    "FlexibleFeedforward",
    "check_rate",
    "parameter_directions",
]

FLEXIBLE_OPTIONS = ("smoothing_s", "oracle", "adaptation_rate")
"""`controller_options` keys of the flexible-joint controllers (besides the integral
action's, `control.integral.PID_OPTIONS`): σ of the timing law's smoothing [s], and
`oracle` (bool, default false): the feed-forward of each robot's true parameters instead
of the nominal ones, the benchmark's lower bound (the delay each robot's own already);
`adaptation_rate` (γ [1/s], default 0, `DEFAULT_ADAPTATION_RATE` for the adaptive
controllers): the online estimate of `ADAPTED_PARAMETERS` (`FlexibleFeedforward`)."""
DEFAULT_ADAPTATION_RATE = 1.0
"""γ [1/s]: a constant model error decays in about a second, three laps."""


def check_rate(value: Any) -> float:
    """`adaptation_rate` as a float >= 0.

    Raises:
        ValueError: not a finite number >= 0.
    """
    if isinstance(value, bool) or not isinstance(value, int | float) or not value >= 0:
        raise ValueError(f"adaptation_rate must be a number >= 0 [1/s], got {value!r}")
    if not math.isfinite(value):
        raise ValueError(f"adaptation_rate must be finite, got {value!r}")
    return float(value)


ADAPTED_PARAMETERS = (
    ("payload_kg", "payload mass at the flange [kg]", 0.0, 8.0),
    ("payload_moment", "payload first moment along the tool, in 1 kg at 0.1 m", -2.0, 12.0),
    ("link2_mass", "link-2 mass and inertia, in 10 % of nominal", -3.0, 3.0),
    ("link3_mass", "link-3 mass and inertia, in 10 % of nominal", -3.0, 3.0),
    ("link3_com", "link-3 COM vector, in 10 % of nominal", -3.0, 3.0),
)
"""The unknowns of `spong-adaptive`: (name, unit, low, high) of each estimate, a
deviation from the model's parameters (the bounds are a projection: the estimate never
leaves them)."""


def parameter_directions(params: RobotParams) -> list[tuple[RobotParams, RobotParams]]:
    """(moved, base) models per `ADAPTED_PARAMETERS` entry, in their order: one unit of
    the parameter is the feed-forward of `moved` minus that of `base`."""
    payload = params.payload
    mass = float(payload.mass_kg)
    moment = mass * np.asarray(payload.com_m, dtype=float)

    def carrying(extra_kg: float, extra_moment_kg_m: tuple[float, float, float]) -> RobotParams:
        total = mass + extra_kg
        com = (moment + np.asarray(extra_moment_kg_m)) / total
        return params.with_payload(total, com, payload.inertia_kg_m2)

    heavier = carrying(1.0, (0.0, 0.0, 0.0))
    return [
        (heavier, params),
        (carrying(1.0, (0.0, 0.0, 0.1)), heavier),
        (params.with_link_scaled(2, mass_factor=1.1), params),
        (params.with_link_scaled(3, mass_factor=1.1), params),
        (params.with_link_scaled(3, com_factor=1.1), params),
    ]


class FlexibleFeedforward(LawState):
    """The flexible-joint feed-forward as a law state over N robots (module docstring).

    With `adaptation_rate` γ > 0 (`spong-adaptive`), each robot also estimates the
    deviations p̂ (N, 5) of `ADAPTED_PARAMETERS` from the model, and its feed-forward is
    that of the model moved by p̂. The table is affine in them (θ_d and u_ff are linear in
    the link inertial parameters, which the directions move linearly to first order), so
    it is the model's table plus p̂_k times the change one unit of parameter k makes, B_k.
    The estimate follows the feedback torque, which near the path is the model error seen
    through the feed-forward's regressor Y_k = ∂u_ff/∂p_k (B_k's torque columns):

        ṗ̂_k = γ · Y_kᵀ τ_fb / ⟨|Y_k|²⟩,   τ_fb = Kp (θ_d − q̂) + Kd (θ̇_d − q̂̇)

    (⟨|Y_k|²⟩ its mean over the lap, so that γ [1/s] is the rate at which a constant
    error decays), projected onto the bounds, reset to 0 (the model) at every reset: a
    desired-compensation adaptation law (N. Sadegh, R. Horowitz, "Stability and robustness
    analysis of a class of adaptive controllers for robotic manipulators", Int. J.
    Robotics Research 9(3), 1990) on the motor side.

    Args:
        reference: the path reference the kernel evaluates.
        params: the model of every robot (its `set_robot_params` replaces one robot's).
        order: "static" or "full".
        smoothing_s: σ of the timing law's smoothing [s].
        period_s: the control period [s] (the integral action and the adaptation).
        integral: an optional integral action on the motor error q̂ − θ_d (one row per
            robot, `control.integral.IntegralAction`), or None for PD.
        n: number of robots.
        knows_plant: the oracle: the loops give each robot's row its true parameters at
            every reset (`set_robot_params`), so the feed-forward is the true robot's.
        adaptation_rate: γ [1/s], 0 for none.
    """

    def __init__(
        self,
        reference: PathReference,
        params: RobotParams,
        order: str,
        smoothing_s: float,
        period_s: float,
        integral: LawState | None = None,
        n: int = 1,
        knows_plant: bool = False,
        adaptation_rate: float = 0.0,
        _tables: tuple[np.ndarray, np.ndarray | None] | None = None,
    ) -> None:
        if not (math.isfinite(adaptation_rate) and adaptation_rate >= 0.0):
            raise ValueError(f"adaptation_rate must be >= 0 [1/s], got {adaptation_rate!r}")
        if knows_plant and adaptation_rate > 0.0:
            raise ValueError("an oracle knows its robot: it takes no adaptation_rate")
        self.reference = reference
        self.params = params
        self.order = order
        self.smoothing_s = float(smoothing_s)
        self.period_s = float(period_s)
        self.n = int(n)
        if integral is not None and integral.n != self.n:
            integral = integral.resized(self.n)
        self.integral = integral
        self.knows_plant = bool(knows_plant)
        self.adaptation_rate = float(adaptation_rate)
        self._row_params: list[RobotParams | None] = [None] * self.n
        if _tables is None:
            table = self._table_of(params)
            basis = None
            if self.adaptation_rate > 0.0:
                basis = np.stack(
                    [
                        self._table_of(moved) - (table if base is params else self._table_of(base))
                        for moved, base in parameter_directions(params)
                    ]
                )
            _tables = (table, basis)
        self._shared, self._basis = _tables
        self._tables: np.ndarray | None = None  # (n, samples, 9) once a robot has its own
        self._scale = self._shared.shape[0] / (2.0 * math.pi)
        self._rows = np.arange(self.n)
        self._motor_reference = None
        self.estimate = np.zeros((self.n, len(ADAPTED_PARAMETERS)))
        if self._basis is not None:
            regressor_sq = np.einsum("ksj,ksj->k", self._basis[..., 6:9], self._basis[..., 6:9])
            self._gain = self.adaptation_rate / (regressor_sq / self._basis.shape[1])
            self._low = np.array([b[2] for b in ADAPTED_PARAMETERS])
            self._high = np.array([b[3] for b in ADAPTED_PARAMETERS])

    def _table_of(self, params: RobotParams) -> np.ndarray:
        return flexible_trajectory(
            self.reference, params, order=self.order, smoothing_s=self.smoothing_s
        ).table()

    def resized(self, n: int) -> FlexibleFeedforward:
        return FlexibleFeedforward(
            self.reference,
            self.params,
            self.order,
            self.smoothing_s,
            self.period_s,
            None if self.integral is None else self.integral.resized(n),
            n,
            self.knows_plant,
            self.adaptation_rate,
            _tables=(self._shared, self._basis),
        )

    def set_robot_params(self, row: int, params: RobotParams) -> None:
        """Give robot `row` its own model (e.g. its true parameters: the oracle); ~20 ms,
        skipped when it already has these very parameters."""
        if self._row_params[row] is params:
            return
        self._row_params[row] = params
        if self._tables is None:
            self._tables = np.repeat(self._shared[None], self.n, axis=0)
        self._tables[row] = self._table_of(params)

    def reset(self, rows=None) -> None:
        self.estimate[slice(None) if rows is None else rows] = 0.0
        if self.integral is not None:
            self.integral.reset(rows)

    def _interpolate(self, theta: np.ndarray) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        samples = self._shared.shape[0]
        position = ((theta + math.pi) % (2.0 * math.pi)) * self._scale
        position = np.where(np.isfinite(position), position, 0.0)
        low = np.minimum(position.astype(np.int64), samples - 1)
        return low, (low + 1) % samples, (position - low)[:, None]

    def lookup(self, theta: np.ndarray) -> np.ndarray:
        """(θ_d, θ̇_d, u_ff) at the plan phases θ (N,) [rad] for the current estimates:
        (N, 9)."""
        return self._lookup(theta)[0]

    def _lookup(self, theta: np.ndarray) -> tuple[np.ndarray, np.ndarray | None]:
        """(`lookup`'s rows, the basis B_k at θ (K, N, 9) or None without adaptation)."""
        low, high, weight = self._interpolate(theta)
        if self._tables is None:
            table = self._shared
            row = table[low] * (1.0 - weight) + table[high] * weight
        else:
            rows = self._rows[: theta.shape[0]]
            row = self._tables[rows, low] * (1.0 - weight) + self._tables[rows, high] * weight
        basis = None
        if self._basis is not None:
            basis = self._basis[:, low] * (1.0 - weight) + self._basis[:, high] * weight
            row += np.einsum("nk,kns->ns", self.estimate[: theta.shape[0]], basis)
        return row, basis

    def apply(self, kernel_out, tau, kp, kd, active=None) -> None:
        row, basis = self._lookup(kernel_out["theta"])
        tau += row[:, 6:9]
        tau += kp * (row[:, 0:3] - kernel_out["q_ref"])
        tau += kd * (row[:, 3:6] - kernel_out["qd_ref"])
        if basis is not None:
            self._adapt(basis[..., 6:9], row, kernel_out, kp, kd, active)
        if self.integral is None:
            return
        if self._motor_reference is None or self._motor_reference.shape != kernel_out.shape:
            self._motor_reference = np.empty_like(kernel_out)
        motor = self._motor_reference
        # as floats: numpy copies a structured array field by field, 2x slower
        motor.view(np.float64)[:] = kernel_out.view(np.float64)
        motor["q_ref"] = row[:, 0:3]  # the integral acts on q̂ − θ_d, not on q̂ − q*
        motor["qd_ref"] = row[:, 3:6]
        self.integral.apply(motor, tau, kp, kd, active)

    def _adapt(self, regressor, row, kernel_out, kp, kd, active) -> None:
        """Advance the estimates by one period; regressor: Y_k at the robots (K, N, 3)."""
        feedback = kp * (row[:, 0:3] - kernel_out["q_hat"]) + kd * (
            row[:, 3:6] - kernel_out["qd_hat"]
        )
        rate = self._gain * np.einsum("knj,nj->nk", regressor, feedback)
        updated = np.clip(self.estimate + self.period_s * rate, self._low, self._high)
        rows = np.isfinite(updated).all(axis=1)
        if active is not None:
            rows &= active
        self.estimate[rows] = updated[rows]

    def info(self) -> dict[str, Any]:
        out = {} if self.integral is None else dict(self.integral.info())
        if self._basis is not None:
            for k, (name, *_rest) in enumerate(ADAPTED_PARAMETERS):
                out[f"{name}_estimate"] = self.estimate[:, k].copy()
        return out
