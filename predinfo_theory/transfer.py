"""Exact numerics of the stationary noisy tanh map by a discretised transfer operator.

The process of eqs. (6)-(8) for one channel is ``x' = tanh(c x) + xi``, ``xi ~ N(0, sigma^2)``.
Its stationary density solves ``p(x') = int K(x'|x) p(x) dx`` with the Gaussian kernel
``K(x'|x) = N(x'; tanh(c x), sigma^2)`` (eqs. 14-15 with the linear drift replaced by tanh).
It is computed by the Nystrom method on a uniform (trapezoid) grid covering
``[-1 - 10 sigma, 1 + 10 sigma]``, exploiting the symmetry ``x -> -x``: the map is odd, so
the operator splits into an even part (which carries the stationary density and has a
*simple* eigenvalue 1 however high the barrier between the two modes is) and an odd part
(whose leading eigenvalue lambda_2 gives the mode-switching time).

With additive Gaussian noise ``H(X_{t+1} | X_t) = 1/2 log2(2 pi e sigma^2)`` exactly, so
``I(X_{t+1}; X_t) = H(X) - 1/2 log2(2 pi e sigma^2)`` (eq. 21) with ``H(X)`` the
differential entropy of the stationary density.  The paper's simulated estimates use 30
bins instead; :func:`binned_quantities` gives the exact infinite-sample limit of those
plug-in estimates.

Accuracy: the trapezoid rule is spectrally accurate for smooth integrands that decay at the
ends; the node spacing is ``min(sigma, 0.5) / (2 max(1, |c|))`` (half the narrowest
width of the kernel in x), for which the refinement error (:attr:`StationaryDensity.error`)
is below 2e-12 bits for c in [0, 8] and sigma in [0.003, 3] (measured; see the tests).
"""

from __future__ import annotations

import contextlib
import dataclasses
import math
from functools import lru_cache
from typing import NamedTuple

import numpy as np
import scipy.linalg

from ._validation import check_finite, check_int, check_positive, check_range, to_base

__all__ = [
    "StationaryDensity",
    "stationary_density",
    "exact_entropy",
    "exact_conditional_entropy",
    "exact_mutual_information",
    "mixing_time",
    "mi_maximum",
    "bimodal_onset",
    "binned_quantities",
    "log_mixing_time",
    "auto_nodes",
    "nystrom_entropy",
    "MIMaximum",
    "BinnedQuantities",
    "MAX_NODES",
]

#: interval half-width is 1 + TAIL * sigma (mass outside ~ exp(-TAIL^2/2) ~ 2e-22)
TAIL = 10.0
#: nodes per narrowest kernel width sigma / max(1, |c|)
RESOLUTION = 2.0
#: largest half-grid size accepted (memory: a dense n x n float64 matrix)
MAX_NODES = 4000
_LOG_SQRT_2PI = 0.5 * math.log(2 * math.pi)


def _one_thread(n: int):
    """Limit BLAS to one thread for small dense problems (threadpoolctl, if installed):
    multi-threaded BLAS on small matrices is 10-50x slower on a loaded machine."""
    global _CONTROLLER
    if n >= 2000:
        return contextlib.nullcontext()
    if _CONTROLLER is None:
        try:
            from threadpoolctl import ThreadpoolController

            _CONTROLLER = ThreadpoolController()
        except ImportError:  # pragma: no cover - optional
            _CONTROLLER = False
    return _CONTROLLER.limit(limits=1, user_api="blas") if _CONTROLLER else \
        contextlib.nullcontext()


_CONTROLLER = None


def _check_sigma(sigma) -> float:
    return check_positive("sigma", sigma)


def _width(c: float, sigma: float) -> float:
    """Narrowest scale of the integrand in x: the kernel width sigma / max(1, |c|), and
    tanh(c x) itself (poles at distance pi / (2|c|) from the real axis) for large sigma."""
    return min(sigma, 0.5) / max(1.0, abs(c))


