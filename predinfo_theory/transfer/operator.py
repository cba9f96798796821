"""The discretised transfer operator of the noisy tanh map: grid, kernel and solver.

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

May import: numpy, scipy.linalg, :mod:`predinfo_theory._validation`.  Imported by the other
modules of :mod:`predinfo_theory.transfer`.
"""

from __future__ import annotations

import contextlib
import math
from functools import lru_cache

import numpy as np
import scipy.linalg

from .._validation import check_int, check_positive

#: interval half-width is 1 + TAIL * sigma (mass outside ~ exp(-TAIL^2/2) ~ 2e-22)
TAIL = 10.0
#: nodes per narrowest kernel width sigma / max(1, |c|)
RESOLUTION = 2.0
#: largest half-grid size accepted (memory: a dense n x n float64 matrix)
MAX_NODES = 4000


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
