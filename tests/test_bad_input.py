"""Bad input (issue 14, items 3-4): the CLI answers with one line on stderr and exit code 2
before doing any work; the env API raises ValueError naming the argument at construction."""

import os
import subprocess
import sys
from pathlib import Path

import gymnasium as gym
import numpy as np
import pytest
from cli_helpers import run_cli

import irb140_env.commands.simulate
from irb140_env.argtypes import output_dir, output_file
from irb140_env.cli import main
from irb140_env.envs import CircleTrackingEnv
from irb140_env.envs.randomization import Randomization, make_randomization


@pytest.fixture
def scratch(tmp_path, monkeypatch):
    """A working folder with a file `a_file` and a folder `a_dir`."""
    (tmp_path / "a_file").write_text("x")
    (tmp_path / "a_dir").mkdir()
    monkeypatch.chdir(tmp_path)
    return tmp_path


@pytest.fixture
def no_work(monkeypatch):
    """Fails the test if a subcommand starts its work."""

    def forbidden(*args, **kwargs):
        raise AssertionError("the work started")

    import irb140_agents.evaluation.demo
    import irb140_agents.evaluation.evaluate
    import irb140_env.commands.plan

    monkeypatch.setattr(irb140_env.commands.simulate, "make_reference", forbidden)
    monkeypatch.setattr(irb140_env.commands.simulate, "run_experiment", forbidden)
    monkeypatch.setattr(irb140_env.commands.plan, "plan", forbidden)
    monkeypatch.setattr(irb140_agents.evaluation.evaluate, "run_evaluation", forbidden)
    monkeypatch.setattr(irb140_agents.evaluation.demo, "run_demo", forbidden)


# ------------------------------------------------------------------- output paths
@pytest.mark.parametrize(
    ("argv", "words"),
    [
        (["plan", "--plot", "a_file"], "--plot: expected a folder, got 'a_file' (an existing"),
        (["plan", "--plot", "a_file/figs"], "cannot create 'a_file/figs': 'a_file' is not a"),
        (["plan", "--plot", ""], "--plot: expected a folder, got an empty path"),
        (["simulate", "--plot", "a_file"], "--plot: expected a folder"),
        (["simulate", "--plot", "a_file/x/y"], "'a_file' is not a folder"),
        (["evaluate", "--policy", "orbital", "--json", "a_dir"], "--json: expected a file, got"),
        (["evaluate", "--policy", "orbital", "--json", "a_file/r.json"], "'a_file' is not a"),
        (["evaluate", "--policy", "orbital", "--plot", "a_file"], "--plot: expected a folder"),
        (["demo", "--out", "a_file"], "--out: expected a folder, got 'a_file'"),
        (["demo", "--out", "a_file/sub"], "cannot create 'a_file/sub'"),
        (["plan", "--plot", "x" * 300], "--plot: bad path"),
    ],
)
def test_output_paths_are_checked_before_any_work(scratch, no_work, capsys, argv, words):
    assert words in run_cli(argv, capsys)


def test_output_path_checks_create_nothing(scratch):
    assert output_dir("new/deeper") == "new/deeper"
    assert output_file("other/report.json") == "other/report.json"
    assert sorted(p.name for p in scratch.iterdir()) == ["a_dir", "a_file"]


@pytest.mark.skipif(os.geteuid() == 0, reason="root may write anywhere")
def test_a_read_only_folder_is_refused(scratch, capsys):
    locked = scratch / "locked"
    locked.mkdir(mode=0o500)
    line = run_cli(["simulate", "--plot", "locked/figs"], capsys)
    assert "cannot write into 'locked' (permission denied)" in line