def auto_nodes(c: float, sigma: float) -> int:
    """Default half-grid size: spacing ``min(sigma, 0.5) / (2 max(1, |c|))`` on
    ``[0, 1 + TAIL * sigma]``."""
    half_width = 1.0 + TAIL * sigma
    h = _width(c, sigma) / RESOLUTION
    return max(33, int(math.ceil(half_width / h)) + 1)


def _check_n(n, c: float, sigma: float) -> int:
    if n is None:
        n = auto_nodes(c, sigma)
        if n > MAX_NODES:
            raise ValueError(
                f"sigma={sigma!r} with c={c!r} needs n={n} nodes (spacing "
                f"sigma/(2 max(1,|c|)) on [0, 1+{TAIL:g} sigma]) > MAX_NODES={MAX_NODES}: too "
                "small a noise to resolve with the dense transfer operator"
            )
        return n
    n = check_int("n", n, minimum=9)
    h = (1.0 + TAIL * sigma) / (n - 1)
    if h > _width(c, sigma):
        raise ValueError(
            f"n={n} too small: node spacing {h:.3g} exceeds the kernel width "
            f"min(sigma, 0.5)/max(1,|c|) = {_width(c, sigma):.3g} (need n >= "
            f"{int(math.ceil((1 + TAIL * sigma) / _width(c, sigma))) + 1})"
        )
    if n > MAX_NODES:
        raise ValueError(f"n must be <= MAX_NODES={MAX_NODES}, got {n}")
    return n


def _half_grid(sigma: float, n: int, half_width: float | None = None):
    xw = 1.0 + TAIL * sigma if half_width is None else half_width
    x = np.linspace(0.0, xw, n)
    w = np.full(n, x[1] - x[0])
    w[0] *= 0.5
    w[-1] *= 0.5
    return x, w


def _gauss(d: np.ndarray, sigma: float) -> np.ndarray:
    return np.exp(-0.5 * d * d) / (sigma * math.sqrt(2 * math.pi))


def _even_operator(x, w, m, sigma):
    """B[i, j] = w_j (K(x_i|x_j) + K(-x_i|x_j)) on the folded grid x >= 0."""
    return (_gauss((x[:, None] - m[None, :]) / sigma, sigma)
            + _gauss((x[:, None] + m[None, :]) / sigma, sigma)) * w[None, :]


def _solve_even(x, w, m, sigma):
    """Stationary density on the folded grid (normalised on the full line)."""
    b = _even_operator(x, w, m, sigma)
    v = 2.0 * w  # full-line mass of an even function
    u = np.full(x.size, 1.0 / (2.0 * x[-1]))
    a = np.eye(x.size) - b + np.outer(u, v)
    with _one_thread(x.size):
        p = scipy.linalg.solve(a, u, overwrite_a=True, check_finite=False)
        p = b @ p  # Nystrom interpolant at the nodes (one polishing step)
    p = np.maximum(p, 0.0)
    return p / (v @ p), b


@dataclasses.dataclass(frozen=True)
class StationaryDensity:
    """The stationary density of ``x' = drift(x) + N(0, sigma^2)`` from the Nystrom method.

    Attributes
    ----------
    c, sigma : float
        Gain and noise strength.
    nodes, weights, values : ndarray, shape (2n - 1,)
        Full symmetric trapezoid grid on ``[-X, X]``, its weights and ``p`` at the nodes
        (``sum(weights * values) == 1``).
    entropy_bits : float
        Differential entropy ``H(X)`` in bits (trapezoid of ``-p log2 p``).
    error : float
        Refinement error estimate ``|H_n - H_{2n-1}|`` in bits (``nan`` if not computed).
    density_error : float
        ``max |p_n - p_{2n-1}|`` at the common nodes (``nan`` if not computed).
    """

    c: float
    sigma: float
    nodes: np.ndarray
    weights: np.ndarray
    values: np.ndarray
    entropy_bits: float
    error: float = math.nan
    density_error: float = math.nan

    def __call__(self, x):
        """Nystrom interpolant ``p(x') = sum_j w_j K(x'|x_j) p_j`` (exact for the discrete
        operator) at the points ``x``."""
        xx = np.asarray(x, dtype=float)
        m = np.tanh(self.c * self.nodes)
        k = _gauss((xx.reshape(-1, 1) - m[None, :]) / self.sigma, self.sigma)
        return (k @ (self.weights * self.values)).reshape(xx.shape)


