"""Stationary density of the two-channel loop: Krylov solver, entropies, refinement.

The leading eigenvector of the Nystrom operator of :mod:`.operator` (followed by the
projection onto the subspace invariant under the symmetries of C) is found by ARPACK
(``scipy.sparse.linalg.eigs`` on a ``LinearOperator``); from it come the 2-D entropy and
the joint densities of each wheel's ``(x_i', x_i)``, cached per (C, sigma, grid).  The
refinement grid starts from the coarse solution interpolated by the Nystrom formula.

May import: numpy, scipy.sparse.linalg, :mod:`.operator`, :mod:`predinfo_theory._threads`
(BLAS on one thread: the threaded GEMM of these small factors is up to 50x slower),
:mod:`predinfo_theory._validation`, :mod:`predinfo_theory.transfer._kernel` (the kernel).
"""

from __future__ import annotations

import dataclasses
import math
from functools import lru_cache

import numpy as np
from numpy.typing import ArrayLike

from .._threads import one_thread
from ..transfer._kernel import _gauss
from .operator import (
    _NAMES,
    _group_indices,
    _means,
    _Operator,
    as_controller,
    check_sigma,
    check_wheel,
    loop_grid_size,
)

__all__ = ["LoopDensity", "loop_stationary_density"]


def _krylov_stationary(op: _Operator, group, v0: np.ndarray):
    """Leading eigenvector of (projection o K) by ARPACK: the stationary density."""
    from scipy.sparse.linalg import ArpackError, ArpackNoConvergence, LinearOperator, eigs

    N = op.n * op.n
    # x -> -x is in every group: projection o K = projection o K o (even part)
    lin = LinearOperator((N, N), matvec=lambda v: op.project(op.apply_even(v.ravel()), group),
                         dtype=float)
    v0 = op.project(v0, group)
    try:
        vals, vecs = eigs(lin, k=1, which="LR", v0=v0, tol=1e-14, ncv=min(N - 2, 24),
                          maxiter=20 * N)
    except (ArpackNoConvergence, ArpackError) as exc:
        raise RuntimeError(f"ARPACK found no stationary density for C={op.C.tolist()}, "
                           f"sigma={op.sigma!r} on {op.n}^2 nodes: {exc}") from None
    lam = complex(vals[0])
    if abs(lam - 1.0) > 1e-4:   # coarse scan grids: quadrature of the mass ~1e-6
        raise RuntimeError(f"leading eigenvalue {lam} is not 1 for C={op.C.tolist()}, "
                           f"sigma={op.sigma!r} on {op.n}^2 nodes: mass leaves the box")
    p = vecs[:, 0].real
    p = p * np.sign(op.W @ p)
    p = op.project(op.apply(p), group)  # Nystrom polishing step, as in 1-D
    p = np.maximum(p, 0.0)
    return p / (op.W @ p), lam


def _entropy(p: np.ndarray, weights: np.ndarray) -> float:
    """-sum weights p ln p (nats) over positive values."""
    pos = p > 0
    return float(-np.sum(weights[pos] * p[pos] * np.log(p[pos])))


def _wheel_joints(op: _Operator, p: np.ndarray):
    """Joint densities of (x_i', x_i) on the grid for i = 1, 2: two (n, n) arrays."""
    n = op.n
    P = p.reshape(n, n)
    A3 = op.A.reshape(n, n, n)          # A[a, j, k]
    B3 = op.Bt.T.reshape(n, n, n)       # B[b, j, k]
    J1 = np.einsum("ajk,jk->aj", A3, P * op.w[None, :])
    J2 = np.einsum("bjk,jk->bk", B3, P * op.w[:, None])
    return J1, J2


def _summary(op: _Operator, p: np.ndarray, lam: complex) -> dict:
    """Entropies (nats) of the stationary density and of the per-wheel joints."""
    w2 = np.outer(op.w, op.w)
    out = {"x": op.x, "w": op.w, "p": p.reshape(op.n, op.n), "eigenvalue": lam,
           "H": _entropy(p, op.W)}
    for i, J in enumerate(_wheel_joints(op, p), start=1):
        now = np.sum(J * op.w[:, None], axis=0)                     # marginal of x_i
        nxt = np.sum(J * op.w[None, :], axis=1)                     # marginal of x_i'
        out[f"H{i}"] = _entropy(now, op.w)
        out[f"H{i}_next"] = _entropy(nxt, op.w)
        out[f"H{i}_joint"] = _entropy(J.ravel(), w2.ravel())
        with np.errstate(divide="ignore", invalid="ignore"):
            ratio = J / np.outer(nxt, now)
            lr = np.where(J > 0, np.log(np.where(J > 0, ratio, 1.0)), 0.0)
        out[f"I{i}"] = float(np.sum(w2 * J * lr))
    for v in out.values():
        if isinstance(v, np.ndarray):
            v.setflags(write=False)
    return out


