"""Fixtures built once per test run and shared by the xdist workers."""

import os
import shutil
from collections.abc import Callable
from pathlib import Path

from filelock import FileLock


def built_once(tmp_path_factory, name: str, build: Callable[[Path], None]) -> Path:
    """The folder `name`, made by `build(folder)` once per test run and shared by every
    test that asks for it, on every xdist worker (pytest-xdist's documented way to run a
    fixture once: the first worker to ask builds it holding a file lock, the others wait
    and reuse it). Tests read it and copy what they change; they never write into it.
    A build that fails leaves no folder marked built, so the next asker builds again."""
    root = tmp_path_factory.getbasetemp()
    if os.environ.get("PYTEST_XDIST_WORKER"):
        root = root.parent  # the run's base folder, shared by its workers
    folder = root / f"shared-{name}"
    with FileLock(str(folder) + ".lock"):
        if not (folder / ".built").is_file():
            shutil.rmtree(folder, ignore_errors=True)
            folder.mkdir(parents=True)
            build(folder)
            (folder / ".built").touch()
    return folder
