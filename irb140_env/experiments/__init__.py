"""The paper's simulation study on the engine (`irb140_env.sim`): named scenarios
(nominal, initial error, link-3 mass and COM, a push), one run's log, its metrics and plots.
`irb140 simulate` and `scripts/reproduce_paper.py` run them."""

from .log import SimulationLog
from .metrics import Metrics, compute_metrics
from .runner import SimulationResult, simulate
from .scenarios import (
    DEFAULT_INITIAL_ERROR_RAD,
    SCENARIOS,
    SWEEP_VARIATIONS,
    Experiment,
    Scenario,
    make_scenario,
    run_experiment,
)

__all__ = [
    "DEFAULT_INITIAL_ERROR_RAD",
    "SCENARIOS",
    "SWEEP_VARIATIONS",
    "Experiment",
    "Metrics",
    "Scenario",
    "SimulationLog",
    "SimulationResult",
    "compute_metrics",
    "make_scenario",
    "run_experiment",
    "simulate",
]
