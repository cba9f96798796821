"""Run the registered paper checks and write ``report.md`` and ``results.json``.

The runner computes nothing about the paper itself: it runs checks, catches their
failures (a ``failed`` row), adds a ``failed`` row for any paper item that no check covers,
and hands the rows to :mod:`paper_checks.report`.  Each finished check is persisted at once (its
row is cached under a key of its id, the mode, the seed and the :func:`~paper_checks.cache.
module_hash` of its module, i.e. of the code it imports, and the report files are rewritten
atomically), so an interrupted run loses nothing and a rerun resumes.  The report's header
gives the run's wall time.

May import: the standard library, tqdm, loky (the side process of :data:`ALONGSIDE`),
:mod:`predinfo_theory.sweeps.files` and
paper_checks' :mod:`.cache`, :mod:`.items`, :mod:`.paths`, :mod:`.registry`,
:mod:`.report`, :mod:`.checks`.
"""

from __future__ import annotations

import importlib
import json
import pkgutil
import time
import traceback
import warnings
from collections.abc import Iterable
from pathlib import Path

from predinfo_theory.sweeps.files import NotARegularFileError

from . import checks as _checks_pkg
from .cache import atomic_write_bytes, load_json, module_hash, source_hash
from .items import ITEMS, item_of
from .paths import DEFAULT_OUT
from .registry import (
    REGISTRY,
    CheckContext,
    CheckResult,
    CheckSpec,
    Outcome,
    Status,
    mode_of,
    unavailable,
)

__all__ = ["run_checks", "run_one", "load_checks", "sort_key", "DEFAULT_OUT"]


def load_checks() -> list[CheckSpec]:
    """Import every module of :mod:`paper_checks.checks` and return the registered specs."""
    for mod in pkgutil.iter_modules(_checks_pkg.__path__):
        if not mod.name.startswith("_"):
            importlib.import_module(f"{_checks_pkg.__name__}.{mod.name}")
    for spec in REGISTRY:
        if item_of(spec.id) is None:
            raise ValueError(f"check id {spec.id!r} ({spec.source}) names no paper item")
    return sorted(REGISTRY, key=lambda s: sort_key(s.id))


def sort_key(check_id: str):
    """Paper order: eq1..eq35, A.1..A.4, sec*, fig*; sub-checks after their item."""
    item = item_of(check_id) or check_id
    order = list(ITEMS)
    pos = order.index(item) if item in order else len(order)
    return (pos, check_id)


def _matches(check_id: str, only: Iterable[str] | None) -> bool:
    if not only:
        return True
    return any(check_id == o or check_id.startswith(o + ".") or item_of(check_id) == o
               for o in only)


def _uncovered_rows(only) -> list[CheckResult]:
    """A ``failed`` row for every selected paper item that no registered check covers."""
    covered = {item_of(s.id) for s in REGISTRY}
    return [CheckResult(id=it.id, paper_ref=it.paper_ref, kind=it.kind, cost="quick",
                        status=Status.FAILED, claim=it.what,
                        observed="no check covers this paper item", tolerance="",
                        message="every item of paper_checks.items needs a check",
                        artefacts=(), source="paper_checks/items.py")
            for it in ITEMS.values() if it.id not in covered and _matches(it.id, only)]


def run_one(spec: CheckSpec, ctx: CheckContext) -> CheckResult:
    """Run one check; an exception becomes a ``failed`` row carrying the traceback."""
    t0 = time.perf_counter()
    try:
        out = spec.fn(ctx)
        if not isinstance(out, Outcome):
            raise TypeError(f"check {spec.id} returned {type(out).__name__}, not Outcome")
    except (KeyboardInterrupt, NotARegularFileError):  # a refused write is the caller's
        raise
    except Exception as exc:  # a broken check is a failed row, not a crashed report
        tb = traceback.format_exc(limit=6)
        out = Outcome(Status.FAILED, claim="", observed=f"{type(exc).__name__}: {exc}",
                      message=tb, values={"raised": type(exc).__name__})
    return CheckResult(id=spec.id, paper_ref=spec.paper_ref, kind=spec.kind, cost=spec.cost,
                       status=out.status, claim=out.claim, observed=out.observed,
                       tolerance=out.tolerance, message=out.message,
                       artefacts=out.artefacts, source=spec.source,
                       values=_jsonable(out.values),
                       seconds=round(time.perf_counter() - t0, 3))


