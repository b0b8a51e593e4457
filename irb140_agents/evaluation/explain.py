"""`irb140 evaluate --explain POLICY`: does a gain-scheduling policy schedule?

`explain_policy` runs one deterministic episode of a policy whose actions scale the base
controller's gains (action mode "gains" or "gains+residual") on each evaluation robot,
all robots as one batch (`irb140_agents.evaluation.loop.run_batch`, recording the applied gains
`info["kp"]`, `info["kd"]` and the lap position `info["theta"]` at every step), and
reports three views of the gains it applied:

1. Within the lap: per joint, the mean ln(multiplier) of Kp and Kd (multiplier =
   applied gain / base gain) in each of `bins` equal bins of the lap position
   θ ∈ [-π, π), averaged over the robots (each robot's bin mean first, then the mean
   over robots; printed as exp, the geometric-mean multiplier), and the within-lap
   spread: the standard deviation over the bins of these bin means of ln(multiplier).
   0 means the gains do not move along the lap; a spread s means the gains typically
   differ from their lap mean by a factor of about e^s.
2. Between robots: per joint, the mean and standard deviation over robots of each
   robot's episode-mean ln(multiplier).
3. Correlation with the robot: Pearson r, with scipy.stats.pearsonr's two-sided p value,
   over the n robots, of each robot's episode-mean Kp [N m/rad] and Kd [N m s/rad], per
   joint, with its drawn parameters: payload mass [kg], link-3 mass [kg] (without the
   payload), the gear stiffness scale (stiffness / the env's nominal; the mean over the
   joints and the gain's own joint's) and the computational delay [samples]. A parameter
   or a gain that is the same on every robot has no correlation: r = p = nan, with the
   reason ("constant parameter", "constant gain").

   The mean over robots of each robot's own spread is given beside it (the spread of
   the robot-averaged profile also picks up robots that drove only part of the lap).

Means and standard deviations are taken about a value of the data (the smallest): a
constant gain's mean is that gain exactly and a constant profile's spread exactly 0,
not a rounding residue.

Only the steps of each robot's own episode count (a robot that terminates early
contributes the part of the lap it drove). Numpy only at import: scipy for the p values
and matplotlib for the figure load when used; a trained policy brings its own torch.
"""

from __future__ import annotations

import math
import warnings
from collections.abc import Sequence
from pathlib import Path
from typing import Any

import numpy as np

from irb140_env.files import save_figure, write_json

__all__ = [
    "SCHEDULING_MODES",
    "THETA_BINS",
    "PARAMETERS",
    "check_scheduling",
    "explain_policy",
    "analyse",
    "format_explanation",
    "plot_explanation",
    "write_explanation",
]

SCHEDULING_MODES = ("gains", "gains+residual")
"""The action modes whose actions scale the gains."""
THETA_BINS = 12
"""Bins of the lap position: 30° each, ~18 control steps per bin and lap."""
PARAMETERS = {
    "payload_kg": "payload mass [kg]",
    "link3_mass_kg": "link-3 mass [kg]",
    "gear_stiffness_scale": "gear stiffness / nominal, mean over joints",
    "gear_stiffness_scale_joint": "gear stiffness / nominal, the gain's joint",
    "delay_samples": "computational delay [samples]",
}
"""The robot parameters the gains are correlated with (key: meaning [unit])."""
_COLUMNS = {
    "payload_kg": "payload",
    "link3_mass_kg": "link-3 mass",
    "gear_stiffness_scale": "stiffness",
    "gear_stiffness_scale_joint": "own stiffness",
    "delay_samples": "delay",
}
MIN_ROBOTS_FOR_CORRELATION = 3
_GAINS = ("kp", "kd")
_GAIN_UNITS = {"kp": "N m/rad", "kd": "N m s/rad"}
_UNIT_SUFFIX = {"kp": "nm_rad", "kd": "nm_s_rad"}
FIGURE_SUFFIXES = (".png", ".pdf", ".svg")
"""`plot_explanation` writes a path with one of these endings as the figure file."""