def _entropy_nats(p, w) -> float:
    """-sum w p ln p over the folded grid, doubled for the full line."""
    pos = p > 0
    return float(-2.0 * np.sum(w[pos] * p[pos] * np.log(p[pos])))


@lru_cache(maxsize=512)
def _solve_tanh(c: float, sigma: float, n: int):
    x, w = _half_grid(sigma, n)
    p, _ = _solve_even(x, w, np.tanh(c * x), sigma)
    p.setflags(write=False)
    return x, w, p, _entropy_nats(p, w)


def _full(x, w, p):
    """Unfold the half grid: nodes, trapezoid weights (centre node h) and values."""
    wf = np.concatenate([w[:0:-1], w])
    wf[x.size - 1] = 2.0 * w[0]
    return np.concatenate([-x[:0:-1], x]), wf, np.concatenate([p[:0:-1], p])


def nystrom_entropy(drift, sigma, *, half_width, n, base=2) -> float:
    """Differential entropy of the stationary density of ``x' = drift(x) + N(0, sigma^2)``.

    The same folded Nystrom solver as for the tanh map, for any *odd* vectorised
    ``drift`` (a test route: the linear map ``drift(x) = c x`` has the Gaussian density
    of eq. 13 and ``H = 1/2 log2(2 pi e sigma^2 / (1 - c^2))``).

    Examples
    --------
    >>> s, c = 0.1, 0.6
    >>> h = nystrom_entropy(lambda x: c * x, s, half_width=12 * s / 0.8, n=200)
    >>> bool(abs(h - 0.5 * np.log2(2 * np.pi * np.e * s * s / (1 - c * c))) < 1e-10)
    True
    """
    sigma = _check_sigma(sigma)
    half_width = check_positive("half_width", half_width)
    n = check_int("n", n, minimum=9)
    x, w = _half_grid(sigma, n, half_width)
    p, _ = _solve_even(x, w, np.asarray(drift(x), dtype=float), sigma)
    return float(to_base(_entropy_nats(p, w) / math.log(2), base))


def stationary_density(c, sigma, *, n=None, refine=True) -> StationaryDensity:
    """Stationary density of the noisy tanh map ``x' = tanh(c x) + N(0, sigma^2)``.

    Parameters
    ----------
    c : float
        Gain (any finite real; the density depends on ``|c|`` only).
    sigma : float
        Noise standard deviation, > 0.
    n : int, optional
        Nodes on the half-line ``[0, 1 + 10 sigma]`` (the full grid has ``2n - 1``);
        default :func:`auto_nodes`.  The node spacing must resolve the kernel width
        ``sigma / max(1, |c|)``.
    refine : bool
        Also solve on the halved spacing (``2n - 1`` nodes) and store the differences in
        ``error`` and ``density_error`` (left ``nan`` if ``2n - 1 > MAX_NODES``).

    Returns
    -------
    StationaryDensity

    Raises
    ------
    ValueError
        ``sigma <= 0``, non-finite ``c``, ``n`` too small or too large.

    Notes
    -----
    Nystrom discretisation of eq. (15)'s marginal with a symmetric trapezoid grid; the
    even-subspace operator ``K(x'|x) + K(-x'|x)`` on ``x, x' >= 0`` has a simple eigenvalue
    1 even when the two modes are practically disconnected (large c, small sigma).

    Examples
    --------
    >>> d = stationary_density(0.5, 0.1)
    >>> round(float(np.sum(d.weights * d.values)), 12)
    1.0
    >>> d.error < 1e-10
    True
    """
    c = abs(check_finite("c", c))
    sigma = _check_sigma(sigma)
    n = _check_n(n, c, sigma)
    x, w, p, h = _solve_tanh(c, sigma, n)
    err = derr = math.nan
    if refine and 2 * n - 1 <= MAX_NODES:
        _, _, p2, h2 = _solve_tanh(c, sigma, 2 * n - 1)
        err = abs(h2 - h) / math.log(2)
        derr = float(np.max(np.abs(p2[::2] - p)))
    xf, wf, pf = _full(x, w, p)
    return StationaryDensity(c, sigma, xf, wf, pf, h / math.log(2), err, derr)


