"""The README and the documentation site: the README's commands are CI's, its examples run,
and every results page, figure and the README's headline are what
`scripts/render_results.py` renders from the shipped files (a changed file changes them)."""

from __future__ import annotations

import importlib.util
import re
import shutil
import sys
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[1]
README = ROOT / "README.md"
CI = ROOT / ".ci" / "run"


def _module(name: str, path: Path):
    spec = importlib.util.spec_from_file_location(name, path)
    module = importlib.util.module_from_spec(spec)
    sys.modules[name] = module
    spec.loader.exec_module(module)
    return module


render = _module("render_results", ROOT / "scripts" / "render_results.py")


def _bash_blocks(text: str, language: str = "bash") -> list[str]:
    return re.findall(rf"```{language}\n(.*?)```", text, re.S)


def _ci_line(marker: str) -> str:
    return next(line for line in CI.read_text().splitlines() if marker in line)


# --------------------------------------------------------------------------- README
def test_readme_is_short():
    assert len(README.read_text().splitlines()) <= 250


def test_readme_test_command_is_the_ci_command_byte_for_byte():
    commands = [b.strip() for b in _bash_blocks(README.read_text())]
    ci = _ci_line("-m pytest").strip()
    assert ci in commands, "the README's test command must be .ci/run's pytest line"


def test_readme_demo_command_sets_up_the_demo_extra_and_runs_the_demo():
    commands = [b.strip() for b in _bash_blocks(README.read_text())]
    demo = [c for c in commands if c.endswith("irb140 demo")]
    assert len(demo) == 1, demo
    assert demo[0].startswith("python3 -m venv .venv && ")
    assert '-e ".[demo]"' in demo[0] and "torch==2.13.0" in demo[0]


def test_readme_docs_command_is_the_ci_docs_build():
    commands = [b.strip() for b in _bash_blocks(README.read_text())]
    ci = _ci_line("-m sphinx").strip()
    assert ci in commands
    assert " -W " in ci, "the site is built with warnings as errors"


def test_readme_links_into_the_docs_resolve():
    links = re.findall(r"\]\(((?:docs/)[^)#]+)", README.read_text())
    assert links
    missing = [link for link in links if not (ROOT / link).is_file()]
    assert not missing, missing


def test_readme_cites_no_design_document_outside_the_project():
    assert "../shared" not in README.read_text()


def test_readme_env_example_runs_the_tools_default_version():
    from irb140_agents.env_versions import latest_env_id

    block = next(b for b in _bash_blocks(README.read_text(), "python") if "gym.make" in b)
    assert latest_env_id() in block
    namespace: dict = {}
    exec(compile(block, "README.md", "exec"), namespace)
    assert namespace["done"] and len(namespace["errors"]) > 0


def test_readme_shipped_agent_example_runs():
    pytest.importorskip("torch")
    pytest.importorskip("stable_baselines3")
    block = next(b for b in _bash_blocks(README.read_text(), "python") if "load_pretrained" in b)
    namespace: dict = {}
    exec(compile(block, "README.md", "exec"), namespace)
    assert namespace["done"]


# --------------------------------------------------------------------------- results
@pytest.fixture(scope="module")
def outputs() -> dict[str, str]:
    return render.render_all(render.load_inputs(ROOT))


def test_committed_results_pages_are_what_the_script_renders(outputs):
    stale = render.stale(outputs, ROOT)
    assert not stale, f"stale: {stale}; run: python scripts/render_results.py"


def test_every_results_page_says_what_produced_it(outputs):
    pages = [p for p in outputs if p.startswith("docs/results/") and p != "docs/results/index.md"]
    assert len(pages) >= 7
    for path in pages:
        text = outputs[path]
        assert text.startswith(render.GENERATED), path
        if path.endswith("sweeps.md"):  # configurations only: no result is shipped
            assert "No sweep result is shipped" in text
            continue
        for row in ("| commit |", "| machine |", "| robots |"):
            assert row in text, (path, row)


