"""Execute each teaching notebook once per source state and share the executed copy.

The documentation renders executed notebooks and the test suite executes them too; both
call :func:`executed`, which runs a notebook with nbclient only if no executed copy of the
same inputs exists yet (the notebook's bytes, the package sources and the versions of the
libraries that compute or draw).  Copies live in ``build/executed_notebooks/`` and are
written atomically; a per-notebook file lock makes a second caller (another pytest-xdist
worker, or the docs build running next to the notebook tests) wait for the first one and
reuse its copy instead of executing the notebook a second time.

``PREDINFO_NB_FRESH=1`` ignores existing copies (every caller executes).  Each execution
appends a line (notebook, key, process id, seconds) to ``build/executed_notebooks/log.txt``.
"""

from __future__ import annotations

import contextlib
import fcntl
import hashlib
import os
import sys
import tempfile
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parents[2]
NB_DIR = ROOT / "notebooks"
CACHE = ROOT / "build" / "executed_notebooks"
_VERSIONED = ("numpy", "scipy", "sympy", "matplotlib", "nbclient", "ipykernel")


def sources() -> list[Path]:
    """The teaching notebooks ``notebooks/NN_*.ipynb`` (and any ``NN_*.py`` without a pair)."""
    nbs = {p.stem: p for p in NB_DIR.glob("[0-9][0-9]_*.py")}
    nbs.update({p.stem: p for p in NB_DIR.glob("[0-9][0-9]_*.ipynb")})
    return [nbs[k] for k in sorted(nbs)]


def _read(path: Path):
    if path.suffix == ".py":
        import jupytext

        return jupytext.read(path)
    import nbformat

    return nbformat.read(path, as_version=4)


def key(path: Path) -> str:
    """Hash of a notebook, the package sources and the versions of the libraries used."""
    from importlib.metadata import PackageNotFoundError, version

    h = hashlib.sha256(Path(path).read_bytes())
    for top in ("predinfo_theory", "paper_checks"):
        for p in sorted((ROOT / top).rglob("*.py")):
            h.update(str(p.relative_to(ROOT)).encode())
            h.update(p.read_bytes())
    h.update(sys.version.encode())
    for dist in _VERSIONED:
        with contextlib.suppress(PackageNotFoundError):
            h.update(f"{dist}={version(dist)}".encode())
    return h.hexdigest()[:16]


@contextlib.contextmanager
def _lock(name: str):
    CACHE.mkdir(parents=True, exist_ok=True)
    with open(CACHE / f".{name}.lock", "w") as f:
        fcntl.flock(f, fcntl.LOCK_EX)
        try:
            yield
        finally:
            fcntl.flock(f, fcntl.LOCK_UN)


def execute(path: Path, *, timeout: int = 600):
    """Execute the notebook at ``path`` in a fresh kernel (cwd: a temporary directory).

    Raises ``nbclient.exceptions.CellExecutionError`` if a cell raises.
    """
    import nbclient

    nb = _read(Path(path))
    with tempfile.TemporaryDirectory(prefix="nbexec-") as cwd:
        client = nbclient.NotebookClient(nb, timeout=timeout, kernel_name="python3",
                                         resources={"metadata": {"path": cwd}})
        client.execute()
    return nb


def executed(path: Path, *, timeout: int = 600) -> Path:
    """Path of an executed copy of the notebook at ``path``, executing it if needed."""
    import nbformat

    path = Path(path)
    target = CACHE / f"{path.stem}-{key(path)}.ipynb"
    with _lock(path.stem):
        if target.exists() and os.environ.get("PREDINFO_NB_FRESH") != "1":
            return target
        t0 = time.perf_counter()
        nb = execute(path, timeout=timeout)
        with open(CACHE / "log.txt", "a") as log:
            log.write(f"{path.stem} {target.stem.rsplit('-', 1)[1]} pid={os.getpid()} "
                      f"{time.perf_counter() - t0:.1f}s\n")
        for old in CACHE.glob(f"{path.stem}-*.ipynb"):
            old.unlink()
        fd, tmp = tempfile.mkstemp(dir=CACHE, prefix=f".{path.stem}.", suffix=".tmp")
        with os.fdopen(fd, "w", encoding="utf-8") as f:
            nbformat.write(nb, f)
        os.replace(tmp, target)
    return target