def check_scheduling(name: str, action_mode: str) -> None:
    """Raise ValueError unless `action_mode` schedules the gains."""
    if action_mode not in SCHEDULING_MODES:
        raise ValueError(
            f"--explain needs a gain-scheduling policy (action mode "
            f"{' or '.join(repr(m) for m in SCHEDULING_MODES)}); {name} has action mode "
            f"{action_mode!r}"
        )


def _reference(x: np.ndarray, axis: int | None) -> np.ndarray:
    """A value of each slice (its smallest finite one; 0 where it has none)."""
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", RuntimeWarning)  # an all-NaN slice
        ref = np.nanmin(x, axis=axis, keepdims=True) if x.size else np.zeros((1,) * x.ndim)
    return np.where(np.isfinite(ref), ref, 0.0)


def _mean(x: np.ndarray, axis: int | None = None) -> np.ndarray:
    """NaN-ignoring mean about a value of each slice: exact for a constant slice."""
    x = np.asarray(x, dtype=float)
    ref = _reference(x, axis)
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", RuntimeWarning)  # an all-NaN slice: NaN
        mean = np.nanmean(x - ref, axis=axis, keepdims=True)
    out = ref + mean
    return out.reshape(()) if axis is None else np.squeeze(out, axis=axis)


def _std(x: np.ndarray, axis: int | None = None) -> np.ndarray:
    """NaN-ignoring population standard deviation: exactly 0 for a constant slice."""
    x = np.asarray(x, dtype=float)
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", RuntimeWarning)
        return np.nanstd(x - _reference(x, axis), axis=axis)


def _robot_parameters(start: dict[str, Any], nominal: Any) -> dict[str, Any]:
    params, sensors = start["plant_params"], start["sensors"]
    stiffness = np.asarray(params.gear_stiffness_nm_rad) / np.asarray(nominal.gear_stiffness_nm_rad)
    return {
        "payload_kg": float(params.payload.mass_kg),
        "link3_mass_kg": float(params.links[2].mass_kg),
        "gear_stiffness_scale": float(_mean(stiffness)),
        "gear_stiffness_scale_per_joint": [float(v) for v in stiffness],
        "delay_samples": int(sensors.delay_steps),
        "preset": start.get("preset"),  # a mixture's draw (None: dict ranges)
    }


