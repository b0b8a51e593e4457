"""The planners compared on the paper's circle: every row of docs/planning.md's table,
each one `irb140 plan ... --json` call, into one JSON file that
`scripts/render_results.py` renders into the page.

Rows: eq. (10)'s velocity bound, the paper's order-10 Bezier profile, topp with speed
limits alone, topp with speed and torque limits (the default, 90 % of τ_max), and topp
planned for a 6 kg payload. Lap times and ratios are deterministic (no machine timing is
rendered; each call's `compute_time_s` is kept in the file).

Run: python scripts/planners_table.py [--json FILE] (default results/planning/planners.json)
"""

from __future__ import annotations

import argparse
import contextlib
import io
import json
import sys
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
DEFAULT_JSON = ROOT / "results" / "planning" / "planners.json"
ROWS = {
    "velocity-bound": ["--planner", "velocity-bound"],
    "bezier": ["--planner", "bezier"],
    "topp-speed": ["--planner", "topp", "--constraints", "velocity"],
    "topp": ["--planner", "topp"],
    "topp-payload-6": ["--planner", "topp", "--payload", "6"],
}
"""Row id -> the `irb140 plan` arguments of that row."""


def plan_row(arguments: list[str]) -> dict:
    """One `irb140 plan <arguments> --json` report (the command's own JSON)."""
    from irb140_env.cli import main

    out = io.StringIO()
    with contextlib.redirect_stdout(out):
        code = main(["plan", *arguments, "--json"])
    if code != 0:
        raise RuntimeError(f"irb140 plan {' '.join(arguments)} exited {code}")
    return json.loads(out.getvalue())


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--json", default=str(DEFAULT_JSON), metavar="FILE")
    args = parser.parse_args(argv)
    from irb140_agents.provenance import provenance
    from irb140_env.files import write_json

    started = time.perf_counter()
    rows = {}
    for name, arguments in ROWS.items():
        rows[name] = {"command": f"irb140 plan {' '.join(arguments)}", **plan_row(arguments)}
        print(f"{name:<16} lap {rows[name]['period_s']:.4f} s")
    Path(args.json).parent.mkdir(parents=True, exist_ok=True)
    write_json(
        args.json,
        {
            "rows": rows,
            "wall_time_s": round(time.perf_counter() - started, 1),
            "provenance": provenance(),
        },
    )
    return 0


if __name__ == "__main__":
    sys.exit(main())
