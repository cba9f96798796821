"""Gradient ascent of eq. (29) on the exact mutual information of the noisy tanh map.

May import: numpy, :mod:`predinfo_theory._progress`, :mod:`predinfo_theory._units`,
:mod:`predinfo_theory._validation`, :mod:`predinfo_theory.transfer`.
"""

from __future__ import annotations

import dataclasses
import math

import numpy as np

from .. import transfer
from .._progress import progress_bar
from .._units import from_bits, unit_name
from .._validation import check_int, check_range
from ..transfer.operator import resolvable_range

__all__ = ["GradientAscentResult", "exact_gradient_ascent"]


@dataclasses.dataclass(frozen=True)
class GradientAscentResult:
    """Result of :func:`exact_gradient_ascent`.

    Attributes
    ----------
    c_final : float
        The maximiser of the exact MI (to ``tol``).
    mi_final : float
        Exact MI there, in units of ``base``.
    gradient : float
        Central difference dI/dc there, in units of ``base`` per unit of c.
    path, mi_path : ndarray, shape (n_iter + 1,)
        The gains visited and their MI (units of ``base``).
    converged : bool
    settings : dict
        The arguments.
    unit : str
        The unit of the information values (``"bit"`` for ``base=2``, see
        :func:`predinfo_theory._units.unit_name`).
    """

    c_final: float
    mi_final: float
    gradient: float
    path: np.ndarray
    mi_path: np.ndarray
    converged: bool
    settings: dict
    unit: str = "bit"

    def __repr__(self) -> str:
        return (f"GradientAscentResult(c_final={self.c_final:.6g}, mi_final="
                f"{self.mi_final:.6g}, {len(self.path) - 1} iterations, "
                f"converged={self.converged})")


def exact_gradient_ascent(c0: float, sigma: float, *, step=None, h=None, tol=1e-7, max_iter=200,
                          max_move=0.05, base=2, nodes=None,
                          progress=True) -> GradientAscentResult:
    """Gradient ascent of eq. (29) on the *exact* MI of the noisy tanh map.

    Each iteration evaluates ``I(c - h), I(c), I(c + h)`` with
    :func:`predinfo_theory.exact_mutual_information` on one fixed grid (so I(c) is a
    smooth function of c) and moves ``Delta c = eps0 dI/dc`` with
    ``eps0 = step`` (plain eq. 29) or, by default, the adaptive ``eps0 = -1/I''`` where
    I is concave (a Newton step) and a backtracked gradient step elsewhere.  Moves are
    capped at ``max_move`` and never lower I.

    Parameters
    ----------
    c0, sigma : float
        Start ``0 < c0 < 5`` and noise ``sigma > 0``.
    step : float, optional
        Constant eps0 of eq. (29); None for the adaptive rate.
    h : float, optional
        Difference step in [1e-8, 0.1]; default ``min(1e-3, 0.01 sigma)``.  With the
        transfer-operator accuracy delta ~ 1e-8 bits (documented bound; tested far lower)
        the gradient error is ``~ delta/h + h^2 |I'''| / 6``, and the peak width ~ sigma
        sets ``|I'''|``.
    tol, max_iter, max_move : float, int, float
        Stop when ``|Delta c| < tol`` or after ``max_iter``; largest move per iteration.
    base : float
        Logarithm base of the reported MI.
    nodes : int, optional
        Transfer-operator half-grid nodes; default fine enough for c up to
        ``max(2, 2 c0)``.
    progress : bool, default True
        tqdm progress bar over the iterations, shown once the call has run a few seconds
        (from a start near c = 0 the MI is flat and the ascent creeps: up to ``max_iter``
        iterations of three transfer-operator solves each).

    Returns
    -------
    GradientAscentResult

    Raises
    ------
    ValueError
        Bad ``c0``, ``sigma``, ``step``, ``h``, ``tol`` or ``max_iter``.

    Examples
    --------
    >>> r = exact_gradient_ascent(1.3, 0.1)
    >>> r.converged and abs(r.c_final - 1.1035) < 1e-3
    True
    """
    c = check_range("c0", c0, 0.0, 5.0, closed=(False, False))
    sigma = check_range("sigma", sigma, 0.0, math.inf, closed=(False, False))
    if step is not None:
        step = check_range("step", step, 0.0, math.inf, closed=(False, False))
    h = min(1e-3, 0.01 * sigma) if h is None else check_range("h", h, 1e-8, 0.1)
    tol = check_range("tol", tol, 0.0, math.inf, closed=(False, False))
    max_iter = check_int("max_iter", max_iter, minimum=1)
    max_move = check_range("max_move", max_move, 0.0, math.inf, closed=(False, False))
    c_cap = max(2.0, 2.0 * c)
    n = transfer.auto_nodes(c_cap, sigma) if nodes is None else nodes
    if nodes is None and n > transfer.MAX_NODES:
        raise ValueError(f"sigma = {sigma!r} needs {n} nodes > MAX_NODES = "
                         f"{transfer.MAX_NODES} on the grid for gains up to {c_cap:g}; "
                         f"{resolvable_range(c_cap, sigma)}")

    def mi(cc):
        return transfer.exact_mutual_information(cc, sigma, nodes=n)

    bar = progress_bar(progress, max_iter, "exact_gradient_ascent", unit="iteration")
    try:
        c, mis, path, g, converged = _ascend(mi, c, c_cap, h, step, tol, max_iter, max_move,
                                             bar)
    finally:
        bar.close()
    settings = dict(c0=float(c0), sigma=sigma, step=step, h=h, tol=tol, max_iter=max_iter,
                    max_move=max_move, nodes=n)
    return GradientAscentResult(c, float(from_bits(mis[-1], base)), float(from_bits(g, base)),
                                np.array(path), np.asarray(from_bits(np.array(mis), base)),
                                converged, settings, unit_name(base))


def _ascend(mi, c, c_cap, h, step, tol, max_iter, max_move, bar):
    """The iterations of :func:`exact_gradient_ascent`: (c, MI path, c path, g, converged)."""
    path, mis = [c], [mi(c)]
    converged, g = False, math.nan
    for _ in range(max_iter):
        f0 = mis[-1]
        fm, fp = mi(c - h), mi(c + h)
        g = (fp - fm) / (2 * h)
        curv = (fp - 2 * f0 + fm) / (h * h)
        d = step * g if step is not None else (-g / curv if curv < 0 else 1e-2 * g)
        d = float(np.clip(d, -max_move, max_move))
        while True:
            cn = min(max(c + d, h), c_cap)
            fn = mi(cn)
            if fn >= f0 - 1e-13 or abs(d) < tol:
                break
            d *= 0.5
        moved = cn - c
        c = cn
        path.append(c)
        mis.append(fn)
        bar.update()
        if abs(moved) < tol:
            converged = True
            break
    return c, mis, path, g, converged
