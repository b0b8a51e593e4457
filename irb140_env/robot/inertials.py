"""Mass properties of rigid bodies: a link (`LinkInertial`), a payload at the flange
(`Payload`) and the body several of them make together (`lump_inertials`)."""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Any

import numpy as np

__all__ = ["LinkInertial", "Payload", "as_vector", "lump_inertials"]


def as_vector(name: str, value: Any, size: int) -> np.ndarray:
    """`value` as a finite, read-only float array of shape (size,).

    Raises:
        ValueError: naming `name`, for another shape or a non-finite entry.
    """
    array = np.array(value, dtype=float)
    if array.shape != (size,):
        raise ValueError(f"{name} must have shape ({size},), got {array.shape}: {value!r}")
    if not np.all(np.isfinite(array)):
        raise ValueError(f"{name} must be finite, got {value!r}")
    array.flags.writeable = False
    return array


def _inertia_matrix(name: str, value: Any) -> np.ndarray:
    array = np.array(value, dtype=float)
    if array.shape == (6,):
        ixx, iyy, izz, ixy, ixz, iyz = array
        array = np.array([[ixx, ixy, ixz], [ixy, iyy, iyz], [ixz, iyz, izz]])
    if array.shape != (3, 3):
        raise ValueError(f"{name} must be a 3x3 matrix or (Ixx, Iyy, Izz, Ixy, Ixz, Iyz)")
    if not np.all(np.isfinite(array)) or not np.allclose(array, array.T, rtol=0, atol=1e-12):
        raise ValueError(f"{name} must be finite and symmetric, got {array.tolist()}")
    array.flags.writeable = False
    return array


@dataclass(frozen=True, eq=False)
class LinkInertial:
    """Mass properties of one rigid link.

    Attributes:
        mass_kg: mass [kg], > 0.
        com_m: centre of mass in the link frame, shape (3,) [m].
        inertia_kg_m2: inertia tensor about the COM in link-frame axes, shape (3, 3)
            [kg m^2]; (Ixx, Iyy, Izz, Ixy, Ixz, Iyz) is accepted too. Positive definite
            and physically realisable (each principal moment at most the sum of the others).
    """

    mass_kg: float
    com_m: np.ndarray
    inertia_kg_m2: np.ndarray

    def __post_init__(self) -> None:
        object.__setattr__(self, "mass_kg", float(self.mass_kg))
        object.__setattr__(self, "com_m", as_vector("com_m", self.com_m, 3))
        object.__setattr__(
            self, "inertia_kg_m2", _inertia_matrix("inertia_kg_m2", self.inertia_kg_m2)
        )
        if not np.isfinite(self.mass_kg) or self.mass_kg <= 0:
            raise ValueError(f"mass_kg must be positive, got {self.mass_kg}")
        moments = np.linalg.eigvalsh(self.inertia_kg_m2)
        if moments[0] <= 0:
            raise ValueError(
                f"inertia_kg_m2 must be positive definite, got principal moments {moments.tolist()}"
            )
        if moments[2] > moments[0] + moments[1] + 1e-12:
            raise ValueError(
                "inertia_kg_m2 violates the triangle inequality of a rigid body "
                f"(principal moments {moments.tolist()})"
            )

    def moved(self, offset_m: np.ndarray) -> LinkInertial:
        """The same body expressed in a frame whose origin is at -offset_m (COM + offset)."""
        return LinkInertial(self.mass_kg, self.com_m + np.asarray(offset_m), self.inertia_kg_m2)

    def scaled(self, mass_factor: float = 1.0, com_factor: float = 1.0) -> LinkInertial:
        """A copy with mass (and, at constant density and shape, inertia) times
        `mass_factor` and the COM vector times `com_factor`."""
        if mass_factor <= 0:
            raise ValueError(f"mass_factor must be positive, got {mass_factor}")
        return LinkInertial(
            self.mass_kg * mass_factor, self.com_m * com_factor, self.inertia_kg_m2 * mass_factor
        )

    def __eq__(self, other: object) -> bool:
        if not isinstance(other, LinkInertial):
            return NotImplemented
        return (
            self.mass_kg == other.mass_kg
            and np.array_equal(self.com_m, other.com_m)
            and np.array_equal(self.inertia_kg_m2, other.inertia_kg_m2)
        )

    __hash__ = None  # type: ignore[assignment]


def lump_inertials(bodies: list[LinkInertial | Payload]) -> LinkInertial:
    """One rigid body equivalent to several expressed in the same frame (parallel axes).

    Each body needs `mass_kg`, `com_m` (3,) and `inertia_kg_m2` (3, 3) about its COM; a
    point mass (zero inertia, e.g. a `Payload`) is allowed as long as the sum is valid."""
    masses = np.array([b.mass_kg for b in bodies])
    coms = np.array([b.com_m for b in bodies])
    total = masses.sum()
    com = masses @ coms / total
    inertia = np.zeros((3, 3))
    for body in bodies:
        r = body.com_m - com
        inertia += body.inertia_kg_m2 + body.mass_kg * (r @ r * np.eye(3) - np.outer(r, r))
    return LinkInertial(total, com, inertia)


@dataclass(frozen=True, eq=False)
class Payload:
    """A payload rigidly fixed to the flange.

    Attributes:
        mass_kg: mass [kg], >= 0 (ABB's rated maximum is 6 kg).
        com_m: centre of mass in the flange frame (z along the tool axis), shape (3,) [m].
        inertia_kg_m2: inertia about its COM in flange axes, shape (3, 3) [kg m^2]
            (default zero: a point mass).
    """

    mass_kg: float = 0.0
    com_m: np.ndarray = field(default_factory=lambda: np.zeros(3))
    inertia_kg_m2: np.ndarray = field(default_factory=lambda: np.zeros((3, 3)))

    def __post_init__(self) -> None:
        object.__setattr__(self, "mass_kg", float(self.mass_kg))
        object.__setattr__(self, "com_m", as_vector("payload com_m", self.com_m, 3))
        object.__setattr__(
            self, "inertia_kg_m2", _inertia_matrix("payload inertia_kg_m2", self.inertia_kg_m2)
        )
        if not np.isfinite(self.mass_kg) or self.mass_kg < 0:
            raise ValueError(f"payload mass_kg must be >= 0, got {self.mass_kg}")
        if np.linalg.eigvalsh(self.inertia_kg_m2)[0] < -1e-12:
            raise ValueError("payload inertia_kg_m2 must be positive semi-definite")
