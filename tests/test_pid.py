"""PD+ with integral action (`pid`, `orbital-pid`): the steady error of an unknown load,
anti-windup, the batched loop, reset and options."""

import numpy as np
import pytest
from loop_pairs import batched_and_single_loops, lap_run

from irb140_env.control import make_controller, make_reference
from irb140_env.control.integral import PID_OPTIONS
from irb140_env.experiments import make_scenario
from irb140_env.robot import RobotParams
from irb140_env.sim import ClosedLoop, LoopConfig, make_loop_controller

PAYLOAD = RobotParams.nominal().with_payload(5.0)  # unknown to the controllers


@pytest.fixture(scope="module")
def reference():
    return make_reference("topp")


def last_lap_sync_error(reference, name, plant, options=None):
    result = lap_run(reference, name, plant, options)
    last = result.log.time_s >= 2 * reference.period_s
    return float(result.log.sync_error_norm[last].mean()), result


@pytest.mark.parametrize("pd, pid", [("pdplus", "pid"), ("orbital", "orbital-pid")])
def test_integral_removes_most_of_an_unknown_payloads_error(reference, pd, pid):
    """A 5 kg payload the model does not know: PD+ leaves e ≈ −Kp⁻¹ ΔG(q), whose lap mean
    (the payload's gravity torque at the circle's centre) the integral removes; the part
    that changes at the lap frequency (7.4 rad/s, above Ki / Kp = 1.2 rad/s) stays. The
    mean sync error over the last lap at least halves (measured 0.172 -> 0.083 rad
    time-based, 0.182 -> 0.104 orbital: factors 2.1 and 1.75; asserted 1.5)."""
    without, _ = last_lap_sync_error(reference, pd, PAYLOAD)
    with_integral, result = last_lap_sync_error(reference, pid, PAYLOAD)
    assert with_integral < without / 1.5
    # the integral carries the payload's gravity on joint 2 (5 kg x g x ~0.6 m ≈ 30 N m
    # at the circle; measured 29-52 N m at the end of the run)
    assert abs(result.controller_state["integral_torque_nm"][1]) > 10.0


def test_pid_without_load_error_is_pd_plus(reference):
    """On the nominal robot the error is ~0.04 mm: the integral stays near zero and the
    path error within 0.05 mm of PD+'s."""
    _, pd = last_lap_sync_error(reference, "pdplus", RobotParams.nominal())
    _, pid = last_lap_sync_error(reference, "pid", RobotParams.nominal())
    assert abs(pid.metrics.path_error_rms_mm - pd.metrics.path_error_rms_mm) < 0.05


def recovery(reference, options):
    """From 0.3 rad of joint error at rest with the unknown payload, Ki = 1000: the torque
    saturates for ~30 steps. Returns (largest |Ki z| per joint (3,) [N m], peak path
    error after lap 1 [mm])."""
    options = {"ki": 1000.0, **options}
    config = LoopConfig()
    start = make_scenario("initial-error", reference, initial_error_rad=(0.3, 0.3, -0.3))
    controller = make_loop_controller("pid", reference, config, options=options)
    loop = ClosedLoop(controller, reference.joint_path.path, PAYLOAD, config)
    loop.reset(start.q0, start.qd0)
    largest, saturated, errors = np.zeros(3), 0, []
    for _ in range(3 * 213):
        assert loop.step(250.0, 50.0)
        largest = np.maximum(largest, np.abs(controller.info()["integral_torque_nm"]))
        saturated += loop.last_saturated
        errors.append(loop.path_error_m * 1e3)
    assert saturated >= 20  # saturation was forced
    return largest, max(errors[213:])


def test_anti_windup_bounds_the_integral_and_the_overshoot(reference):
    """Plain integration winds up to 104 N m on joint 1 on the way in and overshoots to
    86 mm after the first lap; conditional integration (and back-calculation), each with
    the default clamp 0.3 τ_max (75, 120, 36 N m), stay within the clamp and peak at 71
    (66) mm. Asserted: the clamp holds, and the peak falls by at least 10 %."""
    windup, peak_windup = recovery(reference, {"anti_windup": "none", "integral_limit_nm": np.inf})
    limit = 0.3 * RobotParams.nominal().tau_max_nm
    assert (windup > limit).any()  # without anti-windup the integral passes the clamp
    for mode in ("conditional", "back-calculation"):
        largest, peak = recovery(reference, {"anti_windup": mode})
        assert (largest <= limit + 1e-9).all()
        assert peak < 0.9 * peak_windup


def test_batched_pid_equals_single_loops(reference):
    """Two robots in one BatchedLoop follow their single loops (same integral rows)."""
    plants = [PAYLOAD, RobotParams.nominal().with_link_scaled(3, 0.9)]
    batch, singles, start = batched_and_single_loops("orbital-pid", reference, plants)
    for i, loop in enumerate(singles):
        np.testing.assert_allclose(batch.q[i], loop.q, atol=1e-9)
        np.testing.assert_allclose(
            batch.state_info()["integral_torque_nm"][i],
            loop.controller.info()["integral_torque_nm"],
            atol=1e-9,
        )
    batch.reset(0, start.q0, start.qd0)
    assert (batch.state_info()["integral_torque_nm"][0] == 0).all()
    assert (batch.state_info()["integral_torque_nm"][1] != 0).any()
    batch.close()


def test_reset_forgets_the_integral(reference):
    controller = make_controller("pid", reference, 0.004)
    start = reference.at_time(0.0)
    controller.compute(start.q + 0.01, start.qd, 0.0, 250.0, 50.0)
    assert (controller.info()["integral_torque_nm"] != 0).all()
    controller.reset()
    assert (controller.info()["integral_torque_nm"] == 0).all()


def test_options_are_checked(reference):
    with pytest.raises(ValueError, match="allowed: " + ", ".join(PID_OPTIONS)):
        make_controller("pid", reference, options={"kii": 1.0})
    with pytest.raises(ValueError, match="controller 'orbital'; allowed: none"):
        make_controller("orbital", reference, options={"ki": 1.0})
    with pytest.raises(ValueError, match="anti_windup"):
        make_controller("pid", reference, options={"anti_windup": "clamp"})
    with pytest.raises(ValueError, match="ki"):
        make_controller("pid", reference, options={"ki": [1.0, -2.0, 3.0]})
    with pytest.raises(ValueError, match="tracking_time_s"):
        make_controller("pid", reference, options={"tracking_time_s": 0})
