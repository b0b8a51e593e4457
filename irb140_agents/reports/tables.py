"""The agent report's tables and model card (`irb140_agents.reports.agent_report`): the markdown
table of a report (`format_table`, also on the results pages), its known limits, and the
model card of a shipped agent (`model_card`)."""

from __future__ import annotations

import json
from collections.abc import Sequence
from typing import Any

from .stats import BAR_RATIO, BAR_SPEED

__all__ = ["format_table", "known_limits", "model_card"]

MIN_SEEDS = 3  # what the issue asks for; fewer is reported as a known limit


def _jsonable(value: Any) -> Any:
    return json.loads(json.dumps(value, default=lambda v: getattr(v, "tolist", lambda: str(v))()))


# --------------------------------------------------------------------------- tables
def _ci(pair: Sequence[float], fmt: str = "{:.3f}") -> str:
    return f"[{fmt.format(pair[0])}, {fmt.format(pair[1])}]"


def _number(value: float | None, fmt: str = "{:.3f}") -> str:
    """`value` formatted, "-" where it was not measured (no oracle in the baselines)."""
    return "-" if value is None else fmt.format(value)


def _bar_text(entry: dict[str, Any]) -> str:
    return "yes" if entry["bar"]["holds"] else "no"


def format_table(report: dict[str, Any]) -> str:
    """Markdown: one row per preset (agent across seeds against the best baseline),
    then one row per preset and seed."""
    ev = report["evaluation"]
    runs = report["runs"]
    lines = [
        f"{report['name']} on {report['env_id']}: {len(runs)} training seeds "
        f"({', '.join(str(r['seed']) for r in runs)}), {ev['episodes']} robots per preset "
        f"(seeds {ev['seeds'][0]}..{ev['seeds'][1]}), {_laps(ev['laps'])}.",
        f"{report['score_rule']}; {report['best_baseline_rule']}; bar: {report['bar_rule']}.",
        "",
        "| preset | best baseline (tuned on) | baseline score [mm] | agent score [mm] "
        "| agent IQM [mm] (95 % CI) | ratio (95 % CI) | oracle [mm] | gap closed | wins "
        "| term. agent / baseline | speed/plan | bar |",
        "|---|---|---|---|---|---|---|---|---|---|---|---|",
    ]
    for preset, entry in report["presets"].items():
        base, agent = entry["best_baseline"], entry["agent"]
        lines.append(
            f"| {preset} | {base['policy']} ({base['tuned_on']}) | {base['score_mean_mm']:.3f} "
            f"| {agent['score_mean_mm']:.3f} | {agent['score_iqm_mm']:.3f} "
            f"{_ci(agent['score_iqm_ci95_mm'])} | {agent['ratio']:.3f} "
            f"{_ci(agent['ratio_ci95'])} | {_number(base.get('oracle_score_mean_mm'))} "
            f"| {_number(agent.get('gap_closed'), '{:.2f}')} | {agent['win_rate']:.0%} "
            f"| {agent['termination_rate']:.2f} / {base['termination_rate']:.2f} "
            f"| {agent['path_speed_ratio_mean']:.3f} | {_bar_text(entry)} |"
        )
    lines += [
        "",
        "| preset | seed | mean RMS [mm] | term. | speed/plan | score [mm] | ratio (95 % CI) "
        "| gap closed | wins |",
        "|---|---|---|---|---|---|---|---|---|",
    ]
    for preset, entry in report["presets"].items():
        for row in entry["per_seed"]:
            lines.append(
                f"| {preset} | {row['seed']} | {row['path_error_rms_mm_mean']:.3f} "
                f"| {row['termination_rate']:.2f} | {row['path_speed_ratio_mean']:.3f} "
                f"| {row['score_mean_mm']:.3f} | {row['ratio']:.3f} {_ci(row['ratio_ci95'])} "
                f"| {_number(row.get('gap_closed'), '{:.2f}')} | {row['win_rate']:.0%} |"
            )
    median = report["median_run"]
    lines += [
        "",
        f"median seed: {median['seed']} (mean score over the presets "
        f"{median['score_mean_mm']:.3f} mm; by seed: "
        + ", ".join(f"{s}: {v:.3f}" for s, v in median["score_mean_mm_by_seed"].items())
        + ")",
    ]
    return "\n".join(lines)


