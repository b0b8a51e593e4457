"""`irb140 demo`: the project's main job in a few minutes on 2 cores.

1. Plans the lap with the three planners (eq. (10) bound, the paper's Bezier, the
   time-optimal toppra profile) and writes the planners' comparison (Figs. 3-5).
2. For each preset (default on v1: `paper` and `industrial`), on the same unseen robots
   (`reset(seed=S + i)`, i < episodes, S = 100000: disjoint from every training, tuning
   and validation seed):

   | version | policies | reference (/ref) |
   |---|---|---|
   | v1, v2 | orbital PD+ at the paper's gains, the version's agents | the best tuned baseline |
   | v0 | PD+, orbital PD+, computed torque, best-fixed-gains, the v0 agents | orbital PD+ |

   The best tuned baseline of a preset is the one the version's shipped benchmark
   (`irb140_agents/pretrained/benchmark_v<N>.json`, `irb140 benchmark` on the 50
   evaluation robots 100000-100049 a preset) ranks first; at the default seed the demo's
   robots are the first of those. A version or preset without that file's entry falls
   back on `irb140 evaluate`'s way
   (`irb140_agents.evaluation.evaluate.run_evaluation`): every tuned baseline but the oracle runs on
   the demo's robots and the one of lowest mean score is the reference.
3. Prints one table per preset (each policy's score and its ratio to the reference) and
   a summary of the ratios, and writes report.json and one figure per preset,
   `evaluation_<preset>.png`, whose title names the env id and the preset.

Default size: 8 robots, 3 laps, 2 presets on v1 and v2, 3-5 policies a preset.
"""

from __future__ import annotations

import re
import time
from collections.abc import Sequence
from pathlib import Path
from typing import Any

import numpy as np

from irb140_env.files import write_json

__all__ = [
    "run_demo",
    "demo_policies",
    "demo_presets",
    "default_demo_env_id",
    "demo_env_id",
    "demo_env_ids",
    "shipped_best_baselines",
    "plot_preset",
    "preset_figure",
    "format_summary",
    "DEMO_POLICIES",
    "DEMO_PRESETS",
    "DEMO_EPISODES",
]

DEMO_POLICIES = (
    "pdplus",
    "orbital",
    "computed-torque",
    "best-fixed-gains",
    "pretrained:gains",
    "pretrained:residual",
)
"""The v0 demo's policies (its reference is orbital PD+)."""
DEMO_POLICIES_BY_VERSION: dict[int, tuple[str, ...]] = {0: DEMO_POLICIES}
"""A version's own demo line-up (else: orbital PD+ and the version's shipped agents)."""
DEMO_PRESETS: dict[int, tuple[str, ...]] = {
    0: ("paper",),
    1: ("paper", "industrial"),
    2: ("paper", "industrial"),
}
"""The presets a version's demo runs by default."""
DEMO_EPISODES = 8
"""Robots per policy and preset by default (the CPU time grows ~2.8 s a robot: 10 robots
took 67 s of CPU warm, 6 took 56 s)."""


def demo_policies(env_id: str) -> tuple[list[str], list[str]]:
    """(policies the demo evaluates on `env_id`, shipped agents it lacks): on v0
    `DEMO_POLICIES`; on later versions orbital PD+ and the version's shipped agents
    (`irb140_agents.policies.PRETRAINED_BY_VERSION`). The reference comes on top (`run_demo`)."""
    from ..env_versions import env_version
    from ..policies import PRETRAINED, PRETRAINED_BY_VERSION

    version = env_version(env_id)
    agents = [f"pretrained:{name}" for name in PRETRAINED_BY_VERSION.get(version, ())]
    wanted = list(DEMO_POLICIES_BY_VERSION.get(version, ("orbital", *agents)))
    missing = [
        s
        for s in wanted
        if s.startswith("pretrained:") and not PRETRAINED[s.split(":")[1]].is_file()
    ]
    return [s for s in wanted if s not in missing], missing


def shipped_best_baselines(env_id: str) -> tuple[dict[str, str], str | None]:
    """({preset: best tuned baseline} of `env_id`'s shipped benchmark, its file name), or
    ({}, None) where the version ships none."""
    import json

    from ..env_versions import env_version
    from ..policies import PRETRAINED_DIR

    path = PRETRAINED_DIR / f"benchmark_v{env_version(env_id)}.json"
    if not path.is_file():
        return {}, None
    presets = json.loads(path.read_text())["presets"]
    return {preset: entry["best_baseline"] for preset, entry in presets.items()}, path.name