def exact_entropy(c, sigma, *, base=2, n=None) -> float:
    """Differential entropy ``H(X)`` of the stationary density (eq. 18 for the tanh map).

    Examples
    --------
    >>> s = 0.1
    >>> bool(abs(exact_entropy(0.0, s) - 0.5 * np.log2(2 * np.pi * np.e * s * s)) < 1e-10)
    True
    """
    c = abs(check_finite("c", c))
    sigma = _check_sigma(sigma)
    n = _check_n(n, c, sigma)
    return float(to_base(_solve_tanh(c, sigma, n)[3] / math.log(2), base))


def exact_conditional_entropy(c, sigma, *, base=2) -> float:
    """``H(X_{t+1} | X_t) = 1/2 log2(2 pi e sigma^2)`` (eq. 19; independent of c).

    Examples
    --------
    >>> round(exact_conditional_entropy(1.0, 1 / np.sqrt(2 * np.pi * np.e)), 12)
    0.0
    """
    check_finite("c", c)
    sigma = _check_sigma(sigma)
    return float(to_base(0.5 * math.log2(2 * math.pi * math.e * sigma * sigma), base))


def exact_mutual_information(c, sigma, *, base=2, n=None) -> float:
    """Exact ``I(X_{t+1}; X_t)`` of the stationary noisy tanh map (eqs. 16, 21).

    ``I = H(X) - 1/2 log2(2 pi e sigma^2)``; compare eq. 25 (``-1/2 log2(1 - c^2)``, small
    sigma, c < 1) and eq. 26 (``1 - 1/2 log2(1 - L^2)``, c well above 1).

    Parameters
    ----------
    c : float
    sigma : float, > 0
    base : float
        Logarithm base of the result (2: bits).
    n : int, optional
        Half-grid nodes (see :func:`stationary_density`).

    Returns
    -------
    float
        Mutual information in units of ``base``.

    Examples
    --------
    >>> round(exact_mutual_information(0.5, 0.003), 5)   # eq. 25: -0.5 log2(0.75) = 0.20752
    0.20752
    >>> round(exact_mutual_information(0.0, 0.3), 12)
    0.0
    """
    c = abs(check_finite("c", c))
    sigma = _check_sigma(sigma)
    n = _check_n(n, c, sigma)
    h = _solve_tanh(c, sigma, n)[3]
    i_nats = h - 0.5 * math.log(2 * math.pi * math.e * sigma * sigma)
    return float(to_base(i_nats / math.log(2), base))


# --------------------------------------------------------------------------- mixing time

_FLUX_REGIME = 1e-4  # below this spectral gap, use the (grid-independent) flux identity


def _log_odd_kernel(y, x, m, sigma):
    """log(K(y|x_j) - K(-y|x_j)) for y > 0, m_j > 0, without cancellation or underflow."""
    d = (y[:, None] - m[None, :]) / sigma
    a = 2.0 * y[:, None] * m[None, :] / (sigma * sigma)
    return -0.5 * d * d - math.log(sigma) - _LOG_SQRT_2PI + np.log(-np.expm1(-a))


def _lse(a, axis=-1):
    mx = np.max(a, axis=axis, keepdims=True)
    mx = np.where(np.isfinite(mx), mx, 0.0)
    return np.squeeze(mx, axis) + np.log(np.sum(np.exp(a - mx), axis=axis))


def _log_gap_flux(c, x, w, m, sigma, phi0, *, maxit=3000, rtol=1e-11):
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


