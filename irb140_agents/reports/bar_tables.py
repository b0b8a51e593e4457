"""The tables of `docs/bar.md`, rendered from the shipped files, never typed.

- the budgets: every tuned baseline x preset of the tuned file
  (`configs/baselines_v<N>.yaml`): robots, laps, trials run of the budget, patience,
  warm start, training score;
- the feasibility of each preset's robots: `scripts/feasibility.py`'s JSON
  (`pretrained/feasibility_v<N>.json`);
- the results: `irb140 benchmark`'s JSON (`pretrained/benchmark_v<N>.json`), per preset
  every policy's score on the evaluation robots, its ratio to the best baseline, the share
  of the baseline-to-oracle gap it closes, terminations, speed/plan and chatter.

`render(page, tuned, benchmark, feasibility, suffix=...)` replaces the text between each
pair of markers ``<!-- begin NAME -->`` / ``<!-- end NAME -->`` of the page (NAME: budgets,
results, feasibility, each followed by `suffix`: "" for v1's sections, "-v2" for v2's);
`python -m irb140_agents.reports.bar_tables` rewrites `docs/bar.md` in place (atomically), and a
test fails when the committed page differs from what this renders.
"""

from __future__ import annotations

import re
import sys
from collections.abc import Callable
from pathlib import Path
from typing import Any

__all__ = [
    "POLICY_CELLS",
    "policy_table",
    "evaluation_table",
    "budgets_table",
    "results_table",
    "feasibility_rows",
    "feasibility_table",
    "render",
    "inputs",
    "main",
]

_MARKERS = "<!-- begin {name} -->\n(.*?)<!-- end {name} -->"


def budgets_table(tuned: dict[str, Any]) -> str:
    """Markdown: one row per preset and tuned baseline of a tuned file's data."""
    rows = [
        "| preset | baseline | robots x laps | trials run / budget | patience | start | "
        "training score [mm] |",
        "|---|---|---|---|---|---|---|",
    ]
    for preset, entries in tuned["presets"].items():
        for name, entry in entries.items():
            training, search = entry["training"], entry.get("search", {})
            start = search.get("start", "")
            warm = re.search(r"preset's tuned (.+?) values", start)
            rows.append(
                f"| {preset} | {name} | {training['robots']} x {training['laps']} | "
                f"{search.get('trials_run', search.get('trials'))} / {search.get('trials')} | "
                f"{search.get('patience') or '-'} | {warm.group(1) if warm else 'own start'} | "
                f"{training['objective_mm_mean']:.3f} |"
            )
    return "\n".join(rows) + "\n"


POLICY_CELLS: dict[str, Callable[[dict[str, Any]], str]] = {
    "policy": lambda r: f"`{r['policy']}`",
    "policy (kind)": lambda r: f"`{r['policy']}`{KIND_MARK.get(r['kind'], '')}",
    "kind": lambda r: r["kind"],
    "score": lambda r: f"{r['score_mm_mean']:.3f}",
    "ratio": lambda r: f"{r['ratio_to_best_baseline']:.3f}",
    "gap": lambda r: "-" if r.get("gap_closed") is None else f"{r['gap_closed']:.2f}",
    "termination": lambda r: f"{r['termination_rate']:.2f}",
    "speed": lambda r: f"{r['path_speed_ratio_mean']:.3f}",
    "rms": lambda r: f"{r['path_error_rms_mm_mean']:.3f}",
    "torque increment": lambda r: f"{r['torque_increment_mean']:.3f}",
    "chattering": lambda r: f"{r['chattering_rate']:.2f}",
}
"""The cells of a benchmark policy row (an entry of `report["presets"][p]["policies"]`)."""
KIND_MARK = {"agent": " (agent)", "oracle": " (oracle)"}


def policy_table(policies: list[dict[str, Any]], columns: list[tuple[str, str]]) -> list[str]:
    """Markdown lines: a table of `policies` by ascending score, one column per
    (header, `POLICY_CELLS` key) of `columns`."""
    lines = ["| " + " | ".join(header for header, _ in columns) + " |", "|" + "---|" * len(columns)]
    for row in sorted(policies, key=lambda r: r["score_mm_mean"]):
        lines.append("| " + " | ".join(POLICY_CELLS[key](row) for _, key in columns) + " |")
    return lines


def evaluation_table(policies: list[dict[str, Any]]) -> list[str]:
    """Markdown lines: the policies of an `irb140 evaluate` report (its order), with their
    path error, speed against the plan, saturation and termination."""
    lines = [
        "| policy | RMS path [mm] mean ± std | median | worst max [mm] | speed/plan "
        "| τ sat. | q̇ sat. | term. |",
        "|---|---|---|---|---|---|---|---|",
    ]
    for e in policies:
        name = e["policy"] + (f" (tuned on `{e['tuned_on']}`)" if e.get("note") else "")
        lines.append(
            f"| {name} | {e['path_error_rms_mm_mean']:.3f} ± {e['path_error_rms_mm_std']:.3f} "
            f"| {e['path_error_rms_mm_median']:.3f} | {e['path_error_max_mm_worst']:.2f} "
            f"| {e['path_speed_ratio_mean']:.3f} | {e['torque_saturation_mean']:.1%} "
            f"| {e.get('speed_saturation_mean', float('nan')):.1%} "
            f"| {e['termination_rate']:.0%} |"
        )
    return lines


