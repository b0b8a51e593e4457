"""`irb140 demo`: by default the newest version whose bar and agents both ship (a table a
preset against its best tuned baseline, that version's shipped agents, orbital PD+), v0
still reachable, figures that name the env id and
preset with a legend that covers no axes, bad input and a missing extra in one line."""

import json
import subprocess
import sys

import pytest

from irb140_agents.baselines.analytic import TUNED_BASELINES
from irb140_agents.evaluation.demo import (
    DEMO_POLICIES,
    default_demo_env_id,
    demo_env_ids,
    preset_figure,
    shipped_best_baselines,
)
from irb140_agents.policies import PRETRAINED_DIR, pretrained_agents
from irb140_env.cli import main
from tests.cli_helpers import run_cli
from tests.shared import built_once

V1 = "IRB140/CircleTracking-v1"
DEFAULT = default_demo_env_id()  # v1 until v2's agents ship


@pytest.fixture(scope="module")
def default_demo(tmp_path_factory):
    """`irb140 demo --episodes 1` with the defaults, once per test run
    (`tests.shared.built_once`): (stdout, report, folder)."""
    import contextlib
    import io

    def build(folder):
        out = io.StringIO()
        with contextlib.redirect_stdout(out):
            code = main(["demo", "--episodes", "1", "--out", str(folder), "--no-progress"])
        assert code == 0
        (folder / "stdout.txt").write_text(out.getvalue())

    folder = built_once(tmp_path_factory, "demo", build)
    stdout = (folder / "stdout.txt").read_text()
    return stdout, json.loads((folder / "report.json").read_text()), folder


def test_demo_runs_its_version_on_paper_and_industrial_by_default(default_demo):
    out, report, folder = default_demo
    assert report["env_id"] == DEFAULT and DEFAULT in (V1, "IRB140/CircleTracking-v2")
    assert list(report["presets"]) == ["paper", "industrial"]
    assert report["planners"]["topp"]["period_s"] < report["planners"]["bezier"]["period_s"]
    agents = pretrained_agents(DEFAULT)
    assert agents  # the default version is one whose agents ship
    for preset, evaluation in report["presets"].items():
        assert evaluation["env_id"] == DEFAULT and evaluation["randomization"] == preset
        assert [e["policy"] for e in evaluation["policies"]] == ["orbital", *agents]
        assert f"randomization={preset!r}" in out
        assert (folder / f"evaluation_{preset}.png").is_file()
    for name in ("orbital", *(a.split(":")[1] for a in agents)):
        assert name in out
    assert len(list(folder.glob("fig*.png"))) >= 3


def test_each_preset_is_compared_with_its_best_tuned_baseline(default_demo):
    """The reference is the tuned baseline that the version's shipped benchmark ranks
    first on the preset's 50 evaluation robots (the demo's robots are the first of
    those), evaluated on the demo's robots beside the agents."""
    out, report, _ = default_demo
    best, benchmark = shipped_best_baselines(DEFAULT)
    shipped = json.loads((PRETRAINED_DIR / benchmark).read_text())["presets"]
    for preset, evaluation in report["presets"].items():
        reference = evaluation["reference"]
        assert reference["policy"] == best[preset] == shipped[preset]["best_baseline"]
        assert best[preset] in TUNED_BASELINES
        assert list(reference["candidates"]) == [best[preset]]
        assert f"the best tuned baseline of {preset!r}" in reference["rule"]
        assert benchmark in reference["rule"] and benchmark in out
        assert reference["entry"]["ratio_to_reference"] == 1.0
        for entry in evaluation["policies"]:
            ratio = entry["score_mm_mean"] / reference["score_mm_mean"]
            assert entry["ratio_to_reference"] == pytest.approx(ratio)
        assert f"{best[preset]} *" in out  # the reference's row in the preset's table
    assert "Score / the preset's reference" in out  # the summary over the presets


def test_figure_titles_name_env_and_preset_and_the_legend_covers_no_axes(default_demo):
    _, report, _ = default_demo
    evaluation = report["presets"]["industrial"]
    fig = preset_figure(evaluation, {}, None)  # traces are optional
    fig.canvas.draw()
    title = fig.get_suptitle()
    assert DEFAULT in title and "'industrial'" in title
    renderer = fig.canvas.get_renderer()
    (legend,) = fig.legends
    box = legend.get_window_extent(renderer)
    for ax in fig.axes:
        assert not box.overlaps(ax.get_window_extent(renderer)), ax.get_title()
    labels = [text.get_text() for text in legend.get_texts()]
    assert labels[0] == f"{evaluation['reference']['label']} (reference)"
    assert len(labels) == 1 + len(evaluation["policies"])


