"""The transfer operator of the two-channel loop on a 2-D grid, and its stationary density.

The loop of eqs. (2), (7)-(8) with a general 2x2 controller is
``x_{t+1} = tanh(C x_t) + sigma xi_{t+1}``, ``xi ~ N(0, 1_2)``.  Its kernel is a product of
two 1-D Gaussians, ``K(x'|x) = N(x'_1; m_1(x), sigma^2) N(x'_2; m_2(x), sigma^2)`` with
``m = tanh(C x)``.  On a tensor trapezoid grid ``x_j`` (n nodes per axis, N = n^2 source
points ``s = (j, k)``) the Nystrom operator is applied as

    p'(a, b) = sum_s A[a, s] B[b, s] w_s p_s,   A[a, s] = N(x_a; m_1(s)),  B[b, s] = N(x_b; m_2(s)),

one matrix product of the ``n x N`` factor ``A`` and the ``N x n`` factor ``diag(w p) B^T``:
``O(n^4)`` work and ``O(n^3)`` memory, never the dense ``n^2 x n^2`` matrix.

Symmetries.  A signed permutation T (a reflection or a quarter turn of the square)
commutes with tanh, so it commutes with the loop whenever ``T C T^T = C``; the stationary
density is then T-invariant.  :func:`symmetry_group` finds that subgroup (always ``x -> -x``;
all eight for ``C = c 1``; the swap ``x_1 <-> x_2`` for ``[[c, d], [d, c]]``; the quarter
turn for ``[[c, d], [-d, c]]``) and the Krylov solver works on the invariant subspace: the
operator is followed by the projection onto it, so modes related by a symmetry carry equal
weight however rarely the loop switches between them (the 1-D code's even subspace, in 2-D).

Grid.  The box is ``[-X, X]^2`` with ``X = tanh(g X) + TAIL sigma`` (the invariant box of the
map plus TAIL noise widths; ``g`` the largest absolute row sum of C), the spacing
``min(sigma, 0.5) / (RESOLUTION max(1, g))`` (the narrowest width of the kernel as a function
of the source point).  The refinement grid has REFINE times as many nodes per axis; the
difference of the two results is the error estimate reported with every value.  The
Krylov solver and the stationary density are in :mod:`.solver`.

May import: numpy, scipy (optimize, sparse.linalg),
:mod:`predinfo_theory._validation`, :mod:`predinfo_theory.transfer._kernel` (the trapezoid
grid and the Gaussian kernel it shares with the one-channel operator).
"""

from __future__ import annotations

import math

import numpy as np
from numpy.typing import ArrayLike

from .._validation import as_finite_array, check_flag, check_int, check_positive
from ..transfer._kernel import _gauss, _trapezoid

__all__ = ["loop_grid_size", "symmetry_group", "as_controller", "check_sigma", "check_wheel",
           "TAIL", "RESOLUTION", "REFINE", "MAX_BYTES", "SIGMA_MIN", "SIGMA_MAX"]

#: the box reaches TAIL noise widths beyond the map's invariant box (mass outside ~1e-15)
TAIL = 8.0
#: nodes per narrowest kernel width sigma / max(1, g)
RESOLUTION = 1.25
#: node-count ratio of the refinement grid
REFINE = 1.5
#: smallest sigma accepted at all (the density values, ~1/sigma^2, stay finite)
SIGMA_MIN = 1e-100
#: largest sigma accepted at all (the box TAIL sigma and its grid stay finite; any sigma
#: much above 1 is refused by the grid-size check anyway)
SIGMA_MAX = 1e6
#: largest memory (bytes) the operator of the finest grid may take: two n x n^2 float64
#: factors and one product temporary, 24 n^3 bytes
MAX_BYTES = 2.0e9

_SIGNED_PERMUTATIONS = tuple(
    np.array(t, dtype=float) for t in (
        [[1, 0], [0, 1]], [[-1, 0], [0, -1]], [[-1, 0], [0, 1]], [[1, 0], [0, -1]],
        [[0, 1], [1, 0]], [[0, -1], [-1, 0]], [[0, -1], [1, 0]], [[0, 1], [-1, 0]]))