def known_limits(report: dict[str, Any]) -> list[str]:
    """One line per preset where the bar fails (the measured values), and for too few
    seeds or presets left out."""
    from ..env_versions import presets_for

    lines = []
    for preset, entry in report["presets"].items():
        agent, base, bar = entry["agent"], entry["best_baseline"], entry["bar"]
        if bar["holds"]:
            continue
        reasons = []
        if not bar["ratio_ok"]:
            reasons.append(
                f"score ratio {agent['ratio']:.3f} (95 % CI {_ci(agent['ratio_ci95'])}) "
                f"> {BAR_RATIO} against {base['policy']}"
            )
        if not bar["termination_ok"]:
            reasons.append(
                f"termination rate {agent['termination_rate']:.3f} > the baseline's "
                f"{base['termination_rate']:.3f}"
            )
        if not bar["speed_ok"]:
            reasons.append(f"speed/plan {agent['path_speed_ratio_mean']:.4f} < {BAR_SPEED}")
        if bar["ratio_ok"]:
            reasons.append(
                f"(ratio {agent['ratio']:.3f}, 95 % CI {_ci(agent['ratio_ci95'])}, meets "
                f"{BAR_RATIO})"
            )
        lines.append(f"`{preset}`: bar not met: " + "; ".join(reasons))
    for preset, entry in report["presets"].items():
        agent = entry["agent"]
        if entry["bar"]["holds"] and not entry["bar"]["ratio_ci_high_ok"]:
            lines.append(
                f"`{preset}`: the bar holds at the point estimate (ratio {agent['ratio']:.3f}) "
                f"but the 95 % CI {_ci(agent['ratio_ci95'])} reaches above {BAR_RATIO}"
            )
    if len(report["runs"]) < MIN_SEEDS:
        lines.append(f"only {len(report['runs'])} training seed(s); {MIN_SEEDS} are asked for")
    missing = [p for p in presets_for(report["env_id"]) if p not in report["presets"]]
    if missing:
        lines.append(f"not evaluated on the preset(s) {', '.join(missing)}")
    return lines


def _yaml(value: Any, flow_lists: bool = True) -> str:
    import yaml

    flow = None if flow_lists else False  # None: lists of numbers on one line
    return yaml.safe_dump(_jsonable(value), sort_keys=False, default_flow_style=flow).rstrip()


def _laps(laps: int) -> str:
    return f"{laps} lap{'' if laps == 1 else 's'}"


def _recipe_line(config: dict[str, Any], median: dict[str, Any]) -> list[str]:
    """The card's line naming the shipped training config of the recipe, where one is."""
    from ..resources import shipped_config_for

    name = shipped_config_for(config)
    if name is None:
        return []
    return [
        f"Training config: `configs/{name}.yaml`; the shipped seed retrains with "
        f"`irb140 train --config configs/{name}.yaml --seed {median['seed']}`.",
        "",
    ]


