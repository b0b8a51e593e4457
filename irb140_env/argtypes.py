"""argparse value types shared by the `irb140` subcommands: each rejects a bad value with
a one-line message naming it and what is allowed (argparse then exits with code 2)."""

from __future__ import annotations

import argparse
import math
from collections.abc import Callable

__all__ = ["number", "integer"]


def number(
    low: float | None = None,
    high: float | None = None,
    strict_low: bool = False,
    what: str = "a finite number",
) -> Callable[[str], float]:
    """A parser of finite floats in [low, high] ((low, high] with `strict_low`)."""

    def parse(text: str) -> float:
        try:
            value = float(text)
        except ValueError:
            raise argparse.ArgumentTypeError(f"expected {what}, got {text!r}") from None
        too_low = low is not None and (value <= low if strict_low else value < low)
        too_high = high is not None and value > high
        if not math.isfinite(value) or too_low or too_high:
            raise argparse.ArgumentTypeError(f"expected {what}, got {text!r}")
        return value

    return parse


def integer(low: int | None = None, what: str = "an integer") -> Callable[[str], int]:
    """A parser of integers >= low."""

    def parse(text: str) -> int:
        try:
            value = int(text)
        except ValueError:
            raise argparse.ArgumentTypeError(f"expected {what}, got {text!r}") from None
        if low is not None and value < low:
            raise argparse.ArgumentTypeError(f"expected {what}, got {text!r}")
        return value

    return parse