def test_the_shipped_v2_baselines_are_the_tuning_runs_the_page_shows():
    """Every entry of v2's tuning runs (results/tuning_v2, the page's rows) is the one the
    tools read (configs/baselines_v2.yaml), and the tools read no other."""
    from irb140_agents.baselines.tuned_store import load_tuned

    shipped = load_tuned(ROOT / "irb140_agents" / "configs" / "baselines_v2.yaml")["presets"]
    runs = {}
    for path in sorted((ROOT / "results" / "tuning_v2").glob("*.yaml")):
        for preset, entries in load_tuned(path)["presets"].items():
            runs.setdefault(preset, {}).update(entries)
    assert runs == shipped
    assert sum(len(entries) for entries in runs.values()) == 48  # 12 baselines x 4 presets


def test_figures_carry_the_data_they_plot(outputs):
    inputs = render.load_inputs(ROOT)
    _, data = render.benchmark_figure(inputs.benchmarks[1])
    assert render.figure_data(outputs["docs/figures/benchmark_v1.svg"]) == data
    committed = (ROOT / "docs" / "figures" / "benchmark_v1.svg").read_text()
    assert render.figure_data(committed) == data


def _copy_inputs(tmp_path: Path) -> Path:
    for folder in (
        "irb140_agents/pretrained",
        "irb140_agents/configs",
        "results/tuning_v2",
        "results/planning",
        "results/paper",
        "results/physics",
        "results/benchmark",
        "results/agents_v2",
        "results/control",
        "results/speed",
        "results/agents",
    ):
        shutil.copytree(ROOT / folder, tmp_path / folder, ignore=shutil.ignore_patterns("*.zip"))
    (tmp_path / "docs").mkdir()
    pages = ("bar.md", "planning.md", "control.md", "physics.md", "benchmark.md", "training.md")
    for page in pages:
        shutil.copy(ROOT / "docs" / page, tmp_path / "docs" / page)
    shutil.copy(README, tmp_path / "README.md")
    return tmp_path


def test_a_changed_json_changes_the_pages(tmp_path, outputs):
    import json

    root = _copy_inputs(tmp_path)
    path = root / "irb140_agents" / "pretrained" / "benchmark_v1.json"
    report = json.loads(path.read_text())
    report["presets"]["paper"]["best_baseline_score_mm"] = 12.345678
    path.write_text(json.dumps(report))
    changed = render.render_all(render.load_inputs(root))
    differ = {p for p in outputs if not render._same(p, outputs[p], changed[p])}
    assert {
        "README.md",
        "docs/results/index.md",
        "docs/results/best-baselines.md",
        "docs/figures/benchmark_v1.svg",
    } <= differ
    assert "12.35 mm" in changed["README.md"]


def test_the_robustness_page_renders_the_comparison_file(tmp_path, outputs):
    """Each policy of robustness_v2.json has its row with its mixture score, and a changed
    choice or score in the file changes the page."""
    import json

    page = outputs["docs/results/robustness-v2.md"]
    report = json.loads((ROOT / "irb140_agents" / "pretrained" / "robustness_v2.json").read_text())
    for row in report["results"]:
        assert f"| `{row['policy']}` |" in page
        assert f"| {row['mixture_score_mm']:.3f} |" in page
    assert f"Chosen: `{report['chosen']}`." in page
    root = _copy_inputs(tmp_path)
    path = root / "irb140_agents" / "pretrained" / "robustness_v2.json"
    report["results"][1]["mixture_score_mm"] = 9.87654
    report["chosen"] = "some-candidate"
    path.write_text(json.dumps(report))
    changed = render.render_all(render.load_inputs(root))["docs/results/robustness-v2.md"]
    assert "| 9.877 |" in changed and "Chosen: `some-candidate`." in changed


def test_the_planners_table_is_rendered_from_its_json(tmp_path, outputs):
    """docs/planning.md's planners table comes from results/planning/planners.json: each
    row's lap, and a changed lap in the file changes the page."""
    import json

    page = outputs["docs/planning.md"]
    data = json.loads((ROOT / "results" / "planning" / "planners.json").read_text())
    for row in data["rows"].values():
        assert f"{row['period_s']:.4f}" in page
    root = _copy_inputs(tmp_path)
    data["rows"]["bezier"]["period_s"] = 0.987654
    (root / "results" / "planning" / "planners.json").write_text(json.dumps(data))
    changed = render.render_all(render.load_inputs(root))["docs/planning.md"]
    assert "| 0.9877 |" in changed and "below the bound is 0.988 s" in changed


