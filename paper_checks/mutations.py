"""Planted faults: proof that the paper checks can fail (``predinfo check --mutations``).

Each :class:`Fault` names a file of the tree, an exact snippet of it, its replacement and
the check ids (or items) whose verdict it must change.  :func:`run_suite` copies
``predinfo_theory`` and ``paper_checks`` to a temporary directory, applies one fault
(:class:`FaultError` unless the snippet occurs exactly once), runs only the named checks with
``--quick`` and no cache in a subprocess whose ``PYTHONPATH`` is the copy, and compares the
statuses with an unmutated run of the same checks.  A fault is *caught* if a verdict
changes, a row is ``failed`` or the run raises; the score is caught / planted.

The faults are curated (as mutmut or cosmic-ray would plant them, but by hand), at least
one in each route: every derivation module, the closed forms, the fixed points, the
transfer operator, the mean field, the simulator, each estimator, the arena's physics and
sensors, the learning rule and the sweep's seeding.  :data:`FAULTS` (in
:mod:`paper_checks.faults`) is the list; add one with a snippet that occurs once and the
cheapest checks that must notice it.
"""

from __future__ import annotations

import dataclasses
import json
import os
import shutil
import subprocess
import sys
import tempfile
import time
from concurrent.futures import ThreadPoolExecutor
from pathlib import Path

from .faults import FAULTS, Fault

__all__ = ["Fault", "FaultError", "FaultResult", "SuiteResult", "FAULTS", "apply_fault",
           "copy_tree", "run_checks_in", "run_suite", "write_score"]

ROOT = Path(__file__).resolve().parent.parent
TREES = ("predinfo_theory", "paper_checks")


class FaultError(RuntimeError):
    """A fault's snippet is not found exactly once in its file."""


@dataclasses.dataclass(frozen=True)
class FaultResult:
    """Outcome of one fault: ``caught``, the rows whose status changed ``{id: (before,
    after)}``, ``error`` (a raised run or a missing snippet) and the wall time."""

    fault: Fault
    caught: bool
    changed: dict
    error: str
    seconds: float


@dataclasses.dataclass(frozen=True)
class SuiteResult:
    """All faults' results, the baseline statuses, and the wall time of the suite."""

    results: tuple[FaultResult, ...]
    baseline: dict
    seconds: float
    #: ``{fault name: reason}`` of the faults left out (an optional dependency is missing)
    left_out: dict = dataclasses.field(default_factory=dict)

    @property
    def caught(self) -> int:
        return sum(r.caught for r in self.results)

    @property
    def planted(self) -> int:
        return len(self.results)

    def summary(self) -> str:
        lines = [f"planted faults caught: {self.caught}/{self.planted} "
                 f"({self.seconds:.0f} s)"]
        for r in self.results:
            what = (", ".join(f"{k}: {a} -> {b}" for k, (a, b) in sorted(r.changed.items()))
                    or r.error or "no verdict changed")
            lines.append(f"  [{'caught' if r.caught else 'MISSED'}] {r.fault.name} "
                         f"({r.fault.route}): {what}")
        for name, why in self.left_out.items():
            lines.append(f"  [left out] {name}: {why}")
        return "\n".join(lines)


#: numba's on-disk cache files (an index and the compiled code per kernel)
_NUMBA_CACHE = ("*.nbi", "*.nbc")


def _ignore_but_numba(directory, names):
    """Leave out build output and bytecode; keep numba's cache files in ``__pycache__``."""
    if Path(directory).name == "__pycache__":
        return [n for n in names if not any(Path(n).match(p) for p in _NUMBA_CACHE)]
    return [n for n in names if n == "build" or n.endswith(".pyc")]


