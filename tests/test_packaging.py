"""Package data: the shipped agents and every config the code loads are inside the wheel
and found through importlib.resources; one version source; the `configs` link."""

import shutil
import subprocess
import sys
import zipfile
from importlib.metadata import version
from pathlib import Path

import pytest

import irb140_env
from irb140_agents.baselines.analytic import BEST_FIXED_GAINS_FILE, load_best_fixed_gains
from irb140_agents.policies import PRETRAINED
from irb140_agents.resources import config_path, shipped_configs
from irb140_agents.training.config import load_config
from irb140_agents.training.zoo import ZOO_FILES

ROOT = Path(__file__).resolve().parent.parent
SHIPPED_DATA = {
    "irb140_agents/pretrained/gains.zip",
    "irb140_agents/pretrained/residual.zip",
    "irb140_agents/pretrained/gains-v1.zip",
    "irb140_agents/pretrained/gains-v1.md",
    "irb140_agents/pretrained/evaluation_gains-v1.json",
    "irb140_agents/pretrained/residual-v1.zip",
    "irb140_agents/pretrained/residual-v1.md",
    "irb140_agents/pretrained/gains-residual-v1.zip",
    "irb140_agents/pretrained/gains-residual-v1.md",
    "irb140_agents/pretrained/evaluation_v1_paper.json",
    "irb140_agents/pretrained/evaluation_paper.json",
    "irb140_agents/pretrained/evaluation_wide.json",
    "irb140_agents/pretrained/gains-residual-v2.zip",
    "irb140_agents/pretrained/gains-residual-v2.md",
    "irb140_agents/pretrained/evaluation_gains-residual-v2.json",
    "irb140_agents/pretrained/residual-v2.zip",
    "irb140_agents/pretrained/residual-v2.md",
    "irb140_agents/pretrained/evaluation_residual-v2.json",
    "irb140_agents/pretrained/benchmark_v1.json",
    "irb140_agents/pretrained/benchmark_v2.json",
    "irb140_agents/pretrained/robustness_v2.json",
    "irb140_agents/configs/best_fixed_gains.yaml",
    "irb140_agents/configs/baselines_v1.yaml",
    "irb140_agents/configs/baselines_v2.yaml",
    "irb140_agents/configs/ppo_gains.yaml",
    "irb140_agents/configs/ppo_gains_n8.yaml",
    "irb140_agents/configs/ppo_gains_wide.yaml",
    "irb140_agents/configs/ppo_residual.yaml",
    "irb140_agents/configs/ppo_gains_v1.yaml",
    "irb140_agents/configs/ppo_residual_v1.yaml",
    "irb140_agents/configs/ppo_gains_residual_v1.yaml",
    "irb140_agents/configs/ppo_gains_residual_v2.yaml",
    "irb140_agents/configs/ppo_gains_residual_v2_union.yaml",
    "irb140_agents/configs/zoo_ppo.yml",
    "irb140_agents/configs/zoo_sac.yml",
    "irb140_agents/configs/zoo_td3.yml",
}


def test_code_finds_its_files_inside_the_package():
    package = Path(irb140_env.__file__).resolve().parent.parent / "irb140_agents"
    for path in (*PRETRAINED.values(), BEST_FIXED_GAINS_FILE, *ZOO_FILES.values()):
        assert path.is_file(), path
        assert path.resolve().is_relative_to(package.resolve()), path
    assert load_best_fixed_gains()["action"]


def test_shipped_config_names_and_repository_paths_name_the_same_file():
    assert shipped_configs() == [
        "ppo_gains",
        "ppo_gains_n8",
        "ppo_gains_residual_v1",
        "ppo_gains_residual_v2",
        "ppo_gains_residual_v2_union",
        "ppo_gains_v1",
        "ppo_gains_v2",
        "ppo_gains_v2_1mm",
        "ppo_gains_v2_capped",
        "ppo_gains_v2_kd",
        "ppo_gains_wide",
        "ppo_residual",
        "ppo_residual_v1",
        "ppo_residual_v2",
        "ppo_residual_v2_1mm",
    ]
    for name in shipped_configs():
        by_name = load_config(name)
        assert load_config(f"{name}.yaml") == by_name
        if (ROOT / "configs").is_dir():  # a clone: configs -> irb140_agents/configs
            assert load_config(f"{ROOT}/configs/{name}.yaml") == by_name
    with pytest.raises(
        ValueError, match="ppo_gains, ppo_gains_n8, ppo_gains_residual_v1, ppo_gains_residual_v2"
    ):
        config_path("ppo_gain")
    with pytest.raises(ValueError, match="not/here.yaml"):
        load_config("not/here.yaml")


