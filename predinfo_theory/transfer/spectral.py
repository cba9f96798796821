"""Mode-switching (relaxation) time of the noisy tanh map from its transfer operator.

The operator of :mod:`.operator` restricted to *odd* functions has the
leading eigenvalue lambda_2; ``1 / (1 - lambda_2)`` is the relaxation time of an imbalance
between the two modes above the bifurcation point (the drop of Fig. 3's model curve near
c = 1.2 happens where it exceeds the run length).  Where the gap ``1 - lambda_2`` is too
small for the eigenvalue to resolve, it comes from an exact flux identity evaluated in log
space.  Public names are re-exported by :mod:`predinfo_theory.transfer`.

May import: numpy, scipy (sparse eigensolver, special), :mod:`predinfo_theory._threads`,
:mod:`predinfo_theory._validation`, :mod:`.operator`, :mod:`._kernel`, :mod:`.result`.
"""

from __future__ import annotations

import math
from functools import lru_cache

import numpy as np
from numpy.typing import ArrayLike

from .._threads import one_thread
from .._validation import check_finite, warn_sigma_swapped
from ._kernel import _gauss
from .operator import MAX_NODES, _check_n, _check_sigma, _half_grid
from .result import ExactResult, ExactValue, broadcast

__all__ = ["mixing_time", "log_mixing_time"]

_LOG_SQRT_2PI = 0.5 * math.log(2 * math.pi)
_FLUX_REGIME = 1e-4  # below this spectral gap, use the (grid-independent) flux identity


def _log_odd_kernel(y, x: ArrayLike, m, sigma: float):
    """log(K(y|x_j) - K(-y|x_j)) for y > 0, m_j > 0, without cancellation or underflow."""
    d = (y[:, None] - m[None, :]) / sigma
    a = 2.0 * y[:, None] * m[None, :] / (sigma * sigma)
    return -0.5 * d * d - math.log(sigma) - _LOG_SQRT_2PI + np.log(-np.expm1(-a))


def _lse(a, axis=-1):
    mx = np.max(a, axis=axis, keepdims=True)
    mx = np.where(np.isfinite(mx), mx, 0.0)
    return np.squeeze(mx, axis) + np.log(np.sum(np.exp(a - mx), axis=axis))


def _log_gap_flux(c: float, x: ArrayLike, w, m, sigma: float, phi0, *, maxit=3000, rtol=1e-11):
    """log(1 - lambda_2) from the flux identity of the odd eigenfunction phi >= 0:

    (1 - lambda_2) int_0^X phi = 2 int_0^X phi(x) P(x' < 0 | x) dx,

    with phi refined by power iterations in log space (its small values near the saddle
    x = 0 carry the flux and underflow or drown in rounding in linear space), and the
    integrals by 8-point Gauss-Legendre on every grid interval, phi there from the Nystrom
    interpolant (both integrands vanish linearly at 0, so the trapezoid would be O(h^2)).
    """
    from scipy.special import log_ndtr

    xi, mi, wi = x[1:], m[1:], w[1:]
    logk = _log_odd_kernel(xi, xi, mi, sigma) + np.log(wi)[None, :]
    gx, gw = np.polynomial.legendre.leggauss(8)
    lo, hi = x[:-1], x[1:]
    y = (0.5 * (hi - lo)[:, None] * (gx[None, :] + 1) + lo[:, None]).ravel()
    ly = np.log(np.repeat(0.5 * (hi - lo), 8) * np.tile(gw, lo.size))
    lwi = np.log(wi)

    def log_phi_at_y(lphi):  # Nystrom interpolant at the Gauss points, in blocks (memory)
        return np.concatenate([
            _lse(_log_odd_kernel(y[k:k + 2048], xi, mi, sigma) + (lwi + lphi)[None, :])
            for k in range(0, y.size, 2048)])

    log_cross = log_ndtr(-np.tanh(c * y) / sigma)
    # start from the linear-space vector where it is reliable and from 0 (log -inf) where
    # it is not: the small values then rise to their fixed point within ~20 iterations
    # (from above, a too-large start would decay only at the saddle's local rate)
    good = phi0 > 1e-10 * np.max(phi0)
    lphi = np.where(good, np.log(np.where(good, phi0, 1.0)), -np.inf)
    prev = None
    for it in range(maxit):
        lphi = _lse(logk + lphi[None, :])
        lphi -= np.max(lphi)
        if it % 10 == 9:
            lpy = log_phi_at_y(lphi)
            val = math.log(2.0) + _lse(ly + lpy + log_cross) - _lse(ly + lpy)
            if prev is not None and abs(val - prev) <= rtol * max(1.0, abs(val)):
                return float(val)
            prev = val
    raise RuntimeError(f"flux iteration did not converge in {maxit} iterations")


def _leading_odd(o: np.ndarray, c: float, sigma: float) -> tuple[float, np.ndarray]:
    """Leading eigenvalue and |eigenvector| of the odd operator: ARPACK, then dense LAPACK
    if ARPACK fails (e.g. a zero operator at c ~ 0: its start vector is annihilated)."""
    from scipy.sparse.linalg import ArpackError, ArpackNoConvergence, eigs

    with one_thread(o.shape[0]):
        try:
            vals, vecs = eigs(o, k=1, which="LR", v0=np.ones(o.shape[0]), tol=0.0)
            return float(vals[0].real), np.abs(vecs[:, 0].real)
        except (ArpackError, ArpackNoConvergence) as exc:
            arpack = exc
        try:
            vals, vecs = np.linalg.eig(o)
        except np.linalg.LinAlgError as exc:
            raise ValueError(f"the odd transfer operator at c = {c!r}, sigma = {sigma!r} has "
                             f"no computable leading eigenvalue (ARPACK: {arpack}; LAPACK: "
                             f"{exc})") from None
    k = int(np.argmax(vals.real))
    return float(vals[k].real), np.abs(vecs[:, k].real)


