"""Sphinx extension: the pages generated from the code at build time.

Written into `docs/_generated/` (not committed) when the builder starts, before Sphinx
reads the sources, so that they can never drift from the code:

- `envs.md`: one section per env version, its class docstring (the Gymnasium-style
  Markdown tables of spaces, rewards, arguments, presets and version history), and the
  registered ids of that version with their entry points;
- `cli.md`: every `irb140` subcommand from the argparse parsers (`irb140_env.cli.build_parser`,
  which adds the subcommands registered under the `irb140.commands` entry points);
- `api/<package>.md`: the API reference of each public package, from `__all__` and the
  docstrings (parsed as MyST Markdown, which is how the project writes them).

A file is rewritten (atomically) only when its text changes, so an unchanged page is not
re-read by an incremental build.
"""

from __future__ import annotations

import argparse
import importlib
import inspect
import os
import re
from pathlib import Path
from typing import Any

__all__ = [
    "API_PACKAGES",
    "api_page",
    "cli_page",
    "envs_page",
    "generate",
    "setup",
]

API_PACKAGES: tuple[str, ...] = (
    "irb140_env",
    "irb140_env.robot",
    "irb140_env.planning",
    "irb140_env.control",
    "irb140_env.sim",
    "irb140_env.experiments",
    "irb140_env.envs",
    "irb140_agents",
)
"""The packages whose `__all__` the API reference documents, in this order."""

ENV_CLASSES: tuple[tuple[int, str], ...] = (
    (2, "irb140_env.envs.circle_tracking_v2:CircleTrackingEnvV2"),
    (1, "irb140_env.envs.circle_tracking_v1:CircleTrackingEnvV1"),
    (0, "irb140_env.envs.circle_tracking:CircleTrackingEnv"),
)
"""(version, "module:class") of each env version's class, newest first."""

_HEADING = re.compile(r"^(#{1,6})\s+(.*)$")


def _load(spec: str) -> Any:
    module, _, name = spec.partition(":")
    return getattr(importlib.import_module(module), name)


def _shift_headings(text: str, top: int) -> str:
    """`text` with its Markdown headings moved so that the highest one is level `top`
    (fenced code blocks left alone)."""
    lines, fenced = text.splitlines(), False
    levels = []
    for line in lines:
        if line.lstrip().startswith("```"):
            fenced = not fenced
        elif not fenced and (match := _HEADING.match(line)):
            levels.append(len(match.group(1)))
    if not levels:
        return text
    shift, out, fenced = top - min(levels), [], False
    for line in lines:
        if line.lstrip().startswith("```"):
            fenced = not fenced
        elif not fenced and (match := _HEADING.match(line)):
            line = "#" * min(6, len(match.group(1)) + shift) + " " + match.group(2)
        out.append(line)
    return "\n".join(out)


def _headings_to_bold(text: str) -> str:
    """Markdown headings as bold paragraphs: a docstring inside an API entry may not
    open sections of the page."""
    out, fenced = [], False
    for line in text.splitlines():
        if line.lstrip().startswith("```"):
            fenced = not fenced
        elif not fenced and (match := _HEADING.match(line)):
            line = f"**{match.group(2).strip()}**"
        out.append(line)
    return "\n".join(out)


# ------------------------------------------------------------------------ the envs
def envs_page() -> str:
    """Markdown: per env version (newest first) its ids and its class docstring."""
    import gymnasium as gym

    import irb140_env

    lines = [
        "% Generated at build time by docs/_ext/irb140_docs.py from the env docstrings.",
        "",
    ]
    for version, spec in ENV_CLASSES:
        cls = _load(spec)
        ids = [i for i in irb140_env.ENV_IDS if i.endswith(f"-v{version}")]
        lines += [
            f"## `IRB140/CircleTracking-v{version}`",
            "",
            f"Class `{cls.__module__}.{cls.__name__}`"
            + (" (the newest version)." if ids and irb140_env.LATEST_ENV_ID in ids else "."),
            "",
            "| id | action mode |",
            "|---|---|",
        ]
        points = set()
        for env_id in ids:
            registered = gym.spec(env_id)
            mode = registered.kwargs.get("action_mode")
            lines.append(f"| `{env_id}` | " + (f"`{mode}` |" if mode else "the argument's |"))
            points.add((registered.entry_point, registered.vector_entry_point))
        for entry, vector in sorted(points):
            lines += ["", f"Entry point `{entry}`; batched (`gym.make_vec`): `{vector}`."]
        lines += ["", _shift_headings(inspect.getdoc(cls) or "", 3), ""]
    return "\n".join(lines)