def analyse(
    kp: Sequence[np.ndarray],
    kd: Sequence[np.ndarray],
    theta: Sequence[np.ndarray],
    parameters: Sequence[dict[str, Any]],
    base_kp: np.ndarray,
    base_kd: np.ndarray,
    bins: int = THETA_BINS,
) -> dict[str, Any]:
    """The three views (module docstring) of the gains applied to n robots.

    Args:
        kp, kd: per robot, the applied gains at each step, (steps_i, 3) [N m/rad,
            N m s/rad].
        theta: per robot, the lap position after each step, (steps_i,) [rad].
        parameters: per robot, `payload_kg`, `link3_mass_kg`, `gear_stiffness_scale`,
            `gear_stiffness_scale_per_joint` (3,), `delay_samples`.
        base_kp, base_kd: the base gains the multipliers refer to, (3,).
        bins: bins of θ over [-π, π).

    Returns:
        `n` (robots), `within_lap`, `between_robots`, `correlations` (a list),
        `largest_correlation` (None when no r is defined; with `tests`, the number of
        defined r, and `p_bonferroni` = min(1, p · tests)) and per robot `robot_means`.
    """
    n = len(kp)
    if not (len(kd) == len(theta) == len(parameters) == n) or n < 1:
        raise ValueError("need the same number (>= 1) of robots in kp, kd, theta, parameters")
    base = {"kp": np.asarray(base_kp, dtype=float), "kd": np.asarray(base_kd, dtype=float)}
    gains = {"kp": [np.asarray(k, dtype=float) for k in kp]}
    gains["kd"] = [np.asarray(k, dtype=float) for k in kd]
    edges = np.linspace(-np.pi, np.pi, bins + 1)
    centres = 0.5 * (edges[:-1] + edges[1:])
    within: dict[str, Any] = {"bins": bins, "theta_edges_rad": edges, "theta_centres_rad": centres}
    between: dict[str, Any] = {}
    robot_means: dict[str, np.ndarray] = {}
    for name in _GAINS:
        log_m = [np.log(g / base[name]) for g in gains[name]]
        # (robots, bins, 3): each robot's mean ln m in each bin (NaN where it never was)
        per_bin = np.full((n, bins, 3), np.nan)
        for i, (values, th) in enumerate(zip(log_m, theta, strict=True)):
            wrapped = np.mod(np.asarray(th, dtype=float) + np.pi, 2 * np.pi) - np.pi
            index = np.clip(np.searchsorted(edges, wrapped, side="right") - 1, 0, bins - 1)
            for b in np.unique(index):
                per_bin[i, b] = _mean(values[index == b], axis=0)
        profile = _mean(per_bin, axis=0)  # (bins, 3): the mean over robots
        within[f"log_{name}_bin_mean"] = profile
        within[f"{name}_multiplier_bin_geomean"] = np.exp(profile)
        within[f"{name}_bin_geomean_{_UNIT_SUFFIX[name]}"] = np.exp(profile) * base[name]
        within[f"{name}_spread_log"] = _std(profile, axis=0)  # (3,)
        within[f"{name}_spread_log_per_robot_mean"] = np.array(
            [float(_mean(_std(per_bin[:, :, j], axis=1))) for j in range(3)]
        )
        episode_log = np.array([_mean(v, axis=0) for v in log_m])  # (robots, 3)
        between[f"log_{name}_mean"] = _mean(episode_log, axis=0)
        between[f"log_{name}_std"] = _std(episode_log, axis=0)
        robot_means[f"log_{name}_multiplier"] = episode_log
        robot_means[f"{name}_mean"] = np.array([_mean(g, axis=0) for g in gains[name]])
    correlations = _correlations(robot_means, parameters)
    defined = [c for c in correlations if c["r"] is not None and math.isfinite(c["r"])]
    largest = dict(max(defined, key=lambda c: abs(c["r"]))) if defined else None
    if largest is not None:
        # the largest of len(defined) tests: its p value times their number (Bonferroni)
        largest["tests"] = len(defined)
        largest["p_bonferroni"] = min(1.0, largest["p"] * len(defined))
    return {
        "n": n,
        "within_lap": within,
        "between_robots": between,
        "correlations": correlations,
        "largest_correlation": largest,
        "robot_means": robot_means,
    }


def _correlations(
    robot_means: dict[str, np.ndarray], parameters: Sequence[dict[str, Any]]
) -> list[dict[str, Any]]:
    n = len(parameters)
    rows = []
    for parameter in PARAMETERS:
        for name in _GAINS:
            for j in range(3):
                if parameter == "gear_stiffness_scale_joint":
                    x = np.array([p["gear_stiffness_scale_per_joint"][j] for p in parameters])
                else:
                    x = np.array([p[parameter] for p in parameters], dtype=float)
                y = robot_means[f"{name}_mean"][:, j]
                row = {"gain": name, "joint": j + 1, "parameter": parameter, "n": n}
                note = None
                if n < MIN_ROBOTS_FOR_CORRELATION:
                    note = f"needs >= {MIN_ROBOTS_FOR_CORRELATION} robots"
                elif np.ptp(x) == 0:
                    note = "constant parameter"
                elif not np.isfinite(y).all():
                    note = "non-finite gain"
                elif np.ptp(y) == 0:
                    note = "constant gain"
                if note is None:
                    from scipy import stats

                    result = stats.pearsonr(x, y)
                    row.update(r=float(result.statistic), p=float(result.pvalue), note=None)
                else:
                    row.update(r=float("nan"), p=float("nan"), note=note)
                rows.append(row)
    return rows