_NAMES = ("identity", "x->-x", "x1->-x1", "x2->-x2", "x1<->x2", "x1<->-x2",
          "quarter turn", "quarter turn back")


def as_controller(C: ArrayLike, name: str = "C") -> np.ndarray:
    """Validate a finite 2x2 controller matrix (eq. 2) and return it as a float array."""
    C = as_finite_array(name, C)
    if C.shape != (2, 2):
        raise ValueError(f"{name} must be a 2x2 matrix, got shape {C.shape}")
    return C


def check_sigma(sigma) -> float:
    """Validate the loop's noise: finite, in [SIGMA_MIN, SIGMA_MAX] (errors name sigma)."""
    sigma = check_positive("sigma", sigma)
    if not SIGMA_MIN <= sigma <= SIGMA_MAX:
        raise ValueError(f"sigma must be in [{SIGMA_MIN:g}, {SIGMA_MAX:g}] (density values "
                         f"~1/sigma^2 and the box ~{TAIL:g} sigma must stay finite), "
                         f"got {sigma!r}")
    return sigma


def check_wheel(wheel, name: str = "wheel") -> int:
    """Validate a wheel number: the integer 1 or 2 (errors name ``name``).

    Wheels are numbered 1 and 2 (the paper's) in arguments; in arrays (C, states of shape
    (..., 2)) wheel 1 is index 0 and wheel 2 index 1."""
    wheel = check_int(name, wheel, integral_float=False)   # a label, not a count
    if wheel not in (1, 2):
        raise ValueError(f"{name} must be 1 or 2, got {wheel!r}")
    return wheel


def symmetry_group(C: ArrayLike) -> tuple[str, ...]:
    """Names of the signed permutations T with ``T C T^T = C`` (they commute with the loop).

    Examples
    --------
    >>> symmetry_group([[1.1, 0.2], [0.2, 1.1]])
    ('identity', 'x->-x', 'x1<->x2', 'x1<->-x2')
    >>> len(symmetry_group(np.eye(2)))
    8
    """
    return tuple(_NAMES[i] for i in _group_indices(as_controller(C)))


def _group_indices(C: np.ndarray) -> tuple[int, ...]:
    tol = 1e-13 * (1.0 + float(np.max(np.abs(C))))
    return tuple(i for i, T in enumerate(_SIGNED_PERMUTATIONS)
                 if np.max(np.abs(T @ C @ T.T - C)) <= tol)


def _gain(C: np.ndarray) -> float:
    return float(np.max(np.sum(np.abs(C), axis=1)))


def _half_width(C: np.ndarray, sigma: float) -> float:
    """Largest root of ``X = tanh(g X) + TAIL sigma`` (unique on X > 0: the rhs is concave)."""
    from scipy.optimize import brentq

    g, t = _gain(C), TAIL * sigma
    if g == 0.0:
        return t

    def f(X):
        return math.tanh(g * X) + t - X

    b = 1.0 + t + 1e-12
    if f(b) >= 0.0:   # rounding at huge sigma: the root is 1 + t to double precision
        return b
    return float(brentq(f, 0.0, b, xtol=1e-13 * t))


def _spacing(C: np.ndarray, sigma: float, resolution: float) -> float:
    return min(sigma, 0.5) / (resolution * max(1.0, _gain(C)))


