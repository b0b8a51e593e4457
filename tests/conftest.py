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


# The suites run on pytest-xdist's workers (pyproject's addopts: `-n auto`), each test
# handed to the next idle worker: measured on 2 cores, 1.6x faster than the whole suite in
# one process, and 2.1x faster than a file a worker (`--dist loadfile`), whose longest
# files ran alone at the end; a module's fixtures (a trained run, a built env) are then
# built once per worker that runs its tests. Several tests may start Ray at once, each
# its own embedded instance (`sweep_ray.connect` never joins another on the machine).