# ---------------------------------------------------------- bounds and units
@pytest.mark.parametrize(
    ("argv", "words"),
    [
        (["simulate", "--laps", "0.5"], "--laps: expected a number of laps in [1, 1000]"),
        (["simulate", "--laps", "1e9"], "--laps: expected a number of laps in [1, 1000]"),
        (["simulate", "--variation", "150"], "--variation: expected a percentage in (-100, 100)"),
        (["simulate", "--variation", "-100"], "got '-100'"),
        (["simulate", "--physics-step", "0.002"], "--physics-step: expected a step in (0, 0.001]"),
        (["simulate", "--control-period", "0.0045"], "--control-period 0.0045 s must be a whole"),
        (["simulate", "--kp", "1", "2"], "--kp takes 1 or 3 values, got 2"),
        (["plan", "--payload", "1000"], "--payload: expected a payload in [0, 100] kg"),
        (["plan", "--payload", "-1"], "--payload: expected a payload in [0, 100] kg"),
        (["info", "--payload", "1e300"], "--payload: expected a payload in [0, 100] kg"),
        (["plan", "--radius", "0.001"], "--radius: expected a radius in [0.005, 1] m"),
        (["evaluate", "--policy", "orbital", "--laps", "5000"], "laps in [1, 1000]"),
        (["evaluate", "--policy", "orbital", "--episodes", "20000"], "episodes in [1, 10000]"),
        (
            ["evaluate", "--policy", "orbital", "--episodes", "5000", "--laps", "3"],
            "--episodes 5000 x --laps 3 = 15000 laps per policy; at most 10000",
        ),
        (["demo", "--episodes", "4000"], "--episodes 4000 x --laps 3 = 12000 laps per policy"),
    ],
)
def test_bounds_refuse_before_any_work(scratch, no_work, capsys, argv, words):
    assert words in run_cli(argv, capsys)


@pytest.mark.parametrize(
    ("argv", "words"),
    [
        # 1000 laps at 1 ms control: 850 000 logged steps (~250 MB).
        (["--laps", "1000", "--control-period", "0.001"], "at most 250,000"),
        # 3 laps at a 1 ns physics step: 2.6e9 physics steps (hours).
        (["--laps", "3", "--physics-step", "1e-9"], "at most 1,000,000"),
    ],
)
def test_simulate_refuses_runs_that_exhaust_memory_or_time(capsys, monkeypatch, argv, words):
    def forbidden(*args, **kwargs):
        raise AssertionError("the run started")

    monkeypatch.setattr(irb140_env.commands.simulate, "run_experiment", forbidden)
    line = run_cli(["simulate", *argv], capsys)
    assert words in line and line.startswith("irb140 simulate: error: --laps")


def test_a_payload_the_planner_cannot_drive_is_explained(capsys):
    line = run_cli(["plan", "--payload", "30"], capsys)
    assert "no periodic profile" in line
    assert "gravity alone needs 141 N m on axis 3, 130% of the 0.9 x 120 N m" in line


# ----------------------------------------------------- main: expected failures
@pytest.mark.parametrize(
    ("error", "words"),
    [
        (PermissionError(13, "Permission denied", "figs/x.png"), "Permission denied: 'figs/x.png'"),
        (
            RuntimeError("toppra failed to parameterise the path"),
            "toppra failed to parameterise the path",
        ),
        (ValueError("first line\nsecond line"), "first line second line"),
        (MemoryError(), "out of memory (ask for fewer laps, episodes or steps)"),
    ],
)
def test_main_turns_expected_failures_into_one_line(capsys, monkeypatch, error, words):
    def fail(*args, **kwargs):
        raise error

    monkeypatch.setattr(irb140_env.commands.simulate, "make_reference", fail)
    line = run_cli(["simulate"], capsys)
    assert line == f"irb140 simulate: error: {words}"


def test_ctrl_c_is_one_line_and_exit_130(capsys, monkeypatch):
    def interrupt(*args, **kwargs):
        raise KeyboardInterrupt

    monkeypatch.setattr(irb140_env.commands.simulate, "make_reference", interrupt)
    assert main(["simulate"]) == 130
    assert capsys.readouterr().err == "irb140 simulate: interrupted\n"


def test_a_closed_pipe_is_no_traceback():
    # `irb140 info | head -1`: the reader leaves early.
    script = (
        "import subprocess, sys\n"
        "p = subprocess.Popen([sys.executable, '-m', 'irb140_env.cli', 'info'],"
        " stdout=subprocess.PIPE, stderr=subprocess.PIPE)\n"
        "p.stdout.readline(); p.stdout.close()\n"
        "print(p.wait(timeout=60)); sys.stderr.write(p.stderr.read().decode())\n"
    )
    result = subprocess.run([sys.executable, "-c", script], capture_output=True, text=True)
    assert "Traceback" not in result.stderr, result.stderr


@pytest.mark.parametrize("spec", ["corrupt.zip", "notes.txt", "empty_dir"])
def test_a_failed_model_load_is_one_line(scratch, capsys, spec):
    (scratch / "corrupt.zip").write_bytes(b"PK\x03\x04 not a zip")
    (scratch / "notes.txt").write_text("not a model")
    (scratch / "empty_dir").mkdir()
    line = run_cli(["evaluate", "--policy", spec, "--episodes", "1"], capsys)
    assert line.startswith(f"irb140 evaluate: error: {spec}")


