"""Learned agents of several training seeds against the best tuned analytic baseline, per
preset (`irb140_agents.reports.agent_report`): evaluates every run's final agent on the baselines'
evaluation robots, prints a markdown table; with --bundle-median ships the median seed's
bundle with its JSON report and model card.

Run: python scripts/agent_report.py --name NAME --runs DIR [DIR ...]
     [--presets P ...] [--episodes 50] [--seed 100000] [--laps 3] [--baselines DIR]
     [--out DIR] [--bundle-median] [--json FILE] [--quiet]

Exit status 2 with one line on bad input (runs of different configs, evaluation seeds
that overlap the training's, a baseline file of other robots, ...).
"""

from __future__ import annotations

from irb140_agents.reports.agent_report import main

if __name__ == "__main__":
    raise SystemExit(main())
