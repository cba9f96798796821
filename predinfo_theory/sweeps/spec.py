"""An executor of :func:`predinfo_theory.sweeps.sweep` named by a short text (command lines).

``executor_from_spec("dask://HOST:PORT")`` connects to a running Dask scheduler and yields
its executor; ``"serial"``, ``"local"`` (loky's process pool on all cores), ``"N"`` (N
processes), ``"threads"`` / ``"threads:N"`` (a thread pool) and ``"dask"`` (a fresh
``LocalCluster``) are the others.  Whatever the executor, task ``k`` of a sweep draws the
``k``-th child stream of the root seed, so the numbers are the same.

May import: the standard library, :mod:`.executors`; dask.distributed inside the function
that needs it.
"""

from __future__ import annotations

import contextlib
import errno
import re

__all__ = ["EXECUTOR_SPECS", "executor_from_spec"]

#: what ``executor_from_spec`` accepts (for help texts)
EXECUTOR_SPECS = ("serial | local | N (processes) | threads[:N] | dask (a LocalCluster) | "
                  "dask://HOST:PORT (or tcp://, tls://: a running scheduler)")

_REMOTE = re.compile(r"^(dask|tcp|tls|inproc)://(.+)$")


def _int(text: str, what: str) -> int:
    if not text.isdigit() or int(text) < 1:
        raise ValueError(f"{what} must be a positive integer, got {text!r}")
    return int(text)


@contextlib.contextmanager
def executor_from_spec(spec: str, *, workers: int | None = None, timeout: float = 10.0):
    """Yield the ``executor`` argument of :func:`~predinfo_theory.sweeps.sweep` for ``spec``.

    Parameters
    ----------
    spec : str
        One of :data:`EXECUTOR_SPECS`.
    workers : int, optional
        Processes of ``"local"``, threads of ``"threads"``, workers of a ``"dask"``
        LocalCluster (default: all cores; for the LocalCluster 2).
    timeout : float, default 10
        Seconds to wait for a remote scheduler.

    Yields
    ------
    object
        ``"serial"``, ``"local"``, an int, or a :class:`concurrent.futures.Executor`
        (closed, with the cluster or client it opened, on exit).

    Raises
    ------
    ValueError
        An unknown ``spec`` or a bad ``workers`` (naming the value), or ``dask`` missing.
    OSError
        The scheduler named by ``spec`` cannot be reached within ``timeout``.
    """
    if not isinstance(spec, str) or not spec.strip():
        raise ValueError(f"executor must be one of {EXECUTOR_SPECS}, got {spec!r}")
    if workers is not None and (isinstance(workers, bool) or not isinstance(workers, int)
                                or workers < 1):
        raise ValueError(f"workers must be a positive integer, got {workers!r}")
    text = spec.strip()
    if text == "serial":
        yield "serial"
        return
    if text in ("local", "processes"):
        yield workers if workers is not None else "local"
        return
    if text.isdigit():
        yield _int(text, "executor (a number of processes)")
        return
    if text == "threads" or text.startswith("threads:"):
        from concurrent.futures import ThreadPoolExecutor

        from .executors import _n_cores

        n = _int(text[8:], "executor threads:N") if ":" in text else (workers or _n_cores())
        with ThreadPoolExecutor(max_workers=n, thread_name_prefix="predinfo-sweep") as ex:
            yield ex
        return
    remote = _REMOTE.match(text)
    if text != "dask" and remote is None:
        raise ValueError(f"executor must be one of {EXECUTOR_SPECS}, got {spec!r}")
    try:
        from dask.distributed import Client, LocalCluster
    except ImportError:
        raise ValueError(f"executor {spec!r} needs the 'dask' extra: pip install "
                         "'predinfo_theory[dask]'") from None
    with contextlib.ExitStack() as stack:
        if remote is None:
            cluster = stack.enter_context(LocalCluster(
                n_workers=workers or 2, threads_per_worker=1, processes=True,
                dashboard_address=None))
            client = stack.enter_context(Client(cluster))
        else:
            scheme, where = remote.groups()
            address = f"{'tcp' if scheme == 'dask' else scheme}://{where}"
            try:
                client = stack.enter_context(Client(address, timeout=timeout))
            except (OSError, TimeoutError) as exc:
                raise OSError(errno.ECONNREFUSED, f"cannot reach the Dask scheduler "
                              f"within {timeout:g} s ({type(exc).__name__})",
                              address) from None
        yield client.get_executor()
