"""Safe file writes: atomic, and never over something that is not a regular file.

Every writer of the sweeps and of ``predinfo`` (the sweep store, ``--out`` files, the
report, ``results.json``, figures, the findings block, the baseline, the check cache) goes
through :func:`atomic_write`: the data goes to a temporary file beside the target, then
:func:`os.replace` puts it in place, so an interrupted write never leaves half a file.  An
atomic rename would also replace a device node (``/dev/null`` as root), a FIFO, a socket
or a directory: :func:`check_target` refuses any existing path that is not a regular file
(following symbolic links) with :class:`NotARegularFileError`, before anything is written.

May import: the standard library only.
"""

from __future__ import annotations

import errno
import os
import stat
import tempfile
from pathlib import Path

__all__ = ["NotARegularFileError", "atomic_write", "check_target", "file_kind"]

_KINDS = ((stat.S_ISDIR, "a directory"), (stat.S_ISCHR, "a character device"),
          (stat.S_ISBLK, "a block device"), (stat.S_ISFIFO, "a FIFO (named pipe)"),
          (stat.S_ISSOCK, "a socket"))


class NotARegularFileError(OSError):
    """A write was refused: the target exists and is not a regular file.

    An :class:`OSError` (``errno.EEXIST``) whose ``filename`` is the target, so a command
    line reports it like any other file-system error (one line, exit 2).
    """


def file_kind(path) -> str | None:
    """What ``path`` is: ``None`` if absent, ``"a regular file"``, ``"a directory"``,
    ``"a character device"``, ... (symbolic links followed; a dangling link is absent)."""
    try:
        mode = os.stat(path).st_mode
    except FileNotFoundError:
        return None
    if stat.S_ISREG(mode):
        return "a regular file"
    return next((name for test, name in _KINDS if test(mode)), "not a regular file")


def check_target(path) -> Path:
    """``path`` as a Path if a file may be written there (absent, or a regular file).

    Raises
    ------
    NotARegularFileError
        If ``path`` exists and is not a regular file (a directory, a device node, a FIFO,
        a socket): such a path is never replaced or truncated.
    """
    p = Path(path)
    if str(path) == "":
        raise NotARegularFileError(errno.EINVAL, "an empty path names no file", "''")
    kind = file_kind(p)
    if kind not in (None, "a regular file"):
        raise NotARegularFileError(errno.EEXIST, f"refusing to replace {kind} (not a "
                                   "regular file)", str(p))
    return p


def atomic_write(path, data: bytes, *, mkdir: bool = True) -> Path:
    """Write ``data`` to ``path`` through a temporary file and an atomic rename.

    Parameters
    ----------
    path : path-like
        The target: absent or a regular file (checked by :func:`check_target`).
    data : bytes
        The whole new content.
    mkdir : bool, default True
        Create the missing parent directories.

    Returns
    -------
    Path
        The target.

    Raises
    ------
    NotARegularFileError
        If ``path`` exists and is not a regular file; nothing is written.
    OSError
        Any other file-system error (the temporary file is removed).
    """
    p = check_target(path)
    if mkdir:
        p.parent.mkdir(parents=True, exist_ok=True)
    fd, tmp = tempfile.mkstemp(dir=p.parent, prefix=f".{p.name}.", suffix=".tmp")
    try:
        with os.fdopen(fd, "wb") as fh:
            fh.write(data)
        check_target(p)  # not replaced by a device or a directory in the meantime
        os.replace(tmp, p)
    except BaseException:
        Path(tmp).unlink(missing_ok=True)
        raise
    return p
