"""The probe engine of the fuzz test: each call runs in a worker under a time and memory cap.

Workers are forked from the test process (warm imports), cap their address space with
``resource.setrlimit(RLIMIT_AS)`` (a blow-up becomes a MemoryError, reported as such)
and time each call with ``signal.setitimer``: at the soft limit a :class:`ProbeTimeout`
(a ``BaseException``, like ``KeyboardInterrupt``) is raised inside the call.  A call that
then stops cleanly was interruptible; one that does not answer by the hard limit is
killed and reported as a hang, and its worker is replaced.

Outcomes: ``clean`` (ValueError/TypeError naming the argument), ``sensible`` (a finite
result that passes the entry's check), ``interrupted`` (a value that may be valid, or a large
size, ran until the soft limit and stopped within 2 s of it: long work is allowed if it
stops promptly, like on Ctrl-C), and the failures
``unclear`` (an error that does not name the argument), ``crash`` (any other exception, numpy's
RuntimeWarnings included), ``blowup`` (MemoryError), ``nonsense`` (a value that must be
refused was accepted), ``garbage`` (a non-finite or impossible result), ``hang``, ``died``.
"""

from __future__ import annotations

import contextlib
import dataclasses
import math
import multiprocessing as mp
import os
import resource
import signal
import tempfile
import time
import warnings
from multiprocessing.connection import wait

import numpy as np

from predinfo_theory.exceptions import LearningDiverged

OK = ("clean", "sensible", "interrupted")
SOFT_S, HARD_S = 2.0, 6.0
RETRY_FACTOR = 4
MEMORY_HEADROOM = 3 * 2**30


#: result fields whose NaN is documented to mean "not measured", not a failed computation:
#: learn_arena's spatial entropy with entropy_steps < 2, stationary_density's refinement
#: error when the refined grid would exceed MAX_NODES
NAN_DOCUMENTED = {("ArenaLearningResult", "spatial_entropy"), ("StationaryDensity", "error"),
                  ("StationaryDensity", "density_error"),
                  # the coupled loop's refinement error without refinement (refine=False)
                  ("LoopValue", "error"), ("LoopDensity", "error")}


class ProbeTimeout(BaseException):
    """Raised inside a probe at the soft time limit (stands in for Ctrl-C)."""


#: an old argument name (still accepted, with a DeprecationWarning: issue 20 sec. 4) is
#: refused under its new name, which the warning has just given
RENAMED = {"n_robots": ("n_chains",), "bins": ("cells",), "noise": ("sigma",)}


def _finite(obj, depth=0) -> bool:
    """True when every number reachable in ``obj`` is finite."""
    if depth > 4 or obj is None or isinstance(obj, (str, bytes, bool, np.bool_)):
        return True
    if isinstance(obj, (int, np.integer)):
        return True
    if isinstance(obj, (float, np.floating, complex, np.complexfloating)):
        return math.isfinite(abs(obj))
    if isinstance(obj, np.ndarray):
        if obj.dtype.kind in "fc":
            return bool(np.all(np.isfinite(obj)))
        if obj.dtype.kind == "O":
            return all(_finite(v, depth + 1) for v in obj.ravel()[:50])
        return True
    if isinstance(obj, dict):
        return all(_finite(v, depth + 1) for v in obj.values())
    if isinstance(obj, (list, tuple)):
        return all(_finite(v, depth + 1) for v in obj[:200])
    if dataclasses.is_dataclass(obj):
        kind = type(obj).__name__
        return all(_finite(getattr(obj, f.name), depth + 1) for f in dataclasses.fields(obj)
                   if (kind, f.name) not in NAN_DOCUMENTED)
    if type(obj).__module__.startswith("predinfo_theory") and hasattr(obj, "__dict__"):
        return all(_finite(v, depth + 1) for k, v in vars(obj).items())
    return True


def _first(result):
    """A generator's first item (a lazy call's work happens there)."""
    if hasattr(result, "__next__") and hasattr(result, "close"):
        try:
            return next(result)
        except StopIteration:
            return None
        finally:
            result.close()
    return result


