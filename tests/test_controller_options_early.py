"""Controller options are refused before any expensive work (issue 25, item 9): the
checks of `make_controller`, made without a reference by `check_controller_options`, and
a training config's `env_kwargs.controller_options` refused before an env is planned."""

import pytest

from irb140_env.control.factory import check_controller_options


@pytest.mark.parametrize(
    "name, options, message",
    [
        ("pid", {"ki": True}, "ki"),
        ("pid", {"ki": "abc"}, "ki"),
        ("orbital", {"ki": 1.0}, "unknown controller_options"),
        ("adaptive", {"gamma": -1.0}, "gamma"),
        ("spong", {"smoothing_s": 0.0}, "smoothing_s"),
        ("deflection", {"smoothing_s": 1.0}, "smoothing_s"),
        ("spong", {"oracle": 5}, "oracle"),
        ("pid", [1, 2], "must be a dict"),
        ("bogus", None, "unknown controller"),
    ],
)
def test_bad_options_are_refused_without_a_reference(name, options, message):
    with pytest.raises(ValueError, match=message):
        check_controller_options(name, options)


@pytest.mark.parametrize(
    "name, options",
    [("pid", {"ki": 1.0}), ("spong", None), ("adaptive", {"gamma": 0.1}), ("deflection", {})],
)
def test_good_options_pass(name, options):
    assert check_controller_options(name, options) == dict(options or {})


def test_a_training_config_refuses_bad_options_before_an_env_exists(monkeypatch):
    pytest.importorskip("stable_baselines3")
    import irb140_env.control.factory as factory
    from irb140_agents.training.config import TrainConfig

    def no_controller(*args, **kwargs):
        raise AssertionError("a controller was built (after planning) before the check")

    monkeypatch.setattr(factory, "make_controller", no_controller)
    data = {
        "algorithm": "PPO",
        "env_kwargs": {"base_controller": "pid", "controller_options": {"ki": True}},
    }
    with pytest.raises(ValueError, match=r"cfg\.yaml: env_kwargs\.controller_options: ki"):
        TrainConfig.from_dict(data, source="cfg.yaml")
