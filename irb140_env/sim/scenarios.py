"""The paper's simulation study as named scenarios and controllers.

Scenarios (Section III-C/D of the paper):

- `nominal`: plant = nominal robot, start on the orbit at θ = −π with q̇ = q̇*(0).
- `initial-error`: q(0) = q*(0) + ε₁, q̇(0) = 0 (Figs. 6-9). The paper does not give ε₁;
  the default (0.05, 0.05, −0.05) rad (~4 cm at the flange) is this project's choice.
- `link3-mass`, `link3-com`: link 3's mass (with its inertia) or its COM vector scaled by
  1 + variation on the plant only, the controller keeping the nominal M̂, Ĉ, Ĝ (Fig. 10;
  the paper sweeps ±10 %); start on the orbit.
- `push`: start on the orbit; a force on the flange during the second lap (default
  150 N downwards for 50 ms from a quarter of the way into lap 2).

Controllers: `pdplus` (eq. 11), `orbital` (eq. 16), `computed-torque`,
`orbital-computed-torque`, `pid` and `orbital-pid` (PD+ with integral action,
`control.integral`), `adaptive` and `orbital-adaptive` (Slotine-Li, `control.adaptive`),
all with the nominal estimates, a zero-order-hold compensation equal to the control
period (plus the delay when there is one) and the simulator's friction model as
friction compensation unless told otherwise. `controller_options` carries the extra
settings of `pid` (`control.integral.PID_OPTIONS`) and `adaptive`
(`control.adaptive.ADAPTIVE_OPTIONS`); the others take none.
"""

from __future__ import annotations

import pickle
from dataclasses import dataclass, field, replace

import numpy as np

from ..control.adaptive import ADAPTIVE_OPTIONS, ParameterAdaptation, SlotineLiLaw
from ..control.base import PAPER_KD, PAPER_KP
from ..control.estimator import ModelEstimator
from ..control.friction import make_friction
from ..control.integral import PID_OPTIONS, IntegralAction, IntegralOptions
from ..control.law_state import check_options
from ..control.laws import PDPlusLaw
from ..control.orbital import orbital
from ..control.reference import PathReference
from ..control.tracking import LawController, TrackingController, computed_torque, pd_plus
from ..planning.joint_path import JointPath
from ..planning.paths import Circle
from ..planning.planners import plan
from ..robot.params import RobotParams
from .loop import DEFAULT_CONTROL_PERIOD_S, ClosedLoop, LoopConfig, Push
from .runner import SimulationResult, simulate

__all__ = [
    "CONTROLLERS",
    "CONTROLLER_OPTIONS",
    "SCENARIOS",
    "SWEEP_VARIATIONS",
    "DEFAULT_INITIAL_ERROR_RAD",
    "Scenario",
    "make_controller",
    "make_loop_controller",
    "make_scenario",
    "make_reference",
    "Experiment",
    "run_experiment",
]

CONTROLLERS = (
    "pdplus",
    "orbital",
    "computed-torque",
    "orbital-computed-torque",
    "pid",
    "orbital-pid",
    "adaptive",
    "orbital-adaptive",
)
CONTROLLER_OPTIONS: dict[str, tuple[str, ...]] = {
    name: PID_OPTIONS if "pid" in name else ADAPTIVE_OPTIONS if "adaptive" in name else ()
    for name in CONTROLLERS
}
"""The `controller_options` keys each controller accepts."""
SCENARIOS = ("nominal", "initial-error", "link3-mass", "link3-com", "push")
SWEEP_VARIATIONS = (-0.10, -0.05, 0.0, 0.05, 0.10)
"""The paper's Fig. 10 range, as fractions."""
DEFAULT_INITIAL_ERROR_RAD = (0.05, 0.05, -0.05)
DEFAULT_PUSH_FORCE_N = (0.0, 0.0, -150.0)
DEFAULT_PUSH_DURATION_S = 0.05


