"""Controllers built from a tracking law and a source of references.

`LawController` holds what every law-based controller needs (the law, the estimator, an
optional friction compensation and the zero-order-hold compensation) and leaves one
question open: *which reference point does the measured state belong to?*
`TrackingController` answers "the one at the current time", θ = θ*(t) (eq. 12);
`orbital.OrbitalRedesign` answers "the one at the projection", θ = Pr(q, q̇) (eq. 14).

Zero-order-hold compensation (`hold_s`): a torque computed at t_k is held until
t_k + T, so the torque of the continuous law at t_k lags by T/2 on average. With
`hold_s = T` the controller returns the *mean* torque over the hold interval instead, to
O(T²): the law is evaluated for the state expected in the middle of the interval,
q̂ = q + (T/2) q̇ + (T²/8) ā, q̂̇ = q̇ + (T/2) ā, t̂ = t + T/2, with the reference's
acceleration replaced by its mean over the interval, ā = (q̇*(s + T) − q̇*(s)) / T, where
s is the reference time of the measured state (`clock`). The mean, not the midpoint
value, matters for a time-optimal profile, whose θ̈ jumps by up to ~200 rad/s² at its
switching points: a midpoint sample would put the whole jump on the wrong side.
A known actuation delay `delay_s` (e.g. one sample) shifts that interval to
[t + delay, t + delay + T], and the prediction horizon to delay + T/2.
"""

from __future__ import annotations

import numpy as np

from ..planning.paths import Circle
from ..planning.profiles import VelocityProfile
from ..robot.kinematics import arm_geometry
from ..robot.params import RobotParams
from ..robot.rnea import rigid_bodies
from .base import Controller, check_gains
from .estimator import ModelEstimator
from .friction import FrictionCompensation, no_friction
from .law_kernel import LAW_OUTPUT, batch_torque, law_settings
from .law_state import LawState
from .laws import ComputedTorqueLaw, PDPlusLaw, TrackingLaw
from .reference import PathReference, ReferenceState

__all__ = ["LawController", "TrackingController", "pd_plus", "computed_torque"]


