"""The one place numba is imported: the package's compiled kernels (issue 18).

Kernel modules (``arena/_kernel.py``, ``simulate/_kernel.py``, ...) do
``from predinfo_theory._numba import njit`` at their top and are themselves imported only
inside the functions that run them, so ``import predinfo_theory`` (and of any public module)
never imports numba: kernels compile on first use.

``njit`` is :func:`numba.njit` with ``cache=True`` (the compiled machine code is kept on
disk: beside the source in ``__pycache__`` where that is writable, otherwise in numba's
user-wide cache directory, which is what an installed wheel in a read-only site-packages
gets; ``NUMBA_CACHE_DIR`` moves it) and ``nogil=True`` (kernels release the GIL, so thread
executors can run them side by side).

Where numba is missing or fails to import, importing this module raises an
:class:`ImportError` that says so and how to fix it, instead of a crash deep in a check.
May import: numba (only).
"""

from __future__ import annotations

import functools

__all__ = ["njit", "numba", "require_numba"]


def require_numba():
    """Import numba or raise an :class:`ImportError` that names the fix."""
    try:
        import numba
    except Exception as err:  # ImportError, or a numba/numpy/llvmlite version clash
        raise ImportError(
            "predinfo_theory's compiled kernels (the arena, the map simulators and the "
            f"learning loops) need numba, which failed to import: {err}. "
            "Install it with `python -m pip install numba` (it is a dependency of "
            "predinfo_theory; a numba older than the installed numpy supports fails this way)."
        ) from err
    return numba


numba = require_numba()

#: :func:`numba.njit` with the package's settings (disk cache, GIL released).
njit = functools.partial(numba.njit, cache=True, nogil=True)
