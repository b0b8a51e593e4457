"""`irb140 evaluate`: several policies on the same seeded robots, a table, JSON, plots."""

from __future__ import annotations

from collections.abc import Sequence
from pathlib import Path
from typing import Any

import numpy as np

from .evaluation import EpisodeMetrics, evaluate_policy
from .policies import resolve_policy

__all__ = [
    "run_evaluation",
    "resolve_policies",
    "format_table",
    "plot_evaluation",
    "write_json",
    "paired_comparison",
]

TABLE_COLUMNS = (
    ("policy", "policy", "{}"),
    ("path_error_rms_mm_mean", "RMS path [mm]", "{:.3f}"),
    ("path_error_rms_mm_std", "± std", "{:.3f}"),
    ("path_error_rms_mm_median", "median", "{:.3f}"),
    ("path_error_max_mm_worst", "max [mm]", "{:.2f}"),
    ("sync_error_rms_mean", "sync [rad]", "{:.2e}"),
    ("torque_rms_mean", "τ RMS [N m]", "{:.1f}"),
    ("torque_max_ratio_worst", "max|τ|/τmax", "{:.2f}"),
    ("torque_saturation_mean", "τ sat.", "{:.3f}"),
    ("speed_saturation_mean", "q̇ sat.", "{:.3f}"),
    ("path_speed_ratio_mean", "speed/plan", "{:.3f}"),
    ("termination_rate", "term.", "{:.2f}"),
    ("improvement_vs_orbital", "vs orbital", "{:+.1%}"),
)


def resolve_policies(
    specs: Sequence[str],
    env_id: str | None = None,
    randomization: Any = "paper",
    tuned_file: str | Path | None = None,
) -> tuple[str, list[Any]]:
    """(env id, policies) for `specs`, resolved before any episode.

    The env id is `env_id`, else the one the trained agents among `specs` were trained
    on (when they agree), else the latest registered version. A trained agent of another
    version than the env id's is refused (its observations and actions mean other
    things there).

    Raises:
        ValueError: an unknown policy, preset or env id, a bad model file, a version
            mismatch, or a tuned baseline without a tuned entry.
    """
    from .baselines import is_baseline
    from .env_versions import bare_id, check_env_id, check_preset, env_version, latest_env_id
    from .evaluation import policy_env_id

    trained = {spec: resolve_policy(spec) for spec in specs if not is_baseline(spec)}
    if env_id is not None:
        env_id = check_env_id(env_id)
    else:
        versions = {policy_env_id(p) for p in trained.values()}
        env_id = versions.pop() if len(versions) == 1 else latest_env_id()
    if isinstance(randomization, str):
        check_preset(env_id, randomization)
    for spec, policy in trained.items():
        own = policy_env_id(policy)
        if env_version(own) != env_version(env_id):
            raise ValueError(
                f"policy {spec} was trained on {own}; evaluate it with --env-id "
                f"{bare_id(own)} (not {env_id})"
            )
        _check_action_mode(spec, policy, own, env_id)
    preset = randomization if isinstance(randomization, str) else None
    policies = [
        trained[spec] if spec in trained else resolve_policy(spec, env_id, preset, tuned_file)
        for spec in specs
    ]
    return env_id, policies


def _check_action_mode(spec: str, policy: Any, own: str, env_id: str) -> None:
    """Refuse an env id whose action mode (Gains, Residual, GainsResidual) is not the
    agent's: its actions have another size and meaning there."""
    import irb140_env

    wanted = irb140_env.ENV_IDS[env_id].get("action_mode")
    env_kwargs = getattr(policy, "env_kwargs", None) or {}
    acts = env_kwargs.get("action_mode", irb140_env.ENV_IDS[own].get("action_mode", "gains"))
    if wanted is not None and wanted != acts:
        shape = getattr(getattr(getattr(policy, "model", None), "action_space", None), "shape", "")
        raise ValueError(
            f"policy {spec} acts in action_mode {acts!r} (actions of shape {shape}); "
            f"{env_id} takes {wanted!r} actions: evaluate it with --env-id {own}"
        )