def _jsonable(values: dict) -> dict:
    return json.loads(json.dumps(values, default=lambda v: getattr(v, "tolist", repr)()))


def _row_cache(ctx: CheckContext, spec: CheckSpec) -> Path:
    safe = spec.id.replace("/", "_")
    module = getattr(spec.fn, "__module__", "") or ""
    try:
        code = module_hash(module)
    except ValueError:  # a check defined outside the packages (tests): every module counts
        code = source_hash()
    return ctx.cache_dir / "rows" / f"{safe}-{ctx.mode}-{ctx.seed}-{code}.json"


def _resolve_mode(mode, full) -> str:
    if full is None:
        return mode_of(mode)
    warnings.warn("run_checks(full=...) is deprecated: use mode='paper' or mode='quick'",
                  DeprecationWarning, stacklevel=3)
    return "paper" if full else "quick"


def run_checks(*, mode: str = "paper", only: Iterable[str] | None = None,
               out_dir: Path | str = DEFAULT_OUT, progress: bool = True,
               use_cache: bool = True, seed: int = 20080329, write: bool = True,
               executor=None, full: bool | None = None) -> list[CheckResult]:
    """Run the selected checks and (with ``write``) write the report files.

    Parameters
    ----------
    mode : {"paper", "quick"}, default "paper"
        ``"paper"``: the paper's sizes, every check; ``"quick"``: reduced sizes, the
        ``cost="paper"`` checks left out (``predinfo check --quick``).
    only : iterable of str, optional
        Ids or prefixes (``"eq10"`` selects ``eq10`` and ``eq10.*``); blank entries are
        ignored, but an ``only`` with no id at all is refused.
    out_dir : path
        Where ``report.md``, ``results.json``, ``figures/`` and ``cache/`` go.
    use_cache : bool
        Reuse rows and arrays of checks whose inputs and code are unchanged.
    executor : None or sweep executor
        Where the checks' sweeps run (``CheckContext.executor``); None: the mode's default.
    full : bool, optional
        Deprecated: ``True`` is ``mode="paper"``, ``False`` ``mode="quick"``.

    Returns
    -------
    list of CheckResult, in paper order (a ``failed`` row for an uncovered item).  A check
    whose ``requires`` do not import is not run and not returned: ``results.json``
    (``skipped_unavailable``) and ``report.md`` name it with the reason.

    Raises
    ------
    ValueError
        A bad ``mode``, an empty ``only`` or one naming no check or item, an empty
        ``out_dir``.
    NotARegularFileError
        A report file's path exists and is not a regular file.
    """
    mode = _resolve_mode(mode, full)
    if only is not None:
        only = [o.strip() for o in (only.split(",") if isinstance(only, str) else only)]
        if not any(only):
            raise ValueError("only must name at least one check id or paper item, got "
                             "only blank entries")
        only = [o for o in only if o]
    if str(out_dir) == "":
        raise ValueError("out_dir must be a directory path, got ''")
    t_start = time.perf_counter()
    out_dir = Path(out_dir)
    out_dir.mkdir(parents=True, exist_ok=True)
    ctx = CheckContext(out_dir=out_dir, mode=mode, seed=seed, progress=progress,
                       use_cache=use_cache, executor=executor)
    every = load_checks()
    runs = {s.id for s in every if mode == "paper" or s.cost == "quick"}
    specs = [s for s in every if _matches(s.id, only) and s.id in runs]
    if only:
        known = {s.id for s in REGISTRY} | set(ITEMS)
        unknown = [o for o in only if not any(_matches(k, [o]) for k in known)]
        if unknown:
            raise ValueError(f"only names no check or paper item: {unknown}")
    skipped = [s for s in every if _matches(s.id, only) and s.id not in runs]
    missing = unavailable(specs)  # optional dependency not installed: skipped, with why
    specs = [s for s in specs if s.id not in missing]
    pending = _uncovered_rows(only)
    results: list[CheckResult] = []

    bar = None
    if progress:
        from tqdm.auto import tqdm

        bar = tqdm(total=len(specs), unit="check", desc="paper checks", leave=False)

    def done(row):
        results.append(row)
        if write:
            _write(out_dir, results, pending, skipped, mode, partial=True, missing=missing,
                   seconds=time.perf_counter() - t_start)
        if bar is not None:
            bar.update(1)

    cached = {s.id: load_json(_row_cache(ctx, s), CheckResult.from_json) if use_cache
              else None for s in specs}
    side = _alongside(specs, cached, ctx)
    worker = future = None
    try:
        if side:
            worker, future = _start_alongside(side, ctx)
        for spec in specs:
            if spec in side:
                continue
            if bar is not None:
                bar.set_postfix_str(spec.id)
            row = cached[spec.id]
            if row is None:
                row = run_one(spec, ctx)
                if row.status is not Status.FAILED:
                    atomic_write_bytes(_row_cache(ctx, spec), json.dumps(row.to_json()).encode())
            done(row)
        if side:
            if bar is not None:
                bar.set_postfix_str(", ".join(s.id for s in side))
            for row in _finish_alongside(future, side, ctx):
                done(row)
        if worker is not None:  # its work is done: let it exit cleanly
            worker.shutdown(wait=True)
            worker = None
    finally:
        if worker is not None:  # interrupted: its finished rows are cached already
            worker.shutdown(wait=False, kill_workers=True)
        if bar is not None:
            bar.close()
    if write:
        _write(out_dir, results, pending, skipped, mode, partial=False, missing=missing,
               seconds=time.perf_counter() - t_start)
    return sorted(results + pending, key=lambda r: sort_key(r.id))


