"""Every report the tools write records where it came from (`irb140_agents.provenance`), and the
results pages say it: the commit of a clone (None from an installed copy), the machine."""

import importlib.util
import re
import shutil
import sys
from datetime import datetime
from pathlib import Path

from irb140_agents.provenance import provenance

ROOT = Path(__file__).resolve().parents[1]


def test_a_clone_records_its_commit_machine_and_time():
    record = provenance()
    assert re.fullmatch(r"[0-9a-f]{40}", record["commit"]), record
    assert isinstance(record["dirty"], bool)
    assert f"{__import__('os').cpu_count()} cores" in record["machine"]
    assert datetime.fromisoformat(record["created_utc"]).tzinfo is not None


def test_a_copy_outside_a_git_work_tree_records_no_commit(tmp_path):
    package = tmp_path / "installed" / "irb140_agents"
    package.mkdir(parents=True)
    shutil.copy(ROOT / "irb140_agents" / "provenance.py", package / "provenance.py")
    spec = importlib.util.spec_from_file_location("copied_provenance", package / "provenance.py")
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    record = module.provenance()
    assert record["commit"] is None and record["dirty"] is None
    assert record["machine"] and record["python"] == ".".join(map(str, sys.version_info[:3]))


def test_an_evaluation_report_carries_it_and_its_page_says_it():
    from irb140_agents.evaluation.evaluate import run_evaluation

    report, _ = run_evaluation(
        ["orbital"], 1, "paper", 100_000, laps=1, traces=0, progress=False, reference=None
    )
    assert report["provenance"]["commit"] == provenance()["commit"]

    render = sys.modules.get("render_results")
    if render is None:  # as tests/test_docs.py loads it (its dataclasses need the entry)
        path = ROOT / "scripts" / "render_results.py"
        spec = importlib.util.spec_from_file_location("render_results", path)
        render = sys.modules["render_results"] = importlib.util.module_from_spec(spec)
        spec.loader.exec_module(render)
    assert render._commit(report).startswith(f"`{report['provenance']['commit'][:12]}`")
    assert render._recorded_machine(report) == report["provenance"]["machine"]
    tuned = {"presets": {"paper": {"pid": {"provenance": report["provenance"]}}}}
    assert render._commit(tuned) == render._commit(report)  # found in a tuned file's entries
    assert render._commit({"env_id": "x"}) == render.NOT_RECORDED
