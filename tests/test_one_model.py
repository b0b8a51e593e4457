"""Where a model exists twice, once in numpy or MuJoCo and once compiled for the per-step
hot path, the two agree: forward kinematics, the static friction model and MuJoCo's own
friction as the compiled `simulator` compensation computes it."""

import numpy as np
import pytest

from irb140_env.control.estimator import ModelEstimator
from irb140_env.control.friction import CoulombViscous, SimulatorFriction, friction_torque
from irb140_env.robot import Dynamics, RobotParams, forward_kinematics
from irb140_env.robot.kinematics import arm_geometry, flange_position

RNG = np.random.default_rng(7)


def test_compiled_flange_position_is_forward_kinematics():
    q = RNG.uniform(-2.0, 2.0, (200, 3))
    geometry = arm_geometry()
    compiled = np.array([flange_position(geometry, *row) for row in q])
    # The same formula; numpy's and libm's sin/cos may differ in the last bit.
    np.testing.assert_allclose(compiled, forward_kinematics(q), rtol=0, atol=1e-15)


def test_compiled_static_friction_is_the_dynamics_friction():
    """friction_torque (static, no hold, Coulomb on the measured speed) is
    `Dynamics.friction`: F_c tanh(v / v_s) + B v."""
    params = RobotParams.nominal()
    smoothing = 1e-3
    model = CoulombViscous(params, smoothing, coulomb_from="measured").record(params)
    for qd in RNG.normal(0.0, 0.5, (50, 3)):
        compiled = friction_torque(model, qd, qd, np.zeros(3), 0.0)
        np.testing.assert_allclose(
            compiled, Dynamics(params).friction(qd, smoothing), rtol=1e-14, atol=1e-12
        )


@pytest.mark.parametrize("speed", [0.0, 1e-4, 0.3])
def test_compiled_simulator_friction_is_mujocos_inverse_dynamics(speed):
    """The `simulator` compensation without a hold is the friction MuJoCo's inverse
    dynamics adds (passive damping + the soft frictionloss constraint) at (q, q̇, q̈),
    near rest, where the soft constraint is not saturated, as well as in motion."""
    params = RobotParams.nominal()
    estimator = ModelEstimator(params)
    model = SimulatorFriction(samples_per_ms=1).record(params)
    q = np.array([0.1, 0.4, 0.6])
    for _ in range(20):
        qd = RNG.choice([-1.0, 1.0], 3) * speed * RNG.uniform(0.5, 1.5, 3)
        qdd = RNG.normal(0.0, 2.0, 3)
        compiled = friction_torque(model, qd, qd, qdd, 0.0)
        np.testing.assert_allclose(compiled, estimator.friction(q, qd, qdd), rtol=1e-9, atol=1e-9)
