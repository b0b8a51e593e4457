"""3-vectors as tuples in compiled code: the products the Newton-Euler pass
(`robot.rnea`) and the reference lookups (`control.reference_table`) are written with.
Each is inlined into its caller (no call, no allocation)."""

from __future__ import annotations

from numba import njit

__all__ = ["add", "cross", "matvec", "scale"]


@njit(cache=True, inline="always")
def cross(a, b):
    """a × b."""
    return (a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0])


@njit(cache=True, inline="always")
def add(a, b):
    """a + b."""
    return (a[0] + b[0], a[1] + b[1], a[2] + b[2])


@njit(cache=True, inline="always")
def scale(s, a):
    """s a for a scalar s."""
    return (s * a[0], s * a[1], s * a[2])


@njit(cache=True, inline="always")
def matvec(m, a):
    """m a for m (3, 3)."""
    return (
        m[0, 0] * a[0] + m[0, 1] * a[1] + m[0, 2] * a[2],
        m[1, 0] * a[0] + m[1, 1] * a[1] + m[1, 2] * a[2],
        m[2, 0] * a[0] + m[2, 1] * a[1] + m[2, 2] * a[2],
    )