def test_the_paper_study_table_is_rendered_from_its_json(tmp_path, outputs):
    """docs/control.md's table of the paper's study comes from results/paper/results.json:
    a changed convergence time in the file changes the page."""
    import json

    page = outputs["docs/control.md"]
    data = json.loads((ROOT / "results" / "paper" / "results.json").read_text())
    assert f"{data['initial-error/orbital']['convergence_time_s']:.3f} s" in page
    root = _copy_inputs(tmp_path)
    data["initial-error/orbital"]["convergence_time_s"] = 1.23456
    (root / "results" / "paper" / "results.json").write_text(json.dumps(data))
    changed = render.render_all(render.load_inputs(root))["docs/control.md"]
    assert "1.235 s" in changed


def test_the_integrator_study_is_rendered_from_its_json(tmp_path, outputs):
    """docs/physics.md's integrator tables come from results/physics/integrator.json:
    every setting has its verdict row, and a changed figure or verdict changes the page."""
    import json

    page = outputs["docs/physics.md"]
    data = json.loads((ROOT / "results" / "physics" / "integrator.json").read_text())
    for setting in data["settings"]:
        assert f"| {setting['setting']} | {setting['energy_drift_j']['rigid']:.2e} |" in page
    root = _copy_inputs(tmp_path)
    data["settings"][1]["scenarios"][0]["path_error_rms_mm"] = 9.87654
    data["settings"][1]["fails"] = []
    data["cheapest_passing"] = data["settings"][1]["setting"]
    (root / "results" / "physics" / "integrator.json").write_text(json.dumps(data))
    changed = render.render_all(render.load_inputs(root))["docs/physics.md"]
    first = data["settings"][1]
    assert f"| {first['setting']} | rigid | nominal | 9.8765 |" in changed
    assert f"Cheapest passing setting: **{first['setting']}**." in changed


@pytest.mark.parametrize("version", [1, 2])
def test_the_zero_action_tables_are_rendered_from_their_json(tmp_path, outputs, version):
    """docs/benchmark.md's zero-action table of each version comes from
    results/benchmark/zero_action_v<N>.json: every preset's row, and a changed figure in
    the file changes the page."""
    import json

    page = outputs["docs/benchmark.md"]
    path = Path("results") / "benchmark" / f"zero_action_v{version}.json"
    data = json.loads((ROOT / path).read_text())
    assert f"**`{data['env_id']}`**" in page
    for preset, row in data["presets"].items():
        assert f"| `{preset}` | {row['termination_rate']:.0%} " in page
    root = _copy_inputs(tmp_path)
    preset = next(iter(data["presets"]))
    data["presets"][preset]["path_error_rms_mm_mean"] = 98.765
    (root / path).write_text(json.dumps(data))
    changed = render.render_all(render.load_inputs(root))["docs/benchmark.md"]
    assert f"| `{preset}` | " in changed and "| 98.8 ± " in changed


def test_an_agent_that_misses_the_bar_has_its_page_and_verdict(tmp_path, outputs):
    """Each report under results/agents_v2/candidates/ gets its section on
    docs/results/candidates-v2.md, with the presets where it misses the bar; a report
    that holds the bar everywhere reads so."""
    import json

    page = outputs["docs/results/candidates-v2.md"]
    path = Path("results") / "agents_v2" / "candidates" / "gains-v2.json"
    report = json.loads((ROOT / path).read_text())
    assert "## `gains-v2`" in page
    missed = [p for p, row in report["presets"].items() if not row["bar"]["holds"]]
    assert f"Misses the bar on {', '.join(f'`{p}`' for p in missed)}" in page
    root = _copy_inputs(tmp_path)
    for row in report["presets"].values():
        row["bar"]["holds"] = True
    (root / path).write_text(json.dumps(report))
    changed = render.render_all(render.load_inputs(root))["docs/results/candidates-v2.md"]
    assert "Meets the bar on every preset." in changed