def demo_env_ids() -> list[str]:
    """The ids the demo runs: one a version, `IRB140/CircleTracking-vN`."""
    import irb140_env

    from ..env_versions import FAMILY

    return [i for i in irb140_env.ENV_IDS if re.fullmatch(rf"{re.escape(FAMILY)}-v\d+", i)]


def default_demo_env_id() -> str:
    """The demo's default version: the newest one whose tuned baselines and shipped
    agents are both present (the demo is agents against the bar); else the tools' default
    (`irb140_agents.env_versions.latest_env_id`). A version whose bar ships before its agents
    (v2 until its agents are trained) is reached with `--env-id`."""
    from ..env_versions import env_version, latest_env_id
    from ..policies import pretrained_agents

    newest = latest_env_id()
    for candidate in sorted(demo_env_ids(), key=env_version, reverse=True):
        if env_version(candidate) <= env_version(newest) and pretrained_agents(candidate):
            return candidate
    return newest


def demo_env_id(env_id: str | None = None) -> str:
    """`env_id` (default: `default_demo_env_id()`) if it is one of `demo_env_ids()`.

    Raises:
        ValueError: any other id, naming it and the choices.
    """
    from ..env_versions import bare_id

    if env_id is None:
        return default_demo_env_id()
    if bare_id(env_id) not in demo_env_ids():
        raise ValueError(
            f"--env-id {env_id!r}: the demo runs every policy of one version; choose from "
            f"{demo_env_ids()}"
        )
    return bare_id(env_id)


def demo_presets(env_id: str, presets: Sequence[str] | None = None) -> list[str]:
    """`presets` (default: `DEMO_PRESETS` of the version), each checked against the
    version's presets (`irb140_agents.env_versions.check_preset`), repeats dropped.

    Raises:
        ValueError: an unknown preset, naming it and the version's choices.
    """
    from ..env_versions import check_preset, env_version

    chosen = list(presets) if presets else list(DEMO_PRESETS.get(env_version(env_id), ("paper",)))
    return [check_preset(env_id, preset) for preset in dict.fromkeys(chosen)]


def run_demo(
    out: str | Path = "demo_out",
    episodes: int = DEMO_EPISODES,
    randomization: str | Sequence[str] | None = None,
    seed: int = 100_000,
    progress: bool = True,
    laps: int = 3,
    env_id: str | None = None,
) -> dict[str, Any]:
    """Plan the lap, evaluate the demo's policies on each preset, print the tables, write
    `out`/report.json and the figures (module docstring). Returns the report.

    Args:
        randomization: a preset or several (default: `DEMO_PRESETS` of the version).
        env_id: `IRB140/CircleTracking-vN` (default: the latest version).

    Raises:
        ValueError: an unknown env id or preset (before any work).
    """
    from irb140_env.planning.joint_path import JointPath
    from irb140_env.planning.paths import Circle
    from irb140_env.planning.planners import PLANNERS, plan
    from irb140_env.planning.plots import plot_planning

    from .evaluate import format_table, run_evaluation

    env_id = demo_env_id(env_id)
    presets = demo_presets(
        env_id, [randomization] if isinstance(randomization, str) else randomization
    )
    specs, missing = demo_policies(env_id)
    out = Path(out)
    out.mkdir(parents=True, exist_ok=True)
    start = time.perf_counter()
    joint_path = JointPath(Circle())
    profiles = {}
    print("1. Planning the lap (r = 0.2 m circle, nominal robot)")
    for name in PLANNERS:
        t0 = time.perf_counter()
        profiles[name] = plan(name, joint_path)
        print(
            f"   {name:<15} lap {profiles[name].period_s:.4f} s  "
            f"(planned in {time.perf_counter() - t0:.2f} s)"
        )
    figures = [str(p) for p in plot_planning(joint_path, list(profiles.values()), out)]
    print(
        f"2. Tracking the time-optimal lap on {env_id}: {episodes} unseen robots per preset "
        f"(seeds {seed}..{seed + episodes - 1}), {laps} laps, presets {', '.join(presets)}"
    )
    if missing:
        print(f"   (not shipped, skipped: {', '.join(missing)})")
    if _kernel_cache_empty():
        print(
            "   (first run after install: Numba compiles the simulator's kernels first, about "
            "30 s of CPU, once; later runs load them from its cache)"
        )
    best, benchmark = shipped_best_baselines(env_id)
    evaluations: dict[str, Any] = {}
    for preset in presets:
        t0 = time.perf_counter()
        reference = {}
        if preset in best:
            reference = {
                "reference": best[preset],
                "reference_rule": f"the best tuned baseline of {preset!r} on the benchmark's "
                f"evaluation robots, {benchmark}",
            }
        report, per_policy = run_evaluation(
            specs, episodes, preset, seed, laps=laps, progress=progress, env_id=env_id,
            **reference,
        )  # fmt: skip
        traces = _reference_trace(report, env_id, preset, seed, laps)
        print()
        print(format_table(report))
        figures.append(str(plot_preset(report, per_policy, out, reference_trace=traces)))
        report["wall_time_s"] = round(time.perf_counter() - t0, 1)
        evaluations[preset] = report
    if len(evaluations) > 1:
        print()
        print(format_summary(evaluations))
    from ..provenance import provenance

    result = {
        "provenance": provenance(),
        "env_id": env_id,
        "episodes": episodes,
        "seed": seed,
        "seeds": [seed, seed + episodes - 1],
        "laps": laps,
        "presets": evaluations,
        "skipped": missing,
        "planners": {name: {"period_s": p.period_s} for name, p in profiles.items()},
        "figures": figures,
        "wall_time_s": round(time.perf_counter() - start, 1),
    }
    write_json(out / "report.json", result)
    print(f"3. Wrote {out}/report.json and the figures:")
    for path in figures:
        print(f"   {path}")
    print(f"   ({result['wall_time_s']:.0f} s)")
    return result


