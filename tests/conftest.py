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

import pytest  # noqa: E402

# The suites run on pytest-xdist's workers (pyproject's addopts: `-n auto --dist
# loadgroup`). A worker takes a whole file, so a module's fixtures (a trained run, a
# built env) are built once; the files that start Ray share one group, so that no two
# Ray sessions run at once (a `ray.init()` without an address joins a cluster that
# `ray start` made, such as the two-node test's).
RAY_FILES = frozenset(
    {"test_sweep.py", "test_sweep_faults.py", "test_reliability_disk.py", "test_tuning_table.py"}
)


def pytest_collection_modifyitems(config, items):
    for item in items:
        if item.get_closest_marker("xdist_group") is None:
            name = item.path.name
            item.add_marker(pytest.mark.xdist_group("ray" if name in RAY_FILES else name))
    # The Ray group is the longest: first, so that it does not run alone at the end
    # (xdist hands out groups in the order of their first test).
    items.sort(key=lambda item: item.path.name not in RAY_FILES)
