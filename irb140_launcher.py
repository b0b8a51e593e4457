"""The `irb140` console script: Ctrl-C and SIGTERM handled from its first instruction.

`irb140_env.cli.main` is reached only through imports that take seconds (gymnasium and
NumPy for the package, then torch, Stable-Baselines3, MuJoCo and numba for the
subcommands), and Python's own Ctrl-C during an import is a page of traceback, or an
`ImportError('initialization failed')` from inside a C extension. So the console script
is this module, which imports only the standard library and, before anything else,
takes SIGINT and SIGTERM away from the imports (`Startup`): either one prints one line
(``irb140 train: interrupted``) and exits 130 at once, since nothing has been written
while the CLI starts. Once the arguments are parsed, `irb140_env.cli.main` ends the
startup and hands the signals to the command (see `irb140_env.cli`).

Run it as `irb140 ...` or `python -m irb140_launcher ...` (`python -m irb140_env.cli`
imports the package first, so its first quarter second is not covered).
"""

from __future__ import annotations

import contextlib
import os
import signal
import sys
import threading

__all__ = ["main", "Startup", "INTERRUPTED", "prefix"]

INTERRUPTED = 130
"""The exit code of a command stopped by Ctrl-C or SIGTERM (128 + SIGINT, as a shell
reports a Ctrl-C; `irb140 train` used it first, for both signals)."""

_SIGNALS = {signal.SIGINT: "interrupted", signal.SIGTERM: "terminated"}
_POLL_S = 0.02  # how long `Startup.end` may wait for the watcher to notice


def prefix(argv: list[str]) -> str:
    """`irb140 <subcommand>` for the messages, from the first word not an option."""
    command = next((word for word in argv if not word.startswith("-")), None)
    return f"irb140 {command}" if command else "irb140"


def _children() -> list[int]:
    """This process's child processes (Linux's /proc; none found elsewhere)."""
    found = []
    with contextlib.suppress(OSError):
        for task in os.listdir("/proc/self/task"):
            with open(f"/proc/self/task/{task}/children") as file:
                found += [int(pid) for pid in file.read().split()]
    return found


class Startup:
    """SIGINT and SIGTERM while the CLI starts: one line on stderr, exit 130 at once.

    The two signals are blocked in the main thread, so no import sees them: a thread
    an import starts inherits the block, and so does a helper process an import runs
    (`import mujoco` runs one, through glfw), which then finishes quietly instead of
    dying with its own traceback when the terminal's Ctrl-C reaches the whole process
    group. A watcher thread takes the signal (`sigtimedwait`), ends such helpers
    (SIGKILL: they only ever answer a question of the import) and exits. `end()` stops
    the watcher and unblocks the signals, delivering a pending one to the handlers
    installed by then. Where `sigtimedwait` is missing (macOS, Windows), a handler
    prints the line and exits instead (the helpers are not covered there).
    """

    def __init__(self, argv: list[str]) -> None:
        self._head = prefix(argv)
        self._stop = threading.Event()
        self._watcher: threading.Thread | None = None
        if hasattr(signal, "sigtimedwait"):
            signal.pthread_sigmask(signal.SIG_BLOCK, set(_SIGNALS))
            self._watcher = threading.Thread(target=self._watch, name="irb140-startup", daemon=True)
            self._watcher.start()
        else:
            for signum in _SIGNALS:
                signal.signal(signum, self._handle)

    def _exit(self, signum: int) -> None:
        for child in _children():
            with contextlib.suppress(OSError):
                os.kill(child, signal.SIGKILL)
        os.write(2, f"{self._head}: {_SIGNALS[signum]}\n".encode())
        os._exit(INTERRUPTED)

    def _handle(self, signum: int, frame: object) -> None:
        self._exit(signum)

    def _watch(self) -> None:
        while not self._stop.is_set():
            info = signal.sigtimedwait(set(_SIGNALS), _POLL_S)
            if info is not None:
                self._exit(info.si_signo)

    def end(self) -> None:
        """Back to Python's signal handling, in the main thread (once); the caller has
        installed the handlers it wants by then."""
        if self._stop.is_set():
            return
        self._stop.set()
        if self._watcher is not None:
            self._watcher.join()
            signal.pthread_sigmask(signal.SIG_UNBLOCK, set(_SIGNALS))


def main() -> int:
    """Run `irb140 ARGV` (`sys.argv[1:]`); returns the exit code."""
    argv = sys.argv[1:]
    startup = Startup(argv)
    from irb140_env.cli import main as cli_main

    return cli_main(argv, startup=startup)


if __name__ == "__main__":
    sys.exit(main())
