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
