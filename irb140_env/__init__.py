"""irb140-env: time-optimal path motion, orbital PD+ control and a Gymnasium benchmark
for the ABB IRB 140 (axes 1-3) simulated in MuJoCo.

Importing the package registers the environments (Gymnasium >= 1.0 reads no entry
points), so `gym.make("irb140_env:IRB140/CircleTracking-v1")` works in a fresh
interpreter: Gymnasium imports `irb140_env` for the part before the colon. Two versions
are registered: v1 (the realistic plant, `CircleTrackingEnvV1`) and v0 (unchanged,
`CircleTrackingEnv`), each with its Gains / Residual / GainsResidual variants. Every
id's entry point puts the env in a `TimeLimit` at its own `max_steps` (639 = 3 laps at
the default 4 ms step; 1 064 with `laps=5`), through `gym.make` and `gym.make_vec` alike;
the ids are registered without `max_episode_steps`, so that no second, fixed limit cuts
an episode short (`irb140_env.making`).
"""

import warnings

from gymnasium.envs.registration import register, registry

from .making import (
    ENTRY_POINTS,
    ENV_IDS,
    LATEST_ENV_ID,
    PACKAGE_PREFIX,
    env_class,
    env_version,
    importable_id,
    make,
    make_vec_env,
)

# The one version source: pyproject.toml reads it ([tool.setuptools.dynamic]).
__version__ = "0.1.0"

__all__ = [
    "DEFAULT_MAX_EPISODE_STEPS",
    "ENV_IDS",
    "LATEST_ENV_ID",
    "PACKAGE_PREFIX",
    "env_class",
    "env_version",
    "__version__",
    "importable_id",
    "make",
    "make_vec_env",
]

# = irb140_env.envs.circle_tracking.DEFAULT_MAX_EPISODE_STEPS (tested), written out here
# so that importing the package does not import MuJoCo and plan the lap: v0's and v1's
# 3 laps of the same planned lap at the same 4 ms step (v2's lap is longer: 678 steps).
DEFAULT_MAX_EPISODE_STEPS = 639
# Every older version stays a maintained, frozen version (published numbers are
# reproduced on it), not a superseded one: Gymnasium's "is out of date ... consider
# upgrading" warning on every gym.make of a v0 or v1 id would put a second line on the
# stderr of every `irb140` command run on them. Only that message, for these ids, is
# silenced.
warnings.filterwarnings(
    "ignore",
    message=r".*The environment IRB140/CircleTracking\w*-v\d+ is out of date",
    category=DeprecationWarning,
)
for _env_id, _kwargs in ENV_IDS.items():
    if _env_id not in registry:
        _entry, _vector_entry = ENTRY_POINTS[env_version(_env_id)]
        register(
            id=_env_id,
            entry_point=_entry,
            vector_entry_point=_vector_entry,
            kwargs=_kwargs,
            # None: the entry point's TimeLimit follows laps / control_period_s / planner
            max_episode_steps=None,
        )
