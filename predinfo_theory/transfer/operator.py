"""The transfer operator of the noisy tanh map, its stationary density, entropies and MI.

The process of eqs. (6)-(8) for one channel is ``x' = tanh(c x) + xi``, ``xi ~ N(0, sigma^2)``.
Its stationary density solves ``p(x') = int K(x'|x) p(x) dx`` with the Gaussian kernel
``K(x'|x) = N(x'; tanh(c x), sigma^2)`` (eqs. 14-15 with the linear drift replaced by tanh).
It is computed by the Nystrom method on a uniform (trapezoid) grid covering
``[-1 - 10 sigma, 1 + 10 sigma]``, exploiting the symmetry ``x -> -x``: the map is odd, so
the operator splits into an even part (which carries the stationary density and has a
*simple* eigenvalue 1 however high the barrier between the two modes is) and an odd part
(whose leading eigenvalue lambda_2 gives the mode-switching time, :mod:`.spectral`).

Accuracy: the trapezoid rule is spectrally accurate for smooth integrands that decay at the
ends; the node spacing is ``min(sigma, 0.5) / (2 max(1, |c|))`` (half the narrowest
width of the kernel in x), for which the refinement error (``StationaryDensity.error``)
is below 2e-12 bits for c in [0, 8] and sigma in [0.003, 3] (measured; see the tests).

With additive Gaussian noise ``H(X_{t+1} | X_t) = 1/2 log2(2 pi e sigma^2)`` exactly, so
``I(X_{t+1}; X_t) = H(X) - 1/2 log2(2 pi e sigma^2)`` (eq. 21) with ``H(X)`` the
differential entropy of the stationary density.  The paper's simulated estimates use 30
bins instead; :func:`~predinfo_theory.transfer.binned_quantities` gives the exact
infinite-sample limit of those plug-in estimates.

The grid and solver helpers (``_half_grid``, ``_solve_tanh``, ...) are private to
:mod:`predinfo_theory.transfer` and imported by its other modules; the trapezoid rule and
the kernel are in :mod:`._kernel`; the exact entropies and MI on this solver in
:mod:`.information`.

May import: numpy, scipy.linalg, :mod:`predinfo_theory._threads`, :mod:`predinfo_theory._units`,
:mod:`predinfo_theory._validation`, :mod:`._kernel`.
"""

from __future__ import annotations

import dataclasses
import math
from collections.abc import Callable
from functools import lru_cache

import numpy as np
import scipy.linalg
from numpy.typing import ArrayLike

from .._threads import one_thread
from .._units import from_nats
from .._validation import as_finite_array, check_finite, check_flag, check_int, check_positive
from ._kernel import _gauss, _trapezoid

#: interval half-width is 1 + TAIL * sigma (mass outside ~ exp(-TAIL^2/2) ~ 2e-22)
TAIL = 10.0
#: nodes per narrowest kernel width sigma / max(1, |c|)
RESOLUTION = 2.0
#: largest half-grid size accepted (memory: a dense n x n float64 matrix)
MAX_NODES = 4000


def _check_sigma(sigma: float) -> float:
    return check_positive("sigma", sigma)


def _width(c: float, sigma: float) -> float:
    """Narrowest scale of the integrand in x: the kernel width sigma / max(1, |c|), and
    tanh(c x) itself (poles at distance pi / (2|c|) from the real axis) for large sigma."""
    return min(sigma, 0.5) / max(1.0, abs(c))


def _nodes_needed(c: float, sigma: float) -> float:
    """The node count :func:`auto_nodes` asks for, as a float (inf where it overflows)."""
    with np.errstate(over="ignore"):
        h = _width(c, sigma) / RESOLUTION
        need = (1.0 + TAIL * sigma) / h if h > 0 else math.inf
    return need + 1.0 if math.isfinite(need) else math.inf


