"""Circle and joint path: derivatives, projection, periodicity, reachability errors."""

import numpy as np
import pytest

from irb140_env.planning import Circle, JointPath
from irb140_env.robot import forward_kinematics

THETA = np.linspace(-np.pi, np.pi, 97)


def test_circle_derivatives_and_projection():
    circle = Circle()
    step = 1e-6
    numeric = (circle.position(THETA + step) - circle.position(THETA - step)) / (2 * step)
    np.testing.assert_allclose(circle.derivative(THETA), numeric, atol=1e-9)
    numeric2 = (circle.derivative(THETA + step) - circle.derivative(THETA - step)) / (2 * step)
    np.testing.assert_allclose(circle.second_derivative(THETA), numeric2, atol=1e-9)
    inner = THETA[1:-1]
    np.testing.assert_allclose(circle.project(circle.position(inner)), inner, atol=1e-12)
    np.testing.assert_allclose(circle.distance(circle.position(THETA)), 0.0, atol=1e-15)
    # A point 3 mm above and 4 mm outside the circle is 5 mm away.
    point = circle.position(0.3) + np.array([0.004 * np.cos(0.3), 0.004 * np.sin(0.3), 0.003])
    assert circle.distance(point) == pytest.approx(0.005, abs=1e-12)


@pytest.mark.parametrize(
    "circle_args", [(0.2, (0.65, 0.0, 0.3)), (0.15, (0.6, 0.1, 0.45)), (0.1, (0.5, -0.2, 0.6))]
)
def test_joint_path_derivatives_and_periodicity(circle_args):
    path = JointPath(Circle(*circle_args))
    q, dq, ddq = path.derivatives(THETA)
    np.testing.assert_allclose(forward_kinematics(q), path.path.position(THETA), atol=1e-12)
    step = 1e-6
    # Central differences: truncation ~ step^2 |Φ'''| ~ 1e-11, rounding ~ 1e-16/1e-6.
    np.testing.assert_allclose(
        dq, (path.phi(THETA + step) - path.phi(THETA - step)) / (2 * step), atol=1e-7
    )
    np.testing.assert_allclose(
        ddq, (path.phi_prime(THETA + step) - path.phi_prime(THETA - step)) / (2 * step), atol=1e-6
    )
    for value in (q, dq, ddq):
        np.testing.assert_allclose(value[0], value[-1], atol=1e-9)  # closed and periodic
    # Continuous: no branch jump over the lap (joint steps bounded by |Φ'| Δθ).
    dense = np.linspace(-np.pi, np.pi, 20001)
    assert np.abs(np.diff(path.phi(dense), axis=0)).max() < 1e-2


def test_paper_circle_starts_at_the_documented_pose():
    np.testing.assert_allclose(JointPath(Circle()).phi(-np.pi), [0.0, 0.4249, 0.5985], atol=1e-4)


@pytest.mark.parametrize(
    ("args", "words"),
    [
        ((0.0,), "radius_m must be a positive"),
        ((-0.1,), "radius_m must be a positive"),
        ((float("nan"),), "radius_m must be a positive"),
        ((0.2, (0.65, 0.0)), "center_m"),
        ((0.6,), "fails at theta = -3.1416"),  # passes through axis 1's neighbourhood
        ((0.2, (0.65, 0.0, 1.5)), "out of reach"),
        ((0.25, (0.55, 0.0, 0.2)), "outside the joint limits"),
    ],
)
def test_bad_circles_raise_with_the_first_failing_theta(args, words):
    with pytest.raises(ValueError, match=words):
        Circle(*args)