def run_evaluation(
    specs: Sequence[str],
    episodes: int,
    randomization: str = "paper",
    seed: int = 100_000,
    laps: int = 3,
    traces: int = 1,
    progress: bool = True,
    env_id: str | None = None,
    tuned_file: str | Path | None = None,
    batch: bool = True,
) -> tuple[dict[str, Any], dict[str, list[EpisodeMetrics]]]:
    """Evaluate every SPEC on the robots `reset(seed=seed + i)`, i < episodes, of
    `env_id` (see `resolve_policies`), as one batch per policy where its base controller
    allows (`traces` robots run in the single env to record their flange trace).

    `improvement_vs_orbital` = 1 − mean RMS path error / orbital PD+'s on the same robots
    (orbital PD+ is evaluated too if it is not among the specs; it is then not listed).

    Raises:
        ValueError: an unknown policy, preset or env id, or a bad model file (resolved
            before any episode).
    """
    if episodes < 1:
        raise ValueError(f"--episodes must be >= 1, got {episodes}")
    specs = list(dict.fromkeys(specs))
    extra_orbital = "orbital" not in specs
    env_id, policies = resolve_policies(
        [*specs, "orbital"] if extra_orbital else specs, env_id, randomization, tuned_file
    )
    seeds = [seed + i for i in range(episodes)]
    bar = None
    if progress:
        from tqdm import tqdm

        bar = tqdm(total=episodes * len(policies), desc="evaluate", unit="ep", leave=False)
    entries, per_policy = [], {}
    try:
        for policy in policies:
            if bar is not None:
                bar.set_postfix_str(policy.name)
            summary, metrics = evaluate_policy(
                policy,
                seeds,
                randomization=randomization,
                laps=laps,
                record_traces=traces,
                progress=None if bar is None else (lambda: bar.update(1)),
                env_id=env_id,
                batch=batch,
            )
            summary["env"] = {k: v for k, v in policy.env_kwargs.items() if k != "randomization"}
            for key in ("tuned_on", "note"):
                if getattr(policy, key, None) is not None:
                    summary[key] = getattr(policy, key)
            entries.append(summary)
            per_policy[policy.name] = metrics
    finally:
        if bar is not None:
            bar.close()
    orbital = next(e for e in entries if e["policy"] == "orbital")["path_error_rms_mm_mean"]
    for entry in entries:
        entry["improvement_vs_orbital"] = 1.0 - entry["path_error_rms_mm_mean"] / orbital
    if extra_orbital:
        entries = [e for e in entries if e["policy"] != "orbital"]
        per_policy.pop("orbital")
    report = {
        "env_id": env_id,
        "episodes": episodes,
        "randomization": randomization,
        "seed": seed,
        "seeds": [seeds[0], seeds[-1]],
        "laps": laps,
        "orbital_path_error_rms_mm_mean": orbital,
        "policies": entries,
    }
    return report, per_policy


def format_table(report: dict[str, Any]) -> str:
    header = [title for _, title, _ in TABLE_COLUMNS]
    rows = [
        [fmt.format(entry[key]) for key, _, fmt in TABLE_COLUMNS] for entry in report["policies"]
    ]
    widths = [max(len(h), *(len(r[i]) for r in rows)) for i, h in enumerate(header)]
    lines = [
        f"{report.get('env_id', '')}: {report['episodes']} robots, "
        f"randomization={report['randomization']!r}, seeds "
        f"{report['seeds'][0]}..{report['seeds'][1]}, {report['laps']} laps each",
        "  ".join(
            h.ljust(w) if i == 0 else h.rjust(w)
            for i, (h, w) in enumerate(zip(header, widths, strict=True))
        ),
    ]
    for row in rows:
        lines.append(
            "  ".join(
                c.ljust(w) if i == 0 else c.rjust(w)
                for i, (c, w) in enumerate(zip(row, widths, strict=True))
            )
        )
    lines += [f"note: {e['policy']}: {e['note']}" for e in report["policies"] if e.get("note")]
    return "\n".join(lines)


