"""What the controller sees: encoder noise, estimated velocity and a one-sample delay.

The IRC5 measures motor angles, not velocities; a controller on it differentiates the
encoder readings. `Measurement` models that chain at the control period T:

- positions: q_m = q + n, n ~ N(0, σ²) per joint (σ = `encoder_noise_rad`);
- velocities: the true q̇ (plus nothing) when `velocity_filter_hz` is None, else the
  backward difference (q_m,k − q_m,k−1) / T through a first-order low-pass filter with
  cut-off f_c: v_k = v_k−1 + α (d_k − v_k−1), α = 1 − exp(−2π f_c T).
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

__all__ = ["MeasurementConfig", "Measurement"]


@dataclass(frozen=True)
class MeasurementConfig:
    """Sensor model.

    Attributes:
        encoder_noise_rad: standard deviation σ of the position noise [rad], >= 0.
        velocity_filter_hz: cut-off f_c [Hz] of the differentiated-encoder velocity, or
            None for the true velocity.
        delay_steps: 0, or 1 for a one-sample delay (the torque computed from the sample
            at t_k is applied from t_k+1 on).
    """

    encoder_noise_rad: float = 0.0
    velocity_filter_hz: float | None = None
    delay_steps: int = 0

    def __post_init__(self) -> None:
        if not (math.isfinite(self.encoder_noise_rad) and self.encoder_noise_rad >= 0):
            raise ValueError(f"encoder_noise_rad must be >= 0, got {self.encoder_noise_rad}")
        if self.velocity_filter_hz is not None and not (
            math.isfinite(self.velocity_filter_hz) and self.velocity_filter_hz > 0
        ):
            raise ValueError(
                f"velocity_filter_hz must be > 0 or None, got {self.velocity_filter_hz}"
            )
        if self.delay_steps not in (0, 1):
            raise ValueError(f"delay_steps must be 0 or 1, got {self.delay_steps!r}")


class Measurement:
    """Stateful sensor chain at a fixed sample period.

    Args:
        config: the sensor model.
        period_s: sample period T [s] (the control period).
        rng: random generator for the noise.
    """

    def __init__(
        self, config: MeasurementConfig, period_s: float, rng: np.random.Generator
    ) -> None:
        self.config = config
        self.period_s = float(period_s)
        self.rng = rng
        f_c = config.velocity_filter_hz
        self._alpha = None if f_c is None else 1.0 - math.exp(-2 * math.pi * f_c * period_s)
        self._q_prev = np.zeros(3)
        self._v = np.zeros(3)

    def reset(self, q: np.ndarray, qd: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """Start from the true state (filter initialised at the true q̇); returns the first
        measurement."""
        q_m = self._noisy(q)
        self._q_prev = q_m
        self._v = np.array(qd, dtype=float)
        return q_m, self._v.copy()

    def __call__(self, q: np.ndarray, qd: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """(q_m [rad], q̇_m [rad/s]) for the true state (q, q̇), each (3,)."""
        q_m = self._noisy(q)
        if self._alpha is None:
            self._q_prev = q_m
            return q_m, np.array(qd, dtype=float)
        difference = (q_m - self._q_prev) / self.period_s
        self._q_prev = q_m
        self._v = self._v + self._alpha * (difference - self._v)
        return q_m, self._v.copy()

    def _noisy(self, q: np.ndarray) -> np.ndarray:
        sigma = self.config.encoder_noise_rad
        q = np.array(q, dtype=float)
        return q + self.rng.normal(0.0, sigma, 3) if sigma > 0 else q
