"""Learning baselines for the IRB 140 circle-tracking env: analytic baselines as policies,
a Stable-Baselines3 factory driven by YAML configs, training, evaluation and the demo.

Importing `agents` imports neither torch nor Stable-Baselines3; `agents.factory`,
`agents.train` and trained policies do.
"""

from .baselines import BASELINES, ConstantPolicy, make_baseline
from .config import ALGORITHMS, TrainConfig, load_config

__all__ = [
    "BASELINES",
    "ConstantPolicy",
    "make_baseline",
    "ALGORITHMS",
    "TrainConfig",
    "load_config",
]