def test_repository_configs_is_a_link_to_the_package_data():
    link = ROOT / "configs"
    if not link.exists():
        pytest.skip("not a clone")
    assert link.is_symlink() and link.resolve() == (ROOT / "irb140_agents" / "configs").resolve()


def test_one_version_source():
    assert irb140_env.__version__ == version("irb140-env")
    project = (ROOT / "pyproject.toml").read_text()
    assert 'dynamic = ["version"]' in project
    assert 'version = { attr = "irb140_env.__version__" }' in project


def _tracked_tree(destination: Path) -> Path:
    """A copy of the git-tracked files (what a fresh clone holds; no stale build/)."""
    files = subprocess.run(
        ["git", "ls-files", "-z"], cwd=ROOT, capture_output=True, check=True
    ).stdout.split(b"\0")
    for name in filter(None, files):
        source = ROOT / name.decode()
        target = destination / name.decode()
        target.parent.mkdir(parents=True, exist_ok=True)
        if source.is_symlink():
            target.symlink_to(source.readlink())
        elif source.is_file():
            shutil.copy2(source, target)
    return destination


def test_wheel_holds_the_pretrained_agents_configs_and_entry_points(tmp_path):
    if shutil.which("git") is None or not (ROOT / ".git").exists():
        pytest.skip("needs the git checkout")
    tree = _tracked_tree(tmp_path / "src")
    command = [sys.executable, "-m", "pip", "wheel", "--no-deps", "--no-build-isolation"]
    subprocess.run(
        [*command, "-q", "-w", str(tmp_path / "dist"), str(tree)],
        check=True,
        capture_output=True,
        timeout=300,
    )
    (wheel,) = (tmp_path / "dist").glob("irb140_env-*.whl")
    assert wheel.name.startswith(f"irb140_env-{irb140_env.__version__}-")
    with zipfile.ZipFile(wheel) as archive:
        names = set(archive.namelist())
        entry_points = archive.read(
            f"irb140_env-{irb140_env.__version__}.dist-info/entry_points.txt"
        ).decode()
    assert SHIPPED_DATA <= names, SHIPPED_DATA - names
    assert {
        "irb140_agents/training/zoo.py",
        "irb140_agents/resources.py",
        "irb140_env/making.py",
    } <= names
    assert not any(n.startswith(("configs/", "tests/", "scripts/")) for n in names)
    assert "[irb140.commands]" in entry_points
    for command in ("train", "evaluate", "demo"):
        assert f"{command} = irb140_agents.cli.commands:add_{command}_parser" in entry_points
    assert "irb140 = irb140_launcher:main" in entry_points
    assert "irb140_launcher.py" in names  # the console script's module


# ------------------------------------------------------------------- light install
def _project() -> dict:
    import tomllib

    return tomllib.loads((ROOT / "pyproject.toml").read_text())["project"]


def _names(requirements: list[str]) -> set[str]:
    from packaging.requirements import Requirement
    from packaging.utils import canonicalize_name

    return {canonicalize_name(Requirement(r).name) for r in requirements}


def _closure(extra: str) -> set[str]:
    """The distributions an extra installs by name (its own, and those of the extras it
    includes through `irb140-env[...]`)."""
    from packaging.requirements import Requirement

    project = _project()
    names = set()
    for line in project["optional-dependencies"][extra]:
        requirement = Requirement(line)
        if requirement.name == project["name"]:
            for included in requirement.extras:
                names |= _closure(included)
        else:
            names |= _names([line])
    return names


def _third_party_imports(package: str) -> dict[str, set[str]]:
    """Top-level module -> the files of `package` that import it (every import, lazy
    ones included), stdlib and the project's own packages left out."""
    import ast

    found: dict[str, set[str]] = {}
    own = {"irb140_env", "irb140_agents"}
    for path in (ROOT / package).rglob("*.py"):
        for node in ast.walk(ast.parse(path.read_text())):
            if isinstance(node, ast.Import):
                modules = [alias.name for alias in node.names]
            elif isinstance(node, ast.ImportFrom) and node.level == 0 and node.module:
                modules = [node.module]
            else:
                continue
            for module in modules:
                top = module.split(".")[0]
                if top not in sys.stdlib_module_names and top not in own:
                    found.setdefault(top, set()).add(str(path.relative_to(ROOT)))
    return found