def run_one(entry_id, param, value, verdict, env, soft=None) -> tuple[str, str]:
    """Run one probe in this process; return (outcome, detail)."""
    entries, receivers, baselines, checks = env
    from _fuzz_checks import CHECK_DECIDES
    from _fuzz_checks import INF_EXACT as inf_exact
    from _fuzz_table import ALWAYS_REFUSES, EXCEPTIONS, RECORDS, FieldOf, Lazy, resolve

    kwargs = {k: (v.build() if isinstance(v, (Lazy, FieldOf)) else v)
              for k, v in baselines[entry_id].items()}
    args = kwargs.pop("args", ())
    if isinstance(param, tuple):  # a multi-argument probe: param names, value a dict
        kwargs.update(value)
    elif param is not None:
        kwargs[param] = value
    soft = SOFT_S if soft is None else soft
    signal.signal(signal.SIGALRM, _alarm)
    started = time.monotonic()
    try:
        fn = resolve(entry_id, entries, receivers)
        signal.setitimer(signal.ITIMER_REAL, soft)
        with warnings.catch_warnings():
            warnings.simplefilter("error", RuntimeWarning)
            result = _first(fn(*args, **kwargs))
            signal.setitimer(signal.ITIMER_REAL, 0)
        check = checks.get(entry_id)
        try:
            finite = (_finite(result) or (entry_id in inf_exact and check is not None)
                      or entry_id in RECORDS or entry_id in EXCEPTIONS  # stored as given
                      or entry_id in CHECK_DECIDES)
            ok = finite and (check is None or check(kwargs, result, fn))
        except ValueError as exc:  # accepted, then refused clearly where it is used
            return ("clean" if verdict == "either" else "nonsense",
                    f"accepted, then {type(exc).__name__}: {exc}"[:300])
    except ProbeTimeout:
        stopped = time.monotonic() - started - soft
        # a long run is OK only where the call shows progress (a progress bar, like
        # map_statistics) and stops promptly: anything else must size its work up front
        long_ok = (verdict == "either" or _large_work(value)) and _shows_progress(fn)
        return ("interrupted" if long_ok and stopped < 2.0 else "hang",
                f"ran past {soft:.0f} s, stopped {stopped:.2f} s after the alarm"
                + ("" if _shows_progress(fn) else "; the call shows no progress"))
    # WorkTooLargeError (also a MemoryError) too; a diverged learning run (a RuntimeError
    # since issue 20) is judged as before: its message names eps, sigma, the bounds
    except (ValueError, TypeError, LearningDiverged) as exc:
        msg = str(exc)
        if param is None:
            if entry_id in ALWAYS_REFUSES and isinstance(exc, ValueError):
                return "clean", f"refused by design: {msg}"[:300]
            return "crash", f"baseline raised {type(exc).__name__}: {msg}"[:300]
        names = (param if isinstance(param, tuple) else (param,)) + RENAMED.get(param, ())
        named = (any(p in msg for p in names)
                 or entry_id in ALWAYS_REFUSES)  # refused whatever the argument
        return ("clean" if named else "unclear"), f"{type(exc).__name__}: {msg}"[:300]
    except MemoryError as exc:
        return "blowup", f"MemoryError: {exc}"[:300]
    except Exception as exc:  # any other exception is the finding
        return "crash", f"{type(exc).__name__}: {exc}"[:300]
    finally:
        signal.setitimer(signal.ITIMER_REAL, 0)
    if not ok:
        return "garbage", f"returned {_short(result)}"
    if verdict == "refuse":
        return "nonsense", f"accepted, returned {_short(result)}"
    return "sensible", ""


def _shows_progress(fn) -> bool:
    """True for a call with a ``progress`` keyword (the package's tqdm bar)."""
    import inspect

    try:
        return "progress" in inspect.signature(fn).parameters
    except (TypeError, ValueError):
        return False


def _large_work(value) -> bool:
    """A size that may legitimately take long: an int >= 1000 (alone or in a probe dict)."""
    if isinstance(value, dict):
        return any(_large_work(v) for v in value.values())
    return (isinstance(value, (int, np.integer)) and not isinstance(value, bool)
            and abs(int(value)) >= 1000)


def _alarm(signum, frame):
    raise ProbeTimeout


def _short(obj) -> str:
    text = repr(obj)
    return text if len(text) < 160 else text[:157] + "..."