def resolvable_range(c: float, sigma: float) -> str:
    """In words: which |c| the grid resolves at this sigma, which sigma at this c.

    At most N = MAX_NODES nodes of spacing min(sigma, 0.5) / (2 m), m = max(1, |c|), on
    [0, 1 + TAIL sigma]: m <= (N - 1) min(sigma, 0.5) / (2 (1 + TAIL sigma)) and
    2 m / (N - 1 - 2 TAIL m) <= sigma <= ((N - 1) / (4 m) - 1) / TAIL."""
    big = MAX_NODES - 1
    cmax = big * min(sigma, 0.5) / (RESOLUTION * (1.0 + TAIL * sigma))
    at_sigma = (f"at sigma = {sigma:g} it resolves |c| <= {cmax:.4g}" if cmax >= 1 else
                f"at sigma = {sigma:g} it resolves no c at all")
    m = max(1.0, abs(c)) if math.isfinite(c) else math.inf
    lo = RESOLUTION * m / (big - RESOLUTION * TAIL * m) if big > RESOLUTION * TAIL * m else None
    hi = (big / (2 * RESOLUTION * m) - 1.0) / TAIL
    at_c = (f"at c = {c:g} no sigma is resolvable" if lo is None or hi < lo else
            f"at c = {c:g} it resolves sigma in [{lo:.3g}, {hi:.3g}]")
    return f"{at_sigma}; {at_c}"


def auto_nodes(c: float, sigma: float) -> int:
    """Default half-grid size: spacing ``min(sigma, 0.5) / (2 max(1, |c|))`` on
    ``[0, 1 + TAIL * sigma]``.

    Raises ValueError (naming the resolvable range of c and sigma) when the count is
    beyond any dense grid (more than 10**9 nodes, or an overflow)."""
    c = check_finite("c", c)
    sigma = _check_sigma(sigma)
    need = _nodes_needed(c, sigma)
    if need > 1e9:
        raise ValueError(f"c = {c!r}, sigma = {sigma!r} cannot be resolved by the dense "
                         f"transfer operator (it would need about {need:.3g} nodes > "
                         f"MAX_NODES = {MAX_NODES}); {resolvable_range(c, sigma)}")
    return max(33, int(math.ceil(need)))


def _check_n(n, c: float, sigma: float) -> int:
    """Validate the ``nodes`` argument of the public functions (None: :func:`auto_nodes`)."""
    if n is None:
        n = auto_nodes(c, sigma)
        if n > MAX_NODES:
            raise ValueError(
                f"sigma={sigma!r} with c={c!r} needs nodes={n} (spacing "
                f"sigma/(2 max(1,|c|)) on [0, 1+{TAIL:g} sigma]) > MAX_NODES={MAX_NODES}: "
                f"too small a noise (or too large a gain) for the dense transfer operator; "
                f"{resolvable_range(c, sigma)}"
            )
        return n
    n = check_int("nodes", n, minimum=9)
    if n > MAX_NODES:
        raise ValueError(f"nodes must be <= MAX_NODES={MAX_NODES}, got {n}")
    h = (1.0 + TAIL * sigma) / (n - 1)
    if h > _width(c, sigma):
        if _nodes_needed(c, sigma) > MAX_NODES:
            raise ValueError(f"c = {c!r}, sigma = {sigma!r} cannot be resolved with nodes = "
                             f"{n} <= MAX_NODES = {MAX_NODES}; {resolvable_range(c, sigma)}")
        raise ValueError(
            f"nodes={n} too small: node spacing {h:.3g} exceeds the kernel width "
            f"min(sigma, 0.5)/max(1,|c|) = {_width(c, sigma):.3g} (need nodes >= "
            f"{int(math.ceil((1 + TAIL * sigma) / _width(c, sigma))) + 1})"
        )
    return n


def _half_grid(sigma: float, n: int, half_width: float | None = None):
    xw = 1.0 + TAIL * sigma if half_width is None else half_width
    return _trapezoid(0.0, xw, n)


def _even_operator(x: ArrayLike, w, m, sigma: float):
    """B[i, j] = w_j (K(x_i|x_j) + K(-x_i|x_j)) on the folded grid x >= 0."""
    return (_gauss((x[:, None] - m[None, :]) / sigma, sigma)
            + _gauss((x[:, None] + m[None, :]) / sigma, sigma)) * w[None, :]