def plot_evaluation(
    report: dict[str, Any], per_policy: dict[str, list[EpisodeMetrics]], folder: str | Path
) -> list[Path]:
    """path_error_distribution.png (RMS path error per robot, per policy) and
    example_traces.png (the first robot: path error over time and the flange's x-y
    trace with its radial deviation magnified)."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    folder = Path(folder)
    folder.mkdir(parents=True, exist_ok=True)
    names = list(per_policy)
    fig, ax = plt.subplots(figsize=(1.6 + 1.3 * len(names), 3.8))
    data = [[e.path_error_rms_mm for e in per_policy[n]] for n in names]
    ax.boxplot(data, showmeans=True)
    ax.set_xticks(range(1, len(names) + 1), names, rotation=20, ha="right")
    ax.set_yscale("log")
    ax.set(
        ylabel="RMS path error per robot [mm]",
        title=f"{report['episodes']} robots, randomization={report['randomization']}",
    )
    ax.grid(True, which="both", alpha=0.3)
    fig.tight_layout()
    paths = [folder / "path_error_distribution.png"]
    from irb140_env.files import save_figure

    save_figure(fig, paths[0], dpi=90)
    plt.close(fig)

    from irb140_env.planning.paths import Circle

    circle = Circle()
    r, (x0, y0, _) = circle.radius_m, circle.center_m
    fig, (ax1, ax2) = plt.subplots(1, 2, figsize=(11, 4.2))
    magnify = 5.0
    theta = np.linspace(-np.pi, np.pi, 400)
    ax2.plot(x0 + r * np.cos(theta), y0 + r * np.sin(theta), "k--", lw=1, label="desired circle")
    for name in names:
        episode = per_policy[name][0]
        if episode.trace_m is None:
            continue
        t = np.arange(1, len(episode.trace_m) + 1) * 0.004
        error_mm = np.array([circle.distance(p) for p in episode.trace_m]) * 1e3
        ax1.plot(t, error_mm, lw=1, label=name)
        dx, dy = episode.trace_m[:, 0] - x0, episode.trace_m[:, 1] - y0
        radius = np.hypot(dx, dy)
        scale = (r + magnify * (radius - r)) / np.maximum(radius, 1e-9)
        ax2.plot(x0 + dx * scale, y0 + dy * scale, lw=1, label=name)
    ax1.set(xlabel="time [s]", ylabel="path error [mm]", title=f"robot seed {report['seeds'][0]}")
    ax1.set_yscale("log")
    ax1.grid(True, alpha=0.3)
    ax1.legend(fontsize=7)
    ax2.set(xlabel="x [m]", ylabel="y [m]", title=f"flange, radial error x{magnify:g}")
    ax2.set_aspect("equal")
    ax2.legend(fontsize=7, loc="upper right")
    fig.tight_layout()
    paths.append(folder / "example_traces.png")
    save_figure(fig, paths[1], dpi=90)
    plt.close(fig)
    return paths


def write_json(report: dict[str, Any], path: str | Path) -> None:
    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    from irb140_env.files import write_json as write_atomically

    write_atomically(path, report)


def paired_comparison(
    candidate_mm: Sequence[float],
    reference_mm: Sequence[float],
    confidence: float = 0.95,
    resamples: int = 10_000,
    seed: int = 0,
) -> dict[str, Any]:
    """`candidate` against `reference` on the same robots: the per-robot difference of
    their RMS path errors d_i = candidate_i − reference_i [mm] (negative: the candidate
    is more accurate), its mean with a bootstrap confidence interval (scipy's BCa,
    `resamples` resamples of the robots, seeded), the relative mean difference and the
    win rate (robots where the candidate is strictly better; ties counted apart).

    Raises:
        ValueError: lists of different lengths or shorter than 2.
    """
    from scipy import stats

    a = np.asarray(candidate_mm, dtype=float)
    b = np.asarray(reference_mm, dtype=float)
    if a.shape != b.shape or a.ndim != 1 or a.size < 2:
        raise ValueError(f"need two equally long lists of >= 2 robots, got {a.shape} and {b.shape}")
    d = a - b
    if np.ptp(d) == 0.0:  # no spread: the interval is the point (BCa is undefined)
        low = high = float(d[0])
    else:
        import inspect

        # scipy >= 1.15 names the generator `rng`, older ones `random_state`
        name = "rng" if "rng" in inspect.signature(stats.bootstrap).parameters else "random_state"
        result = stats.bootstrap(
            (d,),
            np.mean,
            confidence_level=confidence,
            n_resamples=resamples,
            method="BCa",
            **{name: np.random.default_rng(seed)},
        )
        low, high = float(result.confidence_interval.low), float(result.confidence_interval.high)
    return {
        "robots": int(d.size),
        "mean_difference_mm": float(d.mean()),
        "ci_low_mm": low,
        "ci_high_mm": high,
        "confidence": confidence,
        "relative_difference": float(d.mean() / b.mean()) if b.mean() > 0 else float("nan"),
        "win_rate": float(np.mean(d < 0)),
        "tie_rate": float(np.mean(d == 0)),
        "method": f"scipy.stats.bootstrap BCa, {resamples} resamples, seed {seed}",
    }