@lru_cache(maxsize=256)
def _solve(Ckey: tuple, sigma: float, X: float, n: int, start_n: int = 0) -> dict:
    """Stationary density and entropies on the n-node grid (cached by C, sigma, X, n).

    ``start_n``: a coarser grid whose solution, interpolated by the Nystrom formula, is
    the Krylov start vector (the refinement solve then needs few iterations)."""
    C = np.array(Ckey, dtype=float).reshape(2, 2)
    group = _group_indices(C)
    op = _Operator(C, sigma, X, n)
    if start_n:
        coarse = _solve(Ckey, sigma, X, start_n)
        xc, wc = coarse["x"], coarse["w"]
        mc = _means(C, xc)
        qc = (np.outer(wc, wc) * coarse["p"]).ravel()
        Ac = _gauss((op.x[:, None] - mc[0][None, :]) / sigma, sigma)
        Bc = _gauss((op.x[:, None] - mc[1][None, :]) / sigma, sigma)
        v0 = (Ac @ (qc[:, None] * Bc.T)).ravel()
    else:
        v0 = np.exp(-0.5 * (op.x[:, None] ** 2 + op.x[None, :] ** 2)).ravel()
    with one_thread():
        p, lam = _krylov_stationary(op, group, v0)
        return _summary(op, p, lam)


def _solutions(C: np.ndarray, sigma: float, refine: bool):
    """(coarse, refined or None, grid info) for a validated C and sigma."""
    info = loop_grid_size(C, sigma, refine=refine)
    key = tuple(float(v) for v in C.ravel())
    coarse = _solve(key, sigma, info["half_width"], info["n"])
    fine = (_solve(key, sigma, info["half_width"], info["n_refined"], info["n"])
            if refine else None)
    return coarse, fine, info


@dataclasses.dataclass(frozen=True)
class LoopDensity:
    """Stationary density of the loop ``x' = tanh(C x) + N(0, sigma^2 1)`` on a grid.

    Attributes
    ----------
    C : ndarray (2, 2)
    sigma : float
    nodes, weights : ndarray (n,)
        Trapezoid nodes and weights of each axis of ``[-X, X]^2``.
    values : ndarray (n, n)
        ``p(x_1 = nodes[j], x_2 = nodes[k])`` at ``[j, k]``; ``weights @ values @ weights``
        is 1.
    entropy_bits : float
        Differential entropy H(X_1, X_2) in bits.
    error : float
        ``|H_n - H_{n'}|`` in bits against the refinement grid (n' = REFINE n nodes per
        axis; ``nan`` without refinement).
    symmetries : tuple of str
        The symmetry group used (:func:`symmetry_group`).
    eigenvalue : complex
        The Krylov eigenvalue (1 up to the mass leaving the box, ~1e-15).
    """

    C: np.ndarray
    sigma: float
    nodes: np.ndarray
    weights: np.ndarray
    values: np.ndarray
    entropy_bits: float
    error: float
    symmetries: tuple
    eigenvalue: complex

    @property
    def unit(self) -> str:
        """The unit of ``entropy_bits``: ``"bit"``."""
        return "bit"

    def __repr__(self) -> str:
        return (f"LoopDensity(C={np.asarray(self.C).tolist()}, sigma={self.sigma:g}, "
                f"{self.nodes.size}x{self.nodes.size} nodes, H={self.entropy_bits:.6g} bit, "
                f"error={self.error:.2g})")

    def marginal(self, wheel: int) -> np.ndarray:
        """Marginal density of wheel 1 or 2 at the nodes, shape (n,).

        Raises
        ------
        ValueError
            ``wheel`` is not the integer 1 or 2.
        """
        axis = {1: 1, 2: 0}[check_wheel(wheel)]
        return np.sum(self.values * (self.weights[None, :] if axis == 1
                                     else self.weights[:, None]), axis=axis)


def loop_stationary_density(C: ArrayLike, sigma: float, *,
                            refine: bool = True) -> LoopDensity:
    """Stationary density of the two-channel loop ``x_{t+1} = tanh(C x_t) + sigma xi_{t+1}``.

    Parameters
    ----------
    C : array_like, shape (2, 2)
        Controller matrix of eq. (2) (eq. 3: ``C = diag(c, c)``), finite.
    sigma : float
        Noise standard deviation per channel, > 0.
    refine : bool
        Also solve on the refinement grid and report the difference as ``error``.

    Returns
    -------
    LoopDensity

    Raises
    ------
    ValueError
        ``C`` not a finite 2x2 matrix, ``sigma <= 0``, or sigma so small that the grid
        needs more than :data:`.operator.MAX_BYTES` of memory (the message gives nodes and bytes).
    RuntimeError
        If ARPACK does not converge or its eigenvalue is not 1 (never seen in tests).

    Notes
    -----
    The 2-D analogue of eq. (15)'s marginal: the leading eigenvector (eigenvalue 1) of the
    Nystrom operator (module docstring) on the subspace invariant under the symmetries of
    C, found by ARPACK (``scipy.sparse.linalg.eigs`` on a ``LinearOperator``).

    Examples
    --------
    >>> d = loop_stationary_density(np.diag([0.5, 0.5]), 0.2)
    >>> round(float(d.weights @ d.values @ d.weights), 12)
    1.0
    >>> d.error < 1e-8
    True
    """
    C = as_controller(C)
    sigma = check_sigma(sigma)
    coarse, fine, _ = _solutions(C, sigma, refine)
    err = abs(fine["H"] - coarse["H"]) / math.log(2) if fine is not None else math.nan
    return LoopDensity(C.copy(), sigma, coarse["x"], coarse["w"], coarse["p"],
                       coarse["H"] / math.log(2), err,
                       tuple(_NAMES[i] for i in _group_indices(C)), coarse["eigenvalue"])