#: Rows that run on one core for a minute or more at paper size and share nothing with the
#: other rows (only each other's cached maxima and sweeps): with the default executor they
#: run in one worker process beside the rest, so the paper-size check keeps both cores busy
#: (measured on 2 cores, serially: eq8.coupled.mi_maximum 74 s and eq8.coupled.rules 72 s
#: of a 320 s run; the six MuJoCo rows 92 s of CPU, where the extra is installed).  Their
#: numbers do not depend on where they run (each row draws its own seeded streams).
ALONGSIDE = ("eq8.coupled.mi_maximum", "eq8.coupled.rules",
             "fig3.mujoco.argmax", "fig3.mujoco.coincidence", "fig3.mujoco.agreement",
             "fig4.mujoco.trajectories", "sec4.3.mujoco.mass_residence",
             "sec4.3.mujoco.mass_decay", "sec4.3.mujoco.faster_decay")

#: With ``--quick`` the side process takes these rows too, so that the two processes get
#: about half the work each (measured on 2 cores, in-process: the ALONGSIDE rows 27 s and
#: the others 21 s of a 77 s run; each computes only what no other row reads).  The side
#: process runs them in this order: first the rows that do not run the arena (14 s), so
#: that on a cold numba cache the arena's kernels (9 s to compile) are compiled once, by
#: the main process's first arena row, and loaded from the disk cache here (cold run: 54 s
#: with both processes compiling them)
ALONGSIDE_QUICK = ("eq8.coupled.mi_maximum", "eq8.coupled.rules", "A.1.simulation",
                   "eq35.multichannel.lyapunov", "eq35.multichannel.gradient",
                   "eq35.multichannel.reduction",
                   *(name for name in ALONGSIDE if ".mujoco." in name),
                   "sec4.3.non_markovian", "eq2", "eq5.arena")


