"""Adaptive control (`adaptive`, `orbital-adaptive`): the law against independent
computations, the estimate's movement towards the true link 3, the projection, the
batched loop, reset, the env's info and options."""

import numpy as np
import pytest
from loop_pairs import batched_and_single_loops, lap_run

from irb140_env.control import make_controller, make_reference
from irb140_env.control.adaptive import (
    ADAPTIVE_OPTIONS,
    ParameterAdaptation,
    is_physical,
    parameter_bounds,
)
from irb140_env.envs import CircleTrackingEnv
from irb140_env.experiments import make_scenario
from irb140_env.robot import Dynamics, RobotParams
from irb140_env.robot.regressor import link3_inertial, link3_parameters
from irb140_env.sim import ClosedLoop, LoopConfig, make_loop_controller

NOMINAL = RobotParams.nominal()
HEAVY = NOMINAL.with_link_scaled(3, 1.1, 1.05).with_payload(3.0, com_m=(0.0, 0.02, 0.08))


@pytest.fixture(scope="module")
def reference():
    return make_reference("topp")


def states(reference, n, seed):
    """States near the reference (errors of 0.02 rad, 0.2 rad/s) with random gains."""
    rng = np.random.default_rng(seed)
    for _ in range(n):
        time_s = rng.uniform(0, reference.period_s)
        point = reference.at_time(time_s)
        yield (
            point.q + rng.normal(0, 0.02, 3),
            point.qd + rng.normal(0, 0.2, 3),
            time_s,
            rng.uniform(100, 1000, 3),
            rng.uniform(20, 200, 3),
        )


def with_true_estimate(controller):
    controller.state.estimate[:] = link3_parameters(HEAVY)
    return controller


@pytest.mark.parametrize("name", ["adaptive", "orbital-adaptive"])
def test_adaptive_pd_plus_with_the_true_parameters_is_pd_plus_on_the_true_model(reference, name):
    """form "pd+" (default), π̂ = π of the true link 3 (mass +10 %, COM +5 %, a 3 kg
    payload), Γ = 0, with the hold and one-sample delay compensation: the torque equals
    the kernel's PD+ on the true model to rounding (the regressor and the Newton-Euler
    pass are two exact computations of the same linear terms)."""
    adaptive = with_true_estimate(
        make_controller(name, reference, 0.004, "simulator", delay_s=0.004, options={"gamma": 0})
    )
    pd = make_controller(
        "orbital" if name.startswith("orbital") else "pdplus",
        reference,
        0.004,
        "simulator",
        estimator_params=HEAVY,
        delay_s=0.004,
    )
    for q, qd, time_s, kp, kd in states(reference, 5, 0):
        expected = pd.compute(q, qd, time_s, kp, kd)
        got = adaptive.compute(q, qd, time_s, kp, kd)
        assert np.abs(got - expected).max() <= 1e-9 * np.abs(expected).max()


def test_slotine_li_with_the_true_parameters(reference):
    """form "slotine-li", π̂ = π: on the reference (e = ė = 0, no hold) the torque equals
    PD+ on the true model; off it, M(q) q̈r + C(q, q̇) q̇r + G(q) − Kp e − Kd ė with
    q̇r = q̇* − Λe, Λ = Kp / Kd, from the numpy dynamics of the true robot (armature
    included): both to 1e-9 relative."""
    options = {"form": "slotine-li", "gamma": 0}
    adaptive = with_true_estimate(
        make_controller("adaptive", reference, 0.0, "none", options=options)
    )
    pd = make_controller("pdplus", reference, 0.0, "none", estimator_params=HEAVY)
    dynamics = Dynamics(HEAVY)
    for q, qd, time_s, kp, kd in states(reference, 5, 1):
        point = reference.at_time(time_s)
        on = adaptive.compute(point.q, point.qd, time_s, kp, kd)
        expected = pd.compute(point.q, point.qd, time_s, kp, kd)
        assert np.abs(on - expected).max() <= 1e-9 * np.abs(expected).max()
        lam = kp / kd
        e, ed = q - point.q, qd - point.qd
        v, a = point.qd - lam * e, point.qdd - lam * ed
        expected = (
            dynamics.mass_matrix(q) @ a
            + dynamics.coriolis_matrix(q, qd) @ v
            + dynamics.gravity(q)
            - kp * e
            - kd * ed
        )
        got = adaptive.compute(q, qd, time_s, kp, kd)
        assert np.abs(got - expected).max() <= 1e-9 * np.abs(expected).max()


