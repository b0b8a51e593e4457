"""Closed Cartesian paths for the flange, parameterised by θ ∈ [−π, π).

`ClosedPath` is the interface (position and its θ-derivatives, the projection θ = Pr(p)
and the distance of a point to the path); `Circle` is the paper's path (eq. 4) and its
projection is eq. (6).
"""

from __future__ import annotations

from abc import ABC, abstractmethod

import numpy as np

from ..robot.kinematics import inverse_kinematics
from ..robot.params import RobotParams

__all__ = ["ClosedPath", "Circle", "PAPER_CIRCLE"]


class ClosedPath(ABC):
    """A closed flange path p(θ), θ ∈ [−π, π), p(−π) = p(π). Positions in metres."""

    @abstractmethod
    def position(self, theta: np.ndarray) -> np.ndarray:
        """p(θ) [m], shape (..., 3)."""

    @abstractmethod
    def derivative(self, theta: np.ndarray) -> np.ndarray:
        """dp/dθ [m/rad], shape (..., 3)."""

    @abstractmethod
    def second_derivative(self, theta: np.ndarray) -> np.ndarray:
        """d²p/dθ² [m/rad²], shape (..., 3)."""

    @abstractmethod
    def project(self, p: np.ndarray) -> np.ndarray:
        """θ = Pr(p) ∈ [−π, π] for flange positions p (..., 3); Pr(p(θ)) = θ."""

    @abstractmethod
    def distance(self, p: np.ndarray) -> np.ndarray:
        """Euclidean distance [m] from p (..., 3) to the nearest point of the path."""

    def check_reachable(self, params: RobotParams | None = None, samples: int = 3601) -> None:
        """Raise ValueError naming the first θ whose point is out of reach or needs a joint
        angle outside the limits (checked at `samples` points over the lap)."""
        thetas = np.linspace(-np.pi, np.pi, samples)
        try:
            inverse_kinematics(self.position(thetas), params)  # the whole lap at once
            return
        except ValueError:
            pass
        for theta in thetas:  # some point fails: find and name the first one
            try:
                inverse_kinematics(self.position(theta), params)
            except ValueError as error:
                raise ValueError(f"{self!r} fails at theta = {theta:.4f} rad: {error}") from None


class Circle(ClosedPath):
    """A horizontal circle p(θ) = (r cos θ + x0, r sin θ + y0, z0) (eq. 4).

    Args:
        radius_m: r [m], > 0 (default the paper's 0.2).
        center_m: (x0, y0, z0) [m] (default the paper's (0.65, 0, 0.3)).
        params: robot whose reach and joint limits the whole lap must respect.

    Raises:
        ValueError: for a radius <= 0 or a lap the flange cannot follow (naming the first θ).
    """

    def __init__(
        self,
        radius_m: float = 0.2,
        center_m: tuple[float, float, float] | np.ndarray = (0.65, 0.0, 0.3),
        params: RobotParams | None = None,
    ) -> None:
        radius_m = float(radius_m)
        if not np.isfinite(radius_m) or radius_m <= 0:
            raise ValueError(f"radius_m must be a positive number, got {radius_m}")
        center = np.array(center_m, dtype=float)
        if center.shape != (3,) or not np.all(np.isfinite(center)):
            raise ValueError(f"center_m must be three finite numbers, got {center_m!r}")
        self.radius_m = radius_m
        self.center_m = center
        self.center_m.flags.writeable = False
        self.check_reachable(params)

    def __repr__(self) -> str:
        return (
            f"Circle(radius_m={self.radius_m:g}, center_m={tuple(self.center_m.round(6).tolist())})"
        )

    def position(self, theta: np.ndarray) -> np.ndarray:
        theta = np.asarray(theta, dtype=float)
        r, (x0, y0, z0) = self.radius_m, self.center_m
        return np.stack(
            [r * np.cos(theta) + x0, r * np.sin(theta) + y0, np.full_like(theta, z0)], axis=-1
        )

    def derivative(self, theta: np.ndarray) -> np.ndarray:
        theta = np.asarray(theta, dtype=float)
        r = self.radius_m
        return np.stack([-r * np.sin(theta), r * np.cos(theta), np.zeros_like(theta)], axis=-1)

    def second_derivative(self, theta: np.ndarray) -> np.ndarray:
        theta = np.asarray(theta, dtype=float)
        r = self.radius_m
        return np.stack([-r * np.cos(theta), -r * np.sin(theta), np.zeros_like(theta)], axis=-1)

    def project(self, p: np.ndarray) -> np.ndarray:
        """Eq. (6): θ = atan2(y − y0, x − x0)."""
        p = np.asarray(p, dtype=float)
        return np.arctan2(p[..., 1] - self.center_m[1], p[..., 0] - self.center_m[0])

    def distance(self, p: np.ndarray) -> np.ndarray:
        p = np.asarray(p, dtype=float)
        rho = np.hypot(p[..., 0] - self.center_m[0], p[..., 1] - self.center_m[1])
        return np.hypot(rho - self.radius_m, p[..., 2] - self.center_m[2])


PAPER_CIRCLE = dict(radius_m=0.2, center_m=(0.65, 0.0, 0.3))
