"""The tuner's search spaces (`irb140_agents.baselines.tuning`): a tuned quantity (`Parameter`: its
range, unit, scale, target and start), a baseline's parameters (`SearchSpace`: Optuna's
names, the candidate's env kwargs and constant gain action), the spaces of every
baseline (`SEARCH_SPACES`, with `SPEED_SCALE` added on an env that has it; the ranges in
`irb140_agents.baselines.tuning`'s docstring) and their start points for CMA-ES (`_warm_start`)."""

from __future__ import annotations

import math
from dataclasses import dataclass, field, replace
from typing import Any

import numpy as np

__all__ = [
    "PID_INTEGRAL_KEY",
    "ORACLE_KEY",
    "SMOOTHING_KEY",
    "ADAPTATION_GAIN_KEY",
    "ADAPTATION_RATE_KEY",
    "Parameter",
    "SearchSpace",
    "SEARCH_SPACES",
    "SPEED_SCALE",
    "WARM_STARTED_CONTROLLERS",
]


PID_INTEGRAL_KEY = "ki"
"""`controller_options` keys of the `pid` and adaptive base controllers."""
ORACLE_KEY = "oracle"
"""The flexible-joint controllers' option that gives them each robot's true model."""
SMOOTHING_KEY = "smoothing_s"
"""The flexible-joint controllers' σ of the timing law's smoothing [s]."""
ADAPTATION_GAIN_KEY = "gamma"
"""Γ's scale: `irb140_env.control.adaptive` multiplies it by each parameter's squared
half-range (default 0.01), so it is dimensionless."""


@dataclass(frozen=True)
class Parameter:
    """One tuned quantity.

    Attributes:
        name: its name in the tuned file (`kp`, `kd`, `ki`, `kp_exponent`, ...).
        low, high: the search range (in `unit`).
        unit: its unit.
        target: where it goes: "env" (a constructor argument), "option" (a key of
            `controller_options`) or "action" (exponents of the constant gain action;
            `kp_exponent` fills action[0:3], `kd_exponent` action[3:6]).
        per_joint: three values (one a joint) where the env takes them; else one.
        log: searched on a log scale.
        start: the value at the start point (trial 0).
        off: the value at which the parameter's mechanism is (nearly) off, where it has
            one: a warm start from the baseline it extends puts it there, so that trial 1
            is that baseline (e.g. `spong-adaptive`'s adaptation rate at its range's
            bottom is `spong`); None: the warm start puts it at `start`.
    """

    name: str
    low: float
    high: float
    unit: str
    target: str
    per_joint: bool = True
    log: bool = True
    start: float = 1.0
    off: float | None = None

    def size(self, per_joint_env: bool) -> int:
        """Values of this parameter: 3 per joint, 1 when the env takes one value for all
        joints (an "env" parameter on v0)."""
        if not self.per_joint or (self.target == "env" and not per_joint_env):
            return 1
        return 3

    def fraction(self, value: float) -> float:
        """`value`'s position in the range, 0 at `low`, 1 at `high` (log or linear)."""
        if self.log:
            return math.log(value / self.low) / math.log(self.high / self.low)
        return (value - self.low) / (self.high - self.low)