def test_recipe_validations_and_the_gain_headroom_are_rendered(tmp_path, outputs):
    """docs/results/candidates-v2.md renders results/agents_v2/gain_headroom.json (a row a
    preset) and every results/agents_v2/validation/*.json (a row a trial, its ratios)."""
    import json

    page = outputs["docs/results/candidates-v2.md"]
    headroom = json.loads((ROOT / "results" / "agents_v2" / "gain_headroom.json").read_text())
    for preset, entry in headroom["presets"].items():
        assert f"| `{preset}` | {entry['base_score_mm']:.3f} |" in page
        assert f"{entry['oracle_score_mm']:.3f} ({entry['oracle_ratio']:.3f})" in page
    root = _copy_inputs(tmp_path)
    baseline = {"policy": "spong", "tuned_on": "paper", "score_mm": 1.0}
    trial = {
        "seed": 700,
        "trial": "c0_seed700",
        "periodic_score_mm": 2.0,
        "wall_time_s": 1.0,
        "presets": {"paper": {"score_mm": 0.6789, "ratio": 0.6789}},
    }
    report = {
        "env_id": "IRB140/CircleTracking-v2", "seeds": [20000, 20029], "episodes": 30,
        "laps": 3, "score_rule": "", "baselines": {"paper": baseline},
        "benchmark": "irb140_agents/pretrained/benchmark_v2.json", "provenance": {},
        "recipes": [{"sweep": "sweep_x", "config": "c0", "description": "Some recipe.",
                     "train_config": "", "params": {"env_kwargs.gain_range": [0.25, 1.25]},
                     "periodic_iqm_mm": 2.0, "periodic_ci95_mm": [1.9, 2.1],
                     "trials": [trial]},
                    {"sweep": "sweep_longer", "config": "c0", "description": "Longer.",
                     "train_config": "", "train_config_file": "ppo_x.yaml", "params": {},
                     "timesteps": 8_000_000, "train_config_timesteps": 4_000_000,
                     "periodic_iqm_mm": 2.0, "periodic_ci95_mm": [1.9, 2.1],
                     "trials": [trial]}],
    }  # fmt: skip
    (root / "results" / "agents_v2" / "validation").mkdir(exist_ok=True)
    (root / "results" / "agents_v2" / "validation" / "made-up.json").write_text(json.dumps(report))
    changed = render.render_all(render.load_inputs(root))["docs/results/candidates-v2.md"]
    assert "## Recipes compared on validation robots: `made-up`" in changed
    assert (
        "| `sweep_x` | c0 | `gain_range` [0.25, 1.25] | 2.000 [1.900, 2.100] | 700 | 0.679 |"
        in changed
    )
    assert "- `sweep_x`: Some recipe." in changed
    # a sweep that trains longer than its config says so (its own budget, not the config's)
    assert "| `sweep_longer` | c0 | `ppo_x.yaml`: `timesteps` 8 000 000 |" in changed


def test_the_controllers_table_is_rendered_from_its_json(tmp_path, outputs):
    """docs/control.md's table of the analytic controllers on the v1 plant comes from
    results/control/baseline_controllers.json: every controller's row, and a changed
    figure changes the page."""
    import json

    page = outputs["docs/control.md"]
    path = Path("results") / "control" / "baseline_controllers.json"
    data = json.loads((ROOT / path).read_text())
    for row in data["rows"]:
        assert f"| {row['path_error_rms_mm_mean']:.1f} mm |" in page
    root = _copy_inputs(tmp_path)
    data["rows"][-1]["path_error_rms_mm_mean"] = 87.654
    (root / path).write_text(json.dumps(data))
    changed = render.render_all(render.load_inputs(root))["docs/control.md"]
    assert "| 87.7 mm |" in changed


def test_the_agent_studies_are_rendered_from_their_json(tmp_path, outputs):
    """docs/training.md's `--explain` and history-ablation tables come from
    results/agents/: a row per explanation file and per ablated agent and preset, and a
    changed figure changes the page."""
    import json

    page = outputs["docs/training.md"]
    folder = ROOT / "results" / "agents"
    explanations = sorted(folder.glob("explain_*.json"))
    assert explanations
    for path in explanations:
        report = json.loads(path.read_text())
        assert f"`results/agents/{path.name}`" in page
        assert f"r = {report['largest_correlation']['r']:+.2f}" in page
    ablation = json.loads((folder / "history_ablation.json").read_text())
    for row in ablation["rows"]:
        mm = row["history_removed"]["path_error_rms_mm_mean"]
        assert f"| `{row['agent']}` |" in page and f"| {mm:.2f} (" in page
    root = _copy_inputs(tmp_path)
    ablation["rows"][0]["history_removed"]["path_error_rms_mm_mean"] = 76.543
    (root / "results" / "agents" / "history_ablation.json").write_text(json.dumps(ablation))
    changed = render.render_all(render.load_inputs(root))["docs/training.md"]
    assert "| 76.54 (" in changed