# ------------------------------------------------------------------------ the CLI
def _cell(text: Any) -> str:
    return " ".join(str(text).split()).replace("|", "\\|")


def _flags(action: argparse.Action) -> str:
    if not action.option_strings:
        return f"`{action.metavar or action.dest}`"
    metavar = ""
    if action.nargs != 0:
        shown = action.metavar or action.dest.upper()
        if isinstance(shown, tuple):
            shown = " ".join(shown)
        metavar = f" {shown}"
        if action.nargs in ("*", "+"):
            metavar += " ..."
        elif isinstance(action.nargs, int) and action.nargs > 1 and not action.metavar:
            metavar = " " + " ".join([shown] * action.nargs)
    return ", ".join(f"`{flag}{metavar}`" for flag in action.option_strings)


def _default(action: argparse.Action) -> str:
    if action.nargs == 0 or action.default in (None, argparse.SUPPRESS):
        return ""
    if action.required:
        return "required"
    return f"`{action.default}`"


def _help(action: argparse.Action, parser: argparse.ArgumentParser) -> str:
    text = action.help or ""
    if text == argparse.SUPPRESS:
        return ""
    try:
        text = text % {**vars(action), "prog": parser.prog}
    except (KeyError, TypeError, ValueError):
        pass
    if action.choices and not isinstance(action.choices, dict):
        text += " (choices: " + ", ".join(f"`{c}`" for c in action.choices) + ")"
    return _cell(text)


def _subcommands(parser: argparse.ArgumentParser) -> dict[str, argparse.ArgumentParser]:
    for action in parser._actions:
        if isinstance(action, argparse._SubParsersAction):
            return dict(action.choices)
    return {}


def _summaries(parser: argparse.ArgumentParser) -> dict[str, str]:
    for action in parser._actions:
        if isinstance(action, argparse._SubParsersAction):
            return {choice.dest: choice.help or "" for choice in action._choices_actions}
    return {}


def _parser_section(parser: argparse.ArgumentParser, level: int) -> list[str]:
    name = parser.prog
    lines = [f"{'#' * level} `{name}`", ""]
    if parser.description:
        lines += [parser.description.strip(), ""]
    usage = parser.format_usage().rstrip().removeprefix("usage: ")
    first, *rest = usage.splitlines()
    usage = "\n".join([first, *(line[len("usage: ") :] for line in rest)])
    lines += ["```text", usage, "```", ""]
    rows = [
        a
        for a in parser._actions
        if not isinstance(a, argparse._SubParsersAction | argparse._HelpAction)
        and a.help != argparse.SUPPRESS
    ]
    if rows:
        lines += ["| argument | default | meaning |", "|---|---|---|"]
        for action in rows:
            lines.append(f"| {_flags(action)} | {_default(action)} | {_help(action, parser)} |")
        lines.append("")
    if parser.epilog:
        lines += [parser.epilog.strip(), ""]
    return lines


def cli_page() -> str:
    """Markdown: the `irb140` command and every subcommand, from its argparse parser."""
    from irb140_env.cli import ENTRY_POINT_GROUP, build_parser

    os.environ["COLUMNS"] = "100"  # argparse wraps usage lines at $COLUMNS
    parser = build_parser()
    commands, summaries = _subcommands(parser), _summaries(parser)
    lines = [
        "% Generated at build time by docs/_ext/irb140_docs.py from irb140_env.cli.build_parser.",
        "",
        "# The `irb140` command",
        "",
        f"{parser.description} Every subcommand answers `--help`. `info`, `plan` and "
        f"`simulate` are the package's own; the others are registered by the `irb140_agents` "
        f"package under the entry-point group `{ENTRY_POINT_GROUP}` (pyproject.toml) and "
        "need its extras ([Install and run](install.md)).",
        "",
        "| subcommand | what it does |",
        "|---|---|",
    ]
    for name in commands:
        lines.append(f"| [`irb140 {name}`](#irb140-{name}) | {_cell(summaries.get(name, ''))} |")
    lines.append("")
    for name, sub in commands.items():
        lines += [f"({'irb140-' + name})=", *_parser_section(sub, 2)]
        for nested in _subcommands(sub).values():
            lines += _parser_section(nested, 3)
    return "\n".join(lines)