def model_card(report: dict[str, Any], bundle: str | None = None, sha256: str | None = None) -> str:
    """The model card (markdown), generated from `report`."""
    from irb140_env.envs.randomization import preset_names

    config = report["config"]
    env_kwargs = report["env_kwargs"]
    median = report["median_run"]
    randomization = env_kwargs.get("randomization")
    mixture = (
        randomization["mixture"]
        if isinstance(randomization, dict) and "mixture" in randomization
        else None
    )
    names = preset_names(randomization)
    if len(names) > 1:
        weights = "equal weights" if mixture is None else f"weights {mixture}"
        training_presets = (
            ", ".join(f"`{p}`" for p in names) + f" (a mixture, {weights}; each episode "
            "draws its robot from one of them)"
        )
    else:
        training_presets = f"`{names[0]}`" if names else f"ranges {randomization!r}"
    ev = report["evaluation"]
    lines = [
        f"# {report['name']}: {config.get('algorithm')} "
        f"{env_kwargs.get('action_mode', '')} agent on {report['env_id']}",
        "",
        config.get("description", "").strip() or "(no description in the config)",
        "",
        *_recipe_line(config, median),
        "Generated by `scripts/agent_report.py` from the evaluation "
        f"`evaluation_{report['name']}.json`; every number below is read from it.",
        "",
        "## Use",
        "",
        "```python",
        "from irb140_agents.policies import resolve_policy",
        "",
        f'policy = resolve_policy("{bundle or report["name"] + ".zip"}")',
        "```",
        "",
        f"or `irb140 evaluate --env-id {report['env_id']} --policy "
        f"{bundle or report['name'] + '.zip'} --randomization wide`.",
        "",
    ]
    if sha256:
        lines += [f"`{bundle}` sha256: `{sha256}`", ""]
    lines += [
        "## Environment",
        "",
        f"env id: `{report['env_id']}`; env kwargs of the training config:",
        "",
        "```yaml",
        _yaml(env_kwargs),
        "```",
        "",
        "all constructor arguments of the training env (the config's over the defaults):",
        "",
        "```yaml",
        _yaml(report["env_arguments"]),
        "```",
        "",
        "## Training",
        "",
        f"- presets: {training_presets}",
        f"- seeds: {', '.join(str(r['seed']) for r in report['runs'])} (one run each); "
        "robots they trained or periodically evaluated on:",
    ]
    for run in report["runs"]:
        ranges = "; ".join(f"{what} {a}..{b}" for what, a, b in run["seed_ranges"])
        lines.append(f"  - seed {run['seed']}: {ranges}")
    lines += [
        f"- algorithm: {config.get('algorithm')}, policy {config.get('policy')}, "
        f"policy kwargs {config.get('policy_kwargs')}",
        f"- {config.get('n_envs')} envs ({config.get('vec_env')}), "
        f"{config.get('timesteps')} timesteps, normalize {config.get('normalize')}",
        "- hyperparameters:",
        "",
        "```yaml",
        _yaml(config.get("hyperparameters", {}), flow_lists=False),
        "```",
        "",
        "- wall time per run:",
    ]
    for run in report["runs"]:
        wall = "-" if run["wall_time_s"] is None else f"{run['wall_time_s']:.0f} s"
        lines.append(
            f"  - seed {run['seed']}: {wall} ({run['wall_time_source']}), "
            f"{run['timesteps']} steps, torch {run['torch'] or 'version not recorded'}"
        )
    walls = [r["wall_time_s"] for r in report["runs"] if r["wall_time_s"] is not None]
    if walls:
        lines.append(f"  - all {len(walls)} runs: {sum(walls) / 60:.1f} min of training")
    machine = report["machine"]
    lines += [
        f"- machine: {machine['platform']}, {machine['cpu_count']} CPUs ({machine['note']})",
        "",
        "## Evaluation",
        "",
        f"{ev['episodes']} unseen robots per preset (`reset(seed=s)`, s = "
        f"{ev['seeds'][0]}..{ev['seeds'][1]}), {_laps(ev['laps'])}, the same robots as the "
        "baselines' evaluation. Statistics: the IQM's CI is "
        f"{next(iter(report['presets'].values()))['agent']['score_iqm_method']} (the "
        "seed-to-seed uncertainty on these robots); the ratio's CI is "
        f"{next(iter(report['presets'].values()))['agent']['ratio_method']} (the "
        "uncertainty from the robot sample).",
        "",
        format_table(report),
        "",
        "## Shipped seed",
        "",
        f"The bundle is the run of training seed {median['seed']}, the median seed: "
        f"{median['rule']} ({median['score_mean_mm']:.3f} mm).",
        "",
        "## Known limits",
        "",
    ]
    limits = known_limits(report)
    lines += [f"- {line}" for line in limits] or [
        "- none: the bar holds on every evaluated preset."
    ]
    return "\n".join(lines) + "\n"