@dataclass(frozen=True)
class Scenario:
    """A plant and an initial state (and maybe a push).

    Attributes:
        name: one of SCENARIOS.
        plant_params: the true robot.
        q0, qd0: initial state [rad, rad/s], (3,).
        push: external push, if any.
        variation: the plant change for link3-* (fraction), else 0.
        qdd0: initial link acceleration [rad/s²], (3,) (the reference's on the orbit,
            zero from rest), which sets the flexible plant's initial gear deflection.
    """

    name: str
    plant_params: RobotParams
    q0: np.ndarray
    qd0: np.ndarray
    push: Push | None = None
    variation: float = 0.0
    description: str = field(default="", compare=False)
    qdd0: np.ndarray | None = None


def _check_choice(kind: str, value: str, choices: tuple[str, ...]) -> None:
    if value not in choices:
        raise ValueError(f"unknown {kind} {value!r}; choose from {list(choices)}")


def make_reference(
    planner: str = "topp", params: RobotParams | None = None, segments: int = 4096
) -> PathReference:
    """The paper's circle, its joint path and the named planner's profile, tabulated.

    Planning takes 0.5-2 s, so the result is cached by (planner, robot, segments): every
    env, controller and tuner candidate of one robot shares one reference, which nothing
    modifies."""
    key = (planner, pickle.dumps(params or RobotParams.nominal()), segments)
    if key not in _REFERENCES:
        if len(_REFERENCES) >= _MAX_CACHED_REFERENCES:
            _REFERENCES.pop(next(iter(_REFERENCES)))
        joint_path = JointPath(Circle(), params)
        _REFERENCES[key] = PathReference(plan(planner, joint_path), segments)
    return _REFERENCES[key]


_REFERENCES: dict[tuple, PathReference] = {}
_MAX_CACHED_REFERENCES = 16


def make_scenario(
    name: str,
    reference: PathReference,
    variation: float = 0.10,
    initial_error_rad: tuple[float, float, float] = DEFAULT_INITIAL_ERROR_RAD,
    push_force_n: tuple[float, float, float] = DEFAULT_PUSH_FORCE_N,
    push_duration_s: float = DEFAULT_PUSH_DURATION_S,
    params: RobotParams | None = None,
) -> Scenario:
    """Build scenario `name` along `reference` (see the module docstring).

    Args:
        variation: link3-* plant change as a fraction (0.1 = +10 %), in (−1, 1).
        initial_error_rad: ε₁ for initial-error [rad].
        push_force_n, push_duration_s: the push of the push scenario.
        params: the nominal robot the variations start from.
    """
    _check_choice("scenario", name, SCENARIOS)
    params = params or RobotParams.nominal()
    start = reference.at_time(0.0)
    q0, qd0, qdd0 = start.q.copy(), start.qd.copy(), start.qdd.copy()
    if name == "initial-error":
        error = np.asarray(initial_error_rad, dtype=float)
        if error.shape != (3,) or not np.isfinite(error).all():
            raise ValueError(f"initial_error_rad must be 3 finite numbers, got {initial_error_rad}")
        return Scenario(name, params, q0 + error, np.zeros(3), description="q(0) = q*(0) + ε₁")
    if name in ("link3-mass", "link3-com"):
        if not (np.isfinite(variation) and -1 < variation < 1):
            raise ValueError(f"variation must be in (-1, 1), got {variation}")
        if name == "link3-mass":
            plant = params.with_link_scaled(3, mass_factor=1 + variation)
        else:
            plant = params.with_link_scaled(3, com_factor=1 + variation)
        return Scenario(name, plant, q0, qd0, variation=float(variation), qdd0=qdd0)
    if name == "push":
        lap = reference.period_s
        push = Push(1.25 * lap, push_duration_s, tuple(float(f) for f in push_force_n))
        return Scenario(name, params, q0, qd0, push=push, qdd0=qdd0)
    return Scenario(name, params, q0, qd0, qdd0=qdd0)