# ============================================================== env API (item 4)
@pytest.mark.parametrize(
    ("kwargs", "name"),
    [
        ({"kp": "250"}, "kp"),
        ({"kp": None}, "kp"),
        ({"kp": 10**400}, "kp"),
        ({"kd": [50.0]}, "kd"),
        ({"kd": complex(50, 1)}, "kd"),
        ({"laps": 1e400}, "laps"),
        ({"laps": "3"}, "laps"),
        ({"laps": None}, "laps"),
        ({"laps": 2.5}, "laps"),
        ({"laps": True}, "laps"),
        ({"init_error_rad": "0.01"}, "init_error_rad"),
        ({"gain_range": None}, "gain_range"),
        ({"gain_range": 0.5}, "gain_range"),
        ({"residual_fraction": "0.2"}, "residual_fraction"),
        ({"path_error_scale_mm": 0}, "path_error_scale_mm"),
        ({"path_error_limit_mm": "100"}, "path_error_limit_mm"),
        ({"effort_weight": np.array([0.01])}, "effort_weight"),
        ({"gain_change_weight": float("nan")}, "gain_change_weight"),
        ({"control_period_s": "0.004"}, "control_period_s"),
        ({"control_period_s": 10.0}, "control_period_s"),
        ({"width": "480"}, "width"),
        ({"height": 0}, "height"),
        ({"width": 10**6}, "width"),
        ({"base_controller": ["orbital"]}, "base_controller"),
        ({"action_mode": None}, "action_mode"),
        ({"init": 1}, "init"),
        ({"planner": b"topp"}, "planner"),
        ({"render_mode": "video"}, "render_mode"),
        ({"randomization": 3}, "randomization"),
        ({"randomization": ["paper"]}, "randomization"),
        ({"camera_id": "0"}, "camera_id"),
        ({"camera_name": 5}, "camera_name"),
        ({"default_camera_config": [("distance", 2.0)]}, "default_camera_config"),
        ({"render_shadows": "yes"}, "render_shadows"),
        ({"plant": "elastic"}, "plant"),
        ({"speed_limits": "on"}, "speed_limits"),
        ({"delay_steps": 3}, "delay_steps"),
        ({"delay_steps": "1"}, "delay_steps"),
    ],
)
def test_env_argument_of_a_wrong_type_or_value_names_it(kwargs, name):
    with pytest.raises(ValueError, match=name):
        CircleTrackingEnv(**kwargs)


@pytest.mark.parametrize(
    ("ranges", "name"),
    [
        ({"payload_kg": "ab"}, "payload_kg"),
        ({"payload_kg": (0, "6")}, "payload_kg"),
        ({"payload_kg": (0, 10**400)}, "payload_kg"),
        ({"coulomb_scale": None}, "coulomb_scale"),
        ({"coulomb_scale": (1.5, 0.5)}, "coulomb_scale"),
        ({"link_mass_scale": "0.9"}, "link_mass_scale"),
        ({"link_mass_scale": [(0.9, 1.1)] * 2}, "link_mass_scale"),
        ({"link_com_scale": [[0.9, "x"]] * 3}, "link_com_scale"),
        ({"encoder_noise_rad": (0, float("inf"))}, "encoder_noise_rad"),
        ({"delay_probability": "half"}, "delay_probability"),
        ({"delay_probability": 2}, "delay_probability"),
        ({"velocity_filter_hz": -1.0}, "velocity_filter_hz"),
        ({"velocity_filter_hz": "200"}, "velocity_filter_hz"),
        ({"bogus": 1, 2: 3}, "unknown randomization key"),
    ],
)
def test_randomization_value_of_a_wrong_type_names_it(ranges, name):
    with pytest.raises(ValueError, match=name):
        make_randomization(ranges)
    with pytest.raises(ValueError, match=name):  # at construction, not at reset
        CircleTrackingEnv(randomization=ranges)


def test_randomization_takes_lists_from_yaml_and_one_range_for_all_links():
    randomization = make_randomization(
        {"link_mass_scale": [0.9, 1.1], "payload_kg": [0, 2], "velocity_filter_hz": 200}
    )
    assert randomization.link_mass_scale == ((0.9, 1.1),) * 3
    assert randomization.payload_kg == (0.0, 2.0)
    assert randomization == Randomization(
        link_mass_scale=((0.9, 1.1),) * 3, payload_kg=(0.0, 2.0), velocity_filter_hz=200.0
    )