# Modules the base requirements provide under another name, or through a requirement.
BASE_MODULES = {
    "numpy": "numpy",
    "scipy": "scipy",
    "mujoco": "mujoco",
    "gymnasium": "gymnasium",
    "toppra": "toppra",
    "matplotlib": "matplotlib",
    "numba": "numba",
    "llvmlite": "numba",  # numba's own requirement (physics.py builds IR with it)
}
# Distribution of each optional module (the import name differs from the name on PyPI).
DISTRIBUTIONS = {
    "yaml": "pyyaml",
    "stable_baselines3": "stable-baselines3",
    "sb3_contrib": "sb3-contrib",
    "ray": "ray",
    "rl_zoo3": "rl-zoo3",
}


def test_the_env_alone_needs_only_the_base_requirements():
    """`pip install irb140-env` (no extra) is the environment: every module that
    irb140_env imports is a base requirement."""
    base = _names(_project()["dependencies"])
    assert set(BASE_MODULES.values()) == base
    imports = _third_party_imports("irb140_env")
    extra = {module: files for module, files in imports.items() if module not in BASE_MODULES}
    assert extra == {}, f"irb140_env imports what the base install lacks: {extra}"


def test_every_optional_import_names_the_extra_that_installs_it():
    """Every module of irb140_agents/ beyond the base requirements is in `EXTRAS` (the one-line
    error names it), and the named extra installs its distribution."""
    from packaging.utils import canonicalize_name

    from irb140_agents.resources import EXTRAS

    extras = _project()["optional-dependencies"]
    imports = _third_party_imports("irb140_agents")
    optional = {module for module in imports if module not in BASE_MODULES}
    assert optional - set(EXTRAS) == set(), {m: imports[m] for m in optional - set(EXTRAS)}
    for module, extra in EXTRAS.items():
        assert extra in extras, (module, extra)
        distribution = canonicalize_name(DISTRIBUTIONS.get(module, module))
        assert distribution in _closure(extra), f"{module}: [{extra}] does not install it"
    # the demo needs the agents (torch, SB3) and the tuned baselines (YAML), no more
    assert _closure("demo") == {"torch", "stable-baselines3", "sb3-contrib", "pyyaml", "tqdm"}
    assert "torch" not in _names(_project()["dependencies"])


def test_the_env_runs_without_any_extra():
    """With every optional module blocked (as after `pip install irb140-env`): gym.make on
    every registered id, and a whole default episode (639 steps) of v1."""
    blocked = sorted({"torch", "stable_baselines3", "sb3_contrib", "yaml", "tqdm", "ray"})
    code = f"""
import sys
for name in {blocked!r}:
    sys.modules[name] = None
import gymnasium as gym
import numpy as np
import irb140_env
for env_id in irb140_env.ENV_IDS:
    gym.make(env_id).close()
env = gym.make("IRB140/CircleTracking-v1")
env.reset(seed=0)
steps, done = 0, False
while not done:
    _, _, terminated, truncated, _ = env.step(np.zeros(env.action_space.shape, np.float32))
    steps, done = steps + 1, terminated or truncated
assert steps == 639, steps
assert not any(sys.modules.get(name) for name in {blocked!r})
print(len(irb140_env.ENV_IDS), steps)
"""
    result = subprocess.run(
        [sys.executable, "-c", code], capture_output=True, text=True, timeout=300
    )
    assert result.returncode == 0, result.stderr
    assert result.stdout.split()[1] == "639"


def test_the_extras_include_each_other_as_pyproject_says():
    from packaging.requirements import Requirement

    from irb140_agents.resources import EXTRA_INCLUDES, extra_modules

    project = _project()
    for extra, lines in project["optional-dependencies"].items():
        included = tuple(
            e
            for line in lines
            if (requirement := Requirement(line)).name == project["name"]
            for e in sorted(requirement.extras)
        )
        assert EXTRA_INCLUDES.get(extra, ()) == included, extra
    assert set(extra_modules("demo")) < set(extra_modules("train")) < set(extra_modules("sweep"))