def make_controller(
    name: str,
    reference: PathReference,
    hold_s: float = 0.0,
    friction: str = "simulator",
    estimator_params: RobotParams | None = None,
    delay_s: float = 0.0,
    options: dict | None = None,
    period_s: float | None = None,
) -> LawController:
    """Controller `name` (one of CONTROLLERS) along `reference`, with nominal (or the
    given) estimates, zero-order-hold compensation `hold_s` (after a known delay
    `delay_s`) and friction compensation `friction` ("none", "static", "simulator").

    Args:
        options: `controller_options`, the keys `CONTROLLER_OPTIONS[name]` allows.
        period_s: the control period [s] at which a `pid` or `adaptive` state advances
            (None: `hold_s`, or the default 4 ms period without a hold).

    Raises:
        ValueError: an unknown name or option key (listing the allowed ones), a bad value.
    """
    _check_choice("controller", name, CONTROLLERS)
    options = check_options(name, options, CONTROLLER_OPTIONS[name])
    estimator = ModelEstimator(estimator_params)
    compensation = make_friction(friction, estimator_params)
    if period_s is None:
        period_s = hold_s if hold_s > 0 else DEFAULT_CONTROL_PERIOD_S
    if "pid" in name:
        params = estimator.params
        settings = IntegralOptions.from_dict(options, params.tau_max_nm, name)
        state = IntegralAction(settings, params.tau_max_nm, period_s)
        tracking = TrackingController(
            PDPlusLaw(), reference, estimator, compensation, hold_s, delay_s, state, "pid"
        )
    elif "adaptive" in name:
        state = ParameterAdaptation(estimator.params, options, period_s, controller=name)
        law = SlotineLiLaw() if state.options["form"] == "slotine-li" else PDPlusLaw()
        tracking = TrackingController(
            law, reference, estimator, compensation, hold_s, delay_s, state, "adaptive"
        )
    else:
        make = computed_torque if name.endswith("computed-torque") else pd_plus
        tracking = make(reference, estimator, compensation, hold_s, delay_s)
    return orbital(tracking) if name.startswith("orbital") else tracking


def make_loop_controller(
    name: str,
    reference: PathReference,
    config: LoopConfig,
    friction: str = "simulator",
    hold_compensation: bool = True,
    options: dict | None = None,
) -> LawController:
    """The controller `irb140 simulate` and the gym environment put into a closed loop of
    `config`: with `hold_compensation`, the zero-order hold of the control period is
    compensated, after the sensors' one-sample delay when `config.measurement` has one
    (a known delay); without it, the plain continuous-time law. `options`: the
    controller's `controller_options` (see `make_controller`)."""
    hold = delay = 0.0
    if hold_compensation:
        hold = config.control_period_s
        delay = config.measurement.delay_steps * config.control_period_s
    return make_controller(
        name,
        reference,
        hold,
        friction,
        delay_s=delay,
        options=options,
        period_s=config.control_period_s,
    )


@dataclass(frozen=True)
class Experiment:
    """Everything `run_experiment` needs, with the paper's defaults."""

    controller: str = "orbital"
    scenario: str = "nominal"
    laps: float = 3.0
    kp: float | tuple[float, float, float] = PAPER_KP
    kd: float | tuple[float, float, float] = PAPER_KD
    friction: str = "simulator"
    hold_compensation: bool = True
    variation: float = 0.10
    loop: LoopConfig = field(default_factory=LoopConfig)
    params: RobotParams | None = None
    """The nominal robot the scenario's plant starts from (None: `RobotParams.nominal()`);
    the controller keeps the nominal estimates either way."""
    controller_options: dict | None = None
    """The controller's extra settings (`CONTROLLER_OPTIONS[controller]` keys)."""

    def with_(self, **changes) -> Experiment:
        return replace(self, **changes)


def run_experiment(experiment: Experiment, reference: PathReference) -> SimulationResult:
    """Build the scenario, controller and closed loop of `experiment` and simulate it."""
    _check_choice("controller", experiment.controller, CONTROLLERS)
    scenario = make_scenario(
        experiment.scenario, reference, experiment.variation, params=experiment.params
    )
    loop_config = experiment.loop
    if scenario.push is not None:
        loop_config = replace(loop_config, push=scenario.push)
    controller = make_loop_controller(
        experiment.controller,
        reference,
        loop_config,
        experiment.friction,
        experiment.hold_compensation,
        experiment.controller_options,
    )
    loop = ClosedLoop(controller, reference.joint_path.path, scenario.plant_params, loop_config)
    return simulate(
        loop,
        reference,
        scenario.q0,
        scenario.qd0,
        experiment.laps,
        experiment.kp,
        experiment.kd,
        qdd0=scenario.qdd0,
    )