@pytest.mark.parametrize(
    "plant, options",
    [
        (NOMINAL.with_link_scaled(3, 1.1), None),
        (NOMINAL.with_link_scaled(3, 1.1).with_payload(3.0), None),
        (NOMINAL.with_link_scaled(3, 1.1), {"form": "slotine-li", "gamma": 0.05}),
    ],
    ids=["mass+10%", "mass+10%+3kg", "slotine-li"],
)
def test_estimate_moves_to_the_true_mass_and_beats_orbital_pd_plus(reference, plant, options):
    """Rigid plant, paper gains, 3 laps from the orbit. Orbital PD+ leaves the quasi-static
    model error (ΔG / Kp: 21.7 mm RMS for +10 %, 83 mm with the payload too); as the
    estimate converges the adaptive law removes it. Measured: mass 21.08 -> 22.71 kg
    (true 23.19; 77 % of the way), 2.9 mm RMS; with the payload 24.41 kg (true 26.19,
    65 %), 7.7 mm; Slotine-Li form at γ = 0.05: 23.15 kg, 1.3 mm. Asserted: at least 40 %
    of the way to the true mass, and under half of orbital PD+'s RMS path error."""
    baseline = lap_run(reference, "orbital", plant).metrics.path_error_rms_mm
    result = lap_run(reference, "orbital-adaptive", plant, options)
    nominal_kg, true_kg = link3_parameters(NOMINAL)[0], link3_parameters(plant)[0]
    estimate_kg = result.controller_state["link3_mass_estimate_kg"]
    assert (estimate_kg - nominal_kg) / (true_kg - nominal_kg) > 0.4
    assert result.metrics.path_error_rms_mm < 0.5 * baseline


def test_projection_keeps_the_estimate_physical_and_in_the_box(reference):
    """Wild estimates are projected into the box and onto physical rigid bodies
    (`link3_inertial` accepts every one); and a loop with a 1000x adaptation gain keeps
    its estimate admissible at every step (the loop itself may go badly)."""
    adaptation = ParameterAdaptation(NOMINAL)
    low, high = parameter_bounds(NOMINAL)
    rng = np.random.default_rng(2)
    wild = adaptation.nominal + rng.normal(0, 1, (2000, 10)) * (high - low)
    projected = adaptation.project(wild)
    assert ((projected >= low) & (projected <= high)).all()
    assert is_physical(projected).all()
    for pi in projected[:200]:
        link3_inertial(pi)
    config = LoopConfig()
    controller = make_loop_controller("adaptive", reference, config, options={"gamma": 10.0})
    loop = ClosedLoop(controller, reference.joint_path.path, HEAVY, config)
    start = make_scenario("nominal", reference)
    loop.reset(start.q0, start.qd0, 0.0, start.qdd0)
    moved = False
    for _ in range(100):
        if not loop.step(250.0, 50.0):
            break
        estimate = controller.state.estimate[0]
        assert ((estimate >= low) & (estimate <= high)).all() and is_physical(estimate)
        moved |= not np.allclose(estimate, adaptation.nominal)
    assert moved


def test_batched_adaptive_equals_single_loops(reference):
    """Two robots in one BatchedLoop (one regressor call for both) follow their single
    loops, estimates included; resetting one robot resets only its estimate."""
    plants = [HEAVY, NOMINAL.with_link_scaled(3, 0.9)]
    batch, singles, start = batched_and_single_loops("orbital-adaptive", reference, plants)
    for i, loop in enumerate(singles):
        np.testing.assert_allclose(batch.q[i], loop.q, atol=1e-9)
        np.testing.assert_allclose(
            batch.state_info()["link3_parameter_estimate"][i],
            loop.controller.info()["link3_parameter_estimate"],
            atol=1e-9,
        )
    nominal_kg = link3_parameters(NOMINAL)[0]
    assert (batch.state_info()["link3_mass_estimate_kg"] != nominal_kg).all()
    batch.reset(0, start.q0, start.qd0)
    assert batch.state_info()["link3_mass_estimate_kg"][0] == nominal_kg
    assert batch.state_info()["link3_mass_estimate_kg"][1] != nominal_kg
    batch.close()


def test_env_reports_the_estimate_and_resets_it():
    env = CircleTrackingEnv(
        base_controller="orbital-adaptive",
        randomization={"payload_kg": (4.0, 4.0)},
        controller_options={"gamma": 0.05},
    )
    nominal_kg = link3_parameters(NOMINAL)[0]
    _, info = env.reset(seed=0)
    assert info["link3_mass_estimate_kg"] == nominal_kg
    for _ in range(50):
        _, _, terminated, _, info = env.step(env.action_space.sample() * 0)
        assert not terminated
    assert info["link3_mass_estimate_kg"] > nominal_kg + 0.1  # heavier than the model
    _, info = env.reset(seed=1)
    assert info["link3_mass_estimate_kg"] == nominal_kg
    env.close()


def test_options_are_checked(reference):
    with pytest.raises(ValueError, match="allowed: " + ", ".join(ADAPTIVE_OPTIONS)):
        make_controller("adaptive", reference, options={"Gamma": 1.0})
    with pytest.raises(ValueError, match="gamma"):
        make_controller("adaptive", reference, options={"gamma": [1.0, 2.0]})
    with pytest.raises(ValueError, match="form"):
        make_controller("adaptive", reference, options={"form": "mrac"})
    with pytest.raises(ValueError, match="mass_scale_range"):
        make_controller("adaptive", reference, options={"mass_scale_range": (1.2, 1.5)})
    with pytest.raises(ValueError, match="controller_options"):
        CircleTrackingEnv(base_controller="pid", controller_options={"gamma": 1.0})