def _kernel_cache_empty() -> bool:
    """Whether Numba's cache holds none of irb140_env's compiled kernels yet (the first
    run after install compiles them; False also when it cannot tell: the check reads
    Numba's cache locator, not a public API)."""
    import sys

    try:
        from numba.core.dispatcher import Dispatcher

        import irb140_env.sim.batch  # noqa: F401 - loads the kernels' modules

        caches = [
            value._cache
            for name, module in list(sys.modules.items())
            if name.startswith("irb140_env.") and module is not None
            for value in vars(module).values()
            if isinstance(value, Dispatcher)
        ]
        return bool(caches) and not any(Path(c._cache_file._index_path).is_file() for c in caches)
    except Exception:  # noqa: BLE001 - another Numba: say nothing
        return False


def _reference_trace(
    report: dict[str, Any], env_id: str, preset: str, seed: int, laps: int
) -> Any | None:
    """The flange trace of the reference on the first robot, when the reference is not
    among the policies (`run_evaluation` records the policies' traces only)."""
    from ..policies import resolve_policy
    from .loop import evaluate_policy

    reference = report.get("reference")
    if not reference or reference.get("listed"):
        return None
    policy = resolve_policy(reference["policy"], env_id, preset)
    _, (episode,) = evaluate_policy(
        policy, [seed], randomization=preset, laps=laps, record_traces=1, env_id=env_id
    )
    return episode


def format_summary(evaluations: dict[str, dict[str, Any]]) -> str:
    """Each policy's score over its preset's reference's, one column a preset (the
    reference's name under the preset)."""
    presets = list(evaluations)
    rows: dict[str, dict[str, float]] = {}
    for preset, report in evaluations.items():
        for entry in report["policies"]:
            ratio = entry.get("ratio_to_reference")
            if ratio is not None:
                rows.setdefault(entry["label"], {})[preset] = ratio
    references = {p: (r.get("reference") or {}).get("label", "-") for p, r in evaluations.items()}
    width = max(12, *(len(p) for p in presets), *(len(r) for r in references.values()))
    name_width = max(len("policy"), *(len(n) for n in rows)) if rows else len("policy")
    lines = [
        "Score / the preset's reference (lower is better; < 1 beats it):",
        f"{'policy':<{name_width}}" + "".join(f"  {p:>{width}}" for p in presets),
        f"{'(reference)':<{name_width}}" + "".join(f"  {references[p]:>{width}}" for p in presets),
    ]
    for name, ratios in rows.items():
        cells = "".join(
            f"  {(f'{ratios[p]:.3f}' if p in ratios else '-'):>{width}}" for p in presets
        )
        lines.append(f"{name:<{name_width}}{cells}")
    return "\n".join(lines)


