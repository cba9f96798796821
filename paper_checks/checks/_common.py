"""Small numeric helpers shared by the check modules (one copy each).

Only reductions of arrays a check has already computed: where a curve peaks, where an
error stays below a tolerance; and the one way a check evaluates a
sympy expression (a transcription, a derivation's result) at numbers: :func:`evalf_at`,
by sympy ``evalf``, never by ``lambdify`` (the numeric twins are ``closed_form``'s), with
:func:`printed_with_g` for a transcription that uses the printed g.  No paper statement
is computed here.
"""

from __future__ import annotations

import numpy as np

__all__ = ["argmax_refined", "largest_below", "smallest_above", "corr", "evalf_at",
           "printed_with_g"]


def argmax_refined(x, y) -> float:
    """Argmax of ``y(x)`` refined by the parabola through the largest point and its two
    neighbours (any grid, uniform or not); a maximum at an end point is returned as it is,
    and so is the grid point where the three points are not concave.
    """
    x, y = np.asarray(x, float), np.asarray(y, float)
    i = int(np.argmax(y))
    if i in (0, len(y) - 1):
        return float(x[i])
    a, b, _ = np.polyfit(x[i - 1:i + 2], y[i - 1:i + 2], 2)
    if a >= 0:
        return float(x[i])
    return float(np.clip(-b / (2 * a), x[i - 1], x[i + 1]))


def largest_below(grid, err, tol) -> float | None:
    """Largest grid value g such that ``|err| < tol`` at every grid point <= g
    (``None`` if it fails at the first point)."""
    ok = np.abs(np.asarray(err)) < tol
    if not ok[0]:
        return None
    bad = np.flatnonzero(~ok)
    return float(grid[-1] if bad.size == 0 else grid[bad[0] - 1])


def smallest_above(grid, err, tol) -> float | None:
    """Smallest grid value g such that ``|err| < tol`` at every grid point >= g
    (``None`` if it fails at the last point)."""
    ok = np.abs(np.asarray(err)) < tol
    if not ok[-1]:
        return None
    bad = np.flatnonzero(~ok)
    return float(grid[0] if bad.size == 0 else grid[bad[-1] + 1])


def corr(a, b) -> float:
    """Pearson correlation of two equal-length arrays."""
    a = np.asarray(a, float) - np.mean(a)
    b = np.asarray(b, float) - np.mean(b)
    return float((a * b).sum() / np.sqrt((a * a).sum() * (b * b).sum()))


def evalf_at(expr, *, digits: int = 30, **values):
    """A sympy expression (or matrix) at numbers, by sympy ``evalf`` at ``digits`` digits.

    ``values`` are keyed by the names of :mod:`predinfo_theory.symbols` (``c=1.1``,
    ``sigma=0.06``, ``C11=...``, ``x_1=...``).  Returns a float, or for a matrix a float
    ndarray of its shape.  Not a numeric twin (those are lambdified once, in
    ``predinfo_theory.closed_form``): an independent evaluation of the symbolic side.
    """
    import sympy as sp

    from predinfo_theory import symbols

    out = expr.subs({getattr(symbols, k): v for k, v in values.items()}).evalf(digits)
    if isinstance(out, sp.MatrixBase):
        return np.array(out, dtype=float)
    return float(out)


def printed_with_g(key: str):
    """The transcription ``key`` with the printed g (``eq2.g``, line 156: tanh) for ``g``."""
    import sympy as sp

    from predinfo_theory import paper
    from predinfo_theory import symbols as S

    return paper.parse(key).replace(S.g_f, sp.Lambda(S.z, paper.parse("eq2.g"))).doit()
