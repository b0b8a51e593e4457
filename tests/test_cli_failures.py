"""CLI failures (issue 25, item 8): Ctrl-C while the subcommands load, values that
overflow or conflict, and paths and files that would fail after the work: one line on
stderr, exit code 2 (130 for Ctrl-C), before any work."""

import zipfile

import numpy as np
import pytest
from cli_helpers import run_cli

import irb140_env.cli
import irb140_env.commands.simulate
from irb140_env.cli import main
from irb140_env.control import adaptive
from irb140_env.control.integral import IntegralOptions
from irb140_env.planning import planners


@pytest.fixture
def no_work(monkeypatch):
    def forbidden(*args, **kwargs):
        raise AssertionError("the work started")

    import irb140_agents.evaluation.evaluate
    import irb140_env.commands.plan

    monkeypatch.setattr(irb140_env.commands.simulate, "make_reference", forbidden)
    monkeypatch.setattr(irb140_env.commands.simulate, "run_experiment", forbidden)
    monkeypatch.setattr(irb140_env.commands.plan, "JointPath", forbidden)
    monkeypatch.setattr(irb140_agents.evaluation.evaluate, "run_evaluation", forbidden)


def test_ctrl_c_while_the_subcommands_load_is_one_line_and_exit_130(capsys, monkeypatch):
    # Loading the plugins (torch, SB3, Ray) takes seconds: a Ctrl-C then is no traceback.
    def interrupt():
        raise KeyboardInterrupt

    monkeypatch.setattr(irb140_env.cli, "_plugin_commands", interrupt)
    assert main(["train", "--config", "x.yaml"]) == 130
    assert capsys.readouterr().err == "irb140 train: interrupted\n"
    assert main([]) == 130
    assert capsys.readouterr().err == "irb140: interrupted\n"


@pytest.mark.parametrize(
    ("argv", "words"),
    [
        # a control period / 1e-320 s is inf steps: an OverflowError in round()
        (["simulate", "--physics-step", "1e-320"], "physics steps per --control-period"),
        (["simulate", "--delay", "--delay-samples", "0"], "--delay (one sample) conflicts"),
        (["simulate", "--delay", "--delay-samples", "2"], "with --delay-samples 2"),
        # bounded at parse time: no page of overflow warnings from the kinematics
        (["plan", "--radius", "1e308"], "--radius: expected a radius in [0.005, 1] m"),
        (["plan", "--center", "1e308", "0", "0"], "--center: expected a coordinate in [-2, 2]"),
    ],
)
def test_overflowing_conflicting_and_non_numeric_values_are_refused(no_work, capsys, argv, words):
    line = run_cli(argv, capsys)
    assert words in line, line


def test_a_payload_needs_torque_constraints(capsys):
    line = run_cli(["plan", "--constraints", "velocity", "--payload", "5"], capsys)
    assert "takes no torque limits, got payload_kg 5" in line
    with pytest.raises(ValueError, match="torque_margin 0.5"):
        planners.plan("topp", None, "velocity", torque_margin=0.5)


def test_a_bool_is_not_a_gain(capsys):
    # JSON true would be Ki = 1 (float(True) is 1.0); a string in a list was an unnamed
    # "could not convert string to float".
    options = '{"ki": true}'
    line = run_cli(["simulate", "--controller", "pid", "--controller-options", options], capsys)
    assert line == "irb140 simulate: error: ki must be one number or 3 (per joint), got True"
    tau_max = [250.0, 400.0, 120.0]
    for ki in ([1.0, True, 2.0], ["abc"], [[1, 2, 3]]):
        with pytest.raises(ValueError, match=r"ki must be one number or 3 \(per joint\)"):
            IntegralOptions.from_dict({"ki": ki}, tau_max)
    assert IntegralOptions.from_dict({"ki": [1, 2.5, 3]}, tau_max).ki.tolist() == [1, 2.5, 3]
    assert IntegralOptions.from_dict({"ki": np.float32(2)}, tau_max).ki.tolist() == [2, 2, 2]
    for gamma in ([True], ["abc"]):
        with pytest.raises(ValueError, match="gamma must be one number or 10"):
            adaptive._check_options({"gamma": gamma}, "adaptive")
    with pytest.raises(ValueError, match="mass_scale_range must be"):
        adaptive._check_options({"mass_scale_range": [True, 2]}, "adaptive")