def _alongside(specs, cached, ctx) -> list[CheckSpec]:
    """The selected, uncached side rows (:data:`ALONGSIDE`, with ``--quick``
    :data:`ALONGSIDE_QUICK`), when a side process pays off: with the default executor and
    other rows to run meanwhile."""
    names = ALONGSIDE if ctx.mode == "paper" else ALONGSIDE_QUICK
    side = sorted((s for s in specs if s.id in names and cached[s.id] is None),
                  key=lambda s: names.index(s.id))
    if ctx.executor is not None or len(side) == len(specs):
        return []
    return side


def _start_alongside(side, ctx):
    from loky import ProcessPoolExecutor

    worker = ProcessPoolExecutor(max_workers=1)
    kwargs = dict(out_dir=str(ctx.out_dir), mode=ctx.mode, seed=ctx.seed,
                  use_cache=ctx.use_cache)
    files = [str(_row_cache(ctx, s)) for s in side]
    return worker, worker.submit(_run_alongside, [s.id for s in side], files, kwargs)


def _run_alongside(ids, files, kwargs) -> list[dict]:
    """In the side process: run the rows ``ids`` in order (in-process sweeps, no bars),
    caching each finished row at once, as the main loop does."""
    specs = {s.id: s for s in load_checks()}
    ctx = CheckContext(out_dir=Path(kwargs.pop("out_dir")), progress=False,
                       executor="serial", **kwargs)
    out = []
    for check_id, f in zip(ids, files, strict=True):
        row = run_one(specs[check_id], ctx)
        if row.status is not Status.FAILED:
            atomic_write_bytes(Path(f), json.dumps(row.to_json()).encode())
        out.append(row.to_json())
    return out


def _finish_alongside(future, side, ctx) -> list[CheckResult]:
    """The side process's rows; if the process itself failed (not a check: a broken
    pool), the rows are run here instead, with a warning."""
    try:
        return [CheckResult.from_json(r) for r in future.result()]
    except (KeyboardInterrupt, NotARegularFileError):
        raise
    except Exception as exc:  # the worker died or could not start: no row is lost
        warnings.warn(f"the side process of {[s.id for s in side]} failed "
                      f"({type(exc).__name__}: {exc}); running them here", RuntimeWarning,
                      stacklevel=3)
        rows = []
        for spec in side:
            row = run_one(spec, ctx)
            if row.status is not Status.FAILED:
                atomic_write_bytes(_row_cache(ctx, spec), json.dumps(row.to_json()).encode())
            rows.append(row)
        return rows


def _mutation_score(out_dir) -> dict | None:
    """The score of the last ``--mutations`` run written into ``out_dir``, if any and
    readable (a damaged file is ignored: the report must not fail on it)."""
    path = Path(out_dir) / "mutations.json"
    try:
        if not path.is_file():  # absent, or not a regular file (never read a FIFO)
            return None
        doc = json.loads(path.read_text())
        return {"caught": int(doc["caught"]), "planted": int(doc["planted"]),
                "missed": [f["name"] for f in doc.get("faults", []) if not f.get("caught")]}
    except (OSError, ValueError, KeyError, TypeError):
        return None


def _write(out_dir, results, pending, skipped, mode, *, partial, seconds, missing=None):
    from .report import render_markdown

    rows = sorted(results + pending, key=lambda r: sort_key(r.id))
    doc = {
        "paper": "Ay, Bertschinger, Der, Guettler, Olbrich, Eur. Phys. J. B 63, 329 (2008)",
        "mode": mode,
        "complete": not partial,
        "wall_seconds": round(seconds, 1),
        "skipped_paper_checks": [s.id for s in skipped],
        "skipped_unavailable": dict(missing or {}),
        "checks": [r.to_json() for r in rows],
    }
    atomic_write_bytes(out_dir / "results.json", json.dumps(doc, indent=1).encode())
    md = render_markdown(rows, mode=mode, partial=partial, skipped=[s.id for s in skipped],
                         mutations=_mutation_score(out_dir), seconds=seconds,
                         unavailable=missing)
    atomic_write_bytes(out_dir / "report.md", md.encode())
