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
