"""Cache of intermediate arrays of the checks, keyed by inputs and source (habit 10)."""

from __future__ import annotations

import hashlib
import json
import os
import tempfile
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


def _key(key: str, params: dict) -> str:
    blob = json.dumps({"key": key, "params": params, "src": source_hash()},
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


def cached(ctx, key: str, compute, **params) -> dict:
    safe = "".join(ch if ch.isalnum() or ch in "._-" else "_" for ch in key)
    path = ctx.cache_dir / f"{safe}-{_key(key, params)}.npz"
    if ctx.use_cache and path.exists():
        with np.load(path, allow_pickle=False) as z:
            return {k: z[k] for k in z.files}
    result = compute()
    if not isinstance(result, dict):
        raise TypeError(f"cached compute for {key!r} must return a dict of arrays")
    import io

    buf = io.BytesIO()
    np.savez(buf, **{k: np.asarray(v) for k, v in result.items()})
    atomic_write_bytes(path, buf.getvalue())
    return {k: np.asarray(v) for k, v in result.items()}
