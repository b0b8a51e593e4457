"""The time-stamped record of a closed-loop run."""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

__all__ = ["SimulationLog"]


@dataclass
class SimulationLog:
    """Samples at the control instants t_k = k T, k = 0..N (N control steps taken).

    Attributes:
        time_s: t_k [s], (N + 1,).
        q: true joint positions [rad], (N + 1, 3).
        qd: true joint velocities [rad/s], (N + 1, 3).
        torque_nm: torque applied (after saturation) during [t_k, t_k+1) [N m], (N, 3).
        saturated: whether that torque was clipped, (N,).
        flange_m: true flange position [m], (N + 1, 3).
        theta: θ = Pr(q) of the true state, unwrapped, starting in [−π, π) [rad], (N + 1,).
        sync_error: y = q − Φ(θ) (eq. 17) [rad], (N + 1, 3).
        path_error_m: distance from the flange to the path [m], (N + 1,).
        reference_q: the time-based reference q*(t_k) [rad], (N + 1, 3).
        reference_flange_m: the flange at q*(t_k) [m], (N + 1, 3).
        drive_qd: speeds of the driven joints [rad/s, link units], (N + 1, 3): the rotors'
            θ̇_m on the flexible plant, q̇ on the rigid one (None: not recorded).
        speed_saturated: whether the drive's speed clamp acted during [t_k, t_k+1), (N,)
            (None: not recorded).
    """

    time_s: np.ndarray
    q: np.ndarray
    qd: np.ndarray
    torque_nm: np.ndarray
    saturated: np.ndarray
    flange_m: np.ndarray
    theta: np.ndarray
    sync_error: np.ndarray
    path_error_m: np.ndarray
    reference_q: np.ndarray
    reference_flange_m: np.ndarray
    drive_qd: np.ndarray | None = None
    speed_saturated: np.ndarray | None = None

    @property
    def steps(self) -> int:
        """Number of control steps N."""
        return int(self.torque_nm.shape[0])

    @property
    def path_error_mm(self) -> np.ndarray:
        """Path error [mm], (N + 1,)."""
        return self.path_error_m * 1e3

    @property
    def sync_error_norm(self) -> np.ndarray:
        """‖Y‖ [rad], (N + 1,)."""
        return np.linalg.norm(self.sync_error, axis=-1)

    def to_dict(self) -> dict[str, list]:
        """Plain lists, for JSON or numpy.savez."""
        return {k: np.asarray(v).tolist() for k, v in self.__dict__.items() if v is not None}
