"""The paper's simulation study as named scenarios, and the controller of a closed loop.

Scenarios (Section III-C/D of the paper):

- `nominal`: plant = nominal robot, start on the orbit at θ = −π with q̇ = q̇*(0).
- `initial-error`: q(0) = q*(0) + ε₁, q̇(0) = 0 (Figs. 6-9). The paper does not give ε₁;
  the default (0.05, 0.05, −0.05) rad (~4 cm at the flange) is this project's choice.
- `link3-mass`, `link3-com`: link 3's mass (with its inertia) or its COM vector scaled by
  1 + variation on the plant only, the controller keeping the nominal M̂, Ĉ, Ĝ (Fig. 10;
  the paper sweeps ±10 %); start on the orbit.
- `push`: start on the orbit; a force on the flange during the second lap (default
  150 N downwards for 50 ms from a quarter of the way into lap 2).

The controllers are `control.factory`'s, built for a closed loop's `LoopConfig` (its hold,
delay and period) by the engine's `sim.loop_controller.make_loop_controller`.
"""

from __future__ import annotations

from dataclasses import dataclass, field, replace

import numpy as np

from ..control.base import PAPER_KD, PAPER_KP
from ..control.factory import check_controller
from ..control.reference import PathReference
from ..robot.params import RobotParams
from ..sim.loop import ClosedLoop, LoopConfig, Push
from ..sim.loop_controller import make_loop_controller
from .runner import SimulationResult, simulate

__all__ = [
    "SCENARIOS",
    "SWEEP_VARIATIONS",
    "DEFAULT_INITIAL_ERROR_RAD",
    "Scenario",
    "make_scenario",
    "Experiment",
    "run_experiment",
]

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


def _check_scenario(name: str) -> None:
    if name not in SCENARIOS:
        raise ValueError(f"unknown scenario {name!r}; choose from {list(SCENARIOS)}")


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
    _check_scenario(name)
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
    check_controller(experiment.controller)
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