@dataclass(frozen=True)
class SearchSpace:
    """The tuned parameters of one baseline and its base controller."""

    baseline: str
    base_controller: str
    parameters: tuple[Parameter, ...]
    require_interior: bool = False
    fixed_options: dict[str, Any] = field(default_factory=dict)
    """`controller_options` every candidate carries (e.g. the oracle's true model)."""
    search_from_start: bool = False
    """CMA-ES's initial mean at the start values (else the box centre): for a space whose
    centre is far from any stable controller."""
    warm_from: str | None = None
    """The baseline whose tuned values (of the same preset) are this space's warm start:
    a controller that extends it starts where it ended and can only match or improve."""

    def with_parameter(self, parameter: Parameter) -> SearchSpace:
        """This space with one more searched parameter."""
        return replace(self, parameters=(*self.parameters, parameter))

    def trial_names(self, per_joint_env: bool) -> list[tuple[Parameter, int, str]]:
        """(parameter, value index, Optuna parameter name) for every searched number."""
        names = []
        for p in self.parameters:
            size = p.size(per_joint_env)
            for j in range(size):
                names.append((p, j, f"{p.name}_{j + 1}" if size > 1 else p.name))
        return names

    def values(self, params: dict[str, float], per_joint_env: bool) -> dict[str, Any]:
        """Optuna's params -> {name: float or [3 floats]}."""
        out: dict[str, Any] = {}
        for p in self.parameters:
            size = p.size(per_joint_env)
            if size == 1:
                out[p.name] = float(params[p.name])
            else:
                out[p.name] = [float(params[f"{p.name}_{j + 1}"]) for j in range(size)]
        return out

    def start(self, per_joint_env: bool) -> dict[str, float]:
        """Optuna's params of the start point."""
        return {name: p.start for p, _, name in self.trial_names(per_joint_env)}

    def candidate(self, values: dict[str, Any]) -> tuple[dict[str, Any], np.ndarray]:
        """(env kwargs, constant gain action (6,)) of tuned values."""
        env_kwargs: dict[str, Any] = {"base_controller": self.base_controller}
        options: dict[str, Any] = dict(self.fixed_options)
        action = np.zeros(6)
        for p in self.parameters:
            value = values[p.name]
            if p.target == "env":
                env_kwargs[p.name] = value
            elif p.target == "option":
                options[p.name] = value
            elif p.name == "kp_exponent":
                action[:3] = value
            elif p.name == "kd_exponent":
                action[3:] = value
            else:
                raise ValueError(f"unknown action parameter {p.name!r}")
        if options:
            env_kwargs["controller_options"] = options
        return env_kwargs, action

    def describe(self, per_joint_env: bool) -> dict[str, Any]:
        """The space as the tuned file records it."""
        return {
            p.name: {
                "low": p.low,
                "high": p.high,
                "unit": p.unit,
                "scale": "log" if p.log else "linear",
                "values": p.size(per_joint_env),
                "target": p.target,
            }
            for p in self.parameters
        }


# Computed torque: e'' + Kd e' + Kp e = 0, so Kp = ωn² and Kd = 2ζωn in 1/s², 1/s.
_CT = (
    Parameter("kp", 25.0, 4.0e4, "1/s^2", "env", start=250.0),
    Parameter("kd", 2.5, 1600.0, "1/s", "env", start=50.0),
)
# PD+ (N m/rad): the same ωn and ζ on joint inertias of 0.5-4 kg m².
_PD = (
    Parameter("kp", 10.0, 2.0e5, "N m/rad", "env", start=250.0),
    Parameter("kd", 1.0, 6400.0, "N m s/rad", "env", start=50.0),
)
_EXPONENTS = (
    Parameter("kp_exponent", -1.0, 1.0, "1", "action", log=False, start=0.0),
    Parameter("kd_exponent", -1.0, 1.0, "1", "action", log=False, start=0.0),
)
SEARCH_SPACES: dict[str, SearchSpace] = {
    "best-fixed-gains": SearchSpace("best-fixed-gains", "orbital", _EXPONENTS, True),
    "computed-torque": SearchSpace("computed-torque", "computed-torque", _CT),
    "orbital-computed-torque": SearchSpace(
        "orbital-computed-torque", "orbital-computed-torque", _CT
    ),
}
_KI = Parameter(PID_INTEGRAL_KEY, 0.1, 1.0e5, "N m/(rad s)", "option", start=300.0)
_GAMMA = Parameter(ADAPTATION_GAIN_KEY, 1e-5, 10.0, "1", "option", per_joint=False, start=0.01)
for _name, _extra in (
    ("pid", _KI),
    ("orbital-pid", _KI),
    ("adaptive", _GAMMA),
    ("orbital-adaptive", _GAMMA),
):
    SEARCH_SPACES[_name] = SearchSpace(_name, _name, (*_PD, _extra))
