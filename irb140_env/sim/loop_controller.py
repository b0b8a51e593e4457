"""The controller of a closed loop: `control.factory`'s controller built for a
`LoopConfig`'s control period, sensor delay and zero-order hold (what `irb140 simulate`,
the paper's scenarios and the gym envs put into their loops)."""

from __future__ import annotations

from ..control.factory import make_controller
from ..control.reference import PathReference
from ..control.tracking import LawController
from .loop_config import LoopConfig

__all__ = ["make_loop_controller"]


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
    controller's `controller_options` (see `control.factory.make_controller`)."""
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
