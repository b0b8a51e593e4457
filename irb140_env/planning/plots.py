"""Figures of the planning layer, after the paper's Figs. 3-5 (PNG files)."""

from __future__ import annotations

from pathlib import Path

import numpy as np

from ..files import save_figure
from .joint_path import JointPath
from .profiles import VelocityProfile, velocity_bound

__all__ = ["plot_planning"]


def plot_planning(
    joint_path: JointPath,
    profiles: list[VelocityProfile],
    out_dir: str | Path,
) -> list[Path]:
    """Write fig3_joint_path.png (q*(θ)), fig4_phase_plane.png (h(θ) of every profile with
    the eq. (10) bound) and fig5_theta_of_time.png (θ*(t) of every profile) into `out_dir`.
    Returns the paths written."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    out = Path(out_dir)
    out.mkdir(parents=True, exist_ok=True)
    theta = np.linspace(-np.pi, np.pi, 2001)
    written = []

    fig, ax = plt.subplots(figsize=(6, 4))
    q = joint_path.phi(theta)
    for i, color in enumerate(("tab:blue", "tab:green", "tab:red")):
        ax.plot(theta, q[:, i], color=color, label=f"$q_{i + 1}^*$")
    ax.set(xlabel=r"$\theta$ [rad]", ylabel="joint angle [rad]", title="Joint path (Fig. 3)")
    ax.legend()
    ax.grid(alpha=0.3)
    written.append(_save(fig, out / "fig3_joint_path.png"))

    fig, ax = plt.subplots(figsize=(6, 4))
    ax.plot(
        theta,
        velocity_bound(joint_path, theta),
        color="tab:cyan",
        lw=2.5,
        alpha=0.6,
        label="bound, eq. (10)",
    )
    for profile in profiles:
        ax.plot(theta, profile.speed(theta), label=f"{profile.name} (T = {profile.period_s:.4f} s)")
    ax.set(
        xlabel=r"$\theta$ [rad]",
        ylabel=r"$\dot\theta$ [rad/s]",
        title="Velocity profiles in the phase plane (Fig. 4)",
    )
    ax.set_ylim(0, 1.3 * max(p.speed(theta).max() for p in profiles))
    ax.legend(fontsize=8)
    ax.grid(alpha=0.3)
    written.append(_save(fig, out / "fig4_phase_plane.png"))

    fig, ax = plt.subplots(figsize=(6, 4))
    for profile in profiles:
        t = np.linspace(0, profile.period_s, 500)
        ax.plot(t, profile.theta_at(t), label=f"{profile.name} (T = {profile.period_s:.4f} s)")
    ax.set(xlabel="t [s]", ylabel=r"$\theta^*(t)$ [rad]", title="Path coordinate in time (Fig. 5)")
    ax.legend(fontsize=8)
    ax.grid(alpha=0.3)
    written.append(_save(fig, out / "fig5_theta_of_time.png"))
    return written


def _save(fig, path: Path) -> Path:
    fig.tight_layout()
    save_figure(fig, path, dpi=120)
    import matplotlib.pyplot as plt

    plt.close(fig)
    return path
