"""Bugs found in review (issue 14, item 5) and self-contained docs (item 6)."""

import json
import re
import subprocess
from pathlib import Path

import numpy as np
import pytest

from irb140_env.cli import main
from irb140_env.control import make_controller, make_reference
from irb140_env.envs import CircleTrackingEnv
from irb140_env.envs.randomization import Randomization
from irb140_env.experiments.runner import simulate
from irb140_env.experiments.scenarios import Experiment, run_experiment
from irb140_env.sim import loop as loop_module
from irb140_env.sim.loop import ClosedLoop, LoopConfig
from irb140_env.sim.measurement import MeasurementConfig

ROOT = Path(__file__).resolve().parents[1]


@pytest.fixture(scope="module")
def reference():
    return make_reference("topp")


# ------------------------------------------------------------------ runner truncation
def test_runner_keeps_the_finite_samples_before_a_non_finite_state(reference):
    loop = ClosedLoop(make_controller("orbital", reference, 0.004), reference.joint_path.path)
    real_step, calls = loop.step, []

    def step(kp, kd, residual_nm=None):
        calls.append(1)
        if len(calls) == 50:  # the integrator lost the state in step 50
            loop.data.qpos[:] = np.nan
            loop.stopped_reason = "non-finite state"
            return False
        return real_step(kp, kd, residual_nm)

    loop.step = step
    start = reference.at_time(0.0)
    result = simulate(loop, reference, start.q, start.qd, 1, 250.0, 50.0)
    # Samples 0..49 (the start and 49 good steps) stay; only the bad 50th goes.
    assert result.log.q.shape == (50, 3)
    assert result.log.torque_nm.shape == (49, 3)
    assert np.isfinite(result.log.q).all()
    assert result.stopped_reason == "non-finite state"


def test_runner_refuses_a_non_finite_start(reference):
    loop = ClosedLoop(make_controller("orbital", reference, 0.004), reference.joint_path.path)
    with pytest.raises(ValueError, match="q0 must be 3 finite numbers"):
        simulate(loop, reference, np.array([np.nan, 0, 0]), np.zeros(3), 1, 250.0, 50.0)


# ------------------------------------------------- zero action = `irb140 simulate --delay`
def test_zero_action_with_a_delay_equals_irb140_simulate_delay(capsys):
    """The README's promise, through the code `irb140 simulate --delay` runs: the nominal
    robot, a one-sample delay, the lap's start, 1 lap."""
    env = CircleTrackingEnv(randomization=Randomization(delay_probability=1.0), laps=1)
    _, info = env.reset(seed=0)
    assert info["sensors"].delay_steps == 1
    start = env.reference.at_time(0.0)  # simulate's "nominal" start, t = 0
    env.loop.reset(0, start.q, start.qd, 0.0)
    q, errors = [env.data.qpos.copy()], []
    for _ in range(env.max_steps):  # the raw env: the TimeLimit of its ids truncates
        _, _, terminated, _, step_info = env.step(np.zeros(6, np.float32))
        assert not terminated
        q.append(env.data.qpos.copy())
        errors.append(step_info["path_error_mm"])

    delayed = LoopConfig(measurement=MeasurementConfig(delay_steps=1))
    result = run_experiment(Experiment("orbital", "nominal", 1, loop=delayed), env.reference)
    np.testing.assert_allclose(np.array(q), result.log.q, rtol=0, atol=1e-12)

    assert main(["simulate", "--delay", "--laps", "1", "--json"]) == 0
    report = json.loads(capsys.readouterr().out)
    # The CLI plans its own (identical) reference: equal to rounding.
    assert report["path_error_max_run_mm"] == pytest.approx(max(errors), rel=1e-9, abs=1e-12)
    # The delay matters: without it the same run differs by far more than rounding.
    undelayed = run_experiment(Experiment("orbital", "nominal", 1), env.reference)
    assert np.abs(undelayed.log.q - result.log.q).max() > 1e-7


# ------------------------------------------------------------- docstrings match code
def test_env_docstring_gives_the_observation_size():
    env = CircleTrackingEnv(randomization="none")
    n = env.action_space.shape[0]
    assert env.observation_space.shape == (15 + n,)
    assert "(15 + n,)" in CircleTrackingEnv.__doc__
    assert "14 + n" not in CircleTrackingEnv.__doc__


def test_loop_docstring_gives_the_default_integrator():
    claimed = re.search(r"\((\w+) at dt <= 1 ms by default\)", loop_module.__doc__)
    assert claimed and claimed.group(1).lower() == LoopConfig().integrator == "rk4"


def test_config_docstring_gives_the_grid_search_seeds():
    import yaml

    import irb140_agents.training.config

    path = ROOT / "irb140_agents" / "configs" / "best_fixed_gains.yaml"
    stored = yaml.safe_load(path.read_text())
    seeds = stored["search"]["training_seeds"]
    assert seeds == list(range(len(seeds)))
    assert f"`reset(seed=i)`, i < {len(seeds)}" in " ".join(
        irb140_agents.training.config.__doc__.split()
    )


# ------------------------------------------------------------------ self-contained docs
def _tracked_files() -> list[Path]:
    listed = subprocess.run(
        ["git", "ls-files"], cwd=ROOT, capture_output=True, text=True, check=False
    )
    if listed.returncode != 0:  # not a git checkout (an sdist): every text file
        return [p for p in ROOT.rglob("*") if p.is_file() and ".venv" not in p.parts]
    return [ROOT / name for name in listed.stdout.splitlines()]


def test_nothing_cites_a_design_document_outside_the_project():
    outside = "DESIGN" + ".md"  # not spelled out here, so that this file passes too
    citing = []
    for path in _tracked_files():
        if path.suffix in (".py", ".md", ".yaml", ".yml", ".toml", ".txt") and path.is_file():
            if outside in path.read_text(errors="replace"):
                citing.append(str(path.relative_to(ROOT)))
    assert not citing, f"cite docs/facts.md or the README instead: {citing}"


def test_every_docs_facts_citation_names_a_section_of_it():
    facts = (ROOT / "docs" / "facts.md").read_text()
    headings = {line.lstrip("#").strip() for line in facts.splitlines() if line.startswith("#")}
    cited = []
    for path in _tracked_files():
        if path.suffix == ".py" and path.is_file():
            cited += re.findall(r'docs/facts\.md, "([^"]+)"', path.read_text())
    assert cited, "the code cites docs/facts.md by section"
    assert set(cited) <= headings, set(cited) - headings
    # The facts the tests check are written there, with their sources.
    for fact in ("0.8265 s", "(0, 0.4249, 0.5985) rad", "16.9793", "product specification"):
        assert fact in facts
