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
from agents.baselines import BEST_FIXED_GAINS_FILE, load_best_fixed_gains
from agents.config import load_config
from agents.policies import PRETRAINED
from agents.resources import config_path, shipped_configs
from agents.zoo import ZOO_FILES

ROOT = Path(__file__).resolve().parent.parent
SHIPPED_DATA = {
    "agents/pretrained/gains.zip",
    "agents/pretrained/residual.zip",
    "agents/pretrained/gains-v1.zip",
    "agents/pretrained/gains-v1.md",
    "agents/pretrained/evaluation_gains-v1.json",
    "agents/pretrained/residual-v1.zip",
    "agents/pretrained/residual-v1.md",
    "agents/pretrained/gains-residual-v1.zip",
    "agents/pretrained/gains-residual-v1.md",
    "agents/pretrained/evaluation_v1_paper.json",
    "agents/pretrained/evaluation_paper.json",
    "agents/pretrained/evaluation_wide.json",
    "agents/configs/best_fixed_gains.yaml",
    "agents/configs/ppo_gains.yaml",
    "agents/configs/ppo_gains_n8.yaml",
    "agents/configs/ppo_gains_wide.yaml",
    "agents/configs/ppo_residual.yaml",
    "agents/configs/ppo_gains_v1.yaml",
    "agents/configs/ppo_residual_v1.yaml",
    "agents/configs/ppo_gains_residual_v1.yaml",
    "agents/configs/zoo_ppo.yml",
    "agents/configs/zoo_sac.yml",
    "agents/configs/zoo_td3.yml",
}


def test_code_finds_its_files_inside_the_package():
    package = Path(irb140_env.__file__).resolve().parent.parent / "agents"
    for path in (*PRETRAINED.values(), BEST_FIXED_GAINS_FILE, *ZOO_FILES.values()):
        assert path.is_file(), path
        assert path.resolve().is_relative_to(package.resolve()), path
    assert load_best_fixed_gains()["action"]


def test_shipped_config_names_and_repository_paths_name_the_same_file():
    assert shipped_configs() == [
        "ppo_gains",
        "ppo_gains_n8",
        "ppo_gains_residual_v1",
        "ppo_gains_v1",
        "ppo_gains_wide",
        "ppo_residual",
        "ppo_residual_v1",
    ]
    for name in shipped_configs():
        by_name = load_config(name)
        assert load_config(f"{name}.yaml") == by_name
        if (ROOT / "configs").is_dir():  # a clone: configs -> agents/configs
            assert load_config(f"{ROOT}/configs/{name}.yaml") == by_name
    with pytest.raises(
        ValueError, match="ppo_gains, ppo_gains_n8, ppo_gains_residual_v1, ppo_gains_v1"
    ):
        config_path("ppo_gain")
    with pytest.raises(ValueError, match="not/here.yaml"):
        load_config("not/here.yaml")


def test_repository_configs_is_a_link_to_the_package_data():
    link = ROOT / "configs"
    if not link.exists():
        pytest.skip("not a clone")
    assert link.is_symlink() and link.resolve() == (ROOT / "agents" / "configs").resolve()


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
    assert {"agents/zoo.py", "agents/resources.py", "irb140_env/making.py"} <= names
    assert not any(n.startswith(("configs/", "tests/", "scripts/")) for n in names)
    assert "[irb140.commands]" in entry_points
    for command in ("train", "evaluate", "demo"):
        assert f"{command} = agents.commands:add_{command}_parser" in entry_points
    assert "irb140 = irb140_env.cli:main" in entry_points
