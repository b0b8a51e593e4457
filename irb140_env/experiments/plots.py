"""Figures of a closed-loop run, after the paper's Figs. 6-10 (PNG files, headless)."""

from __future__ import annotations

from collections.abc import Sequence
from pathlib import Path

import numpy as np

from ..files import save_figure
from .log import SimulationLog

__all__ = ["plot_run", "plot_sync_error_sweep"]

_JOINT_COLOURS = ("tab:blue", "tab:green", "tab:red")


def _pyplot():
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    return plt


def plot_run(log: SimulationLog, directory: str | Path, stem: str, title: str = "") -> list[Path]:
    """Write `<stem>_task.png` (flange path in the x-y plane and x, y, z against time, as
    Figs. 6-9), `<stem>_joint.png` (q against the time-based q*, dashed) and
    `<stem>_errors.png` (path error [mm] and ‖Y‖ [rad] against time) into `directory`.

    Returns:
        The paths written.
    """
    plt = _pyplot()
    directory = Path(directory)
    directory.mkdir(parents=True, exist_ok=True)
    t = log.time_s
    written = []

    fig, (top, right) = plt.subplots(1, 2, figsize=(11, 4.5))
    circle = log.reference_flange_m
    angle = np.linspace(-np.pi, np.pi, 400)
    centre = np.array([0.65, 0.0])
    radius = np.median(np.hypot(circle[:, 0] - centre[0], circle[:, 1] - centre[1]))
    top.plot(
        centre[0] + radius * np.cos(angle), radius * np.sin(angle), "r-", lw=1, label="desired"
    )
    top.plot(log.flange_m[:, 0], log.flange_m[:, 1], "b-", lw=0.8, label="flange")
    top.set_aspect("equal")
    top.set_xlabel("x [m]")
    top.set_ylabel("y [m]")
    top.legend(loc="upper right", fontsize=8)
    top.set_title("task space (top view)")
    for i, axis in enumerate("xyz"):
        right.plot(t, log.flange_m[:, i], color=_JOINT_COLOURS[i], lw=1, label=axis)
        right.plot(t, circle[:, i], "--", color=_JOINT_COLOURS[i], lw=0.8)
    right.set_xlabel("t [s]")
    right.set_ylabel("flange position [m] (dashed: x*(t), y*(t), z*(t))")
    right.legend(fontsize=8)
    fig.suptitle(title)
    fig.tight_layout()
    written.append(directory / f"{stem}_task.png")
    save_figure(fig, written[-1], dpi=110)
    plt.close(fig)

    fig, ax = plt.subplots(figsize=(7, 4.5))
    for i in range(3):
        ax.plot(t, log.q[:, i], color=_JOINT_COLOURS[i], lw=1, label=f"q{i + 1}")
        ax.plot(t, log.reference_q[:, i], "--", color=_JOINT_COLOURS[i], lw=0.8)
    ax.set_xlabel("t [s]")
    ax.set_ylabel("joint angle [rad] (dashed: q*(t))")
    ax.legend(fontsize=8)
    ax.set_title(title or "joint space")
    fig.tight_layout()
    written.append(directory / f"{stem}_joint.png")
    save_figure(fig, written[-1], dpi=110)
    plt.close(fig)

    fig, (ax1, ax2) = plt.subplots(2, 1, figsize=(7, 5.5), sharex=True)
    ax1.semilogy(t, np.maximum(log.path_error_mm, 1e-5), lw=0.8)
    ax1.axhline(1.0, color="k", ls=":", lw=0.8)
    ax1.set_ylabel("path error [mm]")
    ax2.semilogy(t, np.maximum(log.sync_error_norm, 1e-9), lw=0.8)
    ax2.set_ylabel("‖Y‖ [rad] (eq. 17)")
    ax2.set_xlabel("t [s]")
    ax1.set_title(title)
    fig.tight_layout()
    written.append(directory / f"{stem}_errors.png")
    save_figure(fig, written[-1], dpi=110)
    plt.close(fig)
    return written


def plot_sync_error_sweep(
    logs: Sequence[SimulationLog],
    labels: Sequence[str],
    path: str | Path,
    title: str = "",
) -> Path:
    """‖Y‖ against time for several runs (a parameter sweep, as Fig. 10)."""
    plt = _pyplot()
    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    fig, ax = plt.subplots(figsize=(7, 4.5))
    for log, label in zip(logs, labels, strict=True):
        ax.plot(log.time_s, log.sync_error_norm, lw=0.9, label=label)
    ax.set_xlabel("t [s]")
    ax.set_ylabel("‖Y‖ [rad] (eq. 17)")
    ax.set_title(title)
    ax.legend(fontsize=8)
    fig.tight_layout()
    save_figure(fig, path, dpi=110)
    plt.close(fig)
    return path
