"""irb140_agents.baselines.tuning_table: the table of tunings waits for the results a warm start
reads, and gives the same tuned entries one after another in this process as side by side as
Ray tasks (the sweep engine's connection)."""

from __future__ import annotations

import pytest

from irb140_agents.baselines.tuned_store import load_tuned
from irb140_agents.baselines.tuning_table import (
    TuningJob,
    TuningSettings,
    dependencies,
    run_table,
    warm_start,
)

V2 = "IRB140/CircleTracking-v2"
TABLE = ["best-fixed-gains", "pid", "spong", "spong-adaptive", "oracle"]


def test_a_job_waits_for_what_its_warm_start_reads():
    assert dependencies("spong-adaptive", TABLE) == ("spong",)
    assert dependencies("pid", TABLE) == ("best-fixed-gains",)
    assert dependencies("adaptive", TABLE) == ("best-fixed-gains",)
    assert dependencies("spong", TABLE) == dependencies("oracle", TABLE) == ()
    assert dependencies("best-fixed-gains", TABLE) == ()
    # only on what the table holds: alone, spong-adaptive starts from the tuned file
    assert dependencies("spong-adaptive", ["spong-adaptive"]) == ()


def _tiny() -> TuningSettings:
    # 2 candidates of 1 robot x 1 lap: seconds, and enough to carry a warm start
    return TuningSettings(env_id=V2, trials=2, robots=1, laps=1)


def _run(out, parallel: int) -> dict:
    stored = []

    def on_result(job, result):
        from irb140_agents.baselines.tuned_store import store_result

        store_result(out, result)
        stored.append(str(job))
        return True

    jobs = [TuningJob("paper", "spong-adaptive"), TuningJob("paper", "spong")]
    failures = run_table(jobs, _tiny(), out, on_result=on_result, parallel=parallel, log=None)
    assert failures == {}
    assert stored == ["spong on paper", "spong-adaptive on paper"]  # the awaited one first
    return load_tuned(out)["presets"]["paper"]


def _comparable(entry: dict) -> dict:
    """An entry without what differs between runs (wall time, machine, provenance)."""
    search = {
        k: v
        for k, v in entry["search"].items()
        if k not in ("wall_time_s", "seconds_per_trial", "cpu_count")
    }
    return {
        **{k: v for k, v in entry.items() if k not in ("search", "provenance")},
        "search": search,
    }


@pytest.mark.slow
def test_ray_tasks_give_the_entries_of_the_in_process_loop(tmp_path):
    here = _run(tmp_path / "here.yaml", parallel=1)
    ray = _run(tmp_path / "ray.yaml", parallel=2)
    assert "tuned spong values" in ray["spong-adaptive"]["search"]["start"]
    assert here["spong-adaptive"]["search"]["start"] == ray["spong-adaptive"]["search"]["start"]
    for name in ("spong", "spong-adaptive"):
        assert _comparable(ray[name]) == _comparable(here[name])


def test_the_warm_start_is_read_when_the_job_starts(tmp_path):
    out = tmp_path / "tuned.yaml"
    job = TuningJob("paper", "spong-adaptive")
    assert warm_start(job, out).values is None  # nothing tuned yet
    _run(out, parallel=1)
    warm = warm_start(job, out)
    spong = load_tuned(out)["presets"]["paper"]["spong"]["values"]
    assert warm.values == spong and warm.source == "spong"