# Flexible-joint controllers: PD (+ I) on the motor around the flexible feed-forward,
# which carries the load. The rotor (J = 0.1-0.3 kg m², link units) behind a one-sample
# delay and the hold (~6 ms of dead time) holds a loop crossover of ~100 rad/s at most:
# Kp from 30 to 3e4 N m/rad puts sqrt(Kp / J) between 10 and 550 rad/s, Kd from 0.3 to
# 300 N m s/rad puts Kd / J between 1 and 3000 /s, both ends beyond what holds. Start:
# Kp 1000, Kd 10 (a soft loop, measured stable on every v1 preset), no integral to speak
# of, the feed-forward's default smoothing σ = 3 ms (tuned with the gains, 1-20 ms).
_FLEXIBLE = (
    Parameter("kp", 30.0, 3.0e4, "N m/rad", "env", start=1000.0),
    Parameter("kd", 0.3, 300.0, "N m s/rad", "env", start=10.0),
    Parameter(PID_INTEGRAL_KEY, 0.1, 3.0e4, "N m/(rad s)", "option", start=1.0),
    Parameter(SMOOTHING_KEY, 1e-3, 2e-2, "s", "option", per_joint=False, start=3e-3),
)
for _name in ("deflection", "orbital-deflection", "spong", "orbital-spong"):
    SEARCH_SPACES[_name] = SearchSpace(_name, _name, _FLEXIBLE, search_from_start=True)
ADAPTATION_RATE_KEY = "adaptation_rate"
_ADAPTATION_RATE = Parameter(
    ADAPTATION_RATE_KEY, 0.01, 30.0, "1/s", "option", per_joint=False, start=1.0, off=0.01
)
for _name in ("spong-adaptive", "orbital-spong-adaptive"):
    SEARCH_SPACES[_name] = SearchSpace(
        _name,
        _name,
        (*_FLEXIBLE, _ADAPTATION_RATE),
        search_from_start=True,
        warm_from=_name.removesuffix("-adaptive"),
    )
SEARCH_SPACES["oracle"] = SearchSpace(
    "oracle", "spong", _FLEXIBLE, fixed_options={ORACLE_KEY: True}, search_from_start=True
)
"""`oracle`: Spong's feed-forward of each robot's *true* parameters (and its own delay),
tuned like the others: the benchmark's lower bound on error."""
SPEED_SCALE = Parameter(
    "speed_scale", 0.985, 1.0, "1", "env", per_joint=False, log=False, start=1.0
)
"""The reference's speed as a share of the plan's (the v1 env's `speed_scale`), searched
with every baseline of an env that has it: the time-optimal lap leaves the drives no
speed margin, and the score's speed rule (speed/plan against the unscaled plan) prices
the time a slower reference costs, so every baseline may buy the same margin."""


def _warm_start(
    space: SearchSpace,
    per_joint_env: bool,
    gains: dict[str, Any] | None,
    values: dict[str, Any] | None = None,
) -> dict[str, float] | None:
    """Optuna params at `values` (tuned values: of `space.warm_from`, or the baseline's own
    earlier tuning; every parameter they hold, the others at their `off` value where they
    have one, else at their start), else at
    `gains` ({"kp", "kd"} in PD+'s units) for a space that searches PD+'s "env" `kp`,
    `kd`, else at the start for a space that searches from it; None otherwise."""
    if values is not None:
        params = space.start(per_joint_env)
        for p, j, name in space.trial_names(per_joint_env):
            if p.name not in values and p.off is not None:
                params[name] = float(p.off)  # what the warm start's source lacks: off
            if p.name in values:
                value = np.atleast_1d(np.asarray(values[p.name], dtype=float))
                params[name] = float(np.clip(value[min(j, value.size - 1)], p.low, p.high))
        return params
    if space.search_from_start:
        params = space.start(per_joint_env)
        if SPEED_SCALE.name in params:  # CMA-ES's mean inside the box, not on its bound
            params[SPEED_SCALE.name] = 0.5 * (SPEED_SCALE.low + SPEED_SCALE.high)
        return params
    if gains is None or space.base_controller not in WARM_STARTED_CONTROLLERS:
        return None
    params = space.start(per_joint_env)
    for p, j, name in space.trial_names(per_joint_env):
        if p.target == "env" and p.name in gains:
            value = np.atleast_1d(np.asarray(gains[p.name], dtype=float))
            params[name] = float(np.clip(value[min(j, value.size - 1)], p.low, p.high))
    return params


WARM_STARTED_CONTROLLERS = ("pid", "orbital-pid", "adaptive", "orbital-adaptive")
"""The base controllers whose `kp`, `kd` are PD+'s (N m/rad, N m s/rad), so that the
tuned constant gains of orbital PD+ are a meaningful start for them."""