@lru_cache(maxsize=256)
def _log_gap(c: float, sigma: float, n: int) -> float:
    from scipy.sparse.linalg import eigs

    x, w = _half_grid(sigma, n)
    m = np.tanh(c * x)
    xi, mi = x[1:], m[1:]
    o = (_gauss((xi[:, None] - mi[None, :]) / sigma, sigma)
         - _gauss((xi[:, None] + mi[None, :]) / sigma, sigma)) * w[1:][None, :]
    with _one_thread(xi.size):
        vals, vecs = eigs(o, k=1, which="LR", v0=np.ones(xi.size), tol=0.0)
    lam = float(vals[0].real)
    phi = np.abs(vecs[:, 0].real)
    if 1.0 - lam > _FLUX_REGIME:
        return math.log(1.0 - lam)
    return _log_gap_flux(c, x, w, m, sigma, phi)


def mixing_time(c, sigma, *, n=None) -> float:
    """Mode-switching (relaxation) time ``1 / (1 - lambda_2)`` in steps.

    ``lambda_2`` is the leading eigenvalue of the transfer operator on odd functions (the
    slowest relaxation of an antisymmetric perturbation, i.e. of the imbalance between the
    two modes above the bifurcation point; ``lambda_2 -> c`` as sigma -> 0 for c < 1).

    Parameters
    ----------
    c : float
        Gain; the result depends on ``|c|`` (for ``c < 0`` lambda_2 is negative and the
        time returned is ``1 / (1 - |lambda_2|)``).
    sigma : float, > 0
    n : int, optional
        Half-grid nodes (see :func:`stationary_density`).

    Returns
    -------
    float
        Relaxation time in steps (``np.inf`` only if it overflows a double).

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
    """
    c = abs(check_finite("c", c))
    sigma = _check_sigma(sigma)
    n = _check_n(n, c, sigma)
    if c == 0.0:
        return 1.0
    lg = _log_gap(c, sigma, n)
    return math.exp(-lg) if -lg < 709.0 else math.inf


def log_mixing_time(c, sigma, *, n=None) -> float:
    """Natural log of :func:`mixing_time` (finite even where the time overflows)."""
    c = abs(check_finite("c", c))
    sigma = _check_sigma(sigma)
    n = _check_n(n, c, sigma)
    return 0.0 if c == 0.0 else -_log_gap(c, sigma, n)


# ------------------------------------------------------------------ maximum and onset

class MIMaximum(NamedTuple):
    """Location and value of the maximum of the exact MI over c."""

    c: float
    mi: float


def mi_maximum(sigma, *, c_range=(0.5, 2.0), base=2, xatol=1e-7) -> MIMaximum:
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
    lo = check_finite("c_range[0]", c_range[0])
    hi = check_range("c_range[1]", c_range[1], lo, math.inf, closed=(False, True))
    n = _check_n(None, max(abs(lo), abs(hi)), sigma)

    def mi(c):
        return exact_mutual_information(c, sigma, n=n)

    grid = np.linspace(lo, hi, 41)
    vals = np.array([mi(c) for c in grid])
    k = int(np.argmax(vals))
    if k in (0, grid.size - 1):
        return MIMaximum(float(grid[k]), float(to_base(vals[k], base)))
    res = minimize_scalar(lambda c: -mi(c), bounds=(grid[k - 1], grid[k + 1]),
                          method="bounded", options={"xatol": xatol})
    return MIMaximum(float(res.x), float(to_base(-res.fun, base)))


def _curvature_at_zero(c: float, sigma: float, n: int) -> float:
    """p''(0) of the Nystrom interpolant, times sigma^3 (sign: > 0 means bimodal)."""
    x, w, p, _ = _solve_tanh(c, sigma, n)
    xf, wf, pf = _full(x, w, p)
    m = np.tanh(c * xf)
    k = _gauss(m / sigma, sigma)
    return float(np.sum(wf * pf * k * ((m / sigma) ** 2 - 1.0))) * sigma


def bimodal_onset(sigma, *, c_max=5.0, xtol=1e-10) -> float:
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
    c_prev = 1.0
    for c in np.arange(1.05, c_max + 1e-12, 0.05):
        if _curvature_at_zero(float(c), sigma, _check_n(None, c, sigma)) > 0:
            n = _check_n(None, c, sigma)
            return float(brentq(_curvature_at_zero, c_prev, float(c), args=(sigma, n),
                                xtol=xtol))
        c_prev = float(c)
    raise ValueError(f"the density is still unimodal at c_max={c_max!r} for sigma={sigma!r}")