def test_v0_stays_reachable_with_its_policies_and_orbital_reference(tmp_path, capsys):
    argv = ["demo", "--env-id", "IRB140/CircleTracking-v0", "--episodes", "1"]
    assert main([*argv, "--out", str(tmp_path), "--no-progress"]) == 0
    report = json.loads((tmp_path / "report.json").read_text())
    assert report["env_id"] == "IRB140/CircleTracking-v0"
    (evaluation,) = report["presets"].values()
    assert evaluation["randomization"] == "paper"
    assert [e["policy"] for e in evaluation["policies"]] == list(DEMO_POLICIES)
    assert evaluation["reference"]["policy"] == "orbital"
    assert "pretrained:gains" not in report["skipped"]


def test_demo_env_ids_are_one_a_version():
    assert {"IRB140/CircleTracking-v0", V1} <= set(demo_env_ids())
    assert all(i.startswith("IRB140/CircleTracking-v") for i in demo_env_ids())


@pytest.fixture
def no_demo(monkeypatch):
    import irb140_agents.evaluation.demo

    def forbidden(*args, **kwargs):
        raise AssertionError("the work started")

    monkeypatch.setattr(irb140_agents.evaluation.demo, "run_demo", forbidden)


@pytest.mark.parametrize(
    ("argv", "words"),
    [
        (["--randomization", "foo"], f"unknown randomization 'foo' for {DEFAULT}"),
        (
            ["--env-id", "IRB140/CircleTracking-v0", "--randomization", "industrial"],
            "unknown randomization 'industrial' for IRB140/CircleTracking-v0; choose from "
            "['none', 'paper', 'wide']",
        ),
        (["--randomization", "paper", "--randomization", "none"], "unknown randomization 'none'"),
        (["--env-id", "IRB140/CircleTrackingGains-v1"], "the demo runs every policy of one"),
        (["--env-id", "nope"], "--env-id 'nope'"),
    ],
)
def test_bad_env_id_or_preset_is_one_line_before_any_work(argv, words, capsys, no_demo):
    line = run_cli(["demo", *argv], capsys)
    assert words in line, line


def test_every_preset_of_the_version_is_accepted(monkeypatch, capsys):
    import irb140_agents.evaluation.demo

    seen = {}
    monkeypatch.setattr(
        irb140_agents.evaluation.demo, "run_demo", lambda *a, **k: seen.update(args=a, kw=k)
    )
    presets = ["nominal", "paper", "wide", "industrial", "held-out"]
    argv = ["demo", *(x for p in presets for x in ("--randomization", p))]
    assert main(argv) == 0
    assert seen["args"][2] == presets and seen["kw"]["env_id"] == DEFAULT


def test_a_missing_extra_is_one_line_naming_it(tmp_path):
    """Without torch (the demo extra), `irb140 demo` says what to install, before any
    work."""
    code = (
        "import sys; sys.modules['torch'] = None\n"
        "from irb140_env.cli import main\n"
        f"sys.exit(main(['demo', '--episodes', '1', '--out', {str(tmp_path / 'd')!r}]))"
    )
    result = subprocess.run(
        [sys.executable, "-c", code], capture_output=True, text=True, timeout=120
    )
    assert result.returncode == 2, result.stderr
    lines = result.stderr.strip().splitlines()
    assert lines == [
        "irb140 demo: error: the 'demo' extra is not installed (no module named 'torch'): "
        'pip install torch==2.13.0 && pip install "irb140-env[demo]"'
    ], result.stderr
    assert not (tmp_path / "d").exists()


def test_the_shipped_benchmark_names_each_presets_reference():
    """v2's demo references come from benchmark_v2.json (every benchmark preset, each a
    tuned baseline); v0 ships no benchmark, so its demo keeps evaluate's own reference."""
    best, benchmark = shipped_best_baselines("IRB140/CircleTracking-v2")
    assert benchmark == "benchmark_v2.json"
    assert set(best) == {"paper", "wide", "industrial", "held-out"}
    assert set(best.values()) <= set(TUNED_BASELINES)
    assert shipped_best_baselines("IRB140/CircleTracking-v0") == ({}, None)
