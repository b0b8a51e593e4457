"""Named controllers built with their nominal estimates.

Controllers: `pdplus` (eq. 11), `orbital` (eq. 16), `computed-torque`,
`orbital-computed-torque`, `pid` and `orbital-pid` (PD+ with integral action,
`control.integral`), `adaptive` and `orbital-adaptive` (Slotine-Li, `control.adaptive`),
and the flexible-joint controllers `deflection` / `orbital-deflection` (static deflection
compensation), `spong` / `orbital-spong` (Spong's full flexible-joint feed-forward on
a smoothed timing law) and `spong-adaptive` / `orbital-spong-adaptive` (the same with an
online estimate of the payload and link masses), PD on the motor side (PID with `ki`,
`control.flexible`), all with the nominal estimates, a zero-order-hold compensation
equal to the control period (plus the delay when there is one) and the simulator's friction model as
friction compensation unless told otherwise. `controller_options` carries the extra
settings of `pid` (`control.integral.PID_OPTIONS`), `adaptive`
(`control.adaptive.ADAPTIVE_OPTIONS`) and the flexible-joint controllers (`smoothing_s`
and the integral action's keys, `ki` defaulting to 0: PD); the others take none.

`sim.loop_controller.make_loop_controller` derives the hold, delay and period from a closed
loop's configuration and calls `make_controller`.
"""

from __future__ import annotations

from ..robot.params import RobotParams
from .adaptive import ADAPTIVE_OPTIONS, ParameterAdaptation, SlotineLiLaw
from .adaptive import _check_options as _check_adaptive_options
from .base import DEFAULT_CONTROL_PERIOD_S
from .estimator import ModelEstimator
from .flexible import DEFAULT_ADAPTATION_RATE, FLEXIBLE_OPTIONS, FlexibleFeedforward, check_rate
from .flexible_trajectory import DEFAULT_SMOOTHING_S, MAX_SMOOTHING_S
from .friction import make_friction
from .integral import PID_OPTIONS, IntegralAction, IntegralOptions
from .law_state import check_flag, check_options
from .laws import PDLaw, PDPlusLaw
from .orbital import orbital
from .reference import PathReference
from .tracking import LawController, TrackingController, computed_torque, pd_plus

__all__ = [
    "CONTROLLERS",
    "CONTROLLER_OPTIONS",
    "FLEXIBLE_CONTROLLERS",
    "check_controller",
    "check_controller_options",
    "make_controller",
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
    "deflection",
    "orbital-deflection",
    "spong",
    "orbital-spong",
    "spong-adaptive",
    "orbital-spong-adaptive",
)
FLEXIBLE_CONTROLLERS = {
    "deflection": "static",
    "orbital-deflection": "static",
    "spong": "full",
    "orbital-spong": "full",
    "spong-adaptive": "full",
    "orbital-spong-adaptive": "full",
}
"""The flexible-joint controllers and their feed-forward order (`control.flexible`)."""
CONTROLLER_OPTIONS: dict[str, tuple[str, ...]] = {
    name: FLEXIBLE_OPTIONS + PID_OPTIONS
    if name in FLEXIBLE_CONTROLLERS
    else PID_OPTIONS
    if "pid" in name
    else ADAPTIVE_OPTIONS
    if "adaptive" in name
    else ()
    for name in CONTROLLERS
}
"""The `controller_options` keys each controller accepts."""


def check_controller(name: str) -> None:
    """Raises ValueError unless `name` is one of CONTROLLERS (the message lists them)."""
    if name not in CONTROLLERS:
        raise ValueError(f"unknown controller {name!r}; choose from {list(CONTROLLERS)}")


def check_controller_options(name: str, options: dict | None) -> dict:
    """The checks `make_controller` makes of `name` and its `options`, without a
    reference: for callers that must refuse bad options before any expensive work (a
    plan, envs, a run folder). Returns the options as a dict.

    Raises:
        ValueError: an unknown name or option key (listing the allowed ones), a bad value
            (naming the key).
    """
    check_controller(name)
    options = check_options(name, options, CONTROLLER_OPTIONS[name])
    tau_max_nm = ModelEstimator(None).params.tau_max_nm
    if name in FLEXIBLE_CONTROLLERS:
        integral = {key: value for key, value in options.items() if key in PID_OPTIONS}
        integral.setdefault("ki", 0.0)
        IntegralOptions.from_dict(integral, tau_max_nm, name)
        smoothing = options.get("smoothing_s", DEFAULT_SMOOTHING_S)
        if (
            isinstance(smoothing, bool)
            or not isinstance(smoothing, int | float)
            or not 0.0 <= smoothing <= MAX_SMOOTHING_S
            or (FLEXIBLE_CONTROLLERS[name] == "full" and smoothing <= 0.0)
        ):
            low = "(0" if FLEXIBLE_CONTROLLERS[name] == "full" else "[0"
            raise ValueError(
                f"controller option smoothing_s of {name!r} must be a number in "
                f"{low}, {MAX_SMOOTHING_S:g}] s, got {smoothing!r}"
            )
        check_flag("oracle", options.get("oracle", False))
        check_rate(options.get("adaptation_rate", 0.0))
    elif "pid" in name:
        IntegralOptions.from_dict(options, tau_max_nm, name)
    elif "adaptive" in name:
        _check_adaptive_options(options, name)
    return options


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
    check_controller(name)
    options = check_options(name, options, CONTROLLER_OPTIONS[name])
    estimator = ModelEstimator(estimator_params)
    compensation = make_friction(friction, estimator_params)
    if period_s is None:
        period_s = hold_s if hold_s > 0 else DEFAULT_CONTROL_PERIOD_S
    if name in FLEXIBLE_CONTROLLERS:
        params = estimator.params
        integral_options = {key: value for key, value in options.items() if key in PID_OPTIONS}
        integral_options.setdefault("ki", 0.0)
        settings = IntegralOptions.from_dict(integral_options, params.tau_max_nm, name)
        integral = (
            IntegralAction(settings, params.tau_max_nm, period_s) if settings.ki.any() else None
        )
        state = FlexibleFeedforward(
            reference,
            params,
            FLEXIBLE_CONTROLLERS[name],
            options.get("smoothing_s", DEFAULT_SMOOTHING_S),
            period_s,
            integral,
            knows_plant=check_flag("oracle", options.get("oracle", False)),
            adaptation_rate=check_rate(
                options.get(
                    "adaptation_rate", DEFAULT_ADAPTATION_RATE if "adaptive" in name else 0.0
                )
            ),
        )
        base = name.removeprefix("orbital-")
        tracking = TrackingController(
            PDLaw(), reference, estimator, compensation, hold_s, delay_s, state, base
        )
    elif "pid" in name:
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
