"""Cache of intermediate arrays of the checks, keyed by inputs and code (habit 10).

A key is derived, never kept by hand: the check's name and parameters, the root seed of the
run (the checks' streams come from it) and :func:`module_hash` of the module that computes
the value: its source and that of every module it imports, transitively, within
predinfo_theory and paper_checks (:func:`import_closure`, read from the source files, so
imports inside functions count).  A change of the code a cached value depends on makes a
new entry (no version number to bump); an edit of code it does not import (the report,
the command line) keeps it.

The cache heals: a damaged entry (an empty or malformed row file, a truncated or corrupted
``.npz``, or one that parses but whose arrays are not those written: keys, shapes, dtypes,
finiteness or content changed, or not the shapes the caller expects) is reported once as a
:class:`CacheWarning` naming the file, moved aside to ``<name>.corrupt`` (kept for
inspection, never read again) and recomputed.  Every write goes through
:func:`predinfo_theory.sweeps.files.atomic_write` (never over a non-regular file).

May import: numpy, the standard library, :mod:`predinfo_theory` (its version),
:mod:`predinfo_theory.sweeps.files`, :mod:`paper_checks.paths`.
"""

from __future__ import annotations

import ast
import contextlib
import hashlib
import json
import os
import sys
import warnings
import zipfile
from functools import cache, lru_cache
from pathlib import Path

import numpy as np

from predinfo_theory.sweeps.files import atomic_write, check_target

from .paths import ROOT

__all__ = ["CacheWarning", "atomic_write_bytes", "cached", "import_closure", "load_json",
           "module_hash", "quarantine", "source_hash"]

#: the packages whose modules count in a key
PACKAGES = ("predinfo_theory", "paper_checks")


def _module_files(root: Path) -> dict[str, Path]:
    out = {}
    for top in PACKAGES:
        for p in sorted((root / top).rglob("*.py")):
            name = ".".join(p.relative_to(root).with_suffix("").parts).removesuffix(".__init__")
            out[name] = p
    return out


def _targets(name: str, path: Path, modules: dict) -> set[str]:
    """Modules of ``modules`` imported by the source at ``path`` (module ``name``), at
    module level or inside functions; ``import a.b`` imports ``a`` and ``a.b``; a
    package's ``__init__.pyi`` (lazy loading, SPEC 1) counts as its imports."""
    is_pkg = path.name == "__init__.py"
    sources = [path] + ([path.with_suffix(".pyi")] if is_pkg and path.with_suffix(".pyi")
                        .exists() else [])
    found: set[str] = set()
    for src in sources:
        for node in ast.walk(ast.parse(src.read_bytes(), filename=str(src))):
            if isinstance(node, ast.Import):
                heads = [a.name for a in node.names]
                subs: list[str] = []
            elif isinstance(node, ast.ImportFrom):
                base = node.module or ""
                if node.level:
                    pkg = name if is_pkg else name.rpartition(".")[0]
                    for _ in range(node.level - 1):
                        pkg = pkg.rpartition(".")[0]
                    base = f"{pkg}.{base}" if node.module else pkg
                heads = [base]
                subs = [f"{base}.{a.name}" for a in node.names]
            else:
                continue
            for mod in heads + subs:
                parts = mod.split(".")
                found.update(".".join(parts[:k]) for k in range(1, len(parts) + 1))
    found.discard(name)
    return {m for m in found if m in modules}


@cache
def _graph(root: Path) -> dict[str, frozenset]:
    modules = _module_files(root)
    return {n: frozenset(_targets(n, p, modules)) for n, p in modules.items()}


def import_closure(module: str, *, root: Path | str = ROOT) -> frozenset[str]:
    """The modules ``module`` imports, transitively, within predinfo_theory and
    paper_checks, itself included (read from the sources under ``root``).

    Raises
    ------
    ValueError
        If ``module`` is not a module of those packages under ``root``.
    """
    graph = _graph(Path(root))
    if module not in graph:
        raise ValueError(f"module must be a module of {PACKAGES} under {root}, got "
                         f"{module!r}")
    seen, todo = {module}, [module]
    while todo:
        for t in graph[todo.pop()]:
            if t not in seen:
                seen.add(t)
                todo.append(t)
    return frozenset(seen)


