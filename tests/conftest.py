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
# loadfile`): a worker takes a whole file, so a module's fixtures (a trained run, a built
# env) are built once. The files that start Ray go first: they are the longest, and would
# otherwise run alone at the end (xdist hands out files in the order of their first test).
# Two of them may run at once, each with its own embedded Ray (`sweep.connect` never joins
# another instance on the machine).
RAY_FILES = frozenset(
    {"test_sweep.py", "test_sweep_faults.py", "test_reliability_disk.py", "test_tuning_table.py"}
)


def pytest_collection_modifyitems(config, items):
    items.sort(key=lambda item: item.path.name not in RAY_FILES)
