"""Tracking laws U(e, ė, Q*) of eq. (13): PD+ (eq. 11) and computed torque.

A law maps an error (e, ė), a reference Q* = (q*, q̇*, q̈*) and the measured state to a
torque, using M̂, Ĉ, Ĝ at the (predicted) q. A law does not know where the error comes
from: a time-based tracker gives e = q − q*(t), the orbital re-design gives
y = q − Φ(θ) (eq. 14); that is what makes the re-design a wrapper rather than a second
law. The arithmetic of every law is written once, in `control.law_kernel`; these
objects name a law and carry its `Law` code.
"""

from __future__ import annotations

from .law_kernel import Law

__all__ = ["TrackingLaw", "PDLaw", "PDPlusLaw", "ComputedTorqueLaw"]


class TrackingLaw:
    """τ = U(e, ė, Q*; q, q̇).

    Attributes:
        name: the law's CLI name.
        code: the law's `Law` code in the compiled kernel.
    """

    name: str
    code: Law


class PDLaw(TrackingLaw):
    """Plain PD on the error, τ = −Kp e − Kd ė [N m], with no model terms: the feedback
    of the flexible-joint controllers, whose feed-forward and motor reference a law state
    adds (`control.flexible`)."""

    name = "pd"
    code = Law.PD


class PDPlusLaw(TrackingLaw):
    """PD+ of Paden and Panja, eq. (11):
    τ = M̂(q) q̈* + Ĉ(q, q̇) q̇* + Ĝ(q) − Kp e − Kd ė, with Kp [N m/rad], Kd [N m s/rad]."""

    name = "pdplus"
    code = Law.PDPLUS


class ComputedTorqueLaw(TrackingLaw):
    """Computed torque (inverse-dynamics PD):
    τ = M̂(q) (q̈* − Kp e − Kd ė) + Ĉ(q, q̇) q̇ + Ĝ(q), with Kp [1/s²], Kd [1/s]: the error
    dynamics are ë + Kd ė + Kp e = 0 when the model is exact."""

    name = "computed-torque"
    code = Law.COMPUTED_TORQUE
