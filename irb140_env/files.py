"""Atomic file writes: every file the project writes goes through `replace_atomically`.

The content goes to a temporary file in the destination's folder
(`.<name>.<host>-<pid>.<random>.tmp`), is flushed and fsync'ed, and only then renamed
over the destination (`os.replace`, atomic on POSIX). So a reader, a crash or a full
disk sees either the previous file, byte for byte, or the complete new one; never a
half-written file. On any failure the temporary file is removed, and an OSError is
raised again as a `WriteError` naming the destination: ``cannot write FILE: No space
left on device``.

Interruptions: an exception of any kind (KeyboardInterrupt included) removes the
temporary file; the `irb140` CLI turns SIGTERM into one (`irb140_env.cli.Interrupted`),
so a SIGTERM mid-write leaves nothing either. Only a process that dies without running
Python code (SIGKILL, power loss, SIGTERM's default action outside the CLI) leaves a
temporary file. Every reader ignores it (`is_temp_file`: a hidden name), `irb140 train
--overwrite` clears it, `--resume` removes those of its checkpoints, and the next
successful write of the same destination removes those whose writer is gone (the
`<host>-<pid>` of the name: this host's and no longer running).

Not through here: the logs that grow while a training runs, written by the libraries
(SB3's `*.monitor.csv`, TensorBoard's event files), which are appended, not replaced.

Only the standard library here: this is the bottom of the layering (`irb140_agents` and the
scripts use it too; it imports neither).
"""

from __future__ import annotations

import contextlib
import json
import os
import re
import secrets
import shutil
import socket
from collections.abc import Callable
from pathlib import Path
from typing import IO, Any

__all__ = [
    "WriteError",
    "replace_atomically",
    "write_bytes",
    "write_text",
    "write_json",
    "save_figure",
    "copy_file",
    "TEMP_SUFFIX",
    "is_temp_file",
    "remove_stale_temp_files",
]

TEMP_SUFFIX = ".tmp"
"""The suffix of a temporary file (`.<name>.<host>-<pid>.<random>.tmp`): only a process
killed mid-write without running Python code (SIGKILL, power loss) leaves one behind."""
_HOST = re.sub(r"[^A-Za-z0-9_-]", "_", socket.gethostname())[:32] or "host"


class WriteError(OSError):
    """A file that could not be written; `str()` is one line naming it:
    ``cannot write FILE: REASON``. `errno` / `strerror` are the underlying error's."""

    def __init__(self, path: str | Path, errno: int | None, strerror: str) -> None:
        super().__init__(errno, strerror)
        self.path = Path(path)

    def __str__(self) -> str:
        return f"cannot write {self.path}: {self.strerror}"

    def __reduce__(self):  # picklable (multiprocessing, Ray) despite the signature
        return (type(self), (self.path, self.errno, self.strerror))


def is_temp_file(path: str | Path) -> bool:
    """Whether `path` names a temporary file of `replace_atomically` (or of the older
    `.<name>.tmp` scheme)."""
    name = Path(path).name
    return name.startswith(".") and name.endswith(TEMP_SUFFIX)


def _fsync_folder(folder: Path) -> None:
    """Make the rename itself durable; best effort (not every file system allows it)."""
    with contextlib.suppress(OSError):
        fd = os.open(folder, os.O_RDONLY)
        try:
            os.fsync(fd)
        finally:
            os.close(fd)


def _temp_path(path: Path) -> Path:
    return path.with_name(f".{path.name}.{_HOST}-{os.getpid()}.{secrets.token_hex(4)}{TEMP_SUFFIX}")


def _writer_gone(tmp: Path, name: str) -> bool:
    """Whether the temporary file `tmp` of destination `name` was left by a writer that
    no longer runs: one of this host (its name says which), not this process, whose
    pid is free. A name of the older `.<name>.<random>.tmp` scheme says nothing: kept."""
    middle = tmp.name[len(name) + 2 : -len(TEMP_SUFFIX)]  # <host>-<pid>.<random>
    writer, _, _ = middle.rpartition(".")
    host, _, pid = writer.rpartition("-")
    if host != _HOST or not pid.isdigit() or int(pid) in (0, os.getpid()):
        return False
    try:
        os.kill(int(pid), 0)
    except ProcessLookupError:
        return True
    except OSError:  # it runs, as another user
        return False
    return False


