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

The identity names ``fn`` by ``module.qualname``; a function that name does not find again
(a lambda, a closure, a function defined inside another, a replaced definition) is also
named by :func:`fn_fingerprint`, a digest of its code and of the values it closes over,
so two different lambdas get two directories and the same one finds its directory in a
new process.

May import: the standard library, :mod:`.files`, :mod:`.result`; cloudpickle inside the
function that needs it.
"""

from __future__ import annotations

import functools
import hashlib
import json
import os
import pickle
import sys
import types
import warnings
from pathlib import Path

from .files import atomic_write, check_target
from .result import SweepTaskWarning

#: first bytes of a checksummed task file (then 32 bytes of SHA-256, then the pickle)
MAGIC = b"predinfo-sweep-task/1\n"


def _atomic_write(path: Path, data: bytes, suffix: str) -> None:
    """:func:`.files.atomic_write` (never over a non-regular file); ``suffix`` unused."""
    atomic_write(path, data, mkdir=False)


def _quarantine(path: Path, problem: str, stacklevel: int = 4) -> None:
    """Move a damaged store file aside (``<name>.corrupt``) and warn once, naming it (a
    path that is not a regular file is never moved: :class:`.files.NotARegularFileError`)."""
    check_target(path)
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


def _by_name(fn) -> bool:
    """True when ``module.qualname`` finds ``fn`` itself (a module-level function)."""
    obj = sys.modules.get(getattr(fn, "__module__", None) or "")
    for part in getattr(fn, "__qualname__", "<lambda>").split("."):
        obj = getattr(obj, part, None)
    return obj is fn


def _feed(h, value, depth: int = 0, seen: frozenset = frozenset()) -> None:
    """Add a process-independent description of ``value`` to the hash ``h``."""
    if depth > 12 or id(value) in seen:  # e.g. a local function calling itself
        h.update(b"<again>")
    elif isinstance(value, types.FunctionType):
        h.update(f"function {value.__module__}.{value.__qualname__}".encode())
        if not _by_name(value):
            seen = seen | {id(value)}
            for part in (value.__code__, value.__defaults__, value.__kwdefaults__):
                _feed(h, part, depth + 1, seen)
            for cell in value.__closure__ or ():
                try:
                    content = cell.cell_contents
                except ValueError:  # a cell not yet filled
                    h.update(b"<empty cell>")
                    continue
                _feed(h, content, depth + 1, seen)
    elif isinstance(value, types.CodeType):
        h.update(value.co_code + repr((value.co_names, value.co_varnames, value.co_freevars,
                                       value.co_argcount, value.co_kwonlyargcount,
                                       value.co_flags)).encode())
        _feed(h, value.co_consts, depth + 1, seen)
    elif isinstance(value, (tuple, list)):
        h.update(f"{type(value).__name__}{len(value)}".encode())
        for v in value:
            _feed(h, v, depth + 1, seen)
    elif isinstance(value, (frozenset, set)):  # str hashes, so the order, vary per process
        parts = []
        for v in value:
            sub = hashlib.sha256()
            _feed(sub, v, depth + 1, seen)
            parts.append(sub.digest())
        h.update(b"set" + b"".join(sorted(parts)))
    elif value is None or isinstance(value, (bool, int, float, complex, str, bytes)):
        h.update(f"{type(value).__name__}:{value!r}".encode())
    else:
        import cloudpickle

        try:
            h.update(cloudpickle.dumps(value, protocol=4))
        except Exception:  # not serialisable: its repr (at worst the store is not reused)
            h.update(f"{type(value).__qualname__}:{value!r}".encode())


def fn_fingerprint(fn) -> dict:
    """``{}`` for a function found by its ``module.qualname`` (its store key stays that
    name), else ``{"code": digest}`` of its code, defaults and closure values (a method:
    of its function and instance; a ``functools.partial``: of the function it wraps)."""
    inner = fn.func if isinstance(fn, functools.partial) else fn
    target = getattr(inner, "__func__", inner)
    if not isinstance(target, types.FunctionType) or (
            _by_name(target) and getattr(inner, "__self__", None) is None):
        return {}
    h = hashlib.sha256()
    _feed(h, target)
    if getattr(inner, "__self__", None) is not None:
        _feed(h, inner.__self__)
    return {"code": h.hexdigest()[:16]}


class _Store:
    """One directory per sweep identity; one checksummed pickle per finished task."""

    def __init__(self, root, identity: dict):
        blob = json.dumps(identity, sort_keys=True).encode()
        self.dir = Path(root) / f"sweep-{hashlib.sha256(blob).hexdigest()[:16]}"
        self.dir.mkdir(parents=True, exist_ok=True)
        manifest = self.dir / "manifest.json"
        if check_target(manifest).exists():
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
            check_target(path)  # a device or FIFO there is refused, never read or moved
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