def copy_tree(dst: Path, root: Path = ROOT) -> Path:
    """Copy the packages of ``root`` (no bytecode, no build output) into ``dst``.

    numba's cache files are copied with their sources (``copytree`` keeps the sources'
    modification times, which numba's index checks), so a copy whose kernels are unchanged
    loads them instead of compiling them again; :func:`apply_fault` drops them all when
    the fault is in a kernel (a kernel's cache does not notice an edit of a kernel it
    calls)."""
    dst = Path(dst)
    for name in TREES:
        shutil.copytree(root / name, dst / name, ignore=_ignore_but_numba)
    return dst


def _warm_numba_cache() -> None:
    """Compile every kernel once in this process, into the tree's numba cache, so that
    the copies start warm (where the tree is read-only numba caches elsewhere and the
    copies compile, as before)."""
    import numpy as np

    from predinfo_theory import learn_loop, simulate_linear, simulate_loop

    from .context import _warm_kernels

    _warm_kernels()
    simulate_loop(np.eye(2) * 0.5, 0.1, 4, rng=0, progress=False)
    simulate_linear(0.5, 0.1, 4, rng=0, progress=False)
    learn_loop(np.eye(2) * 0.5, 0.1, 8, eps=1e-3, rng=0, progress=False)


def apply_fault(fault: Fault, root: Path) -> None:
    """Replace the fault's snippet in the copy at ``root``; it must occur exactly once."""
    path = Path(root) / fault.path
    if not path.is_file():
        raise FaultError(f"{fault.name}: {fault.path} does not exist")
    text = path.read_text()
    n = text.count(fault.original)
    if n != 1:
        raise FaultError(f"{fault.name}: snippet found {n} times in {fault.path} "
                         f"(must be exactly once): {fault.original!r}")
    path.write_text(text.replace(fault.original, fault.replacement))
    if "njit" in text:  # a kernel changed: every compiled kernel is rebuilt from source
        for pattern in _NUMBA_CACHE:
            for f in Path(root).rglob(pattern):
                f.unlink()


def run_checks_in(root: Path, items, *, timeout: float = 180.0) -> dict:
    """Run ``items`` (``--quick``, no cache) with the packages of ``root``; ``{id: status}``.

    Raises
    ------
    RuntimeError
        The run produced no results (it raised or timed out), with the end of stderr.
    """
    root = Path(root)
    out = root / "_out"
    env = {**os.environ, "PYTHONPATH": str(root), "PYTHONDONTWRITEBYTECODE": "1"}
    cmd = [sys.executable, "-m", "paper_checks", "--quick", "--only", ",".join(items),
           "--no-cache",
           "--no-progress", "--out", str(out)]
    try:
        proc = subprocess.run(cmd, cwd=root, env=env, capture_output=True, text=True,
                              timeout=timeout)
    except subprocess.TimeoutExpired:
        raise RuntimeError(f"timed out after {timeout:.0f} s") from None
    res = out / "results.json"
    if not res.is_file():
        raise RuntimeError(f"no results (exit {proc.returncode}): {proc.stderr[-400:]}")
    doc = json.loads(res.read_text())
    return {r["id"]: r["status"] for r in doc["checks"]}


def _check_copy_is_used(root: Path) -> None:
    """The subprocess must import the copy, not the installed tree."""
    env = {**os.environ, "PYTHONPATH": str(root)}
    code = "import paper_checks, predinfo_theory; print(paper_checks.__file__, " \
           "predinfo_theory.__file__)"
    out = subprocess.run([sys.executable, "-c", code], cwd=root, env=env,
                         capture_output=True, text=True, check=True).stdout.split()
    if not all(Path(p).resolve().is_relative_to(Path(root).resolve()) for p in out):
        raise RuntimeError(f"the copy at {root} is not the one imported: {out}")