# ------------------------------------------------------------------------ the API
def _signature(obj: Any) -> str:
    try:
        return str(inspect.signature(obj))
    except (TypeError, ValueError):
        return "(...)"


def _docstring(obj: Any) -> str:
    doc = inspect.getdoc(obj) or ""
    return _headings_to_bold(doc) if doc else "(no docstring)"


def _fence(length: int, directive: str, argument: str, options: list[str], body: str) -> list[str]:
    fence = ":" * length
    return [f"{fence}{{{directive}}} {argument}", *options, "", body, fence, ""]


def _own_methods(cls: type) -> list[tuple[str, Any]]:
    found = []
    for name, value in vars(cls).items():
        if name.startswith("_") and name != "__call__":
            continue
        if isinstance(value, staticmethod | classmethod):
            value = value.__func__
        if inspect.isfunction(value) or isinstance(value, property):
            found.append((name, value))
    return found


def _data_value(value: Any) -> str:
    text = repr(value)
    if len(text) > 160 or "\n" in text:
        return f"{type(value).__name__} (see the source)"
    return text


def api_page(package: str, seen: dict[int, str]) -> str:
    """Markdown: the API reference of `package` (its `__all__`). `seen` maps the id of each
    object already documented to the name it was documented under, so that a re-export
    links there instead of defining the object twice."""
    module = importlib.import_module(package)
    names = list(getattr(module, "__all__", []))
    lines = [
        "% Generated at build time by docs/_ext/irb140_docs.py from the docstrings.",
        "",
        f"# `{package}`",
        "",
        _headings_to_bold(inspect.getdoc(module) or ""),
        "",
        f":::{{py:module}} {package}",
        ":no-index:" if id(module) in seen else "",
        ":::",
        "",
    ]
    for name in names:
        obj = getattr(module, name)
        key = id(obj)
        if key in seen and not isinstance(obj, str | int | float | tuple | bool):
            lines += [f"`{name}`: the same object as {{py:obj}}`{seen[key]}`.", ""]
            continue
        full = f"{package}.{name}"
        if inspect.isclass(obj):
            seen[key] = full
            body = [_docstring(obj), ""]
            for method, value in _own_methods(obj):
                if isinstance(value, property):
                    body += _fence(3, "py:property", method, [], _docstring(value))
                else:
                    body += _fence(
                        3, "py:method", f"{method}{_signature(value)}", [], _docstring(value)
                    )
            lines += _fence(4, "py:class", f"{name}{_signature(obj)}", [], "\n".join(body))
        elif callable(obj):
            seen[key] = full
            lines += _fence(4, "py:function", f"{name}{_signature(obj)}", [], _docstring(obj))
        else:
            lines += _fence(4, "py:data", name, [f":value: {_data_value(obj)}"], "")
    return "\n".join(lines)


def api_index() -> str:
    """Markdown: the API reference's table of contents."""
    lines = [
        "# API reference",
        "",
        "Generated at build time from each package's `__all__` and docstrings.",
        "",
        "```{toctree}",
        ":maxdepth: 1",
        "",
        *[package for package in API_PACKAGES],
        "```",
        "",
    ]
    return "\n".join(lines)


# ------------------------------------------------------------------------ writing
def _write(path: Path, text: str) -> None:
    from irb140_env.files import write_text

    text = text.rstrip("\n") + "\n"
    if not path.is_file() or path.read_text(encoding="utf-8") != text:
        path.parent.mkdir(parents=True, exist_ok=True)
        write_text(path, text)


def generate(out: Path) -> list[Path]:
    """Write every generated page under `out`; returns their paths."""
    pages = {out / "envs.md": envs_page(), out / "cli.md": cli_page()}
    seen: dict[int, str] = {}
    pages[out / "api" / "index.md"] = api_index()
    for package in API_PACKAGES:
        pages[out / "api" / f"{package}.md"] = api_page(package, seen)
    for path, text in pages.items():
        _write(path, text)
    # a page of an earlier build that this one does not write (a renamed package's) would
    # be an orphan document, which -W makes an error
    for stale in out.rglob("*.md"):
        if stale not in pages:
            stale.unlink()
    return list(pages)


def _on_builder_inited(app: Any) -> None:
    generate(Path(app.srcdir) / "_generated")


def setup(app: Any) -> dict[str, Any]:
    """Register the generation with Sphinx."""
    app.connect("builder-inited", _on_builder_inited)
    return {"version": "1", "parallel_read_safe": True, "parallel_write_safe": True}
