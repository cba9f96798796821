"""The one BLAS thread limiter: :func:`one_thread`, used around the dense and Krylov solves
of :mod:`predinfo_theory.transfer` and :mod:`predinfo_theory.coupled_loop`.

On the shared 2-core machines multi-threaded BLAS (OpenBLAS) makes the many small eigen-
and linear solves 10-50x slower than serial BLAS; one thread is faster and gives the same
numbers.  threadpoolctl (a dependency) is imported on first use and its controller built
once (the BLAS libraries are those numpy and scipy.linalg loaded); without it the limiter
does nothing.

May import: threadpoolctl (on first use).
"""

from __future__ import annotations

import contextlib

__all__ = ["LARGE", "one_thread"]

#: problems with at least this many rows keep the threaded BLAS (threads pay there)
LARGE = 2000

_CONTROLLER = None


def one_thread(n: int | None = None):
    """A context manager that limits BLAS to one thread.

    Parameters
    ----------
    n : int, optional
        Rows of the dense problem: at ``n >= LARGE`` the BLAS threads are left as they are.
        ``None`` (default) limits whatever the size.

    Returns
    -------
    contextlib.AbstractContextManager
        threadpoolctl's limiter, or a null context (large ``n``, no threadpoolctl).
    """
    global _CONTROLLER
    if n is not None and n >= LARGE:
        return contextlib.nullcontext()
    if _CONTROLLER is None:
        try:
            from threadpoolctl import ThreadpoolController

            _CONTROLLER = ThreadpoolController()
        except ImportError:  # pragma: no cover - a dependency; kept for stripped installs
            _CONTROLLER = False
    return _CONTROLLER.limit(limits=1, user_api="blas") if _CONTROLLER else \
        contextlib.nullcontext()