def test_evaluate_plot_to_a_figure_file_needs_explain(tmp_path, monkeypatch, no_work, capsys):
    monkeypatch.chdir(tmp_path)
    line = run_cli(["evaluate", "--policy", "orbital", "--plot", "x.png"], capsys)
    assert "--plot: expected a folder, got 'x.png' (a figure file is for --explain" in line
    assert list(tmp_path.iterdir()) == []  # no folder named x.png


def test_a_json_that_is_a_broken_link_is_refused_before_the_work(
    tmp_path, monkeypatch, no_work, capsys
):
    monkeypatch.chdir(tmp_path)
    (tmp_path / "report.json").symlink_to(tmp_path / "gone" / "report.json")
    line = run_cli(["evaluate", "--policy", "orbital", "--json", "report.json"], capsys)
    assert "--json: cannot write 'report.json': a broken link" in line


def test_a_tuned_file_value_that_is_no_number_names_the_file_and_key(tmp_path, capsys):
    import yaml

    from irb140_agents.baselines.tuning import tuned_file_for

    data = yaml.safe_load(tuned_file_for("IRB140/CircleTracking-v1").read_text())
    data["presets"]["paper"]["best-fixed-gains"]["action"][0] = "abc"
    (tmp_path / "tuned.yaml").write_text(yaml.safe_dump(data))
    argv = [
        "evaluate",
        "--policy",
        "best-fixed-gains:paper",
        "--tuned",
        str(tmp_path / "tuned.yaml"),
    ]
    line = run_cli(argv, capsys)
    assert "tuned.yaml: presets.paper.best-fixed-gains: needs action, 6 gain exponents" in line
    assert "got ['abc'," in line


def test_an_agent_is_refused_under_an_id_of_another_action_mode(monkeypatch):
    import irb140_agents.evaluation.evaluate
    from irb140_agents.evaluation.evaluate import resolve_policies

    class GainsAgent:  # what load_trained returns, as far as resolve_policies looks
        env_id = "IRB140/CircleTracking-v1"
        env_kwargs = {"action_mode": "gains", "base_controller": "orbital"}

    monkeypatch.setattr(
        irb140_agents.evaluation.evaluate, "resolve_policy", lambda spec, *a: GainsAgent()
    )
    with pytest.raises(ValueError, match="acts in action_mode 'gains'.*takes 'residual'"):
        resolve_policies(["run/agent.zip"], "IRB140/CircleTrackingResidual-v1")
    for env_id in ("IRB140/CircleTrackingGains-v1", "IRB140/CircleTracking-v1"):
        assert resolve_policies(["run/agent.zip"], env_id)[0] == env_id


def test_best_model_is_loaded_with_the_statistics_saved_with_it(tmp_path):
    from irb140_agents.training.factory import _read_members

    with zipfile.ZipFile(tmp_path / "best_model.zip", "w") as archive:
        archive.writestr("data", "{}")  # an SB3 model zip, as far as the reader looks
    (tmp_path / "vecnormalize.pkl").write_bytes(b"final")
    (tmp_path / "config.yaml").write_text("algorithm: PPO\n")
    assert _read_members(tmp_path / "best_model.zip")["vecnormalize.pkl"] == b"final"
    (tmp_path / "best_vecnormalize.pkl").write_bytes(b"best")
    assert _read_members(tmp_path / "best_model.zip")["vecnormalize.pkl"] == b"best"
    assert _read_members(tmp_path / "best_model.zip")["config.yaml"] == b"algorithm: PPO\n"