def explain_policy(
    spec: str,
    episodes: int = 20,
    randomization: str = "paper",
    seed: int | None = None,
    laps: int = 3,
    env_id: str | None = None,
    tuned_file: str | Path | None = None,
    bins: int = THETA_BINS,
    policy: Any = None,
) -> dict[str, Any]:
    """Run `spec`'s policy (or `policy`, named `spec`) on the robots `reset(seed=seed +
    i)`, i < episodes (default seed `irb140_agents.training.config.EVALUATE_SEED`: the
    evaluation robots, never the training ones) of `env_id` with `laps` laps, as one batch,
    and analyse the gains it applied (`analyse`).

    Returns:
        The report: the run's settings, `analyse`'s views, and per robot its seed,
        steps, termination, parameters and episode-mean gains (`robots`).

    Raises:
        ValueError: an unknown policy, preset or env id, or a policy that does not
            schedule the gains (resolved before any episode).
    """
    from ..training.config import EVALUATE_SEED
    from .evaluate import resolve_policies
    from .loop import make_batch_env, run_batch

    if episodes < 1:
        raise ValueError(f"--episodes must be >= 1, got {episodes}")
    if int(bins) != bins or bins < 2:
        raise ValueError(f"bins must be an integer >= 2, got {bins!r}")
    seed = EVALUATE_SEED if seed is None else int(seed)
    if policy is None:
        env_id, (policy,) = resolve_policies([spec], env_id, randomization, tuned_file)
    else:
        from .loop import policy_env_id

        env_id = policy_env_id(policy, env_id)
    check_scheduling(spec, str(policy.env_kwargs.get("action_mode", "gains")))
    env_kwargs = {**policy.env_kwargs, "laps": laps, "init": "orbit"}
    env_kwargs["randomization"] = randomization
    seeds = [seed + i for i in range(episodes)]
    vec_env = make_batch_env(env_kwargs, episodes, env_id)
    try:
        env = vec_env.task
        check_scheduling(spec, env.action_mode)
        base_kp, base_kd = np.asarray(env.kp, float), np.asarray(env.kd, float)
        nominal = env.nominal
        metrics = run_batch(vec_env, policy, seeds, record=("kp", "kd", "theta"))
    finally:
        vec_env.close()
    parameters = [_robot_parameters(m.recorded["start"], nominal) for m in metrics]
    views = analyse(
        [m.recorded["kp"] for m in metrics],
        [m.recorded["kd"] for m in metrics],
        [m.recorded["theta"] for m in metrics],
        parameters,
        base_kp,
        base_kd,
        bins,
    )
    means = views.pop("robot_means")
    robots = [
        {
            "seed": m.seed,
            "steps": m.steps,
            "terminated": m.terminated,
            "termination_reason": m.termination_reason,
            "path_error_rms_mm": m.path_error_rms_mm,
            "kp_mean_nm_rad": means["kp_mean"][i],
            "kd_mean_nm_s_rad": means["kd_mean"][i],
            "log_kp_multiplier_mean": means["log_kp_multiplier"][i],
            "log_kd_multiplier_mean": means["log_kd_multiplier"][i],
            "parameters": parameters[i],
        }
        for i, m in enumerate(metrics)
    ]
    return {
        "policy": spec,
        "env_id": env_id,
        "action_mode": env.action_mode,
        "randomization": randomization,
        "episodes": episodes,
        "seed": seed,
        "seeds": [seeds[0], seeds[-1]],
        "laps": laps,
        "base_kp_nm_rad": base_kp,
        "base_kd_nm_s_rad": base_kd,
        "terminated": int(sum(m.terminated for m in metrics)),
        **views,
        "robots": robots,
    }


# ----------------------------------------------------------------------------- output
def _fmt(value: float, spec: str = "{:.3f}") -> str:
    return "nan" if value is None or not math.isfinite(value) else spec.format(value)


def _table(header: list[str], rows: list[list[str]]) -> list[str]:
    widths = [max(len(h), *(len(r[i]) for r in rows)) for i, h in enumerate(header)]
    lines = ["  ".join(h.rjust(w) for h, w in zip(header, widths, strict=True))]
    lines += ["  ".join(c.rjust(w) for c, w in zip(r, widths, strict=True)) for r in rows]
    return lines