def loop_grid_size(C: ArrayLike, sigma: float, *, refine: bool = True) -> dict:
    """Nodes per axis and memory of the grid(s) :func:`loop_stationary_density` would use.

    Returns a dict with ``n`` (nodes per axis), ``n_refined`` (0 without ``refine``),
    ``half_width`` X of the box ``[-X, X]^2`` and ``bytes`` (operator memory of the finest
    grid, 24 n^3).  Raises ValueError if that exceeds :data:`MAX_BYTES`.

    Examples
    --------
    >>> g = loop_grid_size(np.diag([1.1, 1.1]), 0.1)   # spacing 0.1 / (1.25 * 1.1)
    >>> g["n"], g["n_refined"], round(g["half_width"], 3)
    (51, 77, 1.759)
    """
    C = as_controller(C)
    sigma = check_sigma(sigma)
    refine = check_flag("refine", refine)
    X = _half_width(C, sigma)
    per_axis = 2.0 * math.ceil(X / _spacing(C, sigma, RESOLUTION)) + 1.0   # float: no overflow
    finest = per_axis * (REFINE if refine else 1.0)
    need = 24.0 * min(finest, 1e100) ** 3
    if not need <= MAX_BYTES:
        raise ValueError(
            f"sigma={sigma!r} with C={C.tolist()} is outside what the grid resolves: it "
            f"needs ~{finest:.3g} nodes per axis (spacing min(sigma, 0.5)/({RESOLUTION:g} "
            f"max(1, g)) with g = {_gain(C):.3g} on [-{X:.3g}, {X:.3g}]^2) and "
            f"{need / 1e9:.3g} GB of operator memory > MAX_BYTES = {MAX_BYTES / 1e9:.2f} GB "
            "(sigma too small for the gain)")
    n = max(int(per_axis), 21)
    nr = (2 * int(math.ceil(REFINE * (n - 1) / 2)) + 1) if refine else 0
    need = 24.0 * max(n, nr) ** 3
    return {"n": n, "n_refined": nr, "half_width": X, "bytes": need}


def _means(C, x):
    """m = tanh(C x) at the N = n^2 source points s = (j, k), j the x_1 index: (2, N)."""
    x1, x2 = np.meshgrid(x, x, indexing="ij")
    return np.tanh(C @ np.stack([x1.ravel(), x2.ravel()]))


class _Operator:
    """The product-structure Nystrom operator of one grid (module docstring)."""

    def __init__(self, C, sigma, X, n):
        self.C, self.sigma, self.n = C, sigma, n
        self.x, self.w = _trapezoid(-X, X, n)
        self.W = np.outer(self.w, self.w).ravel()
        m = _means(C, self.x)
        self.m = m
        self.A = _gauss((self.x[:, None] - m[0][None, :]) / sigma, sigma)   # (n, N)
        self.Bt = np.ascontiguousarray(
            _gauss((self.x[:, None] - m[1][None, :]) / sigma, sigma).T)     # (N, n)
        self.perms = [_permutation(T, n) for T in _SIGNED_PERMUTATIONS]

    def apply(self, p: np.ndarray) -> np.ndarray:
        """K p for p of shape (N,) (values at the nodes, x_1 index first)."""
        return (self.A @ ((self.W * p)[:, None] * self.Bt)).ravel()

    def apply_even(self, p: np.ndarray) -> np.ndarray:
        """K p for p symmetrised under x -> -x first: half the work (K commutes with the
        reflection, so (K p)(-x) = (K p)(x) and only the rows x_1 >= 0 are computed)."""
        n, mid = self.n, (self.n - 1) // 2
        pe = 0.5 * (p + p[::-1])                       # the flat reversal is x -> -x
        half = self.A[mid:] @ ((self.W * pe)[:, None] * self.Bt)   # rows x_1 >= 0
        out = np.empty((n, n))
        out[mid:] = half
        out[:mid] = half[:0:-1, ::-1]
        return out.ravel()

    def project(self, p: np.ndarray, group) -> np.ndarray:
        """Average of p over the symmetry group (projection onto the invariant subspace)."""
        if len(group) == 1:
            return p
        return sum(p[self.perms[i]] for i in group) / len(group)


def _permutation(T: np.ndarray, n: int) -> np.ndarray:
    """Flat index map: (p o T)[j, k] = p at the node T (x_j, x_k) (signed permutation)."""
    j, k = np.meshgrid(np.arange(n), np.arange(n), indexing="ij")
    src = [j, k]
    idx = []
    for row in T:
        axis = int(np.nonzero(row)[0][0])
        i = src[axis]
        idx.append(i if row[axis] > 0 else n - 1 - i)
    return (idx[0] * n + idx[1]).ravel()