@pytest.mark.parametrize(
    ("kwargs", "words"),
    [
        ({"kp": 1e8, "gain_range": 4.0}, "kp \\* gain_range must be <= 1e\\+08"),
        ({"kp": 1.0, "kd": 1e300}, "kd \\* gain_range must be <= 1e\\+08"),
    ],
)
def test_largest_scheduled_gain_is_bounded(kwargs, words):
    with pytest.raises(ValueError, match=words):
        CircleTrackingEnv(**kwargs)


@pytest.fixture(scope="module")
def env():
    environment = CircleTrackingEnv(randomization="none")
    environment.reset(seed=0)
    yield environment
    environment.close()


@pytest.mark.parametrize(
    "action",
    [
        np.zeros(6, complex),
        ["0.1"] * 6,
        "000000",
        np.array([None] * 6),
        None,
        [0.0, 0.0, 0.0, 0.0, 0.0, [0.0]],
        np.zeros(5),
        np.zeros((1, 6)),
        {"kp": 1},
    ],
)
def test_a_non_real_or_misshapen_action_is_refused(env, action):
    with pytest.raises(ValueError, match="action must"):
        env.step(action)


def test_integer_float32_and_list_actions_are_taken_alike(env):
    """The same action as int64, float32, float64 or a list steps the same robot the same."""
    results = []
    for action in (np.zeros(6, np.int64), np.zeros(6, np.float32), np.zeros(6), [0] * 6):
        env.reset(seed=4)
        observation, reward, *_ = env.step(action)
        results.append((observation, reward))
    for observation, reward in results[1:]:
        np.testing.assert_array_equal(observation, results[0][0])
        assert reward == results[0][1]


def test_the_raw_env_refuses_a_step_before_reset():
    environment = CircleTrackingEnv(randomization="none")
    with pytest.raises(gym.error.ResetNeeded, match="reset"):
        environment.step(np.zeros(6, np.float32))
    environment.reset(seed=0)
    environment.step(np.zeros(6, np.float32))


def test_an_image_larger_than_the_offscreen_buffer_is_refused_at_construction():
    with pytest.raises(ValueError, match="width x height must fit the model's offscreen buffer"):
        CircleTrackingEnv(render_mode="rgb_array", width=1920, height=1080)


RENDER_WITHOUT_DISPLAY = """
import numpy as np
from irb140_env.envs import CircleTrackingEnv
env = CircleTrackingEnv(randomization="none", render_mode="rgb_array")
env.reset(seed=0)
try:
    env.render()
    print("RENDERED")
except RuntimeError as error:
    print("ERROR", error)
"""


def test_render_without_an_opengl_context_says_which_mujoco_gl_to_try():
    result = _python_without_a_display(RENDER_WITHOUT_DISPLAY)
    if "RENDERED" in result.stdout:
        pytest.skip("glfw rendered without a display here")
    assert result.stdout.startswith("ERROR"), result.stdout + result.stderr
    for backend in ("MUJOCO_GL=glfw", "egl", "osmesa", "glfw (a display)"):
        assert backend in result.stdout


RENDER_AGAIN_WITHOUT_DISPLAY = """
from irb140_env.envs import CircleTrackingEnv
errors = []
for _ in range(2):  # the same env twice, then another env
    env = CircleTrackingEnv(randomization="none", render_mode="rgb_array")
    env.reset(seed=0)
    for _ in range(2):
        try:
            env.render()
            print("RENDERED")
        except RuntimeError as error:
            errors.append(str(error))
    env.close()
print(len(errors), len(set(errors)))
"""


def test_render_after_a_failed_opengl_start_raises_again_instead_of_aborting():
    """Retrying GLFW after it failed aborts the interpreter (SIGABRT, exit 134); the
    failure is remembered and the same error raised at every later render()."""
    result = _python_without_a_display(RENDER_AGAIN_WITHOUT_DISPLAY)
    if "RENDERED" in result.stdout:
        pytest.skip("glfw rendered without a display here")
    assert result.returncode == 0, result.stdout + result.stderr
    assert result.stdout.split() == ["4", "1"]  # four refusals, one message


def _python_without_a_display(script: str) -> subprocess.CompletedProcess:
    """`script` in a fresh interpreter with MUJOCO_GL=glfw and no display."""
    environment = {k: v for k, v in os.environ.items() if k not in ("DISPLAY", "WAYLAND_DISPLAY")}
    environment["MUJOCO_GL"] = "glfw"  # needs a display; there is none
    return subprocess.run(
        [sys.executable, "-c", script],
        capture_output=True,
        text=True,
        env=environment,
        cwd=Path(__file__).resolve().parents[1],
        timeout=120,
    )
