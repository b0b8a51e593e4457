"""`irb140 evaluate`: several policies on the same seeded robots, a table, JSON, plots."""

from __future__ import annotations

import time
from collections.abc import Sequence
from pathlib import Path
from typing import Any

import numpy as np

from ..policies import resolve_policy
from .loop import EpisodeMetrics, evaluate_policy

__all__ = [
    "one_torch_thread",
    "run_evaluation",
    "usable_policies",
    "resolve_policies",
    "reference_candidates",
    "short_name",
    "format_table",
    "plot_evaluation",
    "write_json",
    "paired_comparison",
]

TABLE_WIDTH = 100
"""The printed table's width limit [characters]."""
ORBITAL = "orbital"
"""Orbital PD+ at the paper's gains: v0's reference (v0 has few tuned baselines)."""
BEST_TUNED = "best-tuned"
"""`run_evaluation(reference=...)`'s default on v1 and later: the best tuned baseline."""
TABLE_COLUMNS = (
    ("score_mm_mean", "score", "{:.3f}"),
    ("ratio_to_reference", "/ref", "{:.3f}"),
    ("path_error_rms_mm_mean", "RMS", "{:.3f}"),
    ("path_error_rms_mm_std", "± std", "{:.3f}"),
    ("path_error_max_mm_worst", "max", "{:.2f}"),
    ("path_speed_ratio_mean", "speed", "{:.3f}"),
    ("termination_rate", "term.", "{:.2f}"),
    ("torque_saturation_mean", "τ sat.", "{:.3f}"),
    ("speed_saturation_mean", "q̇ sat.", "{:.3f}"),
)
"""(key, title, format) of the printed columns after the policy's; the JSON keeps the
rest (median, sync error, torques, chatter, per-episode figures)."""
GENERIC_STEMS = ("agent", "model", "best_model")
"""File stems that say nothing: such a file is named by its folder."""


def short_name(spec: str) -> str:
    """A policy's name in tables: `pretrained:` dropped; a path its folder's name (a
    folder, or a file called agent.zip, model.zip or best_model.zip) or its file stem."""
    if spec.startswith("pretrained:"):
        return spec.removeprefix("pretrained:")
    from ..baselines.analytic import is_baseline

    if is_baseline(spec):
        return spec
    path = Path(spec)
    if path.suffix == ".zip":
        return path.parent.name if path.stem in GENERIC_STEMS and path.parent.name else path.stem
    return path.name or spec


def _labels(specs: Sequence[str]) -> list[str]:
    """`short_name` of each spec, a repeated one numbered (#2, #3, ...)."""
    labels, seen = [], {}
    for spec in specs:
        label = short_name(spec)
        seen[label] = seen.get(label, 0) + 1
        labels.append(label if seen[label] == 1 else f"{label}#{seen[label]}")
    return labels


def usable_policies(
    names: Sequence[str], env_id: str, preset: str | None, tuned_file: str | Path | None = None
) -> tuple[list[str], dict[str, str]]:
    """The `names` that resolve (`resolve_policy` on `preset`'s tuned values) and whose
    env builds on `env_id`, in order, and the others with the reason each does not."""
    from .loop import make_env

    usable, skipped = [], {}
    for name in names:
        try:
            policy = resolve_policy(name, env_id, preset, tuned_file)
            make_env({**policy.env_kwargs, "laps": 1}, env_id=env_id)
            usable.append(name)
        except ValueError as error:
            skipped[name] = str(error)
    return usable, skipped


def reference_candidates(
    env_id: str, randomization: Any, tuned_file: str | Path | None = None
) -> tuple[list[str], dict[str, str]]:
    """The tuned baselines (`irb140_agents.baselines.analytic.TUNED_BASELINES`, the oracle excluded)
    that resolve and build for `randomization` on `env_id` (as `irb140 benchmark` keeps them),
    and the others with the reason each does not (a mixture or dict of ranges has no
    tuned entry: none then)."""
    from ..baselines.analytic import TUNED_BASELINES

    names = [name for name in TUNED_BASELINES if name != "oracle"]
    if not isinstance(randomization, str):
        reason = "tuned values are per preset; this randomization is none"
        return [], dict.fromkeys(names, reason)
    return usable_policies(names, env_id, randomization, tuned_file)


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
    from ..baselines.analytic import is_baseline
    from ..env_versions import bare_id, check_env_id, check_preset, env_version, latest_env_id
    from .loop import policy_env_id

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


