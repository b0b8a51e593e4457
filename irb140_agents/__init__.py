"""Learning baselines for the IRB 140 circle-tracking env: analytic baselines as policies,
a Stable-Baselines3 factory driven by YAML configs, training, evaluation and the demo.

`load_pretrained(name) -> (model, env)` runs a shipped agent (`irb140_agents.loading`);
`ShieldedPolicy(policy, envelope)` puts the safety layer over any policy
(`irb140_agents.shield`).

Importing `irb140_agents` imports neither torch nor Stable-Baselines3;
`irb140_agents.training.factory`, `irb140_agents.training.train`, trained policies and
`load_pretrained` do.
"""

from .baselines.analytic import BASELINES, ConstantPolicy, make_baseline
from .loading import load_pretrained
from .shield import Envelope, ShieldedPolicy, calibrate_envelope
from .training.config import ALGORITHMS, TrainConfig, load_config

__all__ = [
    "BASELINES",
    "ConstantPolicy",
    "make_baseline",
    "ALGORITHMS",
    "TrainConfig",
    "load_config",
    "load_pretrained",
    "Envelope",
    "ShieldedPolicy",
    "calibrate_envelope",
]
