"""Stationary density, entropies and mutual information of the noisy tanh map (exact).

With additive Gaussian noise ``H(X_{t+1} | X_t) = 1/2 log2(2 pi e sigma^2)`` exactly, so
``I(X_{t+1}; X_t) = H(X) - 1/2 log2(2 pi e sigma^2)`` (eq. 21) with ``H(X)`` the
differential entropy of the stationary density computed by :mod:`.operator`.  The paper's
simulated estimates use 30 bins instead; :func:`~predinfo_theory.transfer.binned_quantities`
gives the exact infinite-sample limit of those plug-in estimates.

May import: numpy, :mod:`predinfo_theory._validation`, :mod:`.operator`.
"""

from __future__ import annotations

import dataclasses
import math

import numpy as np

from .._validation import check_finite, check_int, check_positive, to_base
from .operator import (
    MAX_NODES,
    _check_n,
    _check_sigma,
    _entropy_nats,
    _full,
    _gauss,
    _half_grid,
    _solve_even,
    _solve_tanh,
)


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
