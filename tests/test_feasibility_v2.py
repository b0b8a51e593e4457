"""The next version's lower layers: feasibility rules, the v2 plan's robots, PRESETS_V2."""

import dataclasses
import json
from pathlib import Path

import numpy as np
import pytest

from irb140_env.control.reference import make_reference
from irb140_env.envs.feasibility import (
    RULE_V1,
    RULE_V2,
    FeasibilityRule,
    plan_reference,
    preset_feasibility,
    robot_feasibility,
    slowest_reference,
)
from irb140_env.envs.randomization import (
    EVALUATION_ONLY_PRESETS,
    PRESETS_V1,
    PRESETS_V2,
    VELOCITY_FILTER_HZ_V2,
)
from irb140_env.planning import PLAN_V1, PLAN_V2
from irb140_env.robot.params import RobotParams

NOMINAL = RobotParams.nominal()
PRETRAINED = Path(__file__).resolve().parents[1] / "irb140_agents" / "pretrained"
TRAINING = [name for name in PRESETS_V2 if name not in EVALUATION_ONLY_PRESETS]
RATED_PAYLOAD_KG = 6.0  # ABB's product specification (docs/facts.md)


def shipped(version):
    return json.loads((PRETRAINED / f"feasibility_v{version}.json").read_text())


def test_plan_reference_of_plan_v1_is_the_v1_reference():
    ours, v1 = plan_reference(PLAN_V1), make_reference("topp", NOMINAL)
    ours_arrays, v1_arrays = ((t.table.hermite, *t.table.profile) for t in (ours, v1))
    assert all(np.array_equal(a, b) for a, b in zip(ours_arrays, v1_arrays, strict=True))
    assert plan_reference(PLAN_V1) is ours  # cached


@pytest.mark.parametrize("name", ["paper", "industrial"])
def test_rule_v1_reproduces_the_shipped_v1_file(name):
    # The v1 file was written before rules were values: the same draws, the same check.
    row = preset_feasibility(PRESETS_V1[name], make_reference("topp"), rule=RULE_V1)
    assert row == shipped(1)["presets"][name]


def test_the_shipped_v2_file_is_current_and_every_training_preset_feasible():
    # wide is the narrowest (0.97: links x1.2 with 6 kg need joint 2's torque): recompute
    # it from scratch, so a change of plan, rule or preset that the file missed fails.
    report = shipped(2)
    assert report["plan"]["period_s"] == pytest.approx(plan_reference(PLAN_V2).period_s)
    assert (report["speed_ratio"], report["torque_margin"]) == (1.0, 0.9)
    assert report["motor_speed_share"] == 0.99
    row = preset_feasibility(PRESETS_V2["wide"], plan_reference(PLAN_V2), rule=RULE_V2)
    assert row == report["presets"]["wide"]
    for name in TRAINING:
        assert report["presets"][name]["robots"] == 200
        assert report["presets"][name]["feasible_share"] >= 0.95, name
    # held-out is feasible too: it measures controllers, not drives.
    assert report["presets"]["held-out"]["feasible_share"] >= 0.95


def test_rule_v2_checks_the_plan_speed_and_the_motor_speed_share():
    # The nominal robot on the v2 lap at full speed: motors at 0.974 of the clamp (the
    # plan's 0.97 plus the deflection rate). A share of 0.97 must reject it, 0.99 accept.
    reference = slowest_reference(plan_reference(PLAN_V2), RULE_V2.speed_ratio)
    result = robot_feasibility(NOMINAL, reference, motor_speed_share=0.99)
    assert result.feasible and 0.97 < result.speed_ratio.max() < 0.99
    assert not robot_feasibility(NOMINAL, reference, motor_speed_share=0.97).feasible
    # And the v1 lap fails v2's rule on the nominal robot itself: no speed room.
    v1_lap = slowest_reference(make_reference("topp"), RULE_V2.speed_ratio)
    assert not robot_feasibility(NOMINAL, v1_lap, motor_speed_share=0.99).feasible
    with pytest.raises(ValueError, match=r"motor_speed_share must be a number in \(0, 1\]"):
        FeasibilityRule(motor_speed_share=1.5)


def test_v2_training_presets_are_v1_ranges_with_encoder_velocity():
    for name in TRAINING:
        v2 = PRESETS_V2[name]
        assert v2.velocity_filter_hz == VELOCITY_FILTER_HZ_V2 == 100.0
        assert dataclasses.replace(v2, velocity_filter_hz=None) == PRESETS_V1[name]
        _, sensors = v2.sample(np.random.default_rng(0), NOMINAL, extended=True)
        assert sensors.velocity_filter_hz == 100.0
    assert PRESETS_V1["paper"].velocity_filter_hz is None  # v1 untouched


def test_held_out_is_beyond_every_training_range_and_within_the_rating():
    held = PRESETS_V2["held-out"]
    assert held.payload_kg[1] <= RATED_PAYLOAD_KG
    assert held.velocity_filter_hz == 100.0
    for name in TRAINING:
        train = PRESETS_V2[name]
        # Softer gears and more friction than any training robot (ranges meet at most at
        # one end point, a set of measure zero).
        assert held.gear_stiffness_scale[1] <= train.gear_stiffness_scale[0], name
        assert held.coulomb_scale[0] >= train.coulomb_scale[1], name
        assert held.viscous_scale[0] >= train.viscous_scale[1], name
        assert held.payload_com_m[2][0] >= train.payload_com_m[2][1], name
        assert held.delay_steps[0] >= (train.delay_steps or (0, 0))[1], name