class LawController(Controller):
    """τ = U(e, ė, Q*) + friction compensation, with e, ė, Q* from `reference`.

    The arithmetic is `law_kernel.batch_torque` (one robot here; the batched loop calls
    it for N) on this controller's `settings` and its reference's `table`.

    Args:
        law: the tracking law U.
        reference: tabulated path and profile.
        estimator: the parameters M̂, Ĉ, Ĝ are computed for (a `RobotParams`, or a
            `ModelEstimator` whose parameters are taken; nominal if None).
        friction: optional model-based friction compensation, added to the law's torque.
        hold_s: the zero-order-hold interval T [s] to compensate (the control period), or
            0 for the plain continuous-time law.
        delay_s: known delay [s] between the measurement and the start of the hold
            (only used with a hold).
        state: the law's internal state (integral action, parameter adaptation) for one
            robot, or None for a memoryless law; reset by `reset`.
    """

    orbital = False

    def __init__(
        self,
        law: TrackingLaw,
        reference: PathReference,
        estimator: RobotParams | ModelEstimator | None = None,
        friction: FrictionCompensation | None = None,
        hold_s: float = 0.0,
        delay_s: float = 0.0,
        state: LawState | None = None,
    ) -> None:
        if not (np.isfinite(hold_s) and hold_s >= 0):
            raise ValueError(f"hold_s must be >= 0, got {hold_s}")
        if not (np.isfinite(delay_s) and delay_s >= 0):
            raise ValueError(f"delay_s must be >= 0, got {delay_s}")
        if isinstance(estimator, ModelEstimator):
            estimator = estimator.params
        self.law = law
        self.path_reference = reference
        self.estimator = estimator or RobotParams.nominal()
        self.friction = friction
        self.hold_s = float(hold_s)
        self.delay_s = float(delay_s)
        if state is not None and state.n != 1:
            raise ValueError(f"a controller's law state has one row, got {state.n}")
        self.state = state
        self.last_reference: ReferenceState | None = None
        self._settings: np.ndarray | None = None
        self._torque = np.empty((1, 3))
        self._reference_out = np.zeros(1, LAW_OUTPUT)
        self._time = np.empty(1)
        self._delay_scale = np.ones(1)

    @property
    def settings(self) -> np.ndarray:
        """This controller's `law_kernel.LAW_SETTINGS` record (0-d)."""
        if self._settings is None:
            path = self.path_reference.joint_path.path
            if self.orbital and not isinstance(path, Circle):
                raise ValueError(f"the orbital kernel projects onto a Circle, got {path!r}")
            friction = self.friction
            self._settings = law_settings(
                self.law.code,
                orbital=self.orbital,
                hold_s=self.hold_s,
                delay_s=self.delay_s,
                bodies=rigid_bodies(self.estimator),
                friction=no_friction() if friction is None else friction.record(self.estimator),
                geometry_m=arm_geometry(self.estimator),
                center_m=path.center_m if isinstance(path, Circle) else np.zeros(3),
            )
        return self._settings

    def compute(self, q, qd, time_s, kp, kd):
        kp, kd = check_gains(kp, kd)
        q = np.asarray(q, dtype=float).reshape(1, 3)
        qd = np.asarray(qd, dtype=float).reshape(1, 3)
        self._time[0] = time_s
        batch_torque(
            self.settings,
            self.path_reference.table,
            q,
            qd,
            self._time,
            kp=kp.reshape(1, 3),
            kd=kd.reshape(1, 3),
            delay_scale=self._delay_scale,
            torque_out=self._torque,
            reference_out=self._reference_out,
        )
        if self.state is not None:
            self.state.apply(self._reference_out, self._torque, kp.reshape(1, 3), kd.reshape(1, 3))
        out = self._reference_out[0]
        self.last_reference = ReferenceState(
            float(out["theta"]), out["q_ref"].copy(), out["qd_ref"].copy(), out["qdd_ref"].copy()
        )
        return self._torque[0].copy()

    def reset(self) -> None:
        if self.state is not None:
            self.state.reset()

    def info(self) -> dict:
        if self.state is None:
            return {}
        return {
            key: value[0].copy() if value.ndim > 1 else float(value[0])
            for key, value in self.state.info().items()
        }


class TrackingController(LawController):
    """Time-based tracking: e = q − q*(t), ė = q̇ − q̇*(t), Q* = Q*(t) (eq. 12).
    With the PD+ law this is eq. (11). Arguments as `LawController`; `name` (default the
    law's) names a law with a state ("pid": PD+ with integral action)."""

    def __init__(
        self,
        law,
        reference,
        estimator=None,
        friction=None,
        hold_s=0.0,
        delay_s=0.0,
        state=None,
        name: str | None = None,
    ) -> None:
        super().__init__(law, reference, estimator, friction, hold_s, delay_s, state)
        self.name = name or law.name


def pd_plus(
    profile: VelocityProfile | PathReference,
    estimator: RobotParams | ModelEstimator | None = None,
    friction: FrictionCompensation | None = None,
    hold_s: float = 0.0,
    delay_s: float = 0.0,
) -> TrackingController:
    """PD+ (eq. 11), time-based, along `profile`."""
    return TrackingController(
        PDPlusLaw(), _as_reference(profile), estimator, friction, hold_s, delay_s
    )


def computed_torque(
    profile: VelocityProfile | PathReference,
    estimator: RobotParams | ModelEstimator | None = None,
    friction: FrictionCompensation | None = None,
    hold_s: float = 0.0,
    delay_s: float = 0.0,
) -> TrackingController:
    """Computed torque (inverse-dynamics PD), time-based, along `profile`."""
    return TrackingController(
        ComputedTorqueLaw(), _as_reference(profile), estimator, friction, hold_s, delay_s
    )


def _as_reference(profile: VelocityProfile | PathReference) -> PathReference:
    return profile if isinstance(profile, PathReference) else PathReference(profile)