def plot_preset(
    report: dict[str, Any],
    per_policy: dict[str, list[Any]],
    folder: str | Path,
    reference_trace: Any | None = None,
) -> Path:
    """Write `preset_figure` to `folder`/evaluation_<preset>.png (atomically)."""
    import matplotlib.pyplot as plt

    from irb140_env.files import save_figure

    fig = preset_figure(report, per_policy, reference_trace)
    path = Path(folder) / f"evaluation_{report['randomization']}.png"
    save_figure(fig, path, dpi=90)
    plt.close(fig)
    return path


def preset_figure(
    report: dict[str, Any], per_policy: dict[str, list[Any]], reference_trace: Any | None = None
) -> Any:
    """One preset's figure: the RMS path error per robot of the reference and every
    policy (box plot), and on the first robot the path error over time and the flange's
    x-y trace (radial error magnified). The title names the env id, the preset, the
    robots and the laps; one legend below the panels, outside every axes."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    from matplotlib.patches import Patch

    from irb140_env.planning.paths import Circle

    reference = report.get("reference")
    entries = [e for e in report["policies"]]
    traces = {e["policy"]: per_policy[e["policy"]][0] for e in entries if e["policy"] in per_policy}
    if reference and reference.get("entry"):
        entries.insert(0, reference["entry"])
        if reference_trace is not None:
            traces = {reference["policy"]: reference_trace, **traces}
    labels = {e["policy"]: e.get("label", e["policy"]) for e in entries}
    if reference:
        labels[reference["policy"]] = f"{reference['label']} (reference)"
    colors = {e["policy"]: f"C{i % 10}" for i, e in enumerate(entries)}

    fig, (ax0, ax1, ax2) = plt.subplots(
        1, 3, figsize=(15, 5.2), layout="constrained", width_ratios=(1.1, 1.2, 1)
    )
    data = [e["path_error_rms_mm_per_episode"] for e in entries]
    boxes = ax0.boxplot(data, showmeans=True, patch_artist=True)
    for patch, entry in zip(boxes["boxes"], entries, strict=True):
        patch.set(facecolor=colors[entry["policy"]], alpha=0.45)
    ax0.set_xticks(
        range(1, len(entries) + 1),
        [labels[e["policy"]].replace(" (reference)", " *") for e in entries],
        rotation=25,
        ha="right",
    )
    ax0.set_yscale("log")
    ax0.set(
        ylabel="RMS path error per robot [mm]",
        title=f"RMS path error on {report['episodes']} robots (* reference)",
    )
    ax0.grid(True, which="both", alpha=0.3)

    circle = Circle()
    r, (x0, y0, _) = circle.radius_m, circle.center_m
    magnify = 5.0
    theta = np.linspace(-np.pi, np.pi, 400)
    ax2.plot(x0 + r * np.cos(theta), y0 + r * np.sin(theta), "k--", lw=1)
    for name, episode in traces.items():
        if episode.trace_m is None:
            continue
        t = np.arange(1, len(episode.trace_m) + 1) * 0.004
        error_mm = np.array([circle.distance(p) for p in episode.trace_m]) * 1e3
        ax1.plot(t, np.maximum(error_mm, 1e-4), lw=0.9, color=colors[name])
        dx, dy = episode.trace_m[:, 0] - x0, episode.trace_m[:, 1] - y0
        radius = np.hypot(dx, dy)
        scale = (r + magnify * (radius - r)) / np.maximum(radius, 1e-9)
        ax2.plot(x0 + dx * scale, y0 + dy * scale, lw=0.9, color=colors[name])
    ax1.set(
        xlabel="time [s]", ylabel="path error [mm]", title=f"path error, robot {report['seeds'][0]}"
    )
    ax1.set_yscale("log")
    ax1.grid(True, which="both", alpha=0.3)
    ax2.set(
        xlabel="x [m]",
        ylabel="y [m]",
        title=f"flange, radial error x{magnify:g} (dashed: circle)",
    )
    ax2.set_aspect("equal")
    handles = [Patch(color=colors[e["policy"]], label=labels[e["policy"]]) for e in entries]
    fig.legend(handles=handles, loc="outside lower center", ncols=min(len(handles), 5))
    fig.suptitle(
        f"{report['env_id']}, randomization {report['randomization']!r}: "
        f"{report['episodes']} unseen robots (seeds {report['seeds'][0]}-{report['seeds'][1]}), "
        f"{report['laps']} laps"
    )
    return fig
