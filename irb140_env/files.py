"""Atomic file writes: every file the project writes goes through `replace_atomically`.

The content goes to a temporary file in the destination's folder
(`.<name>.<random>.tmp`), is flushed and fsync'ed, and only then renamed over the
destination (`os.replace`, atomic on POSIX). So a reader, a crash or a full disk sees
either the previous file, byte for byte, or the complete new one; never a half-written
file. On any failure the temporary file is removed, and an OSError is raised again as a
`WriteError` naming the destination: ``cannot write FILE: No space left on device``.

Not through here: the logs that grow while a training runs, written by the libraries
(SB3's `*.monitor.csv`, TensorBoard's event files), which are appended, not replaced.

Only the standard library here: this is the bottom of the layering (`agents` and the
scripts use it too; it imports neither).
"""

from __future__ import annotations

import contextlib
import json
import os
import secrets
import shutil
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
]

TEMP_SUFFIX = ".tmp"
"""The suffix of a temporary file (`.<name>.<random>.tmp`): only a process killed
mid-write (SIGKILL, power loss) leaves one behind."""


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


def replace_atomically(path: str | Path, write: Callable[[IO[bytes]], Any]) -> Path:
    """Write `path` atomically: `write(file)` fills a binary file opened on a temporary
    file in the same folder (or writes the path `file.name` itself), which is flushed,
    fsync'ed and renamed to `path`.

    Returns `path`. The folder must exist. Whatever `write` raises propagates (the
    temporary file removed, `path` untouched); an OSError becomes a `WriteError` naming
    `path`.
    """
    path = Path(path)
    tmp = path.with_name(f".{path.name}.{secrets.token_hex(4)}{TEMP_SUFFIX}")
    try:
        # Created by us ("x": exclusive), with the umask's permissions (mkstemp would
        # give 0600); `file.name` is the temporary path, for writers that want a path.
        with open(tmp, "xb") as file:
            write(file)
            file.flush()
            os.fsync(file.fileno())
        os.replace(tmp, path)
    except BaseException as error:  # a Ctrl-C mid-write removes the temporary file too
        with contextlib.suppress(OSError):
            tmp.unlink()
        if isinstance(error, OSError) and not isinstance(error, WriteError):
            raise WriteError(path, error.errno, error.strerror or str(error)) from error
        raise
    _fsync_folder(path.parent)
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
