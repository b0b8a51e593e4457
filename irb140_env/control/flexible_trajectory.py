"""The flexible-joint feed-forward's trajectory: the motor reference and torque that make
the *link* follow the path on the two-mass plant (`flexible_trajectory`), for the
feed-forward law state of `control.flexible`.

The flexible plant (`robot.model`, plant "flexible") is Spong's model, per axis a rotor
of inertia J (link units, the armature) coupled to the link by a gear spring K and
damper D; the motor torque u, the viscous and Coulomb friction act on the rotor:

    link:   M(q) q̈ + C(q, q̇) q̇ + G(q) = K (θ − q) + D (θ̇ − q̇) =: τ_L
    motor:  J θ̈ + friction(θ̇) + τ_L = u

For a link trajectory q_d(t) the link equation gives the gear torque τ_L(t) it needs; the
deflection δ = θ − q solves K δ + D δ̇ = τ_L, so the motor must follow θ_d = q_d + δ and
the motor equation gives the torque u_ff = J θ̈_d + τ_L (+ the friction compensation,
`control.friction`, on the measured motor velocity). Two orders (`FLEXIBLE_ORDERS`):

- "static" (deflection compensation): δ = τ_L / K, θ̇_d = q̇_d and u_ff = J q̈_d + τ_L: the
  deflection's own dynamics are neglected. On a robot at rest under gravity the link then
  settles exactly on q_d (θ = θ_d, K (θ − q) = G(q_d)), where a motor-side PD without it
  leaves the link off by G / K (about 2 mrad on joint 2 of the nominal arm).
- "full" (Spong's feed-forward, M. W. Spong, "Modeling and control of elastic joint
  robots", J. Dyn. Sys. Meas. Control 109 (1987); Spong, Hutchinson, Vidyasagar, *Robot
  Modeling and Control*, ch. "Flexible joints"): δ, δ̇ and δ̈ of the periodic solution of
  K δ + D δ̇ = τ_L. θ̈_d contains τ̈_L, hence the fourth derivative of q_d: the reference
  must be smooth to that order, which a time-optimal profile (θ̈ jumps at every switch)
  is not. The timing law θ*(t) is therefore smoothed by a zero-phase Gaussian of
  standard deviation `smoothing_s` (default 3 ms), in the frequency domain over the
  periodic lap; the path is kept exactly (q_d = Φ(θ_s(t))), only the timing is rounded,
  and the lap period is unchanged.

Everything is computed once, on a time grid of the lap (spectral derivatives, exact for
the periodic band-limited signals); `FlexibleTrajectory.table` tabulates it against the
plan's phase, `TABLE_SAMPLES` points a lap.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from ..planning.profile_table import speed_at, thetas_at
from ..robot.params import RobotParams
from ..robot.rnea import inverse_dynamics, rigid_bodies
from .reference import PathReference

__all__ = [
    "DEFAULT_SMOOTHING_S",
    "FLEXIBLE_ORDERS",
    "MAX_SMOOTHING_S",
    "TABLE_SAMPLES",
    "FlexibleTrajectory",
    "flexible_trajectory",
]

FLEXIBLE_ORDERS = ("static", "full")
DEFAULT_SMOOTHING_S = 0.003
"""σ of the Gaussian that rounds the timing law [s]: the rounded lap's speed stays within
the plan's; the feed-forward's band then ends near 1 / (2π σ) ≈ 50 Hz, below the gear
resonances (≈ 50-80 Hz on the nominal arm) and far below the 250 Hz control rate."""
TABLE_SAMPLES = 4096
"""Table points over a lap (Δθ = 1.5 mrad, ≈ 0.2 ms of the lap: the linear
interpolation's error ≈ q̈ Δt² / 8 is below 1e-6 rad)."""
_TIME_SAMPLES = 4096
MAX_SMOOTHING_S = 0.05
"""The largest σ a timing law is smoothed by [s]."""


@dataclass(frozen=True)
class FlexibleTrajectory:
    """The link and motor references of one lap on a uniform time grid.

    Attributes:
        time_s: (K,) [s], from 0 (θ* = −π) to one period (excluded).
        theta_plan: (K,) [rad] the reference's (unsmoothed) phase θ*(t), unwrapped.
        link_q, link_qd, link_qdd: the smoothed link reference q_d and its first two
            derivatives, (K, 3) [rad, rad/s, rad/s²].
        gear_torque_nm: τ_L the link needs from the gear, (K, 3) [N m].
        motor_q, motor_qd, motor_qdd: θ_d and its derivatives, (K, 3) (link units).
        motor_torque_nm: u_ff = J θ̈_d + τ_L, (K, 3) [N m] (friction not included).
    """

    time_s: np.ndarray
    theta_plan: np.ndarray
    link_q: np.ndarray
    link_qd: np.ndarray
    link_qdd: np.ndarray
    gear_torque_nm: np.ndarray
    motor_q: np.ndarray
    motor_qd: np.ndarray
    motor_qdd: np.ndarray
    motor_torque_nm: np.ndarray

    def table(self, samples: int = TABLE_SAMPLES) -> np.ndarray:
        """(θ_d, θ̇_d, u_ff) against the plan's phase: (samples, 9), row j at
        θ* = −π + 2π j / samples (the lookup `FlexibleFeedforward` interpolates)."""
        period = self.time_s[1] * self.time_s.size
        theta = np.append(self.theta_plan, self.theta_plan[0] + 2.0 * math.pi)
        times = np.append(self.time_s, period)
        grid = -math.pi + 2.0 * math.pi * np.arange(samples) / samples
        at = np.interp(grid, theta, times)
        columns = np.concatenate([self.motor_q, self.motor_qd, self.motor_torque_nm], axis=1)
        columns = np.vstack([columns, columns[:1]])
        return np.stack([np.interp(at, times, c) for c in columns.T], axis=1)


def _spectral(signal: np.ndarray, omega: np.ndarray, order: int) -> np.ndarray:
    """The `order`-th time derivative of a periodic signal (K, ...) sampled uniformly."""
    if order == 0:
        return signal
    spectrum = np.fft.rfft(signal, axis=0)
    factor = (1j * omega) ** order
    return np.fft.irfft(
        spectrum * factor.reshape((-1,) + (1,) * (signal.ndim - 1)), signal.shape[0], axis=0
    )


def flexible_trajectory(
    reference: PathReference,
    params: RobotParams,
    *,
    order: str = "full",
    smoothing_s: float = DEFAULT_SMOOTHING_S,
    samples: int = _TIME_SAMPLES,
) -> FlexibleTrajectory:
    """The motor reference and feed-forward torque for `params` along `reference`.

    Args:
        reference: the path and its (time-optimal) profile.
        params: the model (links, payload, armature J, gear stiffness K and damping D).
        order: "static" or "full" (module docstring).
        smoothing_s: σ of the timing law's zero-phase Gaussian [s], 0 (none: "static"
            only, the profile's own θ̈) to 0.05.
        samples: time samples over the lap (>= 256).

    Raises:
        ValueError: an unknown order, a bad smoothing, or "full" without smoothing.
    """
    if order not in FLEXIBLE_ORDERS:
        raise ValueError(f"unknown order {order!r}; choose from {list(FLEXIBLE_ORDERS)}")
    if isinstance(smoothing_s, bool) or not isinstance(smoothing_s, int | float):
        raise ValueError(f"smoothing_s must be a number in [0, 0.05] s, got {smoothing_s!r}")
    if not (0.0 <= smoothing_s <= MAX_SMOOTHING_S):
        raise ValueError(f"smoothing_s must be in [0, 0.05] s, got {smoothing_s!r}")
    if order == "full" and smoothing_s <= 0.0:
        raise ValueError(
            "the full flexible feed-forward needs a smooth reference: smoothing_s must be "
            f"> 0 s (it differentiates q_d four times), got {smoothing_s!r}"
        )
    period = reference.period_s
    dt = period / samples
    time_s = dt * np.arange(samples)
    profile = reference.table.profile
    theta = thetas_at(profile, time_s)
    omega = 2.0 * math.pi * np.fft.rfftfreq(samples, d=dt)
    rate = 2.0 * math.pi / period
    if smoothing_s > 0.0:
        wobble = theta - (-math.pi + rate * time_s)  # periodic: θ* minus its mean rate
        spectrum = np.fft.rfft(wobble) * np.exp(-0.5 * (omega * smoothing_s) ** 2)
        smooth = [np.fft.irfft(spectrum * (1j * omega) ** k, samples) for k in range(3)]
        theta_s = -math.pi + rate * time_s + smooth[0]
        theta_d = rate + smooth[1]
        theta_dd = smooth[2]
    else:
        theta_s = theta
        wrapped = (theta + math.pi) % (2.0 * math.pi) - math.pi
        pairs = [speed_at(profile, x) for x in wrapped]
        theta_d, theta_dd = np.array(pairs).T
    phi, dphi, ddphi = reference.joint_path.derivatives(theta_s)
    link_q = phi
    link_qd = dphi * theta_d[:, None]
    link_qdd = ddphi * theta_d[:, None] ** 2 + dphi * theta_dd[:, None]
    links_only = rigid_bodies(params.replace(armature_kg_m2=np.zeros(3)))
    gear_torque = inverse_dynamics(links_only, link_q, link_qd, link_qdd)
    stiffness = params.gear_stiffness_nm_rad
    inertia = params.armature_kg_m2
    if order == "static":
        motor_q = link_q + gear_torque / stiffness
        motor_qd = link_qd
        motor_qdd = link_qdd
    else:
        spectrum = np.fft.rfft(gear_torque, axis=0)
        response = stiffness[None, :] + 1j * omega[:, None] * params.gear_damping_nm_s_rad
        deflection = np.fft.irfft(spectrum / response, samples, axis=0)
        motor_q = link_q + deflection
        motor_qd = link_qd + _spectral(deflection, omega, 1)
        motor_qdd = link_qdd + _spectral(deflection, omega, 2)
    return FlexibleTrajectory(
        time_s=time_s,
        theta_plan=theta,
        link_q=link_q,
        link_qd=link_qd,
        link_qdd=link_qdd,
        gear_torque_nm=gear_torque,
        motor_q=motor_q,
        motor_qd=motor_qd,
        motor_qdd=motor_qdd,
        motor_torque_nm=inertia * motor_qdd + gear_torque,
    )
