"""Shared test set-up.

torch runs on one thread in the tests (and in the commands they start, which inherit the
environment): the test networks are 16x16 MLPs, for which a second thread only adds
synchronisation, and on a 2-core machine whose other core is busy (CI running a
subprocess, a Ray worker) torch's spinning threads make an update 10-60x slower. It must
be set before anything imports torch, hence here, at collection.
"""

import os

os.environ["OMP_NUM_THREADS"] = "1"
os.environ.setdefault("MKL_NUM_THREADS", "1")


# The suites run on pytest-xdist's workers (pyproject's addopts: `-n auto --dist
# worksteal`): each worker starts on its share of the tests and takes over tests queued
# for another when it runs out. The files whose tests take longest (seconds to a minute
# each: Ray sweeps, trainings, rl-zoo3) are handed out first, in their own order, so that
# the suite does not end on one of them running alone. Several tests may start Ray at
# once, each its own embedded instance (`sweep_ray.connect` never joins another).
LONG_FILES = (
    "test_sweep.py",
    "test_sweep_faults.py",
    "test_train_interrupt.py",
    "test_zoo.py",
    "test_demo.py",
    "test_agent_report.py",
    "test_train.py",
    "test_reliability_disk.py",
    "test_adaptive.py",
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