@lru_cache(maxsize=256)
def _log_gap(c: float, sigma: float, n: int) -> float:

    x, w = _half_grid(sigma, n)
    m = np.tanh(c * x)
    xi, mi = x[1:], m[1:]
    o = (_gauss((xi[:, None] - mi[None, :]) / sigma, sigma)
         - _gauss((xi[:, None] + mi[None, :]) / sigma, sigma)) * w[1:][None, :]
    lam, phi = _leading_odd(o, c, sigma)
    if 1.0 - lam > _FLUX_REGIME:
        return math.log(1.0 - lam)
    return _log_gap_flux(c, x, w, m, sigma, phi)


def _log_time(c: float, sigma: float, nodes):
    """(ln tau on the grid, a callable giving its refinement error, nodes)."""
    c = abs(check_finite("c", c))
    sigma = _check_sigma(sigma)
    n = _check_n(nodes, c, sigma)
    if c == 0.0:
        return 0.0, lambda: 0.0, n
    lt = -_log_gap(c, sigma, n)

    def error():
        return abs(-_log_gap(c, sigma, 2 * n - 1) - lt) if 2 * n - 1 <= MAX_NODES else math.nan

    return lt, error, n


def _time(lt: float) -> float:
    return math.exp(lt) if lt < 709.0 else math.inf


def _mixing_time(c, sigma, *, nodes) -> ExactValue:
    lt, error, n = _log_time(c, sigma, nodes)
    t = _time(lt)

    def t_error():
        if not math.isfinite(t):
            return math.nan
        e = error()
        return abs(_time(lt + e) - t) if math.isfinite(e) else math.nan

    return ExactValue(t, t_error, n, "steps")


def _log_mixing_time(c, sigma, *, nodes) -> ExactValue:
    lt, error, n = _log_time(c, sigma, nodes)
    return ExactValue(lt, error, n, "ln(steps)")


def mixing_time(c: ArrayLike, sigma: ArrayLike, *, nodes: int | None = None,
                progress: bool = True) -> ExactResult:
    """Mode-switching (relaxation) time ``1 / (1 - lambda_2)`` in steps.

    ``lambda_2`` is the leading eigenvalue of the transfer operator on odd functions (the
    slowest relaxation of an antisymmetric perturbation, i.e. of the imbalance between the
    two modes above the bifurcation point; ``lambda_2 -> c`` as sigma -> 0 for c < 1).

    Parameters
    ----------
    c : float or array_like
        Gain; the result depends on ``|c|`` (for ``c < 0`` lambda_2 is negative and the
        time returned is ``1 / (1 - |lambda_2|)``).
    sigma : float or array_like, > 0
        Noise standard deviation, broadcast against ``c`` like numpy (``UserWarning`` for
        sigma > 1: were c and sigma swapped?).
    nodes : int, optional
        Half-grid nodes (see :func:`stationary_density`).
    progress : bool, default True
        A progress bar over the values of an array input, shown once the call has run a
        few seconds (each value is an eigenvalue solve).

    Returns
    -------
    ExactValue or ExactArray
        Relaxation time in steps (unit ``"steps"``; ``np.inf`` only if it overflows a
        double), a float for scalar inputs and an array of the broadcast shape otherwise,
        with ``error`` ``|tau_n - tau_{2n-1}|`` (computed when first read: a second
        eigenvalue solve) and ``nodes``.

    Notes
    -----
    In a two-state picture with switching probability k per step from either mode,
    ``lambda_2 = 1 - 2k``: the relaxation time is ``1/(2k)`` and the mean residence time in
    one mode is ``1/k = 2 / (1 - lambda_2)``, twice the value returned.  Where
    ``1 - lambda_2 < 1e-4`` the eigenvalue loses relative precision (none below ~1e-13), so
    the gap is computed from the exact flux identity ``(1 - lambda_2) int_0 phi =
    2 int_0 phi(x) P(x' < 0 | x) dx`` of the odd eigenfunction phi, in log space
    (``scipy.special.log_ndtr``).

    Examples
    --------
    >>> round(mixing_time(0.5, 0.01), 3)   # linear limit: 1 / (1 - c)
    2.0
    >>> [round(float(t), 3) for t in mixing_time([0.25, 0.5], 0.01)]
    [1.333, 2.0]
    """
    warn_sigma_swapped(sigma, c)
    return broadcast(lambda c, sigma: _mixing_time(c, sigma, nodes=nodes),
                     {"c": c, "sigma": sigma}, unit="steps", progress=progress,
                     desc="mixing_time")


def log_mixing_time(c: ArrayLike, sigma: ArrayLike, *,
                    nodes: int | None = None, progress: bool = True) -> ExactResult:
    """Natural log of :func:`mixing_time` (finite even where the time overflows).

    Parameters
    ----------
    c : float or array_like
        Gain (as for :func:`mixing_time`).
    sigma : float or array_like, > 0
        Noise standard deviation, broadcast against ``c``.
    nodes : int, optional
        Half-grid nodes.
    progress : bool, default True
        A progress bar over the values of an array input, shown once the call has run a
        few seconds (each value is an eigenvalue solve).

    Returns
    -------
    ExactValue or ExactArray
        ``ln tau`` (unit ``"ln(steps)"``) with its refinement ``error``.
    """
    warn_sigma_swapped(sigma, c)
    return broadcast(lambda c, sigma: _log_mixing_time(c, sigma, nodes=nodes),
                     {"c": c, "sigma": sigma}, unit="ln(steps)",
                     progress=progress, desc="log_mixing_time")
