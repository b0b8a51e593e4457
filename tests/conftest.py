"""Shared test set-up.

torch runs on one thread in the tests (and in the commands they start, which inherit the
environment): the test networks are 16x16 MLPs, for which a second thread only adds
synchronisation, and on a 2-core machine whose other core is busy (CI running a
subprocess, a Ray worker) torch's spinning threads make an update 10-60x slower. It must
be set before anything imports torch, hence here, at collection.
"""

import os
import sys

os.environ["OMP_NUM_THREADS"] = "1"
os.environ.setdefault("MKL_NUM_THREADS", "1")

# Bytecode is written for the test run, whatever the environment says: the venv is
# installed with `pip --no-compile` (the README's commands: it saves minutes of install),
# so under PYTHONDONTWRITEBYTECODE=1 (set on some CI machines) every subprocess of the
# suite (the CLI, rl-zoo3, `irb140 train`, Ray's trials, vector-env workers) would
# compile torch, SciPy and the rest from source again (`import torch, stable_baselines3`:
# 8.5 s from source, 2.9 s from the cache, on 2 cores). Written once, each module's cache
# serves every later process (the workers and subprocesses inherit the environment).
os.environ.pop("PYTHONDONTWRITEBYTECODE", None)
sys.dont_write_bytecode = False


# The suites run on pytest-xdist's workers (pyproject's addopts: `-n auto --dist
# loadgroup`, no test marked: every test is its own unit, handed to the next idle
# worker one at a time). The files whose tests take longest (Ray sweeps, trainings,
# rl-zoo3: seconds to a minute each) are handed out first, so that the suite does not
# end on one of them running alone. Measured on a fresh clone, 2 cores, the default
# suite: 577 s in one process, 370 s so; `--dist worksteal` or `load` (chunks of tests a
# worker) and `loadfile` (a file a worker) 765-787 s. Several tests may start Ray at
# once, each its own embedded instance (`sweeps.ray_connect.connect` never joins another).
LONG_FILES = (
    "test_sweep.py",
    "test_sweep_faults.py",
    "test_reliability_disk.py",
    "test_tuning_table.py",
    "test_train_interrupt.py",
    "test_zoo.py",
)


def pytest_collection_modifyitems(config, items):
    rank = {name: i for i, name in enumerate(LONG_FILES)}
    items.sort(key=lambda item: rank.get(item.path.name, len(LONG_FILES)))


def _compile_once() -> None:
    """A few steps of the rigid (v0) and flexible (v2) plants, single and batched: Numba
    compiles the kernels into its cache (36 s from cold on 2 cores) before the workers
    start, instead of in every worker and Ray trial at once on a fresh clone."""
    import gymnasium as gym
    import numpy as np

    import irb140_env

    for env_id in ("IRB140/CircleTracking-v0", "IRB140/CircleTracking-v2"):
        env = gym.make(env_id)
        env.reset(seed=0)
        for _ in range(3):
            env.step(np.zeros(env.action_space.shape, np.float32))
        env.close()
        batch = irb140_env.make_vec_env(env_id, 2, "vector_entry_point", {})
        batch.reset(seed=0)
        for _ in range(3):
            batch.step(np.zeros(batch.action_space.shape, np.float32))
        batch.close()


def pytest_configure(config):
    distributed = config.getoption("dist", "no") != "no"
    if distributed and not hasattr(config, "workerinput"):  # xdist's controller
        try:
            _compile_once()
        except Exception:  # the tests themselves will show what is broken
            pass
