"""A full disk in a sweep (`irb140_agents.sweeps.sweep`): finding the OSError of one (ENOSPC, a
quota, a file size limit) in an error's chain or text, keeping Ray's records of it off
stderr while Tune runs, and `SweepDiskFull`, the one line that ends the sweep, Tune's
state set aside as `tune.damaged-N` when the failure cut it short."""

from __future__ import annotations

import contextlib
import errno
import logging
import os
from pathlib import Path

from .config import SweepSpec
from .state import _set_aside, _trial_files_problem, _tune_state_problem

__all__ = ["SweepDiskFull"]


_DISK_FULL = (errno.ENOSPC, errno.EDQUOT, errno.EFBIG)  # no room: the disk, a quota, a size limit


class SweepDiskFull(OSError):
    """A sweep that ran out of room in its folder `out`; `str()` is one line naming it:
    ``cannot write into the sweep folder OUT: REASON (STATE)``, STATE what became of
    Tune's state (intact, or cut short and set aside as `aside`). `errno` / `strerror`
    are the underlying error's."""

    def __init__(
        self,
        out: str | Path,
        errno: int | None,
        strerror: str,
        state: str,
        aside: str | Path | None = None,
    ) -> None:
        super().__init__(errno, strerror)
        self.out = Path(out)
        self.state = state
        self.aside = None if aside is None else Path(aside)

    def __str__(self) -> str:
        return f"cannot write into the sweep folder {self.out}: {self.strerror} ({self.state})"

    def __reduce__(self):  # picklable despite the signature
        return (type(self), (self.out, self.errno, self.strerror, self.state, self.aside))


def _disk_full(error: BaseException | str | None) -> OSError | None:
    """The OSError of a full disk (`_DISK_FULL`) in `error` or its chain (causes,
    contexts, a Ray task error's `cause`), else None; an error whose text alone says so
    (a cause Ray could not send back whole, a trial's traceback as text) counts too."""
    seen: set[int] = set()
    stack = [error]
    texts = []
    while stack:
        found = stack.pop()
        if found is None or id(found) in seen:
            continue
        seen.add(id(found))
        if isinstance(found, OSError) and found.errno in _DISK_FULL:
            return found
        texts.append(str(found))  # ResultGrid.errors may hold a trial's traceback as text
        for link in ("__cause__", "__context__", "cause"):
            stack.append(getattr(found, link, None))
    return _disk_full_text(" ".join(texts))


def _disk_full_text(text: str) -> OSError | None:
    for code in _DISK_FULL:
        if os.strerror(code) in text:
            return OSError(code, os.strerror(code))
    return None


class _DiskFullLogs(logging.Filter):
    """On the handlers of Ray's logger while Tune runs: Ray's records of a full disk (a
    trial's traceback, Tune's failed state sync) and every record after the first are
    kept off stderr (the sweep ends in one line about it); `error` is that first OSError."""

    def __init__(self) -> None:
        super().__init__()
        self.error: OSError | None = None

    def filter(self, record: logging.LogRecord) -> bool:
        if self.error is None:
            cause = record.exc_info[1] if record.exc_info else None
            self.error = _disk_full(cause) or _disk_full_text(record.getMessage())
        return self.error is None


@contextlib.contextmanager
def _disk_full_logs():
    """`_DiskFullLogs` on the handlers of the `ray` logger (where Ray's and Tune's records
    end: `ray.init(configure_logging=True)`), for the duration."""
    logs = _DiskFullLogs()
    handlers = list(logging.getLogger("ray").handlers)
    for handler in handlers:
        handler.addFilter(logs)
    try:
        yield logs
    finally:
        for handler in handlers:
            handler.removeFilter(logs)


def _out_of_room(
    spec: SweepSpec, out: Path, experiment: Path, error: OSError, always: bool = True
) -> SweepDiskFull | None:
    """The `SweepDiskFull` of a sweep whose disk filled (`error`), Tune's state set aside
    as `tune.damaged-N` when the failure cut any of it short. `always` False: None when
    the state is whole (a failure that Tune recovered from, by a retry)."""
    problem = None
    if experiment.exists():
        problem = _tune_state_problem(experiment) or _trial_files_problem(experiment)
    if problem is None:
        if not always:
            return None
        state = "Tune's state is whole"
        aside = None
    else:
        aside = _set_aside(experiment)
        state = f"Tune's state, cut short, is set aside as {aside}: {problem}"
        if spec.search is not None:
            state += "; a search cannot continue without it"
    return SweepDiskFull(out, error.errno, error.strerror or str(error), state, aside)
