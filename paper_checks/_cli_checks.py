"""Up-front checks of the command line's arguments and file-system targets (issue 11).

Problems with ``--out`` (a file where a directory is wanted, a directory where a file is
wanted, an unwritable or uncreatable location) and with ``--seed`` are found before any
work starts and reported in one line with exit code 2; exit code 1 keeps its meaning
"a check failed".  :func:`fs_error_line` turns a file-system error met later into the
same one-line form.  An empty path (``--out ""``) is refused (it would mean the current
directory), and so is a file target that exists but is not a regular file (a device node,
a FIFO: :func:`predinfo_theory.sweeps.files.check_target`).

May import: the standard library, :mod:`predinfo_theory.sweeps.files`.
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


def _empty(path, option: str) -> str | None:
    if str(path).strip() == "":
        return f"{option} must name a path, got {str(path)!r}"
    return None


def check_out_dir(path: str | os.PathLike, *, option: str = "--out") -> str | None:
    """None if ``path`` is (or can be created as) a writable directory, else the problem."""
    if _empty(path, option):
        return _empty(path, option)
    p = Path(path)
    return _dir_problem(p, not_dir=f"{option} {p} exists and is not a directory",
                        unwritable=f"{option} {p} is not a writable directory")


def check_out_file(path: str | os.PathLike, *, option: str = "--out") -> str | None:
    """None if a file can be written at ``path`` (its directory is created), else why not."""
    from predinfo_theory.sweeps.files import file_kind

    if _empty(path, option):
        return _empty(path, option)
    p = Path(path)
    if p.is_dir():
        return f"{option} {p} is a directory; give a file name such as {p / 'results.json'}"
    kind = file_kind(p)
    if kind not in (None, "a regular file"):
        return f"{option} {p} is {kind}, not a regular file: refusing to replace it"
    if p.exists() and not os.access(p, os.W_OK):
        return f"{option} {p} is not writable"
    parent = p.parent if str(p.parent) else Path(".")
    return _dir_problem(parent, not_dir=f"{option} {p}: {parent} is not a directory",
                        unwritable=f"{option} {p}: cannot write in {parent}")


def fs_error_line(prog: str, exc: OSError) -> str:
    """One line for a file-system error: what failed and on which file."""
    where = f": {exc.filename}" if getattr(exc, "filename", None) else ""
    return f"{prog}: error: {exc.strerror or type(exc).__name__}{where}"


def check_in_file(path: str | os.PathLike, *, option: str) -> str | None:
    """None if ``path`` is a readable regular file, else the problem (a FIFO or a device
    is not read: it could block or never end)."""
    from predinfo_theory.sweeps.files import file_kind

    if _empty(path, option):
        return _empty(path, option)
    kind = file_kind(path)
    if kind is None:
        return f"{option} {path} does not exist"
    if kind != "a regular file":
        return f"{option} {path} is {kind}, not a regular file"
    if not os.access(path, os.R_OK):
        return f"{option} {path} is not readable"
    return None


def check_baseline(path: str | os.PathLike, *, update: bool) -> str | None:
    """None if ``--baseline path`` can be read (and, with ``update``, written; an absent
    file is then created), else the problem."""
    if update and not Path(path).exists():
        return check_out_file(path, option="--baseline")
    problem = check_in_file(path, option="--baseline")
    if problem is None and update:
        problem = check_out_file(path, option="--baseline")
    return problem


def parse_only(text: str | None) -> list[str] | None:
    """``--only a,b`` as ``["a", "b"]`` (None: every check); blank entries are ignored, but
    a value with no id at all (``""``, ``","``) is a ValueError: it would run everything."""
    if text is None:
        return None
    ids = [s.strip() for s in text.split(",") if s.strip()]
    if not ids:
        raise ValueError(f"--only must name at least one check id or paper item, got "
                         f"{text!r}")
    return ids


#: what ``predinfo check`` writes in its ``--out`` directory (files, then directories)
REPORT_FILES = ("results.json", "report.md", "mutations.json")
REPORT_DIRS = ("figures", "cache")


def check_report_dir(path: str | os.PathLike, *, option: str = "--out") -> str | None:
    """:func:`check_out_dir`, and the report's own files and directories inside it must be
    absent or of the right kind (a device node at ``results.json`` is found before any
    work, not after the first check)."""
    problem = check_out_dir(path, option=option)
    if problem:
        return problem
    for name in REPORT_FILES:
        problem = check_out_file(Path(path) / name, option=option)
        if problem:
            return problem
    for name in REPORT_DIRS:
        d = Path(path) / name
        if d.exists() and not d.is_dir():
            return f"{option} {path}: {d} exists and is not a directory"
    return None
