"""docs/bar.md's tables are rendered from the shipped tuned file and benchmark report:
re-rendering the committed page changes nothing, and a changed report changes it."""

from __future__ import annotations

import copy
from pathlib import Path

from irb140_agents.reports.bar_tables import inputs, render

PAGE = Path(__file__).resolve().parents[1] / "docs" / "bar.md"


def test_the_committed_page_is_what_the_shipped_files_render():
    tuned, benchmark, feasibility = inputs()
    page = PAGE.read_text()
    rerender = "run: python -m irb140_agents.reports.bar_tables"
    assert render(page, tuned, benchmark, feasibility) == page, rerender


def test_a_changed_tuning_changes_the_page():
    tuned, benchmark, feasibility = inputs()
    changed = copy.deepcopy(tuned)
    preset = next(iter(changed["presets"]))
    entry = next(iter(changed["presets"][preset].values()))
    entry["training"]["objective_mm_mean"] += 1.0
    page = PAGE.read_text()
    assert render(page, changed, benchmark, feasibility) != page


def test_a_changed_benchmark_changes_the_page():
    tuned, benchmark, feasibility = inputs()
    assert benchmark is not None, "irb140_agents/pretrained/benchmark_v1.json is shipped"
    changed = copy.deepcopy(benchmark)
    entry = next(iter(changed["presets"].values()))
    entry["policies"][0]["score_mm_mean"] += 1.0
    page = PAGE.read_text()
    assert render(page, tuned, changed, feasibility) != page
