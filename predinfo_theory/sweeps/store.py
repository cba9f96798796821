"""The resumable store of :func:`predinfo_theory.sweeps.sweep`: one pickle per finished task.

``DIR/sweep-<id>/`` holds ``manifest.json`` (the sweep's identity, hashed into ``<id>``)
and ``task-<k>-<hash of params>.pkl`` files, each written atomically (temporary file, then
:func:`os.replace`).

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


def _atomic_pickle(path: Path, obj) -> None:
    fd, tmp = tempfile.mkstemp(dir=path.parent, prefix=".tmp-", suffix=".pkl")
    try:
        with os.fdopen(fd, "wb") as fh:
            pickle.dump(obj, fh, protocol=pickle.HIGHEST_PROTOCOL)
        os.replace(tmp, path)
    except BaseException:
        Path(tmp).unlink(missing_ok=True)
        raise


class _Store:
    """One directory per sweep identity; one pickle per finished task."""

    def __init__(self, root, identity: dict):
        blob = json.dumps(identity, sort_keys=True).encode()
        self.dir = Path(root) / f"sweep-{hashlib.sha256(blob).hexdigest()[:16]}"
        self.dir.mkdir(parents=True, exist_ok=True)
        manifest = self.dir / "manifest.json"
        if manifest.exists():
            if json.loads(manifest.read_text()).get("identity") != identity:
                raise ValueError(f"store {self.dir} holds a different sweep (manifest "
                                 f"mismatch); use another store directory")
        else:
            fd, tmp = tempfile.mkstemp(dir=self.dir, prefix=".tmp-", suffix=".json")
            with os.fdopen(fd, "w") as fh:
                json.dump({"identity": identity, "format": "one pickle per task: "
                           "{'index', 'params', 'result'}"}, fh, indent=1)
            os.replace(tmp, manifest)

    def _path(self, flat: int, params: dict) -> Path:
        h = hashlib.sha256(repr(sorted(params.items())).encode()).hexdigest()[:10]
        return self.dir / f"task-{flat:07d}-{h}.pkl"

    def load(self, params_of) -> dict:
        done = {}
        for path in sorted(self.dir.glob("task-*.pkl")):
            try:
                with path.open("rb") as fh:
                    rec = pickle.load(fh)
                flat = rec["index"]
                ok = repr(rec["params"]) == repr(params_of(flat))
            except Exception as exc:  # unreadable file: recompute that task
                warnings.warn(f"sweep store: ignoring unreadable {path.name}: {exc}",
                              SweepTaskWarning, stacklevel=3)
                continue
            if ok:
                done[flat] = rec["result"]
        return done

    def save(self, flat: int, params: dict, result) -> None:
        _atomic_pickle(self._path(flat, params),
                       {"index": flat, "params": params, "result": result})