def one_torch_thread() -> None:
    """Agents' inference on one torch thread, if torch is loaded (a trained agent among
    the policies): the batched physics already keeps every core busy, and torch's own
    worker threads spinning beside it made a 10-robot evaluation of one agent 10x slower
    on 2 cores (measured: 27 s against 1.7 s). Nothing to do without an agent."""
    import sys

    torch = sys.modules.get("torch")
    if torch is not None:
        torch.set_num_threads(1)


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
    reference: str | None = BEST_TUNED,
    reference_rule: str = "given",
) -> tuple[dict[str, Any], dict[str, list[EpisodeMetrics]]]:
    """Evaluate every SPEC on the robots `reset(seed=seed + i)`, i < episodes, of
    `env_id` (see `resolve_policies`), as one batch per policy where its base controller
    allows (`traces` robots run in the single env to record their flange trace), and
    compare each with a reference on the same robots by the benchmark's score
    (`irb140_env.envs.score.episode_scores`, penalty the env's `path_error_limit_mm`).

    `reference`: `BEST_TUNED` (default) — on v1 and later the preset's best tuned
    baseline: every baseline of `reference_candidates` is evaluated on the same robots
    and the one of lowest mean score is the reference; on v0 (few tuned baselines), and
    where none builds, orbital PD+. Another SPEC: that policy, `reference_rule` saying
    why (the report's `reference.rule`). None: no reference.
    A reference not among `specs` is evaluated too, its entry kept in
    `report["reference"]["entry"]` (`report["policies"]` holds the specs' alone, in
    their order) and printed first by `format_table`; every candidate's mean score,
    RMS, speed/plan and termination rate are in `report["reference"]["candidates"]`.

    Each entry gains `score_mm_mean`, `scores_mm` (per robot), `label` (its short name,
    `short_name`) and `ratio_to_reference` (its mean score over the reference's);
    `improvement_vs_orbital` (1 − mean RMS path error / orbital PD+'s) where orbital PD+
    ran (always on v0, on v1 when it is among `specs`).

    Raises:
        ValueError: an unknown policy, preset or env id, or a bad model file (resolved
            before any episode).
    """
    from ..baselines.tuned_store import tuned_file_for
    from .loop import env_score

    if episodes < 1:
        raise ValueError(f"--episodes must be >= 1, got {episodes}")
    started = time.perf_counter()
    specs = list(dict.fromkeys(specs))
    env_id, policies = resolve_policies(specs, env_id, randomization, tuned_file)
    one_torch_thread()
    candidates, skipped, rule = [], {}, None
    if reference == BEST_TUNED:
        # A version whose tuned baselines ship (v1 on) is measured against its best one;
        # one without (v0, or a version still being tuned) against the paper's controller.
        tuned = Path(tuned_file) if tuned_file is not None else tuned_file_for(env_id)
        if tuned.is_file():
            candidates, skipped = reference_candidates(env_id, randomization, tuned_file)
            rule = f"the best tuned baseline of {randomization!r} by mean score"
        if not candidates:
            candidates = [ORBITAL]
            rule = "orbital PD+ at the paper's gains" + (
                " (no tuned baseline builds)" if tuned.is_file() else ""
            )
    elif reference is not None:
        candidates, rule = [reference], reference_rule
    extra = [name for name in candidates if name not in specs]
    if extra:
        _, more = resolve_policies(extra, env_id, randomization, tuned_file)
        policies += more
    names = [*specs, *extra]
    seeds = [seed + i for i in range(episodes)]
    score = env_score(env_id=env_id)
    bar = None
    if progress:
        from tqdm import tqdm

        bar = tqdm(total=episodes * len(policies), desc="evaluate", unit="ep", leave=False)
    entries, per_policy = {}, {}
    try:
        for name, policy in zip(names, policies, strict=True):
            if bar is not None:
                bar.set_postfix_str(short_name(policy.name))
            summary, metrics = evaluate_policy(
                policy,
                seeds,
                randomization=randomization,
                laps=laps,
                record_traces=traces if name in specs else 0,
                progress=None if bar is None else (lambda: bar.update(1)),
                env_id=env_id,
                batch=batch,
            )
            summary["env"] = {k: v for k, v in policy.env_kwargs.items() if k != "randomization"}
            for key in ("tuned_on", "note"):
                if getattr(policy, key, None) is not None:
                    summary[key] = getattr(policy, key)
            scores = score.of(summary)
            summary["score_mm_mean"] = float(scores.mean())
            summary["scores_mm"] = [round(float(s), 6) for s in scores]
            entries[name] = summary
            per_policy[name] = metrics
    finally:
        if bar is not None:
            bar.close()
    best = min(candidates, key=lambda n: entries[n]["score_mm_mean"]) if candidates else None
    listed = ([best] if best in extra else []) + specs
    for label, name in zip(_labels(listed), listed, strict=True):
        entries[name]["label"] = label
        if best is not None:
            reference_score = entries[best]["score_mm_mean"]
            ratio = entries[name]["score_mm_mean"] / reference_score if reference_score else 1.0
            entries[name]["ratio_to_reference"] = ratio
    orbital = entries[ORBITAL]["path_error_rms_mm_mean"] if ORBITAL in entries else None
    if orbital is not None:
        for name in listed:
            entries[name]["improvement_vs_orbital"] = (
                1.0 - entries[name]["path_error_rms_mm_mean"] / orbital
            )
    from ..provenance import provenance

    report = {
        "provenance": provenance(),
        "env_id": env_id,
        "episodes": episodes,
        "randomization": randomization,
        "seed": seed,
        "seeds": [seeds[0], seeds[-1]],
        "laps": laps,
        "penalty_mm": score.penalty_mm,
        "score_rule": score.statement(),
        "reference": None
        if best is None
        else {
            "policy": best,
            "label": entries[best]["label"],
            "rule": rule,
            "score_mm_mean": entries[best]["score_mm_mean"],
            "listed": best in specs,
            # the reference's own entry where it is not among the policies
            "entry": None if best in specs else entries[best],
            "candidates": {
                name: {
                    key: entries[name][key]
                    for key in (
                        "score_mm_mean",
                        "path_error_rms_mm_mean",
                        "path_speed_ratio_mean",
                        "termination_rate",
                    )
                }
                for name in candidates
            },
            "skipped": skipped,
        },
        "policies": [entries[name] for name in specs],
        "wall_time_s": round(time.perf_counter() - started, 1),
    }
    if orbital is not None:
        report["orbital_path_error_rms_mm_mean"] = orbital
    return report, {name: per_policy[name] for name in specs}


