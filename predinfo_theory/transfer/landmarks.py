"""Landmarks of the exact MI curve over c: its maximum and the onset of bimodality.

:func:`mi_maximum` locates the maximum of the exact ``I(X_{t+1}; X_t)`` over the gain
(compare Fig. 3, c ~ 1.07); :func:`bimodal_onset` the gain at which the stationary density
turns bimodal (the "effective bifurcation point" of Sec. 3.3).  Both work on one fixed
transfer-operator grid of :mod:`.operator` so that the curves are smooth in
c.  Public names are re-exported by :mod:`predinfo_theory.transfer`.

May import: numpy, scipy.optimize, :mod:`predinfo_theory._units`,
:mod:`predinfo_theory._validation`, :mod:`.operator`, :mod:`.information`, :mod:`._kernel`.
"""

from __future__ import annotations

import dataclasses
import math

import numpy as np

from .._units import from_bits, unit_name
from .._validation import check_pair, check_range, check_tolerance
from ._kernel import _gauss
from .information import _mutual_information
from .operator import _check_n, _check_sigma, _full, _solve_tanh

__all__ = ["mi_maximum", "bimodal_onset", "MIMaximum"]


@dataclasses.dataclass(frozen=True)
class MIMaximum:
    """Location and value of the maximum of the exact MI over c (:func:`mi_maximum`).

    Attributes
    ----------
    c : float
        The maximising gain (to the optimiser's ``xatol``; an end of ``c_range`` if the
        maximum lies there).
    mi : float
        The exact ``I(X_{t+1}; X_t)`` at ``c``, eq. (16), in units of ``base``.
    unit : str
        The unit of the information values (``"bit"`` for ``base=2``, see
        :func:`predinfo_theory._units.unit_name`).
    """

    c: float
    mi: float
    unit: str = "bit"


def mi_maximum(sigma: float, *, c_range: tuple[float, float] = (0.5, 2.0), base: float = 2,
               xatol: float = 1e-7) -> MIMaximum:
    """Maximum over c of the exact MI at noise ``sigma`` (compare Fig. 3, c ~ 1.07).

    A scan over 41 values of c in ``c_range`` brackets the largest value, then a bounded
    scalar optimisation (Brent, ``xatol``) refines it, all on one grid (the one
    :func:`auto_nodes` picks for the upper end of ``c_range``) so that I(c) is smooth.
    If the maximum lies at an end of ``c_range`` that end is returned.

    Returns
    -------
    MIMaximum
        ``(c, mi)``: the maximiser (to ``xatol``) and the maximum in units of ``base``.

    Examples
    --------
    >>> m = mi_maximum(0.06)
    >>> 1.0 < m.c < 1.3 and m.mi > 1.5
    True
    """
    from scipy.optimize import minimize_scalar

    sigma = _check_sigma(sigma)
    lo, hi = check_pair("c_range", c_range)
    xatol = check_tolerance("xatol", xatol)
    from_bits(1.0, base)  # validates base before any work
    try:
        n = _check_n(None, max(abs(lo), abs(hi)), sigma)
    except ValueError as exc:
        raise ValueError(f"c_range = {c_range!r} reaches beyond the resolvable gains: "
                         f"{exc}") from None

    def mi(c):
        return float(_mutual_information(c, sigma, base=2, nodes=n))

    grid = np.linspace(lo, hi, 41)
    vals = np.array([mi(c) for c in grid])
    k = int(np.argmax(vals))
    if k in (0, grid.size - 1):
        return MIMaximum(float(grid[k]), float(from_bits(vals[k], base)), unit_name(base))
    res = minimize_scalar(lambda c: -mi(c), bounds=(grid[k - 1], grid[k + 1]),
                          method="bounded", options={"xatol": xatol})
    return MIMaximum(float(res.x), float(from_bits(-res.fun, base)), unit_name(base))


def _curvature_at_zero(c: float, sigma: float, n: int) -> float:
    """p''(0) of the Nystrom interpolant, times sigma^3 (sign: > 0 means bimodal)."""
    x, w, p, _ = _solve_tanh(c, sigma, n)
    xf, wf, pf = _full(x, w, p)
    m = np.tanh(c * xf)
    k = _gauss(m / sigma, sigma)
    return float(np.sum(wf * pf * k * ((m / sigma) ** 2 - 1.0))) * sigma


def bimodal_onset(sigma: float, *, c_max: float = 5.0, xtol: float = 1e-10) -> float:
    """The gain c at which the stationary density turns bimodal (``p''(0) = 0``).

    Below it ``x = 0`` is the maximum of the density; above it a local minimum.  For
    sigma -> 0 it tends to the bifurcation point c = 1; with noise it lies above (the
    "effective bifurcation point" of Sec. 3.3).

    Returns
    -------
    float
        The root in c (Brent, ``xtol``), on one fixed grid.

    Raises
    ------
    ValueError
        If the density is still unimodal at ``c_max``.

    Examples
    --------
    >>> 1.0 < bimodal_onset(0.06) < 1.2
    True
    """
    from scipy.optimize import brentq

    sigma = _check_sigma(sigma)
    c_max = check_range("c_max", c_max, 1.0, math.inf, closed=(False, True))
    xtol = check_tolerance("xtol", xtol)
    c_prev, k = 1.0, 1
    while 1.0 + 0.05 * k <= c_max + 1e-12:
        c = 1.0 + 0.05 * k
        try:
            n = _check_n(None, c, sigma)
        except ValueError as exc:
            raise ValueError(f"the density is still unimodal at c = {c_prev:.4g}, the "
                             f"largest gain resolvable below c_max = {c_max!r} ({exc})"
                             ) from None
        if _curvature_at_zero(c, sigma, n) > 0:
            return float(brentq(_curvature_at_zero, c_prev, c, args=(sigma, n), xtol=xtol))
        c_prev, k = c, k + 1
    raise ValueError(f"the density is still unimodal at c_max={c_max!r} for sigma={sigma!r}")
