"""Up-front checks of the command line's arguments and file-system targets (issue 11).

Problems with ``--out`` (a file where a directory is wanted, a directory where a file is
wanted, an unwritable or uncreatable location) and with ``--seed`` are found before any
work starts and reported in one line with exit code 2; exit code 1 keeps its meaning
"a check failed".  :func:`fs_error_line` turns a file-system error met later into the
same one-line form.
"""

from __future__ import annotations

import argparse
import os
import tempfile
from pathlib import Path

#: the largest root seed accepted (numpy's SeedSequence takes any non-negative int, but
#: the checks store seeds in JSON and file names: 2**63 - 1 keeps them exact everywhere)
MAX_SEED = 2**63 - 1


def seed_type(text: str) -> int:
    """argparse ``type=`` for a root seed: an integer in [0, 2**63 - 1]."""
    try:
        value = int(text, 10)
    except ValueError:
        raise argparse.ArgumentTypeError(f"must be an integer, got {text!r}") from None
    if not 0 <= value <= MAX_SEED:
        raise argparse.ArgumentTypeError(f"must be in [0, 2**63 - 1], got {text}")
    return value


def _probe_write(directory: Path) -> None:
    fd, tmp = tempfile.mkstemp(dir=directory, prefix=".predinfo-write-test.")
    os.close(fd)
    os.unlink(tmp)


def _dir_problem(d: Path, *, not_dir: str, unwritable: str) -> str | None:
    """None if ``d`` is (or can be created as) a writable directory; else ``not_dir`` (it
    exists and is not a directory) or ``unwritable`` followed by the system's reason."""
    if d.exists() and not d.is_dir():
        return not_dir
    try:
        d.mkdir(parents=True, exist_ok=True)
        _probe_write(d)
    except OSError as exc:
        return f"{unwritable} ({exc.strerror or exc})"
    return None


def check_out_dir(path: str | os.PathLike, *, option: str = "--out") -> str | None:
    """None if ``path`` is (or can be created as) a writable directory, else the problem."""
    p = Path(path)
    return _dir_problem(p, not_dir=f"{option} {p} exists and is not a directory",
                        unwritable=f"{option} {p} is not a writable directory")


def check_out_file(path: str | os.PathLike, *, option: str = "--out") -> str | None:
    """None if a file can be written at ``path`` (its directory is created), else why not."""
    p = Path(path)
    if p.is_dir():
        return f"{option} {p} is a directory; give a file name such as {p / 'results.json'}"
    if p.exists() and not os.access(p, os.W_OK):
        return f"{option} {p} is not writable"
    parent = p.parent if str(p.parent) else Path(".")
    return _dir_problem(parent, not_dir=f"{option} {p}: {parent} is not a directory",
                        unwritable=f"{option} {p}: cannot write in {parent}")


def fs_error_line(prog: str, exc: OSError) -> str:
    """One line for a file-system error: what failed and on which file."""
    where = f": {exc.filename}" if getattr(exc, "filename", None) else ""
    return f"{prog}: error: {exc.strerror or type(exc).__name__}{where}"
