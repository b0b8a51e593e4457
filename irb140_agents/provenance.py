"""Where a result came from, recorded in every report the tools write (`irb140 evaluate
--json`, `irb140 benchmark --json`, the tuned files, the agent reports, the demo): the
code's commit, the package's version, the machine and the time, so that a results page can
say which commit and which machine produced each number.

The commit is read from git when the package runs from a git work tree (a clone with
`pip install -e`), with `dirty` true when tracked files differ from it; from an installed
wheel it is None and the version stands for the code.
"""

from __future__ import annotations

import os
import platform
import subprocess
from datetime import UTC, datetime
from functools import lru_cache
from importlib.metadata import PackageNotFoundError, version
from pathlib import Path
from typing import Any

__all__ = ["provenance"]

_SOURCE = Path(__file__).resolve().parent.parent


def provenance() -> dict[str, Any]:
    """`{"commit", "dirty", "package_version", "python", "machine", "created_utc"}`:
    commit (40 hex digits, or None outside a git work tree), dirty (bool, or None with no
    commit), machine ("<os> <arch>, <n> cores")."""
    commit, dirty = _git_state()
    return {
        "commit": commit,
        "dirty": dirty,
        "package_version": _package_version(),
        "python": platform.python_version(),
        "machine": f"{platform.system()} {platform.machine()}, {os.cpu_count()} cores",
        "created_utc": datetime.now(UTC).isoformat(timespec="seconds"),
    }


@lru_cache(maxsize=1)
def _git_state() -> tuple[str | None, bool | None]:
    def git(*args: str) -> str | None:
        try:
            done = subprocess.run(
                ["git", "-C", str(_SOURCE), *args],
                capture_output=True,
                text=True,
                timeout=10,
                check=False,
            )
        except (OSError, subprocess.SubprocessError):
            return None
        return done.stdout.strip() if done.returncode == 0 else None

    if git("rev-parse", "--show-toplevel") != str(_SOURCE):
        return None, None  # an installed copy, or a folder inside someone else's repository
    commit = git("rev-parse", "HEAD")
    if commit is None:
        return None, None
    status = git("status", "--porcelain", "--untracked-files=no")
    return commit, None if status is None else bool(status)


def _package_version() -> str | None:
    try:
        return version("irb140-env")
    except PackageNotFoundError:
        return None
