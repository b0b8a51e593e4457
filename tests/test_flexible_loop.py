"""The closed loop on the flexible plant: the rigid limit, the start at the static gear
deflection, motor-side sensing, the delay line, the drives' speed clamp, the high-gain
probe and bad options."""

import mujoco
import numpy as np
import pytest

from irb140_env.control import make_controller, make_reference
from irb140_env.control.base import Controller
from irb140_env.envs import CircleTrackingEnv
from irb140_env.experiments import Experiment, make_scenario, run_experiment, simulate
from irb140_env.robot import Dynamics, RobotParams, build_model
from irb140_env.robot.kinematics import forward_kinematics
from irb140_env.robot.model_layout import plant_indices
from irb140_env.robot.model_update import plant_state
from irb140_env.sim import ClosedLoop, LoopConfig, MeasurementConfig

POSE = np.array([0.1, 0.4249, 0.5985])


@pytest.fixture(scope="module")
def reference():
    return make_reference("topp")


def test_stiff_flexible_lap_equals_the_rigid_lap(reference):
    """K x 1e4 (D x 100: the same damping ratio of the gear mode, else the ~7 kHz mode
    rings undamped through the motor-side velocity) at a 2e-5 s step (RK4 needs
    omega dt < 2.8): one lap of orbital PD+ on both plants, the drives' speed clamp on on
    both, agrees within 0.01 mm of path error."""
    nominal = RobotParams.nominal()
    stiff = nominal.replace(
        gear_stiffness_nm_rad=nominal.gear_stiffness_nm_rad * 1e4,
        gear_damping_nm_s_rad=nominal.gear_damping_nm_s_rad * 100,
    )
    scenario = make_scenario("nominal", reference)
    logs = {}
    for plant, params in (("rigid", nominal), ("flexible", stiff)):
        config = LoopConfig(
            plant=plant,
            physics_timestep_s=2e-5,
            speed_limits=True,
            measurement=MeasurementConfig(encoder_quantization=False),
        )
        controller = make_controller("orbital", reference, 0.004, "simulator")
        loop = ClosedLoop(controller, reference.joint_path.path, params, config)
        result = simulate(
            loop, reference, scenario.q0, scenario.qd0, 1.0, 250.0, 50.0, 0.0, scenario.qdd0
        )
        assert result.stopped_reason is None
        assert result.metrics.speed_saturation > 0.1  # the clamp acts on both plants
        logs[plant] = result.log
    gap_mm = np.abs(logs["rigid"].path_error_mm - logs["flexible"].path_error_mm)
    assert gap_mm.max() < 0.01  # measured 0.0035 mm


def test_start_at_the_static_deflection_does_not_ring():
    params = RobotParams.nominal()
    model = build_model(params, integrator="rk4", plant="flexible")
    index = plant_indices(model)
    data = mujoco.MjData(model)
    hold = Dynamics(params).gravity(POSE)
    qpos, qvel = plant_state(model, POSE, np.zeros(3))
    deflection = qpos[index.drive_qpos] - POSE
    np.testing.assert_allclose(
        deflection * params.gear_stiffness_nm_rad,
        Dynamics(params.replace(armature_kg_m2=np.zeros(3))).gravity(POSE),
        rtol=1e-6,
    )
    for start, bound in ((qpos, 1e-6), (np.r_[POSE, POSE[::-1]], 1e-4)):
        data.qpos[:], data.qvel[:] = start, qvel
        data.ctrl[:] = hold
        worst = 0.0
        for _ in range(200):
            mujoco.mj_step(model, data)
            worst = max(worst, np.abs(data.qpos[index.link_qpos] - POSE).max())
        if bound < 1e-5:
            assert worst < bound  # held in place
        else:
            assert worst > 1e-5  # without the deflection the gear rings (the test can fail)


def test_the_controller_measures_the_quantised_motor_angle(reference):
    scenario = make_scenario("nominal", reference)
    params = RobotParams.nominal().replace(encoder_resolution_bits=12)
    controller = make_controller("orbital", reference, 0.004)
    loop = ClosedLoop(controller, reference.joint_path.path, params, LoopConfig(plant="flexible"))
    loop.reset(scenario.q0, scenario.qd0, 0.0, scenario.qdd0)
    for _ in range(10):
        loop.step(250.0, 50.0)
    q_m, _ = loop.measured
    step = params.encoder_step_rad
    np.testing.assert_allclose(q_m / step, np.round(q_m / step), atol=1e-6)
    assert np.all(np.abs(q_m - loop.drive_q) <= step / 2 + 1e-15)
    assert np.abs(loop.drive_q - loop.q).max() > 10 * step.max()  # rotor != link


class _Clock(Controller):
    """τ = (t, 2t, 3t): which sample a torque was computed from is readable."""

    name = "clock"

    def compute(self, q, qd, time_s, kp, kd):
        return np.array([1.0, 2.0, 3.0]) * time_s