def remove_stale_temp_files(path: str | Path) -> list[Path]:
    """Remove the temporary files of destination `path` that writers killed mid-write
    left (see the module docstring); returns them. A live writer's are kept."""
    path = Path(path)
    removed = []
    with contextlib.suppress(OSError):
        for entry in os.scandir(path.parent):
            name = entry.name
            if not (name.startswith(f".{path.name}.") and name.endswith(TEMP_SUFFIX)):
                continue
            tmp = path.parent / name
            if entry.is_file(follow_symlinks=False) and _writer_gone(tmp, path.name):
                with contextlib.suppress(FileNotFoundError):
                    tmp.unlink()
                    removed.append(tmp)
    return removed


def replace_atomically(path: str | Path, write: Callable[[IO[bytes]], Any]) -> Path:
    """Write `path` atomically: `write(file)` fills a binary file opened on a temporary
    file in the same folder (or writes the path `file.name` itself), which is flushed,
    fsync'ed and renamed to `path`.

    Returns `path`. The folder must exist. Whatever `write` raises propagates (the
    temporary file removed, `path` untouched), a KeyboardInterrupt included; an OSError
    becomes a `WriteError` naming `path`. Once renamed, temporary files of `path` that
    killed writers left are removed (`remove_stale_temp_files`).
    """
    path = Path(path)
    tmp = _temp_path(path)
    try:
        # Created by us ("x": exclusive), with the umask's permissions (mkstemp would
        # give 0600); `file.name` is the temporary path, for writers that want a path.
        with open(tmp, "xb") as file:
            write(file)
            file.flush()
            os.fsync(file.fileno())
        os.replace(tmp, path)
    except BaseException as error:  # a Ctrl-C or the CLI's SIGTERM mid-write too
        with contextlib.suppress(OSError):
            os.unlink(tmp)  # first: one call, no Python code between it and the except
        if isinstance(error, OSError) and not isinstance(error, WriteError):
            raise WriteError(path, error.errno, error.strerror or str(error)) from error
        raise
    _fsync_folder(path.parent)
    remove_stale_temp_files(path)
    return path


def write_bytes(path: str | Path, data: bytes) -> Path:
    """`data` to `path`, atomically (see `replace_atomically`)."""
    return replace_atomically(path, lambda file: file.write(data))


def write_text(path: str | Path, text: str, encoding: str = "utf-8") -> Path:
    """`text` to `path` (UTF-8 unless told), atomically (see `replace_atomically`)."""
    return write_bytes(path, text.encode(encoding))


def write_json(path: str | Path, value: Any, indent: int | None = 2, **dumps: Any) -> Path:
    """`json.dumps(value, indent=indent, **dumps)` to `path`, atomically. The value is
    serialised before the file is touched, so an unserialisable value leaves no trace."""
    return write_text(path, json.dumps(value, indent=indent, **dumps))


def save_figure(fig: Any, path: str | Path, **savefig: Any) -> Path:
    """A matplotlib figure to `path`, atomically; the format is `format=` or the
    suffix's (`.png`, `.pdf`, `.svg`, ...), since the temporary file's suffix is not."""
    path = Path(path)
    fmt = savefig.pop("format", None) or path.suffix.lstrip(".").lower() or None
    if fmt is None:
        raise ValueError(f"{path}: no suffix to tell the figure's format; give format=")
    return replace_atomically(path, lambda file: fig.savefig(file, format=fmt, **savefig))


def copy_file(source: str | Path, path: str | Path) -> Path:
    """A copy of `source` at `path`, atomically. A missing or unreadable `source`
    raises its own OSError (naming `source`) before `path` is touched."""
    with open(source, "rb") as src:
        return replace_atomically(path, lambda file: shutil.copyfileobj(src, file))