def _solve_even(x: ArrayLike, w, m, sigma: float):
    """Stationary density on the folded grid (normalised on the full line)."""
    b = _even_operator(x, w, m, sigma)
    v = 2.0 * w  # full-line mass of an even function
    u = np.full(x.size, 1.0 / (2.0 * x[-1]))
    a = np.eye(x.size) - b + np.outer(u, v)
    with one_thread(x.size):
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

    @property
    def unit(self) -> str:
        """The unit of ``entropy_bits``: ``"bit"``."""
        return "bit"

    def __repr__(self) -> str:
        return (f"StationaryDensity(c={self.c:g}, sigma={self.sigma:g}, "
                f"{self.nodes.size} nodes, H={self.entropy_bits:.6g} bit, "
                f"error={self.error:.2g})")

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


def _full(x: ArrayLike, w, p):
    """Unfold the half grid: nodes, trapezoid weights (centre node h) and values."""
    wf = np.concatenate([w[:0:-1], w])
    wf[x.size - 1] = 2.0 * w[0]
    return np.concatenate([-x[:0:-1], x]), wf, np.concatenate([p[:0:-1], p])


def nystrom_entropy(drift: Callable[[np.ndarray], np.ndarray], sigma: float, *,
                    half_width: float, nodes: int, base: float = 2) -> float:
    """Differential entropy of the stationary density of ``x' = drift(x) + N(0, sigma^2)``.

    The same folded Nystrom solver as for the tanh map, for any *odd* vectorised
    ``drift`` (a test route: the linear map ``drift(x) = c x`` has the Gaussian density
    of eq. 13 and ``H = 1/2 log2(2 pi e sigma^2 / (1 - c^2))``).

    Examples
    --------
    >>> s, c = 0.1, 0.6
    >>> h = nystrom_entropy(lambda x: c * x, s, half_width=12 * s / 0.8, nodes=200)
    >>> bool(abs(h - 0.5 * np.log2(2 * np.pi * np.e * s * s / (1 - c * c))) < 1e-10)
    True
    """
    if not callable(drift):
        raise ValueError(f"drift must be a callable drift(x) -> array, got {drift!r}")
    sigma = check_positive("sigma", sigma, minimum=1e-6, maximum=1e6)
    half_width = check_positive("half_width", half_width, minimum=1e-6, maximum=1e6)
    n = check_int("nodes", nodes, minimum=9, maximum=MAX_NODES)
    if half_width / (n - 1) > sigma:
        raise ValueError(f"nodes = {n} too small: the spacing half_width / (nodes - 1) = "
                         f"{half_width / (n - 1):.3g} exceeds sigma = {sigma:g}")
    x, w = _half_grid(sigma, n, half_width)
    m = as_finite_array("drift(x)", drift(x))
    if m.shape != x.shape:
        raise ValueError(f"drift(x) must return an array of the shape of x {x.shape}, got "
                         f"shape {m.shape}")
    p, _ = _solve_even(x, w, m, sigma)
    return float(from_nats(_entropy_nats(p, w), base))


def stationary_density(c: float, sigma: float, *, nodes: int | None = None,
                       refine: bool = True) -> StationaryDensity:
    """Stationary density of the noisy tanh map ``x' = tanh(c x) + N(0, sigma^2)``.

    Parameters
    ----------
    c : float
        Gain (any finite real; the density depends on ``|c|`` only).
    sigma : float
        Noise standard deviation, > 0.
    nodes : int, optional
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
        ``sigma <= 0``, non-finite ``c``, ``nodes`` too small or too large.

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
    refine = check_flag("refine", refine)
    n = _check_n(nodes, c, sigma)
    x, w, p, h = _solve_tanh(c, sigma, n)
    err = derr = math.nan
    if refine and 2 * n - 1 <= MAX_NODES:
        _, _, p2, h2 = _solve_tanh(c, sigma, 2 * n - 1)
        err = abs(h2 - h) / math.log(2)
        derr = float(np.max(np.abs(p2[::2] - p)))
    xf, wf, pf = _full(x, w, p)
    return StationaryDensity(c, sigma, xf, wf, pf, h / math.log(2), err, derr)