@cache
def _hash_closure(module: str, root: Path) -> str:
    import predinfo_theory

    files = _module_files(root)
    h = hashlib.sha256(predinfo_theory.__version__.encode())
    for name in sorted(import_closure(module, root=root)):
        p = files[name]
        data = sorted(p.parent.glob("*.json")) if p.name == "__init__.py" else []
        for src in (p, p.with_suffix(".pyi"), *data):  # a package's data files (the paper
            if src.exists():                          # table) are part of its source
                h.update(str(src.relative_to(root)).encode() + b"\0" + src.read_bytes())
    return h.hexdigest()[:16]


def module_hash(module: str, *, root: Path | str = ROOT) -> str:
    """Hash of the source of ``module`` and of every module it imports (see
    :func:`import_closure`), and of the package version: the code key of what it computes."""
    return _hash_closure(module, Path(root))


def source_hash() -> str:
    """Hash of every module of predinfo_theory and paper_checks (kept for callers that
    want one key for everything; the checks' caches use :func:`module_hash`)."""
    return _hash_all(ROOT)


@lru_cache(maxsize=1)
def _hash_all(root: Path) -> str:
    import predinfo_theory

    h = hashlib.sha256(predinfo_theory.__version__.encode())
    for name, p in sorted(_module_files(root).items()):
        h.update(name.encode() + b"\0" + p.read_bytes())
    return h.hexdigest()[:16]


def _caller_module() -> str:
    """``__name__`` of the first frame outside this module and the registry (the module
    that asked for a cached value)."""
    f = sys._getframe(1)
    while f is not None and f.f_globals.get("__name__") in (__name__, "paper_checks.registry"):
        f = f.f_back
    return f.f_globals.get("__name__", "") if f is not None else ""


def _key(key: str, params: dict, seed, code: str) -> str:
    blob = json.dumps({"key": key, "params": params, "seed": seed, "src": code},
                      sort_keys=True, default=repr)
    return hashlib.sha256(blob.encode()).hexdigest()[:20]


def atomic_write_bytes(path: Path, data: bytes) -> None:
    """Write ``data`` to ``path`` through a temporary file and an atomic rename, never over
    a path that is not a regular file (:func:`predinfo_theory.sweeps.files.atomic_write`)."""
    atomic_write(path, data)


class CacheWarning(UserWarning):
    """A damaged cache entry was found, moved aside and will be recomputed."""