def _plant_and_run(fault: Fault, tmp: Path):
    """``(statuses, error, caught_by_raising, seconds)`` of one fault in its own copy."""
    t0 = time.perf_counter()
    root = Path(tempfile.mkdtemp(prefix="fault-", dir=tmp))
    try:
        copy_tree(root)
        apply_fault(fault, root)
        return run_checks_in(root, fault.items), "", False, time.perf_counter() - t0
    except FaultError as exc:  # a stale fault is a defect of the suite: never "caught"
        return {}, f"FaultError: {exc}", False, time.perf_counter() - t0
    except RuntimeError as exc:  # the mutated code raised or hung: the checks noticed
        return {}, f"run raised: {exc}", True, time.perf_counter() - t0
    finally:
        shutil.rmtree(root, ignore_errors=True)


def _judge(fault: Fault, baseline: dict, got: dict, error: str, raised: bool,
           seconds: float) -> FaultResult:
    if error:
        return FaultResult(fault, raised, {}, error, seconds)
    changed = {k: (baseline.get(k, "absent"), v) for k, v in got.items()
               if baseline.get(k) != v}
    changed.update({k: (v, "absent") for k, v in baseline.items()
                    if k in _selected(baseline, fault.items) and k not in got})
    failed = any(v == "failed" for v in got.values())
    return FaultResult(fault, bool(changed) or failed, changed, "", seconds)


def _selected(rows: dict, items) -> set:
    from .items import item_of

    return {k for k in rows if any(k == o or k.startswith(o + ".") or item_of(k) == o
                                   for o in items)}


def run_suite(faults=None, *, workers: int = 2) -> SuiteResult:
    """Plant every fault in its own copy and run its checks, ``workers`` runs at a time.

    The baseline is one unmutated run of the union of the faults' checks, run alongside
    the faults; each fault is judged against it once both are done.

    Raises
    ------
    ValueError
        Duplicate fault names.
    RuntimeError
        The unmutated checks fail (then no fault can be judged).
    """
    faults = tuple(FAULTS if faults is None else faults)
    names = [f.name for f in faults]
    if len(set(names)) != len(names):
        raise ValueError(f"fault names must be unique, got {names}")
    from .registry import CheckSpec, unmet

    left_out = {f.name: why for f in faults
                if (why := unmet(CheckSpec(f.name, "", "", "", None, "", "", f.requires)))}
    faults = tuple(f for f in faults if f.name not in left_out)
    t0 = time.perf_counter()
    _warm_numba_cache()
    with tempfile.TemporaryDirectory(prefix="mutations-") as tmp:
        tmp = Path(tmp)
        base_root = copy_tree(tmp / "baseline")
        _check_copy_is_used(base_root)
        union = sorted({i for f in faults for i in f.items})
        with ThreadPoolExecutor(max_workers=workers) as pool:
            base_future = pool.submit(run_checks_in, base_root, union, timeout=900.0)
            runs = [pool.submit(_plant_and_run, f, tmp) for f in faults]
            baseline = base_future.result()
            raw = [r.result() for r in runs]
    bad = {k: v for k, v in baseline.items() if v == "failed"}
    if bad:
        raise RuntimeError(f"the unmutated checks fail: {bad}")
    results = tuple(_judge(f, baseline, *r) for f, r in zip(faults, raw, strict=True))
    return SuiteResult(results, baseline, time.perf_counter() - t0, left_out)


def write_score(suite: SuiteResult, out_dir: Path | str) -> Path:
    """Write ``mutations.json`` (score and per-fault outcome) into ``out_dir``."""
    out = Path(out_dir) / "mutations.json"
    out.parent.mkdir(parents=True, exist_ok=True)
    doc = {"caught": suite.caught, "planted": suite.planted, "seconds": round(suite.seconds),
           "faults": [{"name": r.fault.name, "route": r.fault.route, "path": r.fault.path,
                       "items": list(r.fault.items), "caught": r.caught,
                       "changed": {k: list(v) for k, v in r.changed.items()},
                       "error": r.error, "seconds": round(r.seconds, 1)}
                      for r in suite.results]}
    from .cache import atomic_write_bytes

    atomic_write_bytes(out, json.dumps(doc, indent=1).encode())
    return out