@pytest.mark.parametrize("plant", ["rigid", "flexible"])
@pytest.mark.parametrize("delay", [0, 1, 2])
def test_delay_line_applies_the_torque_computed_delay_samples_ago(reference, plant, delay):
    config = LoopConfig(
        plant=plant, speed_limits=False, measurement=MeasurementConfig(delay_steps=delay)
    )
    loop = ClosedLoop(_Clock(), reference.joint_path.path, None, config)
    scenario = make_scenario("nominal", reference)
    loop.reset(scenario.q0, scenario.qd0)
    for k in range(6):
        loop.step(0.0, 0.0)
        computed_at = max(k - delay, 0) * loop.period_s
        np.testing.assert_allclose(loop.last_torque_nm, np.array([1.0, 2.0, 3.0]) * computed_at)


@pytest.mark.parametrize("variation", [-0.1, 0.1])
def test_drives_hold_the_motor_speed_limit_on_the_link3_scenarios(reference, variation):
    m = run_experiment(
        Experiment(
            "orbital", "link3-mass", 2, variation=variation, loop=LoopConfig(plant="flexible")
        ),
        reference,
    ).metrics
    assert m.stopped_reason is None
    assert m.speed_saturation > 0.1  # the lap rides the speed limits: the clamp acts
    assert m.drive_speed_ratio_max < 1.005  # measured 1.0014-1.0018
    unclamped = run_experiment(
        Experiment(
            "orbital",
            "link3-mass",
            2,
            variation=variation,
            loop=LoopConfig(plant="flexible", speed_limits=False),
        ),
        reference,
    ).metrics
    assert unclamped.drive_speed_ratio_max > 1.05 and unclamped.speed_saturation == 0.0


def test_rigid_speed_limits_are_an_option_off_by_default(reference):
    experiment = Experiment("orbital", "link3-mass", 2, variation=-0.1)
    off = run_experiment(experiment, reference).metrics
    on = run_experiment(experiment.with_(loop=LoopConfig(speed_limits=True)), reference).metrics
    assert off.speed_saturation == 0.0 and off.joint_speed_ratio_max > 1.02  # measured 1.037
    assert on.speed_saturation > 0.1 and on.joint_speed_ratio_max < 1.005


def test_high_gain_probe_is_bounded_by_the_flexible_plant(reference):
    """The issue's probe: Kp (1e5, 1e5, 2e4), Kd (600, 600, 150), orbital PD+, +10 %
    link-3 mass. On the rigid plant (link-side encoders, no delay) it tracks to 0.08 mm;
    on the nominal flexible plant with a one-sample delay it is a limit cycle at the
    torque limits, far worse."""
    probe = Experiment(
        "orbital", "link3-mass", 2, kp=(1e5, 1e5, 2e4), kd=(600.0, 600.0, 150.0), variation=0.1
    )
    rigid = run_experiment(probe, reference).metrics
    delayed = LoopConfig(plant="flexible", measurement=MeasurementConfig(delay_steps=1))
    flexible = run_experiment(probe.with_(loop=delayed), reference).metrics
    assert rigid.path_error_rms_mm < 0.15
    if flexible.stopped_reason is None:
        assert flexible.path_error_rms_mm > 5 * rigid.path_error_rms_mm
        assert flexible.torque_saturation > 0.5


@pytest.mark.parametrize(
    ("make", "name"),
    [
        (lambda: LoopConfig(plant="soft"), "plant"),
        (lambda: LoopConfig(speed_limits="yes"), "speed_limits"),
        (lambda: MeasurementConfig(delay_steps=3), "delay_steps"),
        (lambda: MeasurementConfig(delay_steps=-1), "delay_steps"),
        (lambda: MeasurementConfig(encoder_quantization=1.5), "encoder_quantization"),
        (lambda: CircleTrackingEnv(plant="soft"), "plant"),
        (lambda: CircleTrackingEnv(delay_steps=3), "delay_steps"),
        (lambda: RobotParams.nominal().replace(encoder_resolution_bits=7), "encoder_resolution"),
    ],
)
def test_bad_plant_options_raise_naming_them(make, name):
    with pytest.raises(ValueError, match=name):
        make()


def test_flexible_env_scores_the_true_flange():
    env = CircleTrackingEnv(plant="flexible", randomization="none", laps=1)
    obs, info = env.reset(seed=0)
    for _ in range(20):
        obs, reward, terminated, truncated, info = env.step(np.zeros(6))
    assert not terminated
    flange = forward_kinematics(env.loop.q[0], env.plant_params)
    assert info["path_error_mm"] == pytest.approx(1e3 * env.circle.distance(flange), abs=1e-9)
    assert env.model.nq == 6
