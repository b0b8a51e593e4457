"""The envs' structure that keeps them one engine: no benchmark-version branch in shared
code (each version's rules live in its `EnvVersion`), short drivers (the task does the
work), and no import cycle anywhere in irb140_env."""

import ast
import inspect
import re
from pathlib import Path

import pytest

import irb140_env
from irb140_env.envs.arguments import MAX_LAPS
from irb140_env.envs.circle_tracking import V0, CircleTrackingEnv
from irb140_env.envs.circle_tracking_v1 import V1, CircleTrackingEnvV1
from irb140_env.envs.single import CircleTrackingBase
from irb140_env.envs.vector import CircleTrackingVectorEnv

PACKAGE = Path(irb140_env.__file__).resolve().parent
VERSION_BRANCH = re.compile(
    r"\bversion(_spec\.number)?\s*(==|!=|>=|<=|<|>)\s*\d|\bversion\s+in\s*\("
)


def test_no_version_branch_in_irb140_env():
    branches = [
        f"{path.relative_to(PACKAGE)}:{number}: {line.strip()}"
        for path in sorted(PACKAGE.rglob("*.py"))
        for number, line in enumerate(path.read_text().splitlines(), 1)
        if VERSION_BRANCH.search(line) and not line.strip().startswith("#")
    ]
    assert branches == []


def test_the_pattern_finds_a_branch():
    assert VERSION_BRANCH.search("        if self.version >= 1:")
    assert VERSION_BRANCH.search("x = 15 + (env.version == 1)")
    assert not VERSION_BRANCH.search("version = 1")


def test_each_version_class_carries_its_rules():
    assert isinstance(CircleTrackingEnv.version_spec, V0)
    assert isinstance(CircleTrackingEnvV1.version_spec, V1)
    assert not issubclass(CircleTrackingEnvV1, CircleTrackingEnv)  # v1 edits no v0 file
    for cls in (CircleTrackingEnv, CircleTrackingEnvV1):
        assert issubclass(cls, CircleTrackingBase)
        assert cls.version == cls.version_spec.number
        assert set(cls.version_spec.tuning_presets) <= set(cls.presets)
        assert cls.version_spec.fallback_preset in cls.version_spec.tuning_presets


def _body_lines(function) -> int:
    """Lines of a function's body without its docstring and comment-only lines."""
    source = inspect.getsource(function)
    node = ast.parse(source.replace("\n    ", "\n")[4:] if source.startswith("    ") else source)
    body = node.body[0].body
    if isinstance(body[0], ast.Expr) and isinstance(body[0].value, ast.Constant):
        body = body[1:]
    lines = source.splitlines()[body[0].lineno - 1 : body[-1].end_lineno]
    return sum(1 for line in lines if line.strip() and not line.strip().startswith("#"))


def test_the_drivers_steps_are_short():
    assert _body_lines(CircleTrackingBase.step) <= 15
    assert _body_lines(CircleTrackingVectorEnv.step) <= 25


def _module_graph(root: Path, absolute: str) -> dict[str, set[str]]:
    """The modules of the package at `root` (imported as `absolute`; dotted names inside
    it, a package's `__init__` as the package's name) and the modules of that package
    each imports anywhere in its file (function bodies included, `if TYPE_CHECKING:`
    blocks not)."""
    modules = {}
    for path in root.rglob("*.py"):
        parts = path.relative_to(root).with_suffix("").parts
        name = ".".join(parts[:-1] if parts[-1] == "__init__" else parts)
        modules[name] = path
    graph = {}
    for name, path in modules.items():
        package = name if path.name == "__init__.py" else name.rpartition(".")[0]
        edges = set()
        tree = ast.parse(path.read_text())
        typing_only = {  # `if TYPE_CHECKING:` imports never run
            id(inner)
            for node in ast.walk(tree)
            if isinstance(node, ast.If) and getattr(node.test, "id", None) == "TYPE_CHECKING"
            for inner in ast.walk(node)
        }
        for node in ast.walk(tree):
            if id(node) in typing_only:
                continue
            if isinstance(node, ast.ImportFrom) and node.level > 0:
                base = package.split(".") if package else []
                base = base[: len(base) - node.level + 1]
                module = ".".join([*base, *(node.module.split(".") if node.module else [])])
            elif isinstance(node, ast.ImportFrom) and (node.module or "").startswith(absolute):
                module = node.module.removeprefix(absolute).lstrip(".")
            else:
                continue
            for alias in node.names:
                child = f"{module}.{alias.name}".strip(".")
                edges.add(child if child in modules else module)
        graph[name] = {edge for edge in edges if edge in modules and edge != name}
    return graph


def _cycles(graph: dict[str, set[str]]) -> list[list[str]]:
    cycles = []

    def visit(name, stack, done):
        if name in stack:
            cycles.append(stack[stack.index(name) :] + [name])
            return
        if name in done:
            return
        for child in sorted(graph[name]):
            visit(child, [*stack, name], done)
        done.add(name)

    done: set[str] = set()
    for name in sorted(graph):
        visit(name, [], done)
    return cycles


def test_no_import_cycle_in_irb140_env():
    graph = _module_graph(PACKAGE, "irb140_env")
    assert len(graph) > 40 and "envs.task" in graph["envs.single"]
    assert _cycles(graph) == []


def test_no_import_cycle_in_agents():
    import irb140_agents

    graph = _module_graph(Path(irb140_agents.__file__).resolve().parent, "irb140_agents")
    assert len(graph) > 40 and "baselines.tuned_store" in graph["baselines.analytic"]
    assert "training.train" in graph["sweeps.trial"]  # across subpackages
    subpackages = {"training", "evaluation", "baselines", "reports", "sweeps", "cli"}
    assert subpackages <= set(graph)
    # A subpackage's __init__ imports none of its modules (each loads when first used), so
    # importing a module through its package adds no edge that the graph leaves out.
    assert {name: graph[name] for name in subpackages if graph[name]} == {}
    assert _cycles(graph) == []


def test_the_cycle_finder_finds_one():
    assert _cycles({"a": {"b"}, "b": {"a"}, "c": set()}) == [["a", "b", "a"]]


def test_an_absurd_episode_length_is_refused_in_one_line():
    for laps in (1e30, 10**100, MAX_LAPS + 1):
        with pytest.raises(ValueError, match=r"laps must be an integer >= 1 and <= 10000"):
            CircleTrackingEnvV1(laps=laps)