def format_explanation(report: dict[str, Any]) -> str:
    """The report as plain-text tables (what `irb140 evaluate --explain` prints)."""
    within, between = report["within_lap"], report["between_robots"]
    lines = [
        f"{report['policy']} on {report['env_id']} (action mode {report['action_mode']!r}): "
        f"{report['episodes']} robots, randomization={report['randomization']!r}, seeds "
        f"{report['seeds'][0]}..{report['seeds'][1]}, {report['laps']} laps each, "
        f"{report['terminated']} terminated early",
        f"base gains Kp {np.round(report['base_kp_nm_rad'], 3).tolist()} N m/rad, "
        f"Kd {np.round(report['base_kd_nm_s_rad'], 3).tolist()} N m s/rad; "
        "multipliers = applied / base",
        "",
        f"1. Within the lap: multiplier per θ bin ({within['bins']} bins), exp of the mean "
        "ln(multiplier) over the bin's steps, then over robots",
    ]
    header = ["θ [deg]", *(f"Kp{j}" for j in (1, 2, 3)), *(f"Kd{j}" for j in (1, 2, 3))]
    rows = []
    for b, centre in enumerate(within["theta_centres_rad"]):
        row = [f"{np.degrees(centre):+.0f}"]
        for name in _GAINS:
            row += [_fmt(v, "{:.3g}") for v in within[f"{name}_multiplier_bin_geomean"][b]]
        rows.append(row)
    spread, per_robot = ["spread"], ["per robot"]
    for name in _GAINS:
        spread += [_fmt(v) for v in within[f"{name}_spread_log"]]
        per_robot += [_fmt(v) for v in within[f"{name}_spread_log_per_robot_mean"]]
    lines += _table(header, [*rows, spread, per_robot])
    lines += [
        "   spread: std over the bins of the bin means of ln(multiplier) (0: the gains do not "
        "move along the lap); per robot: the mean of each robot's own spread",
        "",
        "2. Between robots: each robot's episode-mean ln(multiplier), mean ± std over robots",
    ]
    rows = []
    for name in _GAINS:
        for j in range(3):
            mean, std = between[f"log_{name}_mean"][j], between[f"log_{name}_std"][j]
            rows.append(
                [
                    f"{name.capitalize()}{j + 1}",
                    _fmt(mean),
                    _fmt(std),
                    _fmt(math.exp(mean), "{:.3g}"),
                ]
            )
    lines += _table(["gain", "mean ln m", "std", "exp(mean)"], rows)
    lines += [
        "",
        f"3. Correlation over robots: Pearson r (two-sided p) of each robot's episode-mean "
        f"gain with its parameters, n = {report['n']}",
    ]
    cells: dict[tuple[str, int, str], dict[str, Any]] = {
        (c["gain"], c["joint"], c["parameter"]): c for c in report["correlations"]
    }
    rows = []
    for name in _GAINS:
        for j in (1, 2, 3):
            row = [f"{name.capitalize()}{j}"]
            for parameter in PARAMETERS:
                c = cells[(name, j, parameter)]
                row.append(
                    f"{c['r']:+.2f} ({c['p']:.2g})"
                    if c["note"] is None
                    else {"constant parameter": "const. param", "constant gain": "const. gain"}.get(
                        c["note"], c["note"]
                    )
                )
            rows.append(row)
    lines += _table(["gain", *_COLUMNS.values()], rows)
    lines += [f"   {_COLUMNS[key]}: {key}, {meaning}" for key, meaning in PARAMETERS.items()]
    lines.append("   const.: the same on every robot (r undefined)")
    largest = report["largest_correlation"]
    if largest is None:
        lines.append("largest |r|: none defined (every gain or parameter constant over robots)")
    else:
        lines.append(
            f"largest |r|: {largest['gain'].capitalize()} joint {largest['joint']} with "
            f"{largest['parameter']} ({PARAMETERS[largest['parameter']]}): "
            f"r = {largest['r']:+.3f}, p = {largest['p']:.2g} (x {largest['tests']} tests: "
            f"{largest['p_bonferroni']:.2g}), n = {largest['n']}"
        )
    lines.append(
        "largest within-lap spread [ln m]: "
        + ", ".join(
            f"{name.capitalize()}{int(np.argmax(within[f'{name}_spread_log'])) + 1} "
            f"{_fmt(float(np.max(within[f'{name}_spread_log'])))}"
            for name in _GAINS
        )
    )
    return "\n".join(lines)


