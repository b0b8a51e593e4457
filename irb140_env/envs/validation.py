"""Checks of user-given arguments: each raises `ValueError` naming the argument, the bad
value and what is allowed, whatever the value's type (a string, None, a list, a complex
number or an overflowing integer included)."""

from __future__ import annotations

import inspect
import math
import numbers
from collections.abc import Iterable
from typing import Any

import numpy as np

__all__ = [
    "check_choice",
    "check_real",
    "check_integer",
    "check_action",
    "check_gains",
    "check_gain_range",
    "check_seed",
    "check_known",
]


def check_choice(name: str, value: Any, choices: Iterable[str]) -> str:
    """`value` if it is one of the strings `choices`."""
    choices = list(choices)
    if not isinstance(value, str) or value not in choices:
        raise ValueError(f"unknown {name} {value!r}; choose from {choices}")
    return value


def check_real(
    name: str,
    value: Any,
    low: float | None = None,
    high: float | None = None,
    strict_low: bool = False,
    unit: str = "",
) -> float:
    """`value` as a float if it is a finite real number in [low, high] ((low, high] with
    `strict_low`). Booleans, strings, complex numbers and arrays are refused."""
    allowed = "a finite real number"
    if low is not None:
        allowed += f" {'>' if strict_low else '>='} {low:g}"
    if high is not None:
        allowed += f"{' and' if low is not None else ''} <= {high:g}"
    if unit:
        allowed += f" [{unit}]"
    value = _scalar(value)
    if isinstance(value, bool) or not isinstance(value, numbers.Real):
        raise ValueError(f"{name} must be {allowed}, got {_short(value)}")
    try:
        number = float(value)
    except (OverflowError, TypeError, ValueError):
        raise ValueError(f"{name} must be {allowed}, got {_short(value)}") from None
    too_low = low is not None and (number <= low if strict_low else number < low)
    too_high = high is not None and number > high
    if not math.isfinite(number) or too_low or too_high:
        raise ValueError(f"{name} must be {allowed}, got {_short(value)}")
    return number


def check_integer(name: str, value: Any, low: int | None = None, high: int | None = None) -> int:
    """`value` as an int if it is an integer (or an integral float) in [low, high]."""
    allowed = "an integer"
    if low is not None:
        allowed += f" >= {low}"
    if high is not None:
        allowed += f"{' and' if low is not None else ''} <= {high}"
    value = _scalar(value)
    integral = isinstance(value, numbers.Integral) or (
        isinstance(value, numbers.Real) and math.isfinite(value) and float(value).is_integer()
    )
    if isinstance(value, bool) or not integral:
        raise ValueError(f"{name} must be {allowed}, got {_short(value)}")
    number = int(value)
    if (low is not None and number < low) or (high is not None and number > high):
        raise ValueError(f"{name} must be {allowed}, got {_short(value)}")
    return number


def check_known(env_class: type, kwargs: dict[str, Any], extra: Iterable[str] = ()) -> None:
    """Refuse keyword arguments that `env_class` (or the wrapper, `extra`) does not take:
    a ValueError listing the allowed ones, where Python's TypeError lists none."""
    allowed = [*inspect.signature(env_class).parameters, *extra]
    unknown = sorted(str(key) for key in kwargs if key not in allowed)
    if unknown:
        raise ValueError(
            f"unknown argument(s) {unknown} of {env_class.__name__}; choose from {sorted(allowed)}"
        )


def check_seed(seed: Any, name: str = "seed") -> int:
    """A `reset` seed as an int >= 0: a Python or NumPy integer (not a bool, not a float,
    which would be truncated)."""
    if isinstance(seed, bool | np.bool_) or not isinstance(seed, numbers.Integral):
        raise ValueError(f"{name} must be an integer >= 0 or None, got {_short(seed)}")
    if seed < 0:
        raise ValueError(f"{name} must be an integer >= 0 or None, got {_short(seed)}")
    return int(seed)


def check_gains(name: str, value: Any, unit: str = "") -> np.ndarray:
    """Per-joint gains (3,) from one finite real number >= 0 (all joints) or three."""
    if isinstance(value, (list, tuple)) or (isinstance(value, np.ndarray) and value.ndim >= 1):
        items = list(value)
        if len(items) != 3:
            raise ValueError(f"{name} must be one number or 3 (one per joint), got {_short(value)}")
        gains = [check_real(f"{name}[{j}]", v, 0.0, unit=unit) for j, v in enumerate(items)]
        return np.array(gains)
    return np.full(3, check_real(name, value, 0.0, unit=unit))


def check_gain_range(value: Any) -> tuple[float, float]:
    """(low, high) with 0 < low <= 1 <= high, finite, from a pair or one number g >= 1
    (meaning (1/g, g))."""
    if isinstance(value, (list, tuple)) or (isinstance(value, np.ndarray) and value.ndim >= 1):
        items = list(value)
        if len(items) != 2:
            raise ValueError(
                f"gain_range must be one number >= 1 or a (low, high) pair with "
                f"0 < low <= 1 <= high, got {_short(value)}"
            )
        low = check_real("gain_range low", items[0], 0.0, 1.0, strict_low=True)
        high = check_real("gain_range high", items[1], 1.0)
        return low, high
    g = check_real("gain_range", value, 1.0)
    return 1.0 / g, g


def check_action(action: Any, shape: tuple[int, ...]) -> np.ndarray:
    """`action` as a float64 array of `shape` if it holds finite real numbers (booleans,
    integers or floats); complex, string and object arrays are refused."""
    try:
        array = np.asarray(action)
    except (TypeError, ValueError):  # e.g. a ragged list
        raise ValueError(
            f"action must be an array of shape {shape}, got {_short(action)}"
        ) from None
    if array.dtype.kind not in "biuf":
        raise ValueError(
            f"action must hold real numbers, got dtype {array.dtype} ({_short(action)})"
        )
    if array.shape != shape:
        raise ValueError(f"action must have shape {shape}, got {array.shape}")
    array = array.astype(np.float64)
    if not np.isfinite(array).all():
        raise ValueError(f"action must be finite, got {array.tolist()}")
    return array


def _scalar(value: Any) -> Any:
    """A 0-d numeric array as its number (anything else unchanged)."""
    if isinstance(value, np.ndarray) and value.ndim == 0 and value.dtype.kind in "iuf":
        return value.item()
    return value


def _short(value: Any, limit: int = 60) -> str:
    text = repr(value)
    return text if len(text) <= limit else text[: limit - 3] + "..."
