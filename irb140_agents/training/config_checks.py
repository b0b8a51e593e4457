"""The per-key checks of a training configuration (`irb140_agents.training.config`), each raising a
one-line ValueError that names the file and the key: a value's kind (an integer, a
finite number), a YAML value against a constructor parameter's annotation, unknown keys
against the allowed ones, a bounded integer; and the parameter names of a constructor."""

from __future__ import annotations

import collections.abc
import inspect
import math
import types
import typing
from typing import Any

__all__: list[str] = []


def _is_int(value: Any) -> bool:
    return isinstance(value, int) and not isinstance(value, bool)


def _is_number(value: Any) -> bool:
    """A finite int or float (not a bool); an int of any size (float() of 10**400
    overflows, so ints are not converted)."""
    if isinstance(value, bool):
        return False
    if isinstance(value, int):
        return True
    return isinstance(value, float) and math.isfinite(value)


def _accepts(annotation: Any, value: Any) -> bool | None:
    """Whether the YAML `value` (null, bool, int, float, text, list or mapping) has the
    type `annotation` of a constructor parameter; None when that cannot be told."""
    origin = typing.get_origin(annotation)
    if origin in (typing.Union, types.UnionType):
        verdicts = [_accepts(member, value) for member in typing.get_args(annotation)]
        if True in verdicts:
            return True
        return None if None in verdicts else False
    simple = {
        type(None): lambda v: v is None,
        bool: lambda v: isinstance(v, bool),
        int: _is_int,
        float: _is_number,
        str: lambda v: isinstance(v, str),
        dict: lambda v: isinstance(v, dict),
        list: lambda v: isinstance(v, list),
    }
    check = simple.get(origin or annotation)
    if check is not None:
        return check(value)
    if origin in (tuple, type, collections.abc.Callable) or annotation is type:
        return False  # no YAML value is a tuple, a class or a function
    return None


def _describe(annotation: Any) -> list[str]:
    """What YAML values `annotation` accepts, in words ("a number", "null", ...)."""
    origin = typing.get_origin(annotation)
    if origin in (typing.Union, types.UnionType):
        return [w for member in typing.get_args(annotation) for w in _describe(member)]
    words = {
        type(None): "null",
        bool: "true or false",
        int: "an integer",
        float: "a number",
        str: "text",
        dict: "a mapping",
        list: "a list",
    }
    word = words.get(origin or annotation)
    return [] if word is None else [word]


def _check_types(source: str, section: str, data: dict[str, Any], function, skip=()) -> None:
    """Each value of `data` against the annotation of `function`'s parameter of its name
    (SB3's constructors are annotated), before SB3 would fail on it with a traceback."""
    parameters = inspect.signature(function).parameters
    for name, value in data.items():
        if name in skip or name not in parameters:
            continue
        annotation = parameters[name].annotation
        if annotation is inspect.Parameter.empty or _accepts(annotation, value) is not False:
            continue
        allowed = " or ".join(_describe(annotation)) or "a value YAML cannot hold"
        raise ValueError(f"{source}: {section}.{name} must be {allowed}, got {value!r}")


def _check_keys(source: str, section: str, data: dict[str, Any], allowed: set[str]) -> None:
    unknown = sorted(set(data) - allowed)
    if unknown:
        raise ValueError(
            f"{source}: {section}: unknown key(s) {unknown}; allowed: {sorted(allowed)}"
        )


def _parameters(function) -> set[str]:
    return {
        name
        for name, p in inspect.signature(function).parameters.items()
        if p.kind not in (p.VAR_POSITIONAL, p.VAR_KEYWORD) and name != "self"
    }


def _positive_int(
    source: str, name: str, value: Any, minimum: int = 1, maximum: int | None = None
) -> None:
    if not _is_int(value) or value < minimum or (maximum is not None and value > maximum):
        if maximum is not None:
            what = f"an integer in [{minimum}, {maximum}]"
        else:
            what = "a positive integer" if minimum == 1 else f"an integer >= {minimum}"
        raise ValueError(f"{source}: {name} must be {what}, got {value!r}")
