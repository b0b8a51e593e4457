"""The package's layout: every module of irb140_env is at most `MAX_LINES` lines (one
concept a module), and no layer takes another layer's private names (the plant's
dynamics once came from the controller's private `_rnea`)."""

import ast
from pathlib import Path

import irb140_env

PACKAGE = Path(irb140_env.__file__).resolve().parent
MAX_LINES = 400


def _line_counts(root: Path) -> dict[str, int]:
    return {
        str(path.relative_to(root)): len(path.read_text().splitlines())
        for path in sorted(root.rglob("*.py"))
    }


def test_no_module_of_irb140_env_is_over_400_lines():
    counts = _line_counts(PACKAGE)
    assert len(counts) > 40  # every module of the package, not a few
    assert {name: n for name, n in counts.items() if n > MAX_LINES} == {}


def test_the_line_count_sees_a_long_module(tmp_path):
    (tmp_path / "long.py").write_text("x = 1\n" * (MAX_LINES + 1))
    (tmp_path / "short.py").write_text("x = 1\n" * MAX_LINES)
    assert _line_counts(tmp_path) == {"long.py": MAX_LINES + 1, "short.py": MAX_LINES}


def _private_imports_across_packages(root: Path) -> dict[str, list[str]]:
    """module -> the `_private` names it imports from a module of another subpackage."""
    found = {}
    for path in sorted(root.rglob("*.py")):
        package = path.relative_to(root).parts[:-1]
        names = []
        for node in ast.walk(ast.parse(path.read_text(), filename=str(path))):
            if not isinstance(node, ast.ImportFrom):
                continue
            if node.level > 0:
                base = package[: len(package) - node.level + 1]
                source = (*base, *(node.module.split(".") if node.module else ()))
            elif (node.module or "").startswith(f"{root.name}."):
                source = tuple(node.module.split(".")[1:])
            else:
                continue
            if source[:1] == package[:1]:
                continue
            names += [f"{'.'.join(source)}.{a.name}" for a in node.names if a.name[0] == "_"]
        if names:
            found[str(path.relative_to(root))] = names
    return found


def test_no_layer_imports_another_layers_private_names():
    assert _private_imports_across_packages(PACKAGE) == {}


def test_the_private_import_finder_finds_one(tmp_path):
    root = tmp_path / "pkg"
    for folder in ("control", "sim"):
        (root / folder).mkdir(parents=True)
        (root / folder / "__init__.py").write_text("")
    (root / "control" / "kernel.py").write_text("def _rnea(): ...\n")
    (root / "sim" / "drive.py").write_text(
        "from ..control.kernel import _rnea\nfrom .physics import _step\n"
    )
    assert _private_imports_across_packages(root) == {"sim/drive.py": ["control.kernel._rnea"]}