def test_a_missing_module_of_an_extra_is_one_line_naming_the_command(monkeypatch):
    import importlib.util

    from irb140_agents.resources import missing_extra, require_extra

    real = importlib.util.find_spec
    monkeypatch.setattr(
        importlib.util, "find_spec", lambda name, *a: None if name == "tensorboard" else real(name)
    )
    require_extra("demo")  # the demo needs no TensorBoard
    with pytest.raises(RuntimeError) as error:
        require_extra("sweep")
    assert str(error.value) == (
        "the 'sweep' extra is not installed (no module named 'tensorboard'): "
        'pip install torch==2.13.0 && pip install "irb140-env[sweep]"'
    )
    assert "irb140-env[sweep]" in str(missing_extra(ModuleNotFoundError("x", name="ray.tune")))
    assert missing_extra(ModuleNotFoundError("x", name="not_an_extra")) is None


def test_load_pretrained_and_the_zoo_launcher_name_their_missing_extra(monkeypatch, capsys):
    """The two entry points outside the CLI: without torch (`pip install irb140-env`)
    `load_pretrained` raises one line naming the demo extra, `python -m irb140_agents.training.zoo`
    exits 2 naming the zoo extra; neither reaches the import that would fail."""
    import importlib.util

    from irb140_agents import load_pretrained
    from irb140_agents.training.zoo import main as zoo_main

    real = importlib.util.find_spec
    missing = {"torch", "rl_zoo3"}
    monkeypatch.setattr(
        importlib.util, "find_spec", lambda name, *a: None if name in missing else real(name)
    )
    with pytest.raises(RuntimeError, match=r"^the 'demo' extra is not installed .*torch"):
        load_pretrained("gains-v1")
    assert zoo_main(["train", "--algo", "ppo", "--env", "IRB140/CircleTracking-v1"]) == 2
    err = capsys.readouterr().err.strip().splitlines()
    assert len(err) == 1 and "irb140-env[zoo]" in err[0], err


# ------------------------------------------------------------------------ first run
def _kernels():
    import importlib
    import pkgutil

    from numba.core.dispatcher import Dispatcher

    found = {}
    for info in pkgutil.walk_packages(irb140_env.__path__, "irb140_env."):
        module = importlib.import_module(info.name)
        for name, value in vars(module).items():
            if isinstance(value, Dispatcher) and value.py_func.__module__ == info.name:
                found[f"{info.name}.{name}"] = value
    return found


def test_every_compiled_kernel_is_cached_on_disk():
    """A new process loads the kernels from Numba's cache (next to the sources, in
    site-packages for a wheel install, else the user's cache or NUMBA_CACHE_DIR) instead of
    compiling them again: every njit function of irb140_env has cache=True."""
    from numba.core.caching import NullCache

    kernels = _kernels()
    assert len(kernels) > 20
    uncached = [name for name, kernel in kernels.items() if isinstance(kernel._cache, NullCache)]
    assert uncached == []


@pytest.mark.slow
def test_a_second_process_compiles_nothing(tmp_path):
    """The first episode compiles (cold cache), the next process only loads."""
    code = """
import gymnasium as gym, numpy as np
import irb140_env
from tests.test_packaging import _kernels
env = gym.make("IRB140/CircleTracking-v1")
env.reset(seed=0)
for _ in range(3):
    env.step(np.zeros(env.action_space.shape, np.float32))
kernels = _kernels().values()
print(sum(sum(k.stats.cache_misses.values()) for k in kernels),
      sum(sum(k.stats.cache_hits.values()) for k in kernels))
"""
    import os

    environment = {**os.environ, "NUMBA_CACHE_DIR": str(tmp_path), "PYTHONPATH": str(ROOT)}
    counts = []
    for _ in range(2):
        result = subprocess.run(
            [sys.executable, "-c", code], env=environment, capture_output=True, text=True
        )
        assert result.returncode == 0, result.stderr
        counts.append([int(x) for x in result.stdout.split()[-2:]])
    (cold_misses, _), (warm_misses, warm_hits) = counts
    assert cold_misses > 0 and warm_misses == 0 and warm_hits > 0, counts