# ------------------------------------------------------------------ binned (plug-in) limit

class BinnedQuantities(NamedTuple):
    """Exact infinite-sample limit of the binned plug-in estimates (units of ``base``)."""

    mi: float
    entropy: float
    conditional_entropy: float
    joint: np.ndarray  # joint[i, j] = P(X_t in bin i, X_{t+1} in bin j)


def _plogp(q: np.ndarray) -> float:
    q = q[q > 0]
    return float(-np.sum(q * np.log2(q)))


def binned_quantities(c, sigma, bins=30, range=(-1.0, 1.0), *, base=2, n=None):
    """Exact binned MI, H and H_cond of the stationary process (the paper's estimator limit).

    The simulated 30-bin estimates of Fig. 3 (bins on ``range``, values outside clamped to
    the edge bins) converge to these values as the run length grows, *not* to the
    differential-entropy MI of :func:`exact_mutual_information`: binning loses the
    information finer than a bin (binned MI < exact MI, by a lot when sigma is much
    smaller than the bin width), and the binned entropies are discrete (Shannon) entropies
    of the bin probabilities, not differential entropies.

    Returns
    -------
    BinnedQuantities
        ``mi = H(A) + H(B) - H(A, B)``, ``entropy = H(A)``, ``conditional_entropy =
        H(A, B) - H(A)`` of the bin indices A = bin(X_t), B = bin(X_{t+1}), and ``joint``.

    Notes
    -----
    Marginal and transition bin probabilities are integrated exactly against the Gaussian
    kernel (``ndtr``); the joint ``int_{bin i} p(x) P(x' in bin j | x) dx`` by 12-point
    Gauss-Legendre panels no wider than ``sigma / max(1, |c|)``, with p from the Nystrom
    interpolant.

    Examples
    --------
    >>> b = binned_quantities(0.5, 0.1)
    >>> round(float(b.joint.sum()), 10), b.mi < exact_mutual_information(0.5, 0.1)
    (1.0, True)
    """
    from scipy.special import ndtr

    c = abs(check_finite("c", c))
    sigma = _check_sigma(sigma)
    bins = check_int("bins", bins, minimum=2)
    lo = check_finite("range[0]", range[0])
    hi = check_range("range[1]", range[1], lo, math.inf, closed=(False, True))
    d = stationary_density(c, sigma, n=_check_n(n, c, sigma), refine=False)
    edges = np.linspace(lo, hi, bins + 1)
    big = d.nodes[-1]
    lims = np.clip(np.concatenate([[-big], edges[1:-1], [big]]), -big, big)
    gx, gw = np.polynomial.legendre.leggauss(12)
    width = sigma / max(1.0, c)
    ys, ws, idx = [], [], []
    for i in np.arange(bins):
        a, b = lims[i], lims[i + 1]
        if b <= a:
            continue
        k = int(math.ceil((b - a) / width))
        t = np.linspace(a, b, k + 1)
        half = 0.5 * np.diff(t)
        ys.append(((gx[None, :] + 1) * half[:, None] + t[:-1, None]).ravel())
        ws.append((gw[None, :] * half[:, None]).ravel())
        idx.append(np.full(ys[-1].size, i))
    y, wy, iy = np.concatenate(ys), np.concatenate(ws), np.concatenate(idx)
    py = d(y)
    inner = np.concatenate([[-np.inf], edges[1:-1], [np.inf]])
    cdf = ndtr((inner[None, :] - np.tanh(c * y)[:, None]) / sigma)
    trans = np.diff(cdf, axis=1)  # P(x' in bin j | y)
    joint = np.zeros((bins, bins))
    np.add.at(joint, iy, (wy * py)[:, None] * trans)
    joint /= joint.sum()
    h_a = _plogp(joint.sum(axis=1))
    h_b = _plogp(joint.sum(axis=0))
    h_ab = _plogp(joint.ravel())
    return BinnedQuantities(float(to_base(h_a + h_b - h_ab, base)), float(to_base(h_a, base)),
                            float(to_base(h_ab - h_a, base)), joint)