def results_table(benchmark: dict[str, Any]) -> str:
    """Markdown: per preset, every policy of an `irb140 benchmark` report by score."""
    lines = [
        f"{benchmark['env_id']}, {benchmark['episodes']} evaluation robots per preset (reset "
        f"seeds {benchmark['seeds'][0]}-{benchmark['seeds'][1]}), {benchmark['laps']} laps; "
        f"{benchmark['score_rule']}.",
        "",
    ]
    for preset, entry in benchmark["presets"].items():
        lines += [
            f"**{preset}**: best baseline `{entry['best_baseline']}` "
            f"({entry['best_baseline_score_mm']:.3f} mm)"
            + (
                ""
                if entry.get("oracle_score_mm") is None
                else f", oracle {entry['oracle_score_mm']:.3f} mm"
            ),
            "",
            *policy_table(
                entry["policies"],
                [
                    ("policy", "policy"),
                    ("kind", "kind"),
                    ("score [mm]", "score"),
                    ("/ best baseline", "ratio"),
                    ("gap closed", "gap"),
                    ("term.", "termination"),
                    ("speed/plan", "speed"),
                    ("Δτ/τmax", "torque increment"),
                    ("chattering", "chattering"),
                ],
            ),
        ]
        lines.append("")
    return "\n".join(lines)


def feasibility_rows(
    feasibility: dict[str, Any], robots: bool = False, code_names: bool = False
) -> list[str]:
    """Markdown rows: per preset of `scripts/feasibility.py`'s JSON the share of feasible
    draws, the shares short of torque and of speed and the worst ratios per joint;
    `robots`: with the draws' count, `code_names`: preset names as code."""
    head = "| preset | robots | " if robots else "| preset | "
    rows = [
        head + "feasible | torque short | speed short | worst torque / τ_max per joint | "
        "worst motor speed / limit |",
        "|---|---|---|---|---|---|" + ("---|" if robots else ""),
    ]
    for name, row in feasibility["presets"].items():
        torque = ", ".join(f"{v:.2f}" for v in row["torque_ratio_max"])
        speed = ", ".join(f"{v:.3f}" for v in row["speed_ratio_max"])
        cells = [f"`{name}`" if code_names else name]
        cells += [str(row["robots"])] if robots else []
        cells += [
            f"{row['feasible_share']:.2f}",
            f"{row['torque_infeasible_share']:.2f}",
            f"{row['speed_infeasible_share']:.2f}",
            torque,
            speed,
        ]
        rows.append("| " + " | ".join(cells) + " |")
    return rows


def feasibility_table(feasibility: dict[str, Any]) -> str:
    """Markdown: per preset the share of feasible draws (`scripts/feasibility.py`'s JSON)."""
    intro = (
        f"{feasibility['presets'][next(iter(feasibility['presets']))]['robots']} draws per "
        f"preset (seed {feasibility['seed']}), lap at {feasibility['speed_ratio']:g} x the "
        f"plan, feed-forward within {feasibility['torque_margin']:g} x τ_max:"
    )
    return "\n".join([intro, "", *feasibility_rows(feasibility)]) + "\n"


def render(
    page: str,
    tuned: dict[str, Any],
    benchmark: dict[str, Any] | None,
    feasibility: dict[str, Any] | None = None,
    suffix: str = "",
) -> str:
    """`page` with the marked sections of one version re-rendered (see the module
    docstring): NAME + `suffix` for NAME in budgets, results, feasibility."""
    sections = {f"budgets{suffix}": budgets_table(tuned)}
    if benchmark is not None:
        sections[f"results{suffix}"] = results_table(benchmark)
    if feasibility is not None:
        sections[f"feasibility{suffix}"] = feasibility_table(feasibility)
    for name, text in sections.items():
        pattern = re.compile(_MARKERS.format(name=name), re.S)
        if not pattern.search(page):
            raise ValueError(f"the page has no <!-- begin {name} --> ... <!-- end {name} -->")
        page = pattern.sub(
            lambda _m, name=name, text=text: f"<!-- begin {name} -->\n{text}<!-- end {name} -->",
            page,
        )
    return page


def inputs(env_id: str = "IRB140/CircleTracking-v1") -> tuple[dict, dict | None, dict | None]:
    """(the shipped tuned file's data, the shipped benchmark report, the shipped
    feasibility report) of `env_id`; a report not shipped is None."""
    import json

    from ..baselines.tuned_store import load_tuned, tuned_file_for
    from ..env_versions import env_version
    from ..resources import PRETRAINED, shipped_folder

    folder, version = shipped_folder(PRETRAINED), env_version(env_id)
    reports = []
    for name in ("benchmark", "feasibility"):
        path = folder / f"{name}_v{version}.json"
        reports.append(json.loads(path.read_text()) if path.is_file() else None)
    return load_tuned(tuned_file_for(env_id)), reports[0], reports[1]


BAR_SECTIONS = {"IRB140/CircleTracking-v1": "", "IRB140/CircleTracking-v2": "-v2"}
"""The versions whose sections `docs/bar.md` holds, with their markers' suffix."""


def main(argv: list[str] | None = None) -> int:
    """Rewrite the page (default docs/bar.md) from the shipped files."""
    from irb140_env.files import write_text

    args = sys.argv[1:] if argv is None else argv
    page = Path(args[0] if args else "docs/bar.md")
    text = page.read_text()
    for env_id, suffix in BAR_SECTIONS.items():
        tuned, benchmark, feasibility = inputs(env_id)
        text = render(text, tuned, benchmark, feasibility, suffix=suffix)
    write_text(page, text)
    print(f"wrote {page}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
