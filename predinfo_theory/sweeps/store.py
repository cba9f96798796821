"""The resumable store of :func:`predinfo_theory.sweeps.sweep`: one pickle per finished task.

``DIR/sweep-<id>/`` holds ``manifest.json`` (the sweep's identity, hashed into ``<id>``)
and ``task-<k>-<hash of params>.pkl`` files, each written atomically (temporary file, then
:func:`os.replace`).  A task file is ``MAGIC``, the SHA-256 of the pickled record, then
the pickle, so a file changed after it was written (bit rot, an edit, a truncation) is
detected.  The store heals: a damaged or changed task file, or a damaged manifest, is
reported once (a :class:`SweepTaskWarning` naming the file), moved aside to
``<name>.corrupt`` and recomputed (the manifest rewritten: the directory name already
hashes the sweep's identity).  Files of the previous format (a bare pickle, no checksum)
are still read.

May import: the standard library, :mod:`.result`.
"""

from __future__ import annotations

import hashlib
import json
import os
import pickle
import tempfile
import warnings
from pathlib import Path

from .result import SweepTaskWarning

#: first bytes of a checksummed task file (then 32 bytes of SHA-256, then the pickle)
MAGIC = b"predinfo-sweep-task/1\n"


def _atomic_write(path: Path, data: bytes, suffix: str) -> None:
    fd, tmp = tempfile.mkstemp(dir=path.parent, prefix=".tmp-", suffix=suffix)
    try:
        with os.fdopen(fd, "wb") as fh:
            fh.write(data)
        os.replace(tmp, path)
    except BaseException:
        Path(tmp).unlink(missing_ok=True)
        raise


def _quarantine(path: Path, problem: str, stacklevel: int = 4) -> None:
    """Move a damaged store file aside (``<name>.corrupt``) and warn once, naming it."""
    aside = path.with_name(path.name + ".corrupt")
    try:
        os.replace(path, aside)
        where = f"moved aside to {aside.name}"
    except OSError as exc:
        path.unlink(missing_ok=True)
        where = f"removed ({exc.strerror})"
    warnings.warn(f"sweep store: damaged or unreadable file {path} ({problem}); {where}; "
                  "it is recomputed", SweepTaskWarning, stacklevel=stacklevel)


def _decode(data: bytes):
    """The task record of a file's bytes; ValueError if the checksum does not match."""
    if not data.startswith(MAGIC):
        return pickle.loads(data)  # previous format: a bare pickle
    body = data[len(MAGIC):]
    digest, payload = body[:32], body[32:]
    if len(digest) != 32 or hashlib.sha256(payload).digest() != digest:
        raise ValueError("checksum mismatch: the file changed after it was written")
    return pickle.loads(payload)


class _Store:
    """One directory per sweep identity; one checksummed pickle per finished task."""

    def __init__(self, root, identity: dict):
        blob = json.dumps(identity, sort_keys=True).encode()
        self.dir = Path(root) / f"sweep-{hashlib.sha256(blob).hexdigest()[:16]}"
        self.dir.mkdir(parents=True, exist_ok=True)
        manifest = self.dir / "manifest.json"
        if manifest.exists():
            try:
                found = json.loads(manifest.read_text(encoding="utf-8")).get("identity")
            except (ValueError, UnicodeDecodeError, AttributeError) as exc:
                _quarantine(manifest, f"{type(exc).__name__}: {exc}"[:120])
                found = None
            if found is not None and found != identity:
                raise ValueError(f"store {self.dir} holds a different sweep (manifest "
                                 f"mismatch); use another store directory")
            if found is not None:
                return
        doc = {"identity": identity, "format": "one file per task: MAGIC, sha256, pickle of "
               "{'index', 'params', 'result'}"}
        _atomic_write(manifest, json.dumps(doc, indent=1).encode(), ".json")

    def _path(self, flat: int, params: dict) -> Path:
        h = hashlib.sha256(repr(sorted(params.items())).encode()).hexdigest()[:10]
        return self.dir / f"task-{flat:07d}-{h}.pkl"

    def load(self, params_of) -> dict:
        done = {}
        for path in sorted(self.dir.glob("task-*.pkl")):
            try:
                rec = _decode(path.read_bytes())
                flat = rec["index"]
                ok = repr(rec["params"]) == repr(params_of(flat))
            except Exception as exc:  # damaged or changed: set aside, recompute that task
                _quarantine(path, f"{type(exc).__name__}: {exc}"[:160])
                continue
            if ok:
                done[flat] = rec["result"]
        return done

    def save(self, flat: int, params: dict, result) -> None:
        payload = pickle.dumps({"index": flat, "params": params, "result": result},
                               protocol=pickle.HIGHEST_PROTOCOL)
        data = MAGIC + hashlib.sha256(payload).digest() + payload
        _atomic_write(self._path(flat, params), data, ".pkl")