def quarantine(path: Path, problem: str) -> Path:
    """Move a damaged cache file aside to ``<name>.corrupt`` and warn once, naming it.

    Raises
    ------
    NotARegularFileError
        If ``path`` is not a regular file (a device node is never moved or removed).
    """
    path = check_target(path)
    aside = path.with_name(path.name + ".corrupt")
    try:
        check_target(aside)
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
    the caller recomputes it.  A path that is not a regular file raises
    :class:`~predinfo_theory.sweeps.files.NotARegularFileError` (never read: a FIFO would
    block).
    """
    path = check_target(path)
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


#: the archive member that describes the arrays written (keys, shapes, dtypes, digest)
MANIFEST = "__manifest__"


def _describe(arrays: dict) -> dict:
    """Keys, shapes, dtypes, finiteness and a SHA-256 of the content of ``arrays``."""
    h = hashlib.sha256()
    desc = {}
    for k in sorted(arrays):
        a = np.asarray(arrays[k])  # (ascontiguousarray would make a 0-d array 1-d)
        finite = bool(np.isfinite(a).all()) if a.dtype.kind in "fc" else True
        desc[k] = {"shape": list(a.shape), "dtype": a.dtype.str, "finite": finite}
        h.update(k.encode() + b"\0" + a.dtype.str.encode() + repr(a.shape).encode())
        h.update(a.tobytes(order="C"))
    return {"arrays": desc, "sha256": h.hexdigest()}


def _mismatch(out: dict, manifest: dict, expect) -> str | None:
    """Why the arrays ``out`` are not those the manifest describes (or not ``expect``)."""
    want = manifest.get("arrays", {})
    if set(out) != set(want):
        return f"keys {sorted(out)} differ from those written {sorted(want)}"
    for k, a in out.items():
        w = want[k]
        if list(a.shape) != list(w["shape"]) or a.dtype.str != w["dtype"]:
            return (f"array {k!r} is {a.dtype.str}{list(a.shape)}, written as "
                    f"{w['dtype']}{list(w['shape'])}")
        if a.dtype.kind in "fc" and w["finite"] and not np.isfinite(a).all():
            return f"array {k!r} holds non-finite values (written finite)"
    if _describe(out)["sha256"] != manifest.get("sha256"):
        return "content differs from what was written (checksum mismatch)"
    for k, shape in (expect or {}).items():
        if k not in out:
            return f"expected array {k!r} is missing"
        got = out[k].shape
        if len(got) != len(shape) or any(s is not None and s != g
                                          for s, g in zip(shape, got, strict=True)):
            return f"array {k!r} has shape {got}, expected {tuple(shape)}"
    return None


def _load_npz(path: Path, expect=None) -> dict | None:
    path = check_target(path)
    try:
        with np.load(path, allow_pickle=False) as z:
            out = {k: z[k] for k in z.files}
    except FileNotFoundError:
        return None
    except (zipfile.BadZipFile, ValueError, OSError, EOFError, KeyError) as exc:
        quarantine(path, f"{type(exc).__name__}: {exc}"[:120])
        return None
    raw = out.pop(MANIFEST, None)
    if not out:
        quarantine(path, "no arrays in the archive")
        return None
    try:
        manifest = json.loads(bytes(raw).decode()) if raw is not None else None
        problem = ("no manifest (written by an older version or edited)" if manifest is None
                   else _mismatch(out, manifest, expect))
    except (ValueError, TypeError, KeyError, AttributeError) as exc:
        problem = f"unreadable manifest: {type(exc).__name__}: {exc}"
    if problem:
        quarantine(path, problem[:160])
        return None
    return out


def cached(ctx, key: str, compute, *, expect=None, **params) -> dict:
    """``compute()`` (a dict of arrays), cached under ``key``, ``params``, the context's
    root seed and the :func:`module_hash` of the calling module (healing).

    ``expect`` maps array names to shapes (``None`` for a free axis): a cached entry
    whose arrays do not have them is healed like a damaged one, and so is a freshly
    computed result (a TypeError: the compute function is wrong).
    """
    safe = "".join(ch if ch.isalnum() or ch in "._-" else "_" for ch in key)
    module = _caller_module()
    code = module_hash(module) if module in _graph(ROOT) else _hash_all(ROOT)
    path = ctx.cache_dir / f"{safe}-{_key(key, params, getattr(ctx, 'seed', None), code)}.npz"
    run = getattr(ctx, "run_arrays", None)  # computed earlier in this run (same key)
    if run is not None and path in run:
        return {k: v.copy() for k, v in run[path].items()}   # a row may edit its copy
    if ctx.use_cache:
        hit = _load_npz(path, expect)
        if hit is not None:
            return hit
    result = compute()
    if not isinstance(result, dict) or MANIFEST in result:
        raise TypeError(f"cached compute for {key!r} must return a dict of arrays "
                        f"(no key {MANIFEST!r})")
    arrays = {k: np.asarray(v) for k, v in result.items()}
    problem = _mismatch(arrays, _describe(arrays), expect)
    if problem:
        raise TypeError(f"cached compute for {key!r}: {problem}")
    import io

    buf = io.BytesIO()
    manifest = np.frombuffer(json.dumps(_describe(arrays)).encode(), dtype=np.uint8)
    np.savez(buf, **arrays, **{MANIFEST: manifest})
    atomic_write_bytes(path, buf.getvalue())
    if run is not None:
        run[path] = {k: v.copy() for k, v in arrays.items()}
    return arrays
