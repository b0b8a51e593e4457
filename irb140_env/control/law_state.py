"""The internal state of a law over N robots: what integral action and parameter
adaptation add to a kernel law, and how the single and batched loops drive it.

A kernel law (`law_kernel.batch_torque`) is memoryless. A `LawState` keeps per-robot
state (an error integral, a parameter estimate) in arrays over N robots, adds its torque
to the kernel's and advances its state once per control period from what the kernel
used (its `law_kernel.LAW_OUTPUT` records: the reference, the predicted state q̂, q̂̇ and
the law's v, a).
One object serves both loops: `LawController.compute` is the case N = 1, and
`sim.batch.BatchedLoop` holds a `resized(N)` copy, one row per robot; no Python loop over
robots.
"""

from __future__ import annotations

import numbers
from abc import ABC, abstractmethod
from typing import Any

import numpy as np

__all__ = ["LawState", "check_flag", "check_options", "number_array"]


class LawState(ABC):
    """Per-robot state of a law, N rows (see the module docstring).

    Attributes:
        n: number of robots (rows).
        period_s: the control period T [s]: the state advances by T per `apply`.
    """

    n: int
    period_s: float

    @abstractmethod
    def resized(self, n: int) -> LawState:
        """A fresh state for `n` robots with the same settings."""

    @abstractmethod
    def reset(self, rows: np.ndarray | slice | None = None) -> None:
        """Back to the initial state (all rows, or the given ones)."""

    @abstractmethod
    def apply(
        self,
        kernel_out: np.ndarray,
        tau: np.ndarray,
        kp: np.ndarray,
        kd: np.ndarray,
        active: np.ndarray | None = None,
    ) -> None:
        """Add this state's torque to `tau` (N, 3) [N m] in place, then advance the state of
        the `active` rows (N,) bool (None: all) by one period.

        Args:
            kernel_out: (N,) `law_kernel.LAW_OUTPUT` of the kernel call that gave `tau`.
            kp, kd: the gains of that call, (N, 3).
        """

    def info(self) -> dict[str, np.ndarray]:
        """Quantities worth logging, each an array with N leading rows (default none)."""
        return {}


def number_array(value: Any, sizes: tuple[int, ...]) -> np.ndarray | None:
    """`value` (a number, or a flat list of `sizes` numbers) as a float array of its
    shape; None for anything else: a string, a bool (JSON `true` is no number, though
    float(True) is 1.0), a nested list or another size."""
    array = np.asarray(value, dtype=object)
    items = array.reshape(-1).tolist() if array.ndim <= 1 else []
    if len(items) not in sizes or not all(
        isinstance(item, numbers.Real) and not isinstance(item, bool | np.bool_) for item in items
    ):
        return None
    return array.astype(float)


def check_options(controller: str, options: dict[str, Any] | None, allowed: tuple[str, ...]):
    """`options` as a dict whose keys are all in `allowed`.

    Raises:
        ValueError: not a dict, or an unknown key (listing the allowed ones).
    """
    if options is None:
        return {}
    if not isinstance(options, dict):
        raise ValueError(f"controller_options must be a dict or None, got {options!r}")
    unknown = sorted(str(key) for key in options if key not in allowed)
    if unknown:
        accepted = ", ".join(allowed) if allowed else "none"
        raise ValueError(
            f"unknown controller_options key(s) {unknown} for controller {controller!r}; "
            f"allowed: {accepted}"
        )
    return dict(options)


def check_flag(name: str, value: Any) -> bool:
    """A `controller_options` boolean.

    Raises:
        ValueError: anything but True or False.
    """
    if not isinstance(value, bool):
        raise ValueError(f"controller option {name} must be true or false, got {value!r}")
    return value