def _worker(conn, env):
    soft, hard = resource.getrlimit(resource.RLIMIT_AS)
    with open("/proc/self/statm") as fh:
        vm = int(fh.read().split()[0]) * resource.getpagesize()
    cap = vm + MEMORY_HEADROOM
    with contextlib.suppress(ValueError, OSError):
        resource.setrlimit(resource.RLIMIT_AS, (cap if hard < 0 else min(cap, hard), hard))
    os.chdir(tempfile.mkdtemp(prefix="predinfo-fuzz-"))  # stores and paths land here
    with open("a_file", "w") as fh:  # a path that exists and is a file (store=, out=)
        fh.write("not a directory\n")
    devnull = os.open(os.devnull, os.O_WRONLY)
    os.dup2(devnull, 1)
    os.dup2(devnull, 2)
    while True:
        try:
            job = conn.recv()
        except EOFError:
            return
        if job is None:
            return
        index, probe, soft = job
        conn.send((index, run_one(*probe, env, soft)))


def warm_up(probes, env) -> list[tuple[str, str]]:
    """Run the baseline probes here, before forking, so workers inherit warm caches
    (lambdified closed forms, transfer grids); returns their outcomes."""
    import io
    from contextlib import redirect_stderr, redirect_stdout

    with redirect_stdout(io.StringIO()), redirect_stderr(io.StringIO()), \
            warnings.catch_warnings():
        warnings.simplefilter("ignore")  # the baselines' ShortSeriesWarnings are expected
        return [run_one(*p, env) for p in probes if p[1] is None]


def run_probes(probes, env, *, workers=2) -> list[tuple[str, str]]:
    """Run ``probes`` ((entry, param, value, verdict) tuples) on ``workers`` processes.

    A probe that times out (``hang``) is run once more, alone on a worker, with a limit
    ``RETRY_FACTOR`` times longer: a loaded machine must not turn a slow call into a
    finding; one that still does not finish is a hang."""
    results = _run(probes, env, workers, SOFT_S, HARD_S)
    if os.environ.get("FUZZ_REPORT"):  # the first pass, before the slow retries
        import json

        with open(os.environ["FUZZ_REPORT"] + ".pass1", "w") as fh:
            json.dump([{"entry": p[0], "param": p[1], "value": repr(p[2])[:80],
                        "outcome": r[0], "detail": r[1]} for p, r in zip(probes, results,
                                                                           strict=True)],
                      fh, indent=1)
    again = [i for i, r in enumerate(results) if r[0] == "hang"]
    if again:
        soft, hard = SOFT_S * RETRY_FACTOR, HARD_S * RETRY_FACTOR
        retried = _run([probes[i] for i in again], env, 1, soft, hard)
        for i, r in zip(again, retried, strict=True):
            results[i] = r
    return results


def _run(probes, env, workers, soft, hard) -> list[tuple[str, str]]:
    ctx = mp.get_context("fork")
    results: list = [None] * len(probes)
    pending = list(range(len(probes)))[::-1]
    pool: dict = {}

    def spawn():
        parent, child = ctx.Pipe()
        proc = ctx.Process(target=_worker, args=(child, env), daemon=False)
        proc.start()
        child.close()
        pool[parent] = [proc, None, 0.0]

    for _ in range(workers):
        spawn()
    for conn in list(pool):
        _feed(conn, pool, pending, probes, soft)
    try:
        while any(slot[1] is not None for slot in pool.values()):
            ready = wait([c for c, s in pool.items() if s[1] is not None], timeout=0.5)
            for conn in ready:
                proc, index, _ = pool[conn]
                try:
                    got_index, outcome = conn.recv()
                    results[got_index] = outcome
                    _feed(conn, pool, pending, probes, soft)
                except (EOFError, OSError):
                    results[index] = ("died", f"worker exit code {proc.exitcode}")
                    del pool[conn]
                    spawn()
                    _feed(list(pool)[-1], pool, pending, probes, soft)
            now = time.monotonic()
            for conn, (proc, index, since) in list(pool.items()):
                if index is not None and now - since > hard:
                    proc.kill()
                    proc.join()
                    results[index] = ("hang", f"no answer after {hard:.0f} s; killed")
                    del pool[conn]
                    spawn()
                    _feed(list(pool)[-1], pool, pending, probes, soft)
    finally:
        for conn, (proc, _, _) in pool.items():
            with contextlib.suppress(OSError):
                conn.send(None)
            proc.join(timeout=2)
            if proc.is_alive():
                proc.kill()
    return results


def _feed(conn, pool, pending, probes, soft):
    if not pending:
        pool[conn][1] = None
        return
    index = pending.pop()
    pool[conn][1], pool[conn][2] = index, time.monotonic()
    conn.send((index, probes[index], soft))
