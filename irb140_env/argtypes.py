"""argparse value types shared by the `irb140` subcommands: each rejects a bad value with
a one-line message naming it and what is allowed (argparse then exits with code 2)."""

from __future__ import annotations

import argparse
import math
import os
from collections.abc import Callable
from pathlib import Path

__all__ = ["number", "integer", "output_dir", "output_file", "check_creatable", "MAX_PAYLOAD_KG"]

MAX_PAYLOAD_KG = 100.0
"""The largest `--payload` any subcommand takes: 16 x the rated 6 kg. The time-optimal
planner drives at most ~24.8 kg around the paper's circle (default torque margin)."""


def number(
    low: float | None = None,
    high: float | None = None,
    strict_low: bool = False,
    what: str = "a finite number",
    strict_high: bool = False,
) -> Callable[[str], float]:
    """A parser of finite floats in [low, high] (open at an end with `strict_low` /
    `strict_high`)."""

    def parse(text: str) -> float:
        try:
            value = float(text)
        except ValueError:
            raise argparse.ArgumentTypeError(f"expected {what}, got {text!r}") from None
        too_low = low is not None and (value <= low if strict_low else value < low)
        too_high = high is not None and (value >= high if strict_high else value > high)
        if not math.isfinite(value) or too_low or too_high:
            raise argparse.ArgumentTypeError(f"expected {what}, got {text!r}")
        return value

    return parse


def integer(
    low: int | None = None, what: str = "an integer", high: int | None = None
) -> Callable[[str], int]:
    """A parser of integers in [low, high]."""

    def parse(text: str) -> int:
        try:
            value = int(text)
        except ValueError:
            raise argparse.ArgumentTypeError(f"expected {what}, got {text!r}") from None
        if (low is not None and value < low) or (high is not None and value > high):
            raise argparse.ArgumentTypeError(f"expected {what}, got {text!r}")
        return value

    return parse


def check_creatable(path: Path) -> None:
    """Raise ValueError unless folder `path` exists and is writable or can be created:
    its first existing ancestor must be a writable folder."""
    ancestor = path
    while not ancestor.exists():
        if ancestor.is_symlink():  # a dangling link
            raise ValueError(f"cannot create {str(path)!r}: {str(ancestor)!r} is a broken link")
        if ancestor.parent == ancestor:
            break
        ancestor = ancestor.parent
    if not ancestor.is_dir():
        raise ValueError(f"cannot create {str(path)!r}: {str(ancestor)!r} is not a folder")
    if not os.access(ancestor, os.W_OK | os.X_OK):
        raise ValueError(f"cannot write into {str(ancestor)!r} (permission denied)")


def _os_errors_as_argument_errors(parse: Callable[[str], str]) -> Callable[[str], str]:
    def checked(text: str) -> str:
        try:
            return parse(text)
        except OSError as error:  # e.g. a name too long for the file system
            raise argparse.ArgumentTypeError(f"bad path {text!r}: {error.strerror}") from None

    checked.__name__ = parse.__name__
    checked.__doc__ = parse.__doc__
    return checked


@_os_errors_as_argument_errors
def output_dir(text: str) -> str:
    """An argparse type for a folder to write into: refused if it is a file or cannot be
    created (checked before any work; nothing is created)."""
    path = Path(text)
    if not text.strip():
        raise argparse.ArgumentTypeError("expected a folder, got an empty path")
    if path.exists() and not path.is_dir():
        raise argparse.ArgumentTypeError(f"expected a folder, got {text!r} (an existing file)")
    try:
        check_creatable(path)
    except ValueError as error:
        raise argparse.ArgumentTypeError(str(error)) from None
    return text


@_os_errors_as_argument_errors
def output_file(text: str) -> str:
    """An argparse type for a file to write: refused if it is a folder, is read-only, is
    a link to nothing or its folder cannot be created (checked before any work; nothing
    is created)."""
    path = Path(text)
    if not text.strip():
        raise argparse.ArgumentTypeError("expected a file, got an empty path")
    if path.is_dir() or text.endswith(("/", os.sep)):
        raise argparse.ArgumentTypeError(f"expected a file, got {text!r} (a folder)")
    if path.is_symlink() and not path.exists():  # written after the work: check now
        raise argparse.ArgumentTypeError(f"cannot write {text!r}: a broken link")
    if path.exists() and not os.access(path, os.W_OK):
        raise argparse.ArgumentTypeError(f"cannot write {text!r} (permission denied)")
    try:
        check_creatable(path.parent)
    except ValueError as error:
        raise argparse.ArgumentTypeError(str(error)) from None
    return text
