"""Cache of intermediate arrays of the checks, keyed by inputs and source (habit 10).

A key is derived, never kept by hand: the check's name and parameters, the root seed of the
run (the checks' streams come from it) and :func:`source_hash` of every module of the
package and of paper_checks, so any change of the code a cached value depends on makes a
new entry (no version number to bump).

The cache heals: a damaged entry (an empty or malformed row file, a truncated or corrupted
``.npz``) is reported once as a :class:`CacheWarning` naming the file, moved aside to
``<name>.corrupt`` (kept for inspection, never read again) and recomputed.
"""

from __future__ import annotations

import contextlib
import hashlib
import json
import os
import tempfile
import warnings
import zipfile
from functools import lru_cache
from pathlib import Path

import numpy as np

from .paths import ROOT


@lru_cache(maxsize=1)
def source_hash() -> str:
    """Hash of every ``.py`` file of the package and of paper_checks (and the version)."""
    import predinfo_theory

    h = hashlib.sha256(predinfo_theory.__version__.encode())
    for top in ("predinfo_theory", "paper_checks"):
        for p in sorted((ROOT / top).rglob("*.py")):
            h.update(str(p.relative_to(ROOT)).encode())
            h.update(p.read_bytes())
    return h.hexdigest()[:16]


def _key(key: str, params: dict, seed=None) -> str:
    blob = json.dumps({"key": key, "params": params, "seed": seed, "src": source_hash()},
                      sort_keys=True, default=repr)
    return hashlib.sha256(blob.encode()).hexdigest()[:20]


def atomic_write_bytes(path: Path, data: bytes) -> None:
    """Write ``data`` to ``path`` through a temporary file and an atomic rename."""
    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    fd, tmp = tempfile.mkstemp(dir=path.parent, prefix=f".{path.name}.", suffix=".tmp")
    try:
        with os.fdopen(fd, "wb") as f:
            f.write(data)
        os.replace(tmp, path)
    except BaseException:
        if os.path.exists(tmp):
            os.unlink(tmp)
        raise


class CacheWarning(UserWarning):
    """A damaged cache entry was found, moved aside and will be recomputed."""


def quarantine(path: Path, problem: str) -> Path:
    """Move a damaged cache file aside to ``<name>.corrupt`` and warn once, naming it."""
    path = Path(path)
    aside = path.with_name(path.name + ".corrupt")
    try:
        os.replace(path, aside)
        where = f"moved aside to {aside.name}"
    except OSError as exc:  # cannot move it: delete it so that it is not read again
        with contextlib.suppress(OSError):
            path.unlink()
        where = f"removed (could not move it aside: {exc.strerror})"
    warnings.warn(f"damaged cache file {path} ({problem}); {where}; recomputing",
                  CacheWarning, stacklevel=3)
    return aside


def load_json(path: Path, parse=None):
    """The JSON document at ``path`` (``parse``-d), or None if absent or damaged.

    A damaged file (not UTF-8, not JSON, or rejected by ``parse`` with ValueError,
    KeyError or TypeError) is quarantined with :func:`quarantine` and None returned, so
    the caller recomputes it.
    """
    path = Path(path)
    try:
        text = path.read_text(encoding="utf-8")
    except FileNotFoundError:
        return None
    except UnicodeDecodeError:
        quarantine(path, "not UTF-8 text")
        return None
    try:
        doc = json.loads(text)
        return parse(doc) if parse is not None else doc
    except (ValueError, KeyError, TypeError, AttributeError) as exc:
        what = "empty file" if not text.strip() else f"{type(exc).__name__}: {exc}"
        quarantine(path, what[:120])
        return None


def _load_npz(path: Path) -> dict | None:
    try:
        with np.load(path, allow_pickle=False) as z:
            out = {k: z[k] for k in z.files}
    except FileNotFoundError:
        return None
    except (zipfile.BadZipFile, ValueError, OSError, EOFError, KeyError) as exc:
        quarantine(path, f"{type(exc).__name__}: {exc}"[:120])
        return None
    if not out:
        quarantine(path, "no arrays in the archive")
        return None
    return out


def cached(ctx, key: str, compute, **params) -> dict:
    """``compute()`` (a dict of arrays), cached under ``key``, ``params``, the context's
    root seed and the source hash (healing)."""
    safe = "".join(ch if ch.isalnum() or ch in "._-" else "_" for ch in key)
    path = ctx.cache_dir / f"{safe}-{_key(key, params, getattr(ctx, 'seed', None))}.npz"
    if ctx.use_cache:
        hit = _load_npz(path)
        if hit is not None:
            return hit
    result = compute()
    if not isinstance(result, dict):
        raise TypeError(f"cached compute for {key!r} must return a dict of arrays")
    import io

    buf = io.BytesIO()
    np.savez(buf, **{k: np.asarray(v) for k, v in result.items()})
    atomic_write_bytes(path, buf.getvalue())
    return {k: np.asarray(v) for k, v in result.items()}
