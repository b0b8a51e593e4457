"""Ctrl-C and SIGTERM during training (`irb140_agents.training.train`): the first signal asks the
run to stop at the next env step and save a checkpoint (`TrainingInterrupted`), a second
one stops at once (`_Abort`)."""

from __future__ import annotations

import signal
import threading
from pathlib import Path
from typing import Any

__all__ = ["TrainingInterrupted"]


class TrainingInterrupted(KeyboardInterrupt):
    """Training stopped by SIGINT / SIGTERM; `checkpoint` (None if none) resumes it.

    A KeyboardInterrupt, so that code catching `Exception` does not swallow a Ctrl-C."""

    def __init__(self, message: str, steps: int | None, checkpoint: Path | None) -> None:
        super().__init__(message)
        self.message = message
        self.steps = steps
        self.checkpoint = checkpoint

    def __str__(self) -> str:
        return self.message


class _Abort(BaseException):
    """A second signal: stop now (a BaseException, like KeyboardInterrupt, so that no
    library's `except Exception` swallows it)."""


class _SignalGuard:
    """SIGINT / SIGTERM set a flag that training polls at every env step; a second one
    raises `_Abort`. Installed only in the main thread (Python allows no other)."""

    def __init__(self) -> None:
        self.count = 0
        self._previous: dict[int, Any] = {}

    @property
    def requested(self) -> bool:
        return self.count > 0

    def _handle(self, signum, frame) -> None:
        self.count += 1
        if self.count > 1:
            raise _Abort

    def __enter__(self) -> _SignalGuard:
        if threading.current_thread() is threading.main_thread():
            for signum in (signal.SIGINT, signal.SIGTERM):
                self._previous[signum] = signal.signal(signum, self._handle)
        return self

    def __exit__(self, *exc) -> None:
        for signum, handler in self._previous.items():
            signal.signal(signum, handler)


class _EvalAborted(Exception):
    pass
