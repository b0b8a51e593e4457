"""Layers and API: irb140_env imports neither irb140_agents, torch nor Stable-Baselines3 (read
from the source, every module); its layers import only the ones below them (robot →
planning → control → sim → envs, then experiments and commands); `__all__` in every
package; the `irb140` command is assembled from irb140_env's own subcommands and the
entry points of other packages."""

import ast
import importlib
from importlib.metadata import EntryPoint
from pathlib import Path

import pytest

import irb140_env
from irb140_env import cli

PACKAGE = Path(irb140_env.__file__).resolve().parent
FORBIDDEN = ("irb140_agents", "torch", "stable_baselines3", "sb3_contrib", "rl_zoo3")


def imported_modules(path: Path) -> set[str]:
    """Every absolute module name `path` imports, anywhere in the file (function bodies
    included); relative imports stay inside the package and are skipped."""
    names = set()
    for node in ast.walk(ast.parse(path.read_text(), filename=str(path))):
        if isinstance(node, ast.Import):
            names.update(alias.name for alias in node.names)
        elif isinstance(node, ast.ImportFrom) and node.level == 0 and node.module:
            names.add(node.module)
        elif (
            isinstance(node, ast.Call)
            and getattr(node.func, "attr", getattr(node.func, "id", None)) == "import_module"
            and node.args
            and isinstance(node.args[0], ast.Constant)
        ):
            names.add(str(node.args[0].value))
    return names


def test_imports_parser_sees_every_kind_of_import(tmp_path):
    sample = tmp_path / "sample.py"
    sample.write_text(
        "import torch.nn as nn\nfrom . import x\n"
        "def f():\n    from stable_baselines3 import PPO\n"
        "    import importlib; importlib.import_module('irb140_agents.training.train')\n"
    )
    assert imported_modules(sample) == {
        "torch.nn",
        "stable_baselines3",
        "importlib",
        "irb140_agents.training.train",
    }


def test_irb140_env_imports_no_upper_layer():
    modules = sorted(PACKAGE.rglob("*.py"))
    assert len(modules) > 30  # every module of the package, not a few
    offenders = {
        str(path.relative_to(PACKAGE)): sorted(
            name for name in imported_modules(path) if name.split(".")[0] in FORBIDDEN
        )
        for path in modules
    }
    assert {k: v for k, v in offenders.items() if v} == {}


LAYERS = ("argtypes", "robot", "planning", "control", "sim", "envs", "experiments", "commands")
"""irb140_env's layers, lowest first (`argtypes`: the CLIs' shared argument types): the
library (robot to envs), then its applications (the paper's experiments, the subcommands),
which nothing in the library imports."""


def package_imports(path: Path) -> set[str]:
    """The irb140_env modules `path` imports, relative or absolute, as dotted names under
    irb140_env ("sim.loop", "control"), anywhere in the file."""
    parts = path.relative_to(PACKAGE).parts[:-1]  # the package `path` is in
    names = set()
    for node in ast.walk(ast.parse(path.read_text(), filename=str(path))):
        if isinstance(node, ast.ImportFrom) and node.level > 0:
            base = parts[: len(parts) - node.level + 1]
            module = ".".join((*base, *(node.module.split(".") if node.module else ())))
            names.update(
                [module] if node.module else (f"{module}.{a.name}".strip(".") for a in node.names)
            )
        elif (
            isinstance(node, ast.ImportFrom)
            and node.module
            and node.module.startswith("irb140_env.")
        ):
            names.add(node.module.removeprefix("irb140_env."))
        elif isinstance(node, ast.Import):
            names.update(
                a.name.removeprefix("irb140_env.")
                for a in node.names
                if a.name.startswith("irb140_env.")
            )
    return names


def test_package_imports_resolves_relative_imports():
    scenarios = PACKAGE / "experiments" / "scenarios.py"
    assert package_imports(scenarios) >= {"control.factory", "sim.loop"}
    assert "robot.params" in package_imports(PACKAGE / "control" / "reference.py")


def test_layers_import_only_lower_layers():
    offenders = {}
    for layer in LAYERS:
        rank = LAYERS.index(layer)
        paths = (
            [PACKAGE / f"{layer}.py"] if layer == "argtypes" else (PACKAGE / layer).rglob("*.py")
        )
        for path in paths:
            above = sorted(
                name
                for name in package_imports(path)
                if name.split(".")[0] in LAYERS and LAYERS.index(name.split(".")[0]) > rank
            )
            if above:
                offenders[str(path.relative_to(PACKAGE))] = above
    assert offenders == {}


def test_sim_reexports_the_control_factories():
    import irb140_env.control as control
    import irb140_env.sim as sim

    for name in ("CONTROLLERS", "make_controller", "make_reference"):
        assert getattr(sim, name) is getattr(control, name), name


def _packages() -> list[str]:
    roots = [PACKAGE, PACKAGE.parent / "irb140_agents"]
    return sorted(
        ".".join(init.parent.relative_to(root.parent).parts)
        for root in roots
        for init in root.rglob("__init__.py")
    )


@pytest.mark.parametrize("name", _packages())
def test_every_package_declares_all(name):
    module = importlib.import_module(name)
    assert isinstance(module.__all__, list) and module.__all__, name
    missing = [item for item in module.__all__ if not hasattr(module, item)]
    assert missing == [], f"{name}.__all__ names what it lacks: {missing}"
    assert len(set(module.__all__)) == len(module.__all__)


def test_packages_found():
    assert {"irb140_env", "irb140_env.envs", "irb140_env.sim", "irb140_agents"} <= set(_packages())


def _subcommands(parser) -> list[str]:
    action = next(a for a in parser._actions if a.dest == "command")
    return list(action.choices)


def test_irb140_assembles_own_and_entry_point_subcommands():
    assert _subcommands(cli.build_parser()) == [
        "info",
        "plan",
        "simulate",
        "benchmark",
        "demo",
        "evaluate",
        "sweep",
        "train",
    ]


def _add_hello(subparsers) -> None:
    parser = subparsers.add_parser("hello", help="a subcommand from another package")
    parser.set_defaults(handler=lambda args: 7)


def test_a_new_entry_point_is_one_more_subcommand(monkeypatch):
    """What an `irb140_agents` sweep subcommand needs: one line in pyproject's
    [project.entry-points."irb140.commands"]."""
    import importlib.metadata

    real = importlib.metadata.entry_points

    def entry_points(**selection):
        found = list(real(**selection))
        if selection.get("group") == cli.ENTRY_POINT_GROUP:
            found.append(EntryPoint("hello", f"{__name__}:_add_hello", cli.ENTRY_POINT_GROUP))
        return found

    monkeypatch.setattr(importlib.metadata, "entry_points", entry_points)
    assert "hello" in _subcommands(cli.build_parser())
    assert cli.main(["hello"]) == 7
