"""What the controller sees: encoder noise and quantisation, estimated velocity, delay.

The IRC5 measures motor angles, not velocities; a controller on it differentiates the
encoder readings. `SensorBank` models that chain for N robots at the control period T
for the angles the encoders see (the link angles on the rigid plant, the motor angles /
N on the flexible one, chosen by the loop):

- positions: q_m = Q(q + n), n ~ N(0, σ²) per joint (σ = `encoder_noise_rad`), Q the
  encoder's rounding to its step 2π / 2^bits / N when quantisation is on;
- velocities: the true q̇ (plus nothing) when `velocity_filter_hz` is None, else the
  backward difference (q_m,k − q_m,k−1) / T through a first-order low-pass filter with
  cut-off f_c: v_k = v_k−1 + α (d_k − v_k−1), α = 1 − exp(−2π f_c T).
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import NamedTuple

import numpy as np
from numba import njit

__all__ = ["MeasurementConfig", "SensorArrays", "SensorBank", "DELAY_STEPS", "sample_one"]

DELAY_STEPS = (0, 1, 2)
"""The computational delays a loop models [control samples]."""


class SensorArrays(NamedTuple):
    """N robots' sensor state for a compiled sample (`sample_one`), updated in place.

    Attributes:
        sigma_rad: (N,) encoder noise σ [rad] (0: none).
        noise_rad: (N, 1024, 3) the current block of noise samples [rad].
        noise_at: (N,) int64, the next sample's index in the block.
        quantized: (N,) bool, the encoders round to `step_rad`.
        step_rad: (N, 3) the encoder resolution [rad].
        filtered: (N,) bool, the velocity is the low-passed difference of positions.
        alpha: (N,) the velocity filter's coefficient α = 1 − exp(−2π f_c T).
        q_prev_rad: (N, 3) the previous measured position [rad].
    """

    sigma_rad: np.ndarray
    noise_rad: np.ndarray
    noise_at: np.ndarray
    quantized: np.ndarray
    step_rad: np.ndarray
    filtered: np.ndarray
    alpha: np.ndarray
    q_prev_rad: np.ndarray


@dataclass(frozen=True)
class MeasurementConfig:
    """Sensor model.

    Attributes:
        encoder_noise_rad: standard deviation σ of the position noise [rad], >= 0.
        velocity_filter_hz: cut-off f_c [Hz] of the differentiated-encoder velocity, or
            None for the true velocity.
        delay_steps: computational delay in control samples, 0, 1 or 2 (the torque
            computed from the sample at t_k is applied from t_k+delay on; until the
            delay line has filled, the first torque is held).
        encoder_quantization: round the measured angles to the encoder step
            (`RobotParams.encoder_step_rad`); None: on for the flexible plant (its motor
            encoders), off for the rigid one (the paper's reproduction).
    """

    encoder_noise_rad: float = 0.0
    velocity_filter_hz: float | None = None
    delay_steps: int = 0
    encoder_quantization: bool | None = None

    def __post_init__(self) -> None:
        if not (math.isfinite(self.encoder_noise_rad) and self.encoder_noise_rad >= 0):
            raise ValueError(f"encoder_noise_rad must be >= 0, got {self.encoder_noise_rad}")
        if self.velocity_filter_hz is not None and not (
            math.isfinite(self.velocity_filter_hz) and self.velocity_filter_hz > 0
        ):
            raise ValueError(
                f"velocity_filter_hz must be > 0 or None, got {self.velocity_filter_hz}"
            )
        delay = self.delay_steps
        if isinstance(delay, bool) or delay not in DELAY_STEPS:
            raise ValueError(f"delay_steps must be 0, 1 or 2 control samples, got {delay!r}")
        object.__setattr__(self, "delay_steps", int(delay))
        if self.encoder_quantization not in (None, True, False):
            raise ValueError(
                f"encoder_quantization must be True, False or None, got "
                f"{self.encoder_quantization!r}"
            )

    def quantizes(self, flexible: bool) -> bool:
        """Whether the encoders round to their step on this plant."""
        if self.encoder_quantization is None:
            return bool(flexible)
        return bool(self.encoder_quantization)


_NOISE_BLOCK = 1024
"""Noise samples drawn at a time per robot (the same numbers, in the same order, as one
draw of 3 per sample)."""


@njit(cache=True, nogil=True)
def sample_one(
    q, qd, noise, noisy, quantized, step_rad, filtered, alpha, period_s, q_prev, out_q, out_qd
):
    """One robot's sample of its true (q, q̇) (3,): out_q = Q(q + noise) (the noise added
    when `noisy`, rounded to the nearest multiple of step_rad when `quantized`), out_qd the true q̇
    or, when `filtered`, v + α ((q_m − q_prev) / T − v) with v = out_qd's previous value;
    q_prev (3,) becomes q_m."""
    for j in range(3):
        value = q[j] + noise[j] if noisy else q[j]
        if quantized:
            value = np.rint(value / step_rad[j]) * step_rad[j]
        if filtered:
            v = out_qd[j]
            out_qd[j] = v + alpha * ((value - q_prev[j]) / period_s - v)
        else:
            out_qd[j] = qd[j]
        out_q[j] = value
        q_prev[j] = value


class SensorBank:
    """The sensor chains of N robots sampled together at the control period T, each with
    its own `MeasurementConfig`, encoder step and noise stream (`default_rng(seed)`,
    restarted by `reset`).

    Args:
        n: number of robots.
        period_s: sample period T [s].

    Attributes: measured_q, measured_qd (N, 3): each robot's latest sample (q_m [rad],
    q̇_m [rad/s]).
    """

    def __init__(self, n: int, period_s: float) -> None:
        self.period_s = float(period_s)
        self.configs: list[MeasurementConfig] = [MeasurementConfig()] * n
        self._sigma = np.zeros(n)
        self._alpha = np.zeros(n)
        self._filtered = np.zeros(n, dtype=bool)
        self._quantized = np.zeros(n, dtype=bool)
        self._step_rad = np.ones((n, 3))
        self._seeds = np.zeros(n, dtype=np.int64)
        self._rngs: list[np.random.Generator | None] = [None] * n
        self._noise = np.zeros((n, _NOISE_BLOCK, 3))
        self._noise_at = np.zeros(n, dtype=np.int64)
        self._q_prev = np.zeros((n, 3))
        self.measured_q = np.zeros((n, 3))
        self.measured_qd = np.zeros((n, 3))

    def configure(
        self, i: int, config: MeasurementConfig, step_rad: np.ndarray | None, seed: int
    ) -> None:
        """Robot i's sensor model, encoder step (3,) [rad] to round to (None: no
        rounding) and noise seed; takes effect at its next `reset`."""
        self.configs[i] = config
        self._sigma[i] = config.encoder_noise_rad
        f_c = config.velocity_filter_hz
        self._filtered[i] = f_c is not None
        self._alpha[i] = 0.0 if f_c is None else 1.0 - math.exp(-2 * math.pi * f_c * self.period_s)
        self._quantized[i] = step_rad is not None
        if step_rad is not None:
            self._step_rad[i] = step_rad
        self._seeds[i] = int(seed)

    def reset(self, i: int, q: np.ndarray, qd: np.ndarray) -> None:
        """Restart robot i's chain (noise stream from its seed, the filter at the true
        q̇) and take its first sample of the true (q, q̇) (3,)."""
        self._rngs[i] = np.random.default_rng(int(self._seeds[i]))
        self._noise_at[i] = _NOISE_BLOCK
        noisy = bool(self._sigma[i] > 0)
        noise = self._draw_noise(np.array([i]))[0] if noisy else np.zeros(3)
        sample_one(
            np.asarray(q, dtype=float), np.asarray(qd, dtype=float), noise, noisy,
            bool(self._quantized[i]), self._step_rad[i], False, 0.0, self.period_s,
            self._q_prev[i], self.measured_q[i], self.measured_qd[i],
        )  # fmt: skip

    def refill(self, rows: np.ndarray) -> None:
        """Draw a fresh noise block for each robot of `rows` (int) with σ > 0 whose block
        is used up, so that its next sample can be taken in compiled code."""
        for i in rows[(self._noise_at[rows] >= _NOISE_BLOCK) & (self._sigma[rows] > 0)]:
            self._noise[i] = self._rngs[i].normal(0.0, self._sigma[i], (_NOISE_BLOCK, 3))
            self._noise_at[i] = 0

    @property
    def kernel_arrays(self) -> SensorArrays:
        """The per-robot arrays a compiled sample reads and updates in place
        (`SensorArrays`; the same arrays for the bank's life)."""
        return SensorArrays(
            sigma_rad=self._sigma,
            noise_rad=self._noise,
            noise_at=self._noise_at,
            quantized=self._quantized,
            step_rad=self._step_rad,
            filtered=self._filtered,
            alpha=self._alpha,
            q_prev_rad=self._q_prev,
        )

    def _draw_noise(self, rows: np.ndarray) -> np.ndarray:
        """The next noise sample (len(rows), 3) [rad] of each listed robot (all with
        σ > 0; a robot with σ = 0 draws nothing)."""
        at = self._noise_at[rows]
        for i in rows[at >= _NOISE_BLOCK]:  # a fresh block every 1024 samples
            self._noise[i] = self._rngs[i].normal(0.0, self._sigma[i], (_NOISE_BLOCK, 3))
            self._noise_at[i] = 0
        at = self._noise_at[rows]
        self._noise_at[rows] = at + 1
        return self._noise[rows, at]
