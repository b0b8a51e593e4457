"""The orbital re-design (Section III-A): any time-based tracking controller becomes an
orbitally stabilising one by measuring its error against the projection of the state.

For the wrapped controller's law U, the re-designed controller is τ = U(y, ẏ, Q*(θ))
(eq. 15) with the synchronisation errors of eq. (14):

    θ = Pr(q, q̇) = path.project(FK(q))   (eq. 6 for the circle),
    y = q − Φ(θ),   ẏ = q̇ − Φ′(θ) h(θ),
    q* = Φ(θ),  q̇* = Φ′h,  q̈* = Φ″h² + Φ′h′h, all at θ.

On the orbit, Pr(q*(t), q̇*(t)) = θ*(t), so the two controllers give the same torque
there; off the orbit the re-designed one never waits for (or chases) the clock. Orbital
PD+ (eq. 16) is `OrbitalRedesign(pd_plus(...))`.
"""

from __future__ import annotations

from ..planning.paths import ClosedPath
from .tracking import LawController, TrackingController

__all__ = ["OrbitalRedesign", "orbital"]


class OrbitalRedesign(LawController):
    """The orbital re-design of a time-based `TrackingController` (its law, estimator,
    friction compensation, hold compensation and law state are shared, not copied: an
    integral or an adaptation then runs on the synchronisation errors y, ẏ).

    Args:
        tracking: the controller to re-design.
        path: the flange path whose `project` is Pr (default: the joint path's own; the
            kernel projects onto a `Circle`).
    """

    orbital = True

    def __init__(self, tracking: TrackingController, path: ClosedPath | None = None) -> None:
        if not isinstance(tracking, TrackingController):
            raise ValueError(
                f"the orbital re-design wraps a TrackingController, got {type(tracking).__name__}"
            )
        super().__init__(
            tracking.law,
            tracking.path_reference,
            tracking.estimator,
            tracking.friction,
            tracking.hold_s,
            tracking.delay_s,
            tracking.state,
        )
        self.tracking = tracking
        self.path = path or tracking.path_reference.joint_path.path
        if self.path is not tracking.path_reference.joint_path.path:
            raise ValueError("the orbital re-design projects onto its reference's own path")
        self.name = "orbital" if tracking.name == "pdplus" else f"orbital-{tracking.name}"


def orbital(tracking: TrackingController, path: ClosedPath | None = None) -> OrbitalRedesign:
    """Orbital re-design of `tracking` (eq. 15); `orbital(pd_plus(...))` is eq. (16)."""
    return OrbitalRedesign(tracking, path)