def test_the_flexible_plant_checks_are_rendered_from_their_json(tmp_path, outputs):
    """docs/control.md's checks of the flexible plant come from
    results/control/flexible_plant.json: a row per link-3 case, and a changed figure
    changes the page."""
    import json

    page = outputs["docs/control.md"]
    path = Path("results") / "control" / "flexible_plant.json"
    data = json.loads((ROOT / path).read_text())
    for case in data["checks"]["link3_scenarios"]:
        assert f"peak motor speed / limit {case['drive_speed_ratio_max']:.4f}" in page
    root = _copy_inputs(tmp_path)
    data["checks"]["stiff_gears"]["path_error_max_diff_mm"] = 0.98765
    (root / path).write_text(json.dumps(data))
    changed = render.render_all(render.load_inputs(root))["docs/control.md"]
    assert "largest path-error difference 0.9877 mm" in changed


def test_the_speed_table_is_rendered_from_its_json(tmp_path, outputs):
    """docs/benchmark.md's speed table comes from results/speed/benchmark_env.json: each
    version's single env and its ratio to its own physics, and a changed rate changes
    the page."""
    import json

    page = outputs["docs/benchmark.md"]
    path = Path("results") / "speed" / "benchmark_env.json"
    data = json.loads((ROOT / path).read_text())
    rates = data["robot_steps_per_s"]
    for version in ("v0", "v1", "v2"):
        single = rates[f"{version} single env"] / rates[f"{version} our physics of 1 plants"]
        assert f", **{single:.2f}**" in page
    root = _copy_inputs(tmp_path)
    data["robot_steps_per_s"]["v2 single env"] = 1234567.0
    (root / path).write_text(json.dumps(data))
    changed = render.render_all(render.load_inputs(root))["docs/benchmark.md"]
    assert "1 234 567 (" in changed


def test_check_mode_names_a_stale_page(tmp_path, capsys):
    root = _copy_inputs(tmp_path)
    for path, text in render.render_all(render.load_inputs(root)).items():
        (root / path).parent.mkdir(parents=True, exist_ok=True)
        (root / path).write_text(text)
    assert render.main(["--check", "--root", str(root)]) == 0
    page = root / "docs" / "results" / "v0.md"
    page.write_text(page.read_text() + "typed by hand\n")
    assert render.main(["--check", "--root", str(root)]) == 1
    assert "docs/results/v0.md" in capsys.readouterr().err


# --------------------------------------------------------------------------- the site
def test_generated_pages_come_from_the_code():
    docs = _module("irb140_docs", ROOT / "docs" / "_ext" / "irb140_docs.py")
    envs = docs.envs_page()
    for version in (0, 1, 2):
        assert f"## `IRB140/CircleTracking-v{version}`" in envs
    assert envs.count("### Version History") == 3
    cli = docs.cli_page()
    for command in ("info", "plan", "simulate", "train", "evaluate", "demo", "sweep"):
        assert f"## `irb140 {command}`" in cli


def test_a_generated_page_of_an_earlier_build_is_removed(tmp_path):
    """A page the generator no longer writes (the API page of a renamed package) would be
    an orphan document, an error under -W: generating removes it."""
    docs = _module("irb140_docs", ROOT / "docs" / "_ext" / "irb140_docs.py")
    stale = tmp_path / "api" / "agents.md"
    stale.parent.mkdir(parents=True)
    stale.write_text("# agents\n")
    written = docs.generate(tmp_path)
    assert not stale.exists()
    assert sorted(tmp_path.rglob("*.md")) == sorted(written)


def test_every_site_page_is_in_the_navigation():
    index = (ROOT / "docs" / "index.md").read_text()
    pages = [
        p.relative_to(ROOT / "docs").with_suffix("").as_posix()
        for p in (ROOT / "docs").rglob("*.md")
        if "_build" not in p.parts and "_generated" not in p.parts
    ]
    missing = [p for p in pages if p != "index" and f"\n{p}\n" not in index]
    assert not missing, missing
