"""The Denavit-Hartenberg chain of axes 1-3 with the wrist at zero (eq. 1), on a DH table
alone: what both the robot's parameters (`params`, the flange frame) and its kinematics
(`kinematics`) need, so that neither imports the other for it."""

from __future__ import annotations

import numpy as np

__all__ = ["chain_frames"]


def chain_frames(q: np.ndarray, dh: np.ndarray) -> np.ndarray:
    """Homogeneous transforms T_0^i of the DH frames 0..6 for axes 1-3 at q (..., 3)
    [rad] and the wrist at zero, by the plain chain product A_1 ... A_i, from the DH
    table `dh` (6, 4): (a [m], d [m], alpha [rad], theta offset [rad]) per row. Shape
    (..., 7, 4, 4)."""
    dh = np.asarray(dh)
    q = np.asarray(q, dtype=float)
    joint = np.zeros(q.shape[:-1] + (6,))
    joint[..., :3] = q
    theta = joint + dh[:, 3]
    ct, st = np.cos(theta), np.sin(theta)
    ca, sa = np.cos(dh[:, 2]), np.sin(dh[:, 2])
    a = np.zeros(q.shape[:-1] + (6, 4, 4))
    a[..., 0, 0], a[..., 0, 1], a[..., 0, 2], a[..., 0, 3] = ct, -st * ca, st * sa, dh[:, 0] * ct
    a[..., 1, 0], a[..., 1, 1], a[..., 1, 2], a[..., 1, 3] = st, ct * ca, -ct * sa, dh[:, 0] * st
    a[..., 2, 1], a[..., 2, 2], a[..., 2, 3] = sa, ca, dh[:, 1]
    a[..., 3, 3] = 1.0
    frames = np.empty(q.shape[:-1] + (7, 4, 4))
    frames[..., 0, :, :] = np.eye(4)
    for i in range(6):
        frames[..., i + 1, :, :] = frames[..., i, :, :] @ a[..., i, :, :]
    return frames