def _width(text: str) -> int:
    """Printed width of `text` (combining marks, as in q̇, take no column)."""
    import unicodedata

    return sum(not unicodedata.combining(c) for c in text)


def _pad(text: str, width: int, left: bool) -> str:
    fill = " " * max(0, width - _width(text))
    return text + fill if left else fill + text


def _cut(text: str, width: int) -> str:
    return text if _width(text) <= width else text[: max(1, width - 1)] + "…"


def format_table(report: dict[str, Any], width: int = TABLE_WIDTH) -> str:
    """The report as a plain-text table at most `width` characters wide: one row per
    policy (its short name, cut with … where needed), the reference named above it."""
    import textwrap

    reference = report.get("reference")
    shown = list(report["policies"])
    if reference and reference.get("entry"):
        shown.insert(0, {**reference["entry"], "reference": True})
    columns = [c for c in TABLE_COLUMNS if all(c[0] in e for e in shown)]
    rows = [[fmt.format(e[key]) for key, _, fmt in columns] for e in shown]
    widths = [
        max(_width(title), *(_width(r[i]) for r in rows)) for i, (_, title, _) in enumerate(columns)
    ]
    names = [e.get("label", short_name(e["policy"])) for e in shown]
    names = [f"{n} *" if e.get("reference") else n for n, e in zip(names, shown, strict=True)]
    # the header's combining marks (q̇) take no column but a character: fit both counts
    marks = sum(len(title) - _width(title) for _, title, _ in columns)
    room = width - sum(widths) - 2 * len(widths) - marks
    name_width = max(6, min(room, max(_width("policy"), *(_width(n) for n in names))))

    def line(first: str, cells: list[str]) -> str:
        parts = [_pad(_cut(first, name_width), name_width, True)]
        parts += [_pad(c, w, False) for c, w in zip(cells, widths, strict=True)]
        return "  ".join(parts).rstrip()

    wrap = textwrap.TextWrapper(width=width, subsequent_indent="  ")
    lines = wrap.wrap(
        f"{report.get('env_id', '')}: {report['episodes']} robots, "
        f"randomization={report['randomization']!r}, seeds "
        f"{report['seeds'][0]}..{report['seeds'][1]}, {report['laps']} laps each"
    )
    if reference:
        candidates = len(reference.get("candidates", {}))
        among = f"; of {candidates} evaluated on these robots" if candidates > 1 else ""
        added = bool(reference.get("entry"))
        lines += wrap.wrap(
            f"reference (/ref): {reference['label']}, {reference['rule']} "
            f"({reference['score_mm_mean']:.3f} mm{among})"
            + ("; * = added as the reference" if added else "")
        )
    lines += wrap.wrap(
        "score, RMS (± std over robots), max: path error [mm] (score: the benchmark's, "
        "lower is better); speed: progress over the plan's; term.: share terminated; "
        "τ sat., q̇ sat.: share of steps at the torque limit, at the drives' speed clamp"
    )
    lines.append(line("policy", [title for _, title, _ in columns]))
    lines += [line(n, r) for n, r in zip(names, rows, strict=True)]
    for entry, name in zip(shown, names, strict=True):
        if entry.get("note"):
            lines += wrap.wrap(f"note: {name}: {entry['note']}")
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
    label = {e["policy"]: e.get("label", short_name(e["policy"])) for e in report["policies"]}
    fig, ax = plt.subplots(figsize=(1.6 + 1.3 * len(names), 3.8))
    data = [[e.path_error_rms_mm for e in per_policy[n]] for n in names]
    ax.boxplot(data, showmeans=True)
    ax.set_xticks(
        range(1, len(names) + 1), [label.get(n, n) for n in names], rotation=20, ha="right"
    )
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
        ax1.plot(t, error_mm, lw=1, label=label.get(name, name))
        dx, dy = episode.trace_m[:, 0] - x0, episode.trace_m[:, 1] - y0
        radius = np.hypot(dx, dy)
        scale = (r + magnify * (radius - r)) / np.maximum(radius, 1e-9)
        ax2.plot(x0 + dx * scale, y0 + dy * scale, lw=1, label=label.get(name, name))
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
