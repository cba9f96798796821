"""Executors of :func:`predinfo_theory.sweeps.sweep`: which one, how tasks are submitted.

Task ``k`` gets its stream from :func:`predinfo_theory._rng.task_seed` (the ``k``-th child
of the root seed), whatever the executor; ``_run_task`` is the worker side; ``_drive`` keeps
at most ``max_pending`` tasks in flight and hands results over as they finish.

The default local executor is loky's reusable process pool (:func:`_local_pool`): its
workers start once per Python process and are reused by every later sweep; tasks are
sent with cloudpickle, so functions defined in a notebook, at the prompt or in a script
without a ``__main__`` guard (closures and lambdas included) run; workers are started
fresh (not forked), are safe next to threads, and exit with the interpreter.

May import: numpy, the standard library, :mod:`predinfo_theory._rng`; loky and
cloudpickle inside the functions that need them.
"""

from __future__ import annotations

import concurrent.futures as cf
import os
import traceback

import numpy as np

from .._rng import generator, task_seed


def _run_task(fn, params, seed):
    """Worker side: call ``fn(**params, rng=default_rng(seed))``; capture an Exception."""
    try:
        return True, fn(**params, rng=generator(seed))
    except Exception as exc:
        head = "".join(traceback.format_exception_only(type(exc), exc)).strip()
        return False, (head, traceback.format_exc())


def _n_cores() -> int:
    try:
        return len(os.sched_getaffinity(0))
    except AttributeError:  # pragma: no cover - not Linux
        return os.cpu_count() or 1


def _is_int(x) -> bool:
    return isinstance(x, (int, np.integer)) and not isinstance(x, bool)


def _check_executor(executor) -> None:
    if executor in (None, "serial", "local", "processes") or isinstance(executor, cf.Executor) \
            or callable(getattr(executor, "get_executor", None)):
        return
    if _is_int(executor):
        if executor < 1:
            raise ValueError(f"executor (a number of processes) must be >= 1, got {executor}")
        return
    raise ValueError(f"executor must be None, 'serial', 'local', a number of processes, a "
                     f"concurrent.futures.Executor or a dask Client, got {executor!r}")


def _check_picklable(fn, *, by_value: bool) -> None:
    """Raise a ValueError naming ``fn`` if it cannot be sent to worker processes.

    ``by_value``: the local pool sends tasks with cloudpickle (functions of ``__main__``,
    closures and lambdas by value); a plain ``ProcessPoolExecutor`` needs ``pickle``.
    """
    try:
        if by_value:
            import cloudpickle

            cloudpickle.dumps(fn)
        else:
            import pickle

            pickle.dumps(fn)
    except Exception as exc:
        need = "serialisable by cloudpickle" if by_value else "picklable (module-level)"
        raise ValueError(f"fn must be {need} to run on a process pool, got {fn!r}: "
                         f"{type(exc).__name__}: {exc}") from None


def _local_pool(n_workers: int):
    """loky's reusable executor with ``n_workers`` workers (started once, then reused).

    Idle workers are kept (``timeout=None``) so that every sweep of a session reuses
    them; asking for another size resizes the same pool.  Each worker runs
    :func:`_watch_parent`, so it exits within seconds when this process dies, even by
    SIGKILL.
    """
    from loky import get_reusable_executor

    return get_reusable_executor(max_workers=n_workers, timeout=None,
                                 initializer=_watch_parent, initargs=(os.getpid(),))


def _resolve_executor(executor, n_todo):
    """Return ``(executor or None for in-process, is it sweep's own local pool?)``.

    ``n_todo`` is unused (the local pool keeps its size across sweeps, so that its
    workers are reused); it stays in the signature for callers.
    """
    if executor == "serial":
        return None, False
    if isinstance(executor, cf.Executor):
        return executor, False
    if callable(getattr(executor, "get_executor", None)):  # a dask.distributed.Client
        return executor.get_executor(), False
    n = int(executor) if _is_int(executor) else _n_cores()
    return _local_pool(n), True


#: seconds between two checks of a worker that its parent is still alive
_WATCH_INTERVAL = 0.5


def _watch_parent(parent_pid: int) -> None:
    """Worker initializer: exit at once when the sweep's process dies (even by SIGKILL).

    On Linux the kernel sends SIGKILL to the worker when its parent dies
    (``prctl(PR_SET_PDEATHSIG)``); everywhere a daemon thread also polls the parent pid
    every 0.5 s, so an orphaned worker never runs on for minutes with a long task.
    """
    import sys
    import threading

    if sys.platform.startswith("linux"):
        try:
            import ctypes
            import signal

            libc = ctypes.CDLL(None, use_errno=True)
            libc.prctl(1, signal.SIGKILL, 0, 0, 0)  # PR_SET_PDEATHSIG = 1
        except (OSError, AttributeError):  # pragma: no cover - no libc / prctl
            pass
    if os.getppid() != parent_pid:  # died before the prctl took effect
        os._exit(1)
    import signal

    # Ctrl-C in a terminal reaches the whole process group: the parent handles it (and
    # terminates the workers), the workers must not die with a traceback each
    signal.signal(signal.SIGINT, signal.SIG_IGN)

    def watch():
        import time

        while True:
            time.sleep(_WATCH_INTERVAL)
            if os.getppid() != parent_pid:
                os._exit(1)

    threading.Thread(target=watch, name="predinfo-parent-watch", daemon=True).start()


def _drive(ex, todo, fn, call_params, root, finish, bar, max_pending) -> None:
    """Submit with at most ``max_pending`` in flight; hand results over as they finish."""
    queue = iter(todo)
    pending = {}
    try:
        while True:
            while max_pending is None or len(pending) < max_pending:
                flat = next(queue, None)
                if flat is None:
                    break
                fut = ex.submit(_run_task, fn, call_params(flat), task_seed(root, flat))
                pending[fut] = flat
            if not pending:
                return
            finished, _ = cf.wait(pending, return_when=cf.FIRST_COMPLETED)
            for fut in finished:
                flat = pending.pop(fut)
                exc = fut.exception()
                if exc is None:
                    finish(flat, *fut.result())
                elif isinstance(exc, Exception) and not isinstance(exc, cf.BrokenExecutor):
                    head = "".join(traceback.format_exception_only(type(exc), exc)).strip()
                    finish(flat, False, (head, ""))  # e.g. the result did not unpickle
                else:
                    raise exc
                bar.update()
    finally:
        for fut in pending:
            fut.cancel()