def _jsonable(value: Any) -> Any:
    if isinstance(value, dict):
        return {k: _jsonable(v) for k, v in value.items()}
    if isinstance(value, list | tuple):
        return [_jsonable(v) for v in value]
    if isinstance(value, np.ndarray):
        return _jsonable(value.tolist())
    if isinstance(value, np.generic):
        return _jsonable(value.item())
    if isinstance(value, float) and not math.isfinite(value):
        return None  # JSON has no NaN
    return value


def write_explanation(report: dict[str, Any], path: str | Path) -> None:
    """The whole report as JSON (NaN written as null), with its provenance (the commit,
    the machine and the time)."""
    from ..provenance import provenance

    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    write_json(path, _jsonable({**report, "provenance": provenance()}))


def plot_explanation(report: dict[str, Any], path: str | Path) -> Path:
    """A figure: the mean Kp and Kd multipliers per joint against θ (left), and each
    robot's episode-mean gain against the parameter of the largest |r| (right).

    `path`: a file (.png, .pdf, .svg) or a folder (then `explain.png` in it)."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    import matplotlib.ticker

    path = Path(path)
    if path.suffix.lower() not in FIGURE_SUFFIXES:
        path = path / "explain.png"
    path.parent.mkdir(parents=True, exist_ok=True)
    within = report["within_lap"]
    fig, (ax1, ax2) = plt.subplots(1, 2, figsize=(11, 4.2))
    centres = np.degrees(within["theta_centres_rad"])
    for name, style in (("kp", "-o"), ("kd", "--s")):
        for j in range(3):
            ax1.plot(
                centres,
                within[f"{name}_multiplier_bin_geomean"][:, j],
                style,
                color=f"C{j}",
                ms=3,
                label=f"{name.capitalize()} joint {j + 1}",
            )
    ax1.set_yscale("log")
    ax1.yaxis.set_major_formatter(matplotlib.ticker.FormatStrFormatter("%g"))
    ax1.yaxis.set_minor_formatter(matplotlib.ticker.FormatStrFormatter("%g"))
    ax1.set(
        xlabel="lap position θ [deg]",
        ylabel="gain multiplier (geometric mean over robots)",
        title=f"{report['policy']}: gains along the lap",
    )
    ax1.grid(True, which="both", alpha=0.3)
    ax1.legend(fontsize=7, ncol=2)
    largest = report["largest_correlation"]
    if largest is None:
        ax2.text(0.5, 0.5, "no gain varies with a parameter", ha="center", transform=ax2.transAxes)
        ax2.set_axis_off()
    else:
        parameter, name, j = largest["parameter"], largest["gain"], largest["joint"] - 1
        x = [
            r["parameters"]["gear_stiffness_scale_per_joint"][j]
            if parameter == "gear_stiffness_scale_joint"
            else r["parameters"][parameter]
            for r in report["robots"]
        ]
        key = "kp_mean_nm_rad" if name == "kp" else "kd_mean_nm_s_rad"
        y = np.array([r[key][j] for r in report["robots"]])
        ended = np.array([r["terminated"] for r in report["robots"]], dtype=bool)
        x = np.asarray(x, dtype=float)
        ax2.plot(x[~ended], y[~ended], "o", ms=4, color="C0", label="full episode")
        if ended.any():
            ax2.plot(x[ended], y[ended], "o", ms=4, mfc="none", color="C0", label="ended early")
        ax2.legend(fontsize=7)
        ax2.set(
            xlabel=PARAMETERS[parameter],
            ylabel=f"episode-mean {name.capitalize()} joint {j + 1} [{_GAIN_UNITS[name]}]",
            title=f"r = {largest['r']:+.3f}, p = {largest['p']:.2g}, n = {largest['n']}",
        )
        ax2.grid(True, alpha=0.3)
    fig.tight_layout()
    save_figure(fig, path, dpi=90)
    plt.close(fig)
    return path
