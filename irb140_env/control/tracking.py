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

from abc import abstractmethod

import numpy as np

from ..planning.profiles import VelocityProfile
from .base import Controller, check_gains
from .estimator import ModelEstimator
from .friction import FrictionCompensation
from .laws import ComputedTorqueLaw, PDPlusLaw, TrackingLaw
from .reference import PathReference, ReferenceState

__all__ = ["LawController", "TrackingController", "pd_plus", "computed_torque"]


class LawController(Controller):
    """τ = U(e, ė, Q*) + friction compensation, with e, ė, Q* from `reference`.

    Args:
        law: the tracking law U.
        reference: tabulated path and profile.
        estimator: M̂, Ĉ, Ĝ (nominal parameters if None).
        friction: optional model-based friction compensation, added to the law's torque.
        hold_s: the zero-order-hold interval T [s] to compensate (the control period), or
            0 for the plain continuous-time law.
        delay_s: known delay [s] between the measurement and the start of the hold
            (only used with a hold).
    """

    def __init__(
        self,
        law: TrackingLaw,
        reference: PathReference,
        estimator: ModelEstimator | None = None,
        friction: FrictionCompensation | None = None,
        hold_s: float = 0.0,
        delay_s: float = 0.0,
    ) -> None:
        if not (np.isfinite(hold_s) and hold_s >= 0):
            raise ValueError(f"hold_s must be >= 0, got {hold_s}")
        if not (np.isfinite(delay_s) and delay_s >= 0):
            raise ValueError(f"delay_s must be >= 0, got {delay_s}")
        self.law = law
        self.path_reference = reference
        self.estimator = estimator or ModelEstimator()
        self.friction = friction
        self.hold_s = float(hold_s)
        self.delay_s = float(delay_s)
        self.last_reference: ReferenceState | None = None

    @abstractmethod
    def reference(self, q: np.ndarray, qd: np.ndarray, time_s: float) -> ReferenceState:
        """The reference point Q* that the state (q, q̇) at time t is compared with.
        `self.estimator` has been set to q before the call."""

    @abstractmethod
    def clock(self, q: np.ndarray, qd: np.ndarray, time_s: float) -> float:
        """The reference's time s [s] at the point that (q, q̇) at time t belongs to
        (`reference` is Q*(s)). `self.estimator` has been set to q before the call."""

    def compute(self, q, qd, time_s, kp, kd):
        kp, kd = check_gains(kp, kd)
        q = q_measured = np.asarray(q, dtype=float)
        qd = qd_measured = np.asarray(qd, dtype=float)
        if not (np.isfinite(q).all() and np.isfinite(qd).all()):
            return np.full(3, np.nan)  # the caller decides what a lost state means
        estimator = self.estimator
        estimator.set_position(q)
        hold = self.hold_s
        if hold > 0.0:
            path_reference = self.path_reference
            s = self.clock(q, qd, time_s) + self.delay_s
            mean_qdd = (
                path_reference.velocity_at_time(s + hold) - path_reference.velocity_at_time(s)
            ) / hold
            ahead = self.delay_s + 0.5 * hold
            q = q + ahead * qd + (0.5 * ahead * ahead) * mean_qdd
            qd = qd + ahead * mean_qdd
            estimator.set_position(q)
            reference = self.reference(q, qd, time_s + ahead)._replace(qdd=mean_qdd)
        else:
            reference = self.reference(q, qd, time_s)
        self.last_reference = reference
        tau = self.law.torque(estimator, qd, q - reference.q, qd - reference.qd, reference, kp, kd)
        if self.friction is not None:
            tau = tau + self.friction.torque(estimator, q_measured, qd_measured, reference, hold)
        return tau


class TrackingController(LawController):
    """Time-based tracking: e = q − q*(t), ė = q̇ − q̇*(t), Q* = Q*(t) (eq. 12).
    With the PD+ law this is eq. (11). Arguments as `LawController`."""

    def __init__(
        self, law, reference, estimator=None, friction=None, hold_s=0.0, delay_s=0.0
    ) -> None:
        super().__init__(law, reference, estimator, friction, hold_s, delay_s)
        self.name = law.name

    def reference(self, q, qd, time_s):
        return self.path_reference.at_time(time_s)

    def clock(self, q, qd, time_s):
        return float(time_s)


def pd_plus(
    profile: VelocityProfile | PathReference,
    estimator: ModelEstimator | None = None,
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
    estimator: ModelEstimator | None = None,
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
